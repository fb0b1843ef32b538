"""Instability: the coefficient of variation over seeded runs (Section 5.1.2, Eq. 4, 5)."""

from ._stats import as_runs, mean_std, ratio_metric


def instability(runs):
    """Local and global instability of a stochastic estimate over ``q`` seeded runs.

    ``I(f) = sigma(f) / mu(f)`` with ``mu``, ``sigma`` the mean and population standard
    deviation (ddof 0) of the ``q`` runs at facet ``f`` (Eq. 4); the global instability is
    the mean of ``I(f)`` over the facets (Eq. 5).

    Parameters
    ----------
    runs : (q, nf) array_like of float
        One row per seeded run, one column per facet; non-negative, NaN for "no estimate".

    Returns
    -------
    Metric
        Unpacks as ``(local, global_value)``: ``local`` (nf,) float64, ``global_value``
        float. A facet that is NaN in any run, or whose mean is zero, is NaN in ``local``,
        left out of the mean and counted in ``.left_out`` (``.left_out_zero`` for the zero
        means).

    Raises
    ------
    ValueError
        ``runs`` is not a (q, nf) array with q, nf >= 1, or holds inf or negative values.

    Examples
    --------
    >>> local, value = instability([[1.0, 2.0], [3.0, 2.0]])
    >>> local.tolist(), value
    ([0.5, 0.0], 0.25)
    """
    runs = as_runs(runs)
    mu, sigma = mean_std(runs)
    return ratio_metric(sigma, mu)
