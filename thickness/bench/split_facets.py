"""Split every facet of a mesh into ``N²`` by an ``N``-frequency grid, keeping it closed."""

import numpy as np


def split_facets(V, F, frequency):
    """Every facet cut into ``frequency²`` by points at barycentric coordinates ``(i, j, l) / N``.

    Points on an edge or at a corner are shared between the facets that hold them, so a
    closed mesh stays closed; a frequency of ``2^L`` gives the points of ``L`` midpoint
    subdivisions (in another facet order). The benchmark uses it to reach sizes between the
    powers of four, e.g. 10,530,370 facets from the 29,170-facet armadillo at ``N = 19``.

    Parameters
    ----------
    V : (nv, 3) float
    F : (nf, 3) int
    frequency : int
        ``N >= 1``: segments per edge.

    Returns
    -------
    V2 : (nv2, 3) float64
        The original vertices first, in their order, then the new points.
    F2 : (nf N², 3) int64
        The sub-facets of facet ``f`` are rows ``f N² … (f + 1) N² - 1``, oriented as ``f``.
    """
    V = np.asarray(V, dtype=np.float64)
    F = np.asarray(F, dtype=np.int64)
    if V.ndim != 2 or V.shape[1] != 3 or F.ndim != 2 or F.shape[1] != 3:
        raise ValueError(f"V must be (n, 3) and F (m, 3), got {V.shape} and {F.shape}")
    if int(frequency) != frequency or frequency < 1:
        raise ValueError(f"frequency must be an integer >= 1, got {frequency!r}")
    n = int(frequency)
    # Grid points of one facet: weights (a, b, c) of its corners, a + b + c = n.
    a, b = np.meshgrid(np.arange(n + 1), np.arange(n + 1), indexing="ij")
    keep = a + b <= n
    weights = np.stack([a[keep], b[keep], n - a[keep] - b[keep]], axis=1)  # (p, 3)
    index = np.full((n + 1, n + 1), -1, dtype=np.int64)
    index[a[keep], b[keep]] = np.arange(len(weights))
    # Sub-facets in grid coordinates, oriented as (corner 0, corner 1, corner 2).
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    up = i + j <= n - 1
    down = i + j <= n - 2
    local = np.concatenate([
        np.stack([index[i[up] + 1, j[up]], index[i[up], j[up] + 1], index[i[up], j[up]]], 1),
        np.stack([index[i[down] + 1, j[down]], index[i[down] + 1, j[down] + 1],
                  index[i[down], j[down] + 1]], 1),
    ])
    # A point's key: its corners' vertex ids sorted, with their weights; a zero weight's id is
    # dropped (set to -1), so the facets around an edge or corner name the point alike.
    ids = np.broadcast_to(F[:, None, :], (len(F), len(weights), 3))
    w = np.broadcast_to(weights[None], ids.shape)
    ids = np.where(w > 0, ids, -1)
    order = np.argsort(ids, axis=2, kind="stable")
    keys = np.concatenate([np.take_along_axis(ids, order, 2),
                           np.take_along_axis(w, order, 2)], axis=2).reshape(-1, 6)
    unique, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    inverse = inverse.reshape(-1)
    # Number the original vertices first, the new points after them in order of appearance.
    corner = (unique[:, 3:] == n).any(axis=1)
    corner_vertex = unique[corner, 2]  # a corner key is (-1, -1, v, 0, 0, n)
    new = np.flatnonzero(~corner)
    new = new[np.argsort(first[new], kind="stable")]
    number = np.empty(len(unique), dtype=np.int64)
    number[np.flatnonzero(corner)] = corner_vertex
    number[new] = len(V) + np.arange(len(new))
    facet_of_point = first[new] // len(weights)
    point_weights = weights[first[new] % len(weights)]
    points = np.einsum("pk,pkd->pd", point_weights / n, V[F[facet_of_point]])
    V2 = np.concatenate([V, points])
    global_index = number[inverse].reshape(len(F), len(weights))
    F2 = global_index[:, local].reshape(-1, 3)
    return V2, F2
