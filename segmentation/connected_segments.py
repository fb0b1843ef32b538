"""Segments from clusters: the connected pieces of each cluster, numbered thinnest first."""

import numpy as np
import scipy.sparse
import scipy.sparse.csgraph


def connected_segments(clusters, pairs, values):
    """One segment per connected set of edge-adjacent facets of one cluster.

    As CGAL's ``assign_segments``: the segments are numbered by increasing mean of ``values``
    over their facets (CGAL's ``std::sort`` leaves ties in any order; here a tie goes to the
    segment holding the lower facet index).

    Parameters
    ----------
    clusters : (nf,) int
    pairs : (ne, 2) int
        Edge-adjacent facets, from :func:`interior_edges`.
    values : (nf,) float
        Finite; the mean thickness of a segment orders it.

    Returns
    -------
    segments : (nf,) int64
        In ``0 .. s-1``.
    """
    clusters = np.asanyarray(clusters)
    values = np.asanyarray(values, dtype=np.float64)
    pairs = np.asanyarray(pairs, dtype=np.int64).reshape(-1, 2)
    nf = len(clusters)
    if clusters.shape != (nf,) or values.shape != (nf,):
        raise ValueError(f"need (nf,) clusters and values, got {clusters.shape} and {values.shape}")
    joined = pairs[clusters[pairs[:, 0]] == clusters[pairs[:, 1]]]
    graph = scipy.sparse.coo_matrix(
        (np.ones(len(joined)), (joined[:, 0], joined[:, 1])), shape=(nf, nf)
    )
    count, component = scipy.sparse.csgraph.connected_components(graph, directed=False)
    sizes = np.bincount(component, minlength=count)
    means = np.bincount(component, weights=values, minlength=count) / sizes
    first = np.full(count, nf, dtype=np.int64)
    np.minimum.at(first, component, np.arange(nf))
    order = np.lexsort((first, means))
    rank = np.empty(count, dtype=np.int64)
    rank[order] = np.arange(count)
    return rank[component]
