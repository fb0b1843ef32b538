"""Write a triangle mesh as a lossless binary PLY (float64 vertices)."""

import numpy as np

from pipeline.atomic_output import atomic_output


def write_ply(path, V, F):
    """Write ``(V, F)`` to ``path`` as binary little-endian PLY with double vertices.

    trimesh's own PLY writer stores float32 vertices, which would move every workflow mesh
    by about 1e-7 of its size; this one keeps the float64 coordinates bit for bit, and the
    faces in order, so that ``meshes.load_mesh(path)`` gives back exactly ``(V, F)``.
    The file is written atomically.

    Parameters
    ----------
    path : str or Path
    V : (nv, 3) float
    F : (nf, 3) int
    """
    V = np.ascontiguousarray(V, dtype="<f8")
    F = np.asarray(F)
    if V.ndim != 2 or V.shape[1] != 3 or F.ndim != 2 or F.shape[1] != 3:
        raise ValueError(f"need (nv, 3) vertices and (nf, 3) faces, got {V.shape} and {F.shape}")
    faces = np.empty(len(F), dtype=[("count", "u1"), ("index", "<i4", (3,))])
    faces["count"] = 3
    faces["index"] = F
    with atomic_output(path) as temporary, open(temporary, "wb") as handle:
        handle.write(header(len(V), len(F)).encode("ascii"))
        handle.write(V.tobytes())
        handle.write(faces.tobytes())


def header(vertices, faces):
    """The PLY header :func:`write_ply` writes for a mesh of this size."""
    return (
        "ply\nformat binary_little_endian 1.0\n"
        f"element vertex {vertices}\n"
        "property double x\nproperty double y\nproperty double z\n"
        f"element face {faces}\n"
        "property list uchar int vertex_indices\nend_header\n"
    )
