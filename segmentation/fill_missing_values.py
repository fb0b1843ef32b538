"""Values for the facets that have none (NaN), from their neighbours."""

import numpy as np
import scipy.sparse


def fill_missing_values(values, pairs):
    """Give every NaN facet the mean of its edge neighbours' values, then the minimum.

    CGAL's ``check_missing_sdf_values`` makes one pass in facet order: a facet without a value
    takes the mean of its edge-adjacent facets that have one (values filled earlier in the
    pass count), and the facets still without one take the minimum value, which disturbs the
    log-normalisation less than 0 would. Here the neighbour mean is repeated, all facets of a
    pass at once, until no facet can be reached, so a band of missing facets (near a joint) is
    filled inward from both of its sides rather than mostly with the minimum; facets of a
    component with no value at all still take the minimum.

    Parameters
    ----------
    values : (nf,) float
        NaN where a facet has no value.
    pairs : (ne, 2) int
        Edge-adjacent facets, from :func:`interior_edges`.

    Returns
    -------
    filled : (nf,) float64
        No NaN; the values that were given are unchanged.
    """
    filled = np.array(values, dtype=np.float64)
    if filled.ndim != 1:
        raise ValueError(f"values must be one per facet, an (nf,) array, got shape {filled.shape}")
    missing = np.isnan(filled)
    if missing.all():
        raise ValueError("every value is NaN: give at least one facet a value")
    if not missing.any():
        return filled
    nf = len(filled)
    pairs = np.asanyarray(pairs, dtype=np.int64).reshape(-1, 2)
    adjacency = scipy.sparse.csr_matrix(
        (np.ones(2 * len(pairs)), (np.r_[pairs[:, 0], pairs[:, 1]], np.r_[pairs[:, 1], pairs[:, 0]])),
        shape=(nf, nf),
    )
    while missing.any():
        known = ~missing
        counts = adjacency @ known.astype(np.float64)
        reached = missing & (counts > 0)
        if not reached.any():
            break
        sums = adjacency @ np.where(known, filled, 0.0)
        filled[reached] = sums[reached] / counts[reached]
        missing &= ~reached
    filled[missing] = np.min(filled[~missing])
    return filled
