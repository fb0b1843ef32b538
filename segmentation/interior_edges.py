"""The interior edges of a triangle mesh: pairs of facets that share an edge."""

import numpy as np


def interior_edges(V, F):
    """Facet pairs across every edge shared by exactly two facets, with the edge's corners.

    Vertices at identical positions count as one (files such as STL repeat them per facet), so
    facets that touch along an edge are neighbours whatever the vertex numbering. An edge of one
    facet only is a border; an edge of three or more facets (non-manifold) is treated as a border
    too, as CGAL's halfedge meshes cannot hold one.

    Parameters
    ----------
    V : (nv, 3) float
    F : (nf, 3) int

    Returns
    -------
    pairs : (ne, 2) int64
        The two facets ``f < g`` of each interior edge, sorted by ``(f, g)``.
    corners : (ne, 4) int64
        Vertex indices ``(a, b, c, d)`` per edge: ``a -> b`` is the edge as ``f`` runs around
        it, ``c`` the third vertex of ``f`` and ``d`` the third vertex of ``g``, the order of
        CGAL's dihedral angle of the edge (meaningful where ``f`` and ``g`` are consistently
        oriented). Indices refer to the first vertex at each position.
    """
    V = np.asanyarray(V, dtype=np.float64)
    F = np.asanyarray(F)
    if V.ndim != 2 or V.shape[1] != 3:
        raise ValueError(f"V must be an (n, 3) array of vertex positions, got shape {V.shape}")
    if F.ndim != 2 or F.shape[1] != 3:
        raise ValueError(f"F must be an (m, 3) array of triangles, got shape {F.shape}")
    _, first, inverse = np.unique(V, axis=0, return_index=True, return_inverse=True)
    welded = first[inverse.reshape(-1)][F.astype(np.int64)]

    nf = len(welded)
    # the three halfedges (a -> b, opposite corner c) of each facet, facet-major
    a = welded.reshape(-1)
    b = welded[:, [1, 2, 0]].reshape(-1)
    c = welded[:, [2, 0, 1]].reshape(-1)
    facet = np.repeat(np.arange(nf, dtype=np.int64), 3)
    proper = a != b  # a facet with a repeated vertex has a zero-length edge: no neighbour there
    a, b, c, facet = a[proper], b[proper], c[proper], facet[proper]

    low, high = np.minimum(a, b), np.maximum(a, b)
    order = np.lexsort((facet, high, low))
    key_low, key_high = low[order], high[order]
    starts = np.flatnonzero(
        np.r_[True, (key_low[1:] != key_low[:-1]) | (key_high[1:] != key_high[:-1])]
    )
    counts = np.diff(np.r_[starts, len(order)])
    first_half = order[starts[counts == 2]]
    second_half = order[starts[counts == 2] + 1]
    # a degenerate facet such as (i, j, i) runs both ways along one edge: not a neighbour of itself
    distinct = facet[first_half] != facet[second_half]
    first_half, second_half = first_half[distinct], second_half[distinct]
    pairs = np.column_stack([facet[first_half], facet[second_half]])
    corners = np.column_stack([a[first_half], b[first_half], c[first_half], c[second_half]])
    by_pair = np.lexsort((pairs[:, 1], pairs[:, 0]))
    return pairs[by_pair], corners[by_pair]
