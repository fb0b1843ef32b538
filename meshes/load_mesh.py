"""Read a triangle mesh from any file format trimesh reads."""

from pathlib import Path

import numpy as np

from .check_mesh import MeshError, check_mesh


def load_mesh(path):
    """Read ``path`` as one triangle mesh, merging the parts of a scene.

    Parameters
    ----------
    path : str or Path

    Returns
    -------
    V : (nv, 3) float64
    F : (nf, 3) int64
        Faces in file order, vertices not merged (so face order and count match the file).

    Raises
    ------
    MeshError
        Missing, empty or unreadable file, or a mesh that :func:`check_mesh` refuses.
    """
    import trimesh

    path = Path(path)
    if path.is_dir():
        raise MeshError(f"{path}: is a directory: give a mesh file in it")
    if not path.is_file():
        raise MeshError(f"{path}: no such file")
    if path.stat().st_size == 0:
        raise MeshError(f"{path}: the file is empty")
    try:
        loaded = trimesh.load(path, process=False, force="mesh")
    except Exception as error:  # noqa: BLE001 -- trimesh raises many kinds for a bad file
        raise MeshError(f"{path}: cannot read it as a mesh ({type(error).__name__}: {error}); "
                        "is it complete, and in the format its extension names?") from None
    V = np.asarray(getattr(loaded, "vertices", np.empty((0, 3))))
    F = np.asarray(getattr(loaded, "faces", np.empty((0, 3))))
    if len(F) == 0:
        raise MeshError(f"{path}: the file holds no triangles")
    try:
        return check_mesh(V, F)
    except MeshError as error:
        raise MeshError(f"{path}: {error}") from None
