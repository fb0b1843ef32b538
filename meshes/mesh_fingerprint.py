"""A short fingerprint of a mesh, to tell at once whether two builds made the same surface."""

import hashlib

import numpy as np

from .bounding_box_diagonal import bounding_box_diagonal

#: Vertices are compared on a grid of this step, relative to the bounding-box diagonal: far
#: coarser than another CPU's rounding (about 1e-16), far finer than any change of triangulation.
FINGERPRINT_STEP = 1e-7


def mesh_fingerprint(V, F):
    """Facet and vertex counts, and a hash of the facets and of the vertices on a fine grid.

    Parameters
    ----------
    V : (n, 3) array_like of float
    F : (m, 3) array_like of int

    Returns
    -------
    dict
        ``facets`` and ``vertices`` (counts), ``sha256`` (16 hexadecimal digits of the
        SHA-256 of ``F`` and of ``V`` rounded to :data:`FINGERPRINT_STEP` times the
        bounding-box diagonal, both as little-endian int64).

    Raises
    ------
    ValueError
        If ``V`` is not ``(n, 3)`` or ``F`` not ``(m, 3)``.
    """
    V = np.asarray(V, dtype=np.float64)
    F = np.asarray(F)
    if V.ndim != 2 or V.shape[1] != 3 or F.ndim != 2 or F.shape[1] != 3:
        raise ValueError(f"mesh_fingerprint takes V (n, 3) and F (m, 3), got {V.shape} and {F.shape}")
    step = FINGERPRINT_STEP * max(bounding_box_diagonal(V), np.finfo(float).tiny)
    grid = np.rint(V / step).astype("<i8")
    digest = hashlib.sha256(F.astype("<i8").tobytes())
    digest.update(grid.tobytes())
    return {"facets": len(F), "vertices": len(V), "sha256": digest.hexdigest()[:16]}
