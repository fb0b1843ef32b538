"""Robustness: relative error between a reference and a distorted mesh (Eq. 8, 9)."""

import numpy as np

from ._stats import as_mapping, as_runs, mean_std, ratio_metric


def robustness(ref_runs, dist_runs, mapping=None):
    """Local and global error of the estimate on a distorted mesh against the reference.

    ``R(f) = |mu'(f') - mu(f)| / mu(f)`` for every facet ``f`` of the reference mesh ``S``,
    with ``mu`` the mean of the reference runs, ``mu'`` the mean of the runs on the
    distorted mesh ``S'`` and ``f' = mapping[f]`` the image of ``f`` (Eq. 8); the global
    error is the mean over the facets of ``S`` (Eq. 9). Lower means more robust. The metric
    is not symmetric: ``robustness(a, b) != robustness(b, a)`` in general.

    Parameters
    ----------
    ref_runs : (q, nf) array_like of float
        Runs on the reference mesh; non-negative, NaN for "no estimate".
    dist_runs : (q2, nf2) array_like of float
        Runs on the distorted mesh; ``q2`` may differ from ``q``.
    mapping : (nf,) array_like of int, optional
        ``mapping[f]`` is the index in the distorted mesh of the image of reference facet
        ``f``. ``None`` (default) is the identity, for distortions that keep the facets one
        to one (noise, smoothing, soup, scaling, rigid, pose); it requires ``nf2 == nf``.
        Otherwise use ``nearest_facets(V, F, V2, F2)``.

    Returns
    -------
    Metric
        Unpacks as ``(local, global_value)``: ``local`` (nf,) float64 over the reference
        facets, ``global_value`` float. A reference facet that is NaN in any reference run,
        whose image is NaN in any distorted run, or whose reference mean is zero, is NaN in
        ``local``, left out of the mean and counted in ``.left_out``.

    Raises
    ------
    ValueError
        Bad shapes, facet counts that differ without a mapping, a mapping that is not an
        (nf,) integer array with indices in ``[0, nf2)``, inf or negative values.

    Examples
    --------
    >>> local, value = robustness([[1.0, 2.0]], [[4.0, 1.5]], mapping=[1, 0])
    >>> local.tolist(), value
    ([0.5, 1.0], 0.75)
    """
    ref_runs = as_runs(ref_runs, "ref_runs")
    dist_runs = as_runs(dist_runs, "dist_runs")
    mapping = as_mapping(mapping, ref_runs.shape[1], dist_runs.shape[1])
    mu, _ = mean_std(ref_runs)
    mu_dist, _ = mean_std(dist_runs)
    return ratio_metric(np.abs(mu_dist[mapping] - mu), mu)
