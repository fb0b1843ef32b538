"""A mesh coloured per facet by a scalar field, as a PLY file for MeshLab."""

import numpy as np

from pipeline import atomic_output

#: Facets with no value (NaN) are drawn in this neutral grey.
NO_VALUE_RGBA = (128, 128, 128, 255)


def write_colored_ply(path, V, F, values, *, vmin=None, vmax=None, colormap="viridis"):
    """Write ``(V, F)`` with per-face colours from ``values`` on a perceptual colormap.

    Parameters
    ----------
    path : str or Path
        Output ``.ply`` file, written atomically.
    V : (nv, 3) float
    F : (nf, 3) int
    values : (nf,) float
        NaN facets are grey.
    vmin, vmax : float, optional
        Ends of the colour scale; default the finite range of ``values``. Give the same
        pair to several meshes to make their colours comparable.
    colormap : str
        A matplotlib colormap name.

    Returns
    -------
    vmin, vmax : float
        The colour scale used.
    """
    import trimesh
    from matplotlib import colormaps

    values = np.asarray(values, dtype=np.float64)
    if values.shape != (len(F),):
        raise ValueError(f"need one value per facet ({len(F)}), got shape {values.shape}")
    finite = np.isfinite(values)
    if vmin is None:
        vmin = float(values[finite].min()) if finite.any() else 0.0
    if vmax is None:
        vmax = float(values[finite].max()) if finite.any() else 1.0
    span = vmax - vmin if vmax > vmin else 1.0
    scaled = np.clip((np.where(finite, values, vmin) - vmin) / span, 0.0, 1.0)
    colors = (colormaps[colormap](scaled) * 255).round().astype(np.uint8)
    colors[~finite] = NO_VALUE_RGBA
    mesh = trimesh.Trimesh(V, F, face_colors=colors, process=False)
    with atomic_output(path) as temporary:
        mesh.export(temporary, file_type="ply")
    return vmin, vmax
