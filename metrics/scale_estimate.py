"""Scale estimate alpha~ of a uniform scaling from the thickness (Section 5.3.1)."""

import numpy as np

from ._stats import as_mapping, as_per_facet, as_runs, mean_std, ratio_metric


def _facet_means(values, name):
    try:
        values = np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise ValueError(f"{name} must be an (nf,) or (q, nf) array of floats: {error}") from None
    if values.ndim == 1:
        return as_per_facet(values, name)
    return mean_std(as_runs(values, name))[0]


def scale_estimate(ref_mu, dist_mu, mapping=None):
    """Estimate ``alpha~`` of the ratio of a scaled mesh's thickness to the reference's.

    ``alpha~ = mean_f mu'(f') / mu(f)`` over the facets ``f`` of the reference mesh, with
    ``mu`` the reference means and ``mu'`` those on the scaled mesh. For a mesh scaled by
    ``alpha`` a scale-equivariant estimator gives ``alpha~ = alpha``; the workflow then
    reports ``|alpha~ - alpha| / alpha``.

    The paper's text (Section 5.3.1) writes the ratio the other way round,
    ``mu(f) / mu(f')``, which would estimate ``1 / alpha``; SPEC section 7 fixes the
    distorted-over-reference direction used here, so that ``alpha~`` is compared with
    ``alpha`` itself.

    Parameters
    ----------
    ref_mu : (nf,) or (q, nf) array_like of float
        Per-facet means on the reference mesh, or its runs (then averaged per facet).
    dist_mu : (nf2,) or (q2, nf2) array_like of float
        The same on the scaled mesh.
    mapping : (nf,) array_like of int, optional
        Image ``f'`` of every reference facet, as in :func:`metrics.robustness`; ``None``
        (default) is the identity, which scaling keeps.

    Returns
    -------
    Metric
        Unpacks as ``(ratios, alpha_estimate)``: ``ratios`` (nf,) float64 is
        ``mu'(f') / mu(f)`` per reference facet, ``alpha_estimate`` float their mean.
        Facets with a NaN mean on either side, or a zero reference mean, are NaN in
        ``ratios``, left out and counted in ``.left_out``.

    Raises
    ------
    ValueError
        Bad shapes or mapping, inf or negative values.

    Examples
    --------
    >>> ratios, alpha = scale_estimate([1.0, 2.0], [10.0, 20.0])
    >>> alpha
    10.0
    """
    mu = _facet_means(ref_mu, "ref_mu")
    mu_dist = _facet_means(dist_mu, "dist_mu")
    mapping = as_mapping(mapping, mu.size, mu_dist.size)
    return ratio_metric(mu_dist[mapping], mu)
