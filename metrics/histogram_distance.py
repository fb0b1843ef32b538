"""Distance between two normalised histograms on shared bins."""

import numpy as np


def histogram_distance(h1, h2):
    """Total variation distance between two histograms on the same edges.

    ``TV = 1/2 sum_b |p1(b) - p2(b)|`` over the bins ``b`` of the probability masses: the
    largest difference in the probability the two distributions give to any set of bins. It
    lies in ``[0, 1]``: 0 for identical histograms, 1 for histograms with no bin in common.
    It depends on the binning (finer bins make it larger), so compare values computed with
    the same number of bins only.

    Parameters
    ----------
    h1 : Histogram or tuple (mass, edges)
        From :func:`metrics.histogram`; ``mass`` (nbins,) float, ``edges`` (nbins + 1,).
    h2 : Histogram or tuple (mass, edges)
        On the same edges as ``h1`` (build both with :func:`metrics.shared_bins`).

    Returns
    -------
    float
        The total variation distance, in ``[0, 1]``.

    Raises
    ------
    ValueError
        The edges differ, the shapes are inconsistent, or a histogram has NaN bars (it counted no
        value, or only zero weights), so that no distance is defined.
    """
    (p1, e1), (p2, e2) = _unpack(h1, "h1"), _unpack(h2, "h2")
    if e1.shape != e2.shape or not np.array_equal(e1, e2):
        raise ValueError("the histograms have different bin edges: build both on shared_bins()")
    return float(0.5 * np.abs(p1 - p2).sum())


def _unpack(h, name):
    try:
        mass, edges = h
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a Histogram or a (mass, edges) pair") from None
    mass = np.asarray(mass, dtype=np.float64)
    edges = np.asarray(edges, dtype=np.float64)
    if mass.ndim != 1 or edges.ndim != 1 or edges.size != mass.size + 1:
        raise ValueError(
            f"{name}: mass must be (nbins,) and edges (nbins + 1,), "
            f"got {mass.shape} and {edges.shape}"
        )
    if np.any(np.isnan(mass)):
        raise ValueError(f"{name} has no mass (NaN bars: no value counted): no distance is defined")
    return mass, edges
