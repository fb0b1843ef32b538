"""The unary term of the segmentation: what assigning each facet to each cluster costs."""

import numpy as np

#: CGAL's floor on a probability before its logarithm: every facet may join any cluster.
PROBABILITY_FLOOR = 5e-6


def data_costs(probabilities):
    """``-log(max(p, 5e-6))``, at least the float64 epsilon, as CGAL's
    ``log_normalize_probability_matrix``.

    The epsilon floor is CGAL's too (its max-flow refuses zero terminal capacities); it leaves
    the minimiser unchanged.

    Parameters
    ----------
    probabilities : (nf, k) float
        From :func:`soft_clustering`.

    Returns
    -------
    costs : (nf, k) float64
        Between ``2.2e-16`` and ``-log(5e-6) = 12.2``.
    """
    probabilities = np.asanyarray(probabilities, dtype=np.float64)
    if probabilities.ndim != 2 or np.any(np.isnan(probabilities)):
        raise ValueError(f"probabilities must be an (nf, k) array without NaN, got shape "
                         f"{probabilities.shape}")
    costs = -np.log(np.maximum(probabilities, PROBABILITY_FLOOR))
    return np.maximum(costs, np.finfo(np.float64).eps)
