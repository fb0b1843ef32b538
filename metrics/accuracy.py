"""Accuracy: relative error of the mean estimate against a ground truth (Eq. 6, 7)."""

import numpy as np

from ._stats import as_per_facet, as_runs, mean_std, ratio_metric


def accuracy(runs, truth):
    """Local and global accuracy (relative error) of an estimate against a ground truth.

    ``a(f) = |mu(f) - g(f)| / g(f)`` with ``mu(f)`` the mean of the ``q`` runs at facet ``f``
    and ``g(f)`` the ground truth there, e.g. ``analytic.facet_truth`` (Eq. 6); the global
    accuracy is the mean of ``a(f)`` over the facets (Eq. 7). Lower is better.

    Parameters
    ----------
    runs : (q, nf) array_like of float
        One row per seeded run; non-negative, NaN for "no estimate".
    truth : (nf,) array_like of float
        Ground truth ``g(f)``; non-negative, NaN where unknown.

    Returns
    -------
    Metric
        Unpacks as ``(local, global_value)``: ``local`` (nf,) float64, ``global_value``
        float. A facet that is NaN in any run, whose truth is NaN, or whose truth is zero,
        is NaN in ``local``, left out of the mean and counted in ``.left_out``
        (``.left_out_zero`` for a zero truth).

    Raises
    ------
    ValueError
        Bad shapes (``truth`` must have one value per column of ``runs``), inf or negative
        values.

    Examples
    --------
    >>> local, value = accuracy([[1.0, 2.0], [3.0, 2.0]], [2.0, 4.0])
    >>> local.tolist(), value
    ([0.0, 0.5], 0.25)
    """
    runs = as_runs(runs)
    truth = as_per_facet(truth, "truth", nf=runs.shape[1])
    mu, _ = mean_std(runs)
    return ratio_metric(np.abs(mu - truth), truth)
