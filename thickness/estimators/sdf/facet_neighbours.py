"""Facets sharing a vertex: the 1-ring facet neighbourhood of the SDF's smoothing."""

import numpy as np

from thickness.rays.thread_count import thread_count


def facet_neighbours(F, nv, keep=None):
    """Pairs ``(f, g)``, ``f != g``, of facets that share at least one vertex.

    Parameters
    ----------
    F : (nf, 3) int
    nv : int
        Number of vertices.
    keep : (nf,) bool, optional
        Only facets flagged here take part (the others have no neighbours and are no one's).

    Returns
    -------
    rows, cols : (npairs,) int64
        Each unordered pair appears in both orders, sorted by ``rows`` then ``cols``.
    """
    F = np.ascontiguousarray(F, dtype=np.int64)
    keep = np.ones(len(F), dtype=bool) if keep is None else np.ascontiguousarray(keep, dtype=bool)
    from thickness import _core

    offsets, cols = _core.facet_neighbours(F, int(nv), keep, thread_count())
    rows = np.repeat(np.arange(len(F), dtype=np.int64), np.diff(offsets))
    return rows, cols
