"""Facets sharing a vertex: the 1-ring facet neighbourhood of the SDF's smoothing."""

import numpy as np
import scipy.sparse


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
        Each unordered pair appears in both orders, sorted by ``rows``.
    """
    nf = len(F)
    keep = np.ones(nf, dtype=bool) if keep is None else np.asarray(keep, dtype=bool)
    facets = np.repeat(np.arange(nf), 3)[np.repeat(keep, 3)]
    vertices = F[keep].reshape(-1)
    incidence = scipy.sparse.csr_matrix(
        (np.ones(len(facets)), (facets, vertices)), shape=(nf, nv)
    )
    shared = (incidence @ incidence.T).tocoo()
    off_diagonal = shared.row != shared.col
    rows, cols = shared.row[off_diagonal], shared.col[off_diagonal]
    order = np.lexsort((cols, rows))
    return rows[order].astype(np.int64), cols[order].astype(np.int64)
