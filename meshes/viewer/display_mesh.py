"""The mesh a viewer page draws: the mesh itself, or a decimation of it past a size."""

import numpy as np


def display_mesh(V, F, max_facets):
    """Decimate ``(V, F)`` to at most ``max_facets`` facets for display; map facets back.

    Parameters
    ----------
    V : (nv, 3) float
    F : (nf, 3) int
    max_facets : int
        The page draws at most this many facets; a larger mesh is decimated (quadric edge
        collapse, fast-simplification) for display only.

    Returns
    -------
    V : (mv, 3) float
    F : (mf, 3) int
    original : (mf,) int
        For each drawn facet, the facet of the input mesh whose values it shows: itself when
        the mesh is drawn whole, else the input facet nearest to its centroid.
    """
    V, F = np.asarray(V, dtype=np.float64), np.asarray(F, dtype=np.int64)
    if len(F) <= max_facets:
        return V, F, np.arange(len(F))
    import fast_simplification
    from scipy.spatial import cKDTree

    reduction = 1.0 - max_facets / len(F)
    shown_V, shown_F = fast_simplification.simplify(V.astype(np.float32), F.astype(np.int32),
                                                    target_reduction=reduction)
    shown_V, shown_F = np.asarray(shown_V, np.float64), np.asarray(shown_F, np.int64)
    centroids = V[F].mean(axis=1)
    _, original = cKDTree(centroids).query(shown_V[shown_F].mean(axis=1))
    return shown_V, shown_F, np.asarray(original, dtype=np.int64)
