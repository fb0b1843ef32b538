"""Merge the copies of a vertex that a file stores once per facet (STL does, always)."""

import numpy as np

from .bounding_box_diagonal import bounding_box_diagonal

#: Vertices closer than this, relative to the bounding-box diagonal, are one vertex. STL
#: files written from one model repeat a vertex with coordinates that differ by about 1e-13
#: of the diagonal (the shared CAD parts), far below any feature a mesh resolves.
WELD_TOLERANCE = 1e-10


def weld_vertices(V, F, tolerance=WELD_TOLERANCE):
    """Merge vertices closer than ``tolerance`` times the bounding-box diagonal.

    Facets keep their order and count (facet i of the result is facet i of the input), so
    per-facet values stay comparable with the file's facets; only the vertex indices change.

    Parameters
    ----------
    V : (nv, 3) float
    F : (nf, 3) int
    tolerance : float
        Relative to the bounding-box diagonal.

    Returns
    -------
    V : (nw, 3) float64
        One vertex per group of close vertices (the group's first, in file order), in order
        of first appearance.
    F : (nf, 3) int64
    merged : int
        ``nv - nw``, the number of vertices merged away.
    """
    # scipy only when welding: planning the DAG imports this package
    import scipy.sparse
    import scipy.sparse.csgraph
    from scipy.spatial import cKDTree

    V = np.asarray(V, dtype=np.float64)
    F = np.asarray(F, dtype=np.int64)
    radius = tolerance * bounding_box_diagonal(V)
    pairs = cKDTree(V).query_pairs(radius, output_type="ndarray") if radius > 0 else np.empty((0, 2), int)
    graph = scipy.sparse.coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])),
                                    shape=(len(V), len(V)))
    _, group = scipy.sparse.csgraph.connected_components(graph, directed=False)
    first = np.full(group.max() + 1, len(V))
    np.minimum.at(first, group, np.arange(len(V)))
    order = np.argsort(first, kind="stable")
    new_index = np.empty_like(order)
    new_index[order] = np.arange(len(order))
    return V[first[order]], new_index[group][F], len(V) - len(order)
