"""Normalised histogram of a thickness distribution, for distortions that lose the mapping."""

import numpy as np

from .result import Histogram


def _as_edges(bins, finite):
    if isinstance(bins, str) or np.ndim(bins) == 0:
        if finite.size == 0:
            raise ValueError("no finite value to bin: give explicit edges (see shared_bins)")
        if not isinstance(bins, str) and not (float(bins) == int(bins) and int(bins) >= 1):
            raise ValueError(f"bins must be a positive integer, a rule name or edges, got {bins!r}")
        return np.histogram_bin_edges(finite, bins=bins if isinstance(bins, str) else int(bins))
    edges = np.asarray(bins, dtype=np.float64)
    if edges.ndim != 1 or edges.size < 2:
        raise ValueError(
            f"bin edges must be a 1-D array of at least 2 values, got shape {edges.shape}"
        )
    if not np.all(np.isfinite(edges)) or np.any(np.diff(edges) <= 0):
        raise ValueError("bin edges must be finite and strictly increasing")
    return edges


def histogram(values, bins=32, weights=None):
    """Normalised histogram: probability mass per bin, with the dropped values counted.

    The paper compares thickness distributions on ``S`` and ``S'`` where no facet mapping
    exists (Figure 7, simplification, remeshing). The bars are a probability mass per bin:
    the fraction of the counted values (or of their total weight) in the bin, so they sum
    to 1 whatever the number of facets and the bin width. Compare two histograms only on
    the same edges, from :func:`metrics.shared_bins`.

    Parameters
    ----------
    values : array_like of float
        Any shape, flattened; e.g. the per-facet means ``runs.mean(axis=0)``. NaN values are
        dropped and counted in ``.left_out``.
    bins : int, str or (nbins + 1,) array_like of float
        Number of equal-width bins over the finite values, a ``numpy.histogram_bin_edges``
        rule name, or explicit increasing edges. Default 32.
    weights : array_like of float, optional
        Same shape as ``values``, finite and non-negative; e.g. facet areas, so that the
        distribution does not depend on how finely each region is tessellated. Default: each
        value counts once (the paper's per-facet distribution).

    Returns
    -------
    Histogram
        Unpacks as ``(mass, edges)``: ``mass`` (nbins,) float64 summing to 1 (all NaN when
        nothing was counted, or the counted weights sum to zero), ``edges`` (nbins + 1,)
        float64. Attributes ``.counted``, ``.left_out`` (NaN values) and ``.outside`` (finite
        values beyond the edges) account for every input value. The last bin is closed, as
        in ``numpy.histogram``.

    Raises
    ------
    ValueError
        ``values`` holds inf, bad ``bins`` or edges, bad ``weights``, or ``bins`` is a count
        and no value is finite.
    """
    values = np.asarray(values, dtype=np.float64).ravel()
    if np.any(np.isinf(values)):
        raise ValueError("values contain inf: use NaN for a facet without an estimate")
    if weights is None:
        weights = np.ones_like(values)
    else:
        weights = np.asarray(weights, dtype=np.float64).ravel()
        if weights.size != values.size:
            raise ValueError(f"weights has {weights.size} entries, values {values.size}")
        if not np.all(np.isfinite(weights)) or np.any(weights < 0):
            raise ValueError("weights must be finite and non-negative")
    nan = np.isnan(values)
    finite, finite_weights = values[~nan], weights[~nan]
    edges = _as_edges(bins, finite)
    inside = (finite >= edges[0]) & (finite <= edges[-1])
    counts, _ = np.histogram(finite[inside], bins=edges, weights=finite_weights[inside])
    total = counts.sum()
    # A zero total (nothing inside, or all weights zero) has no distribution: NaN bars,
    # with .counted telling why, rather than a division warning.
    mass = counts / total if total > 0 else np.full(counts.shape, np.nan)
    return Histogram(
        mass,
        edges,
        counted=int(np.count_nonzero(inside)),
        left_out=int(np.count_nonzero(nan)),
        outside=int(np.count_nonzero(~inside)),
    )
