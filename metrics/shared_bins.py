"""Common bin edges for comparing two thickness distributions."""

import numpy as np


def shared_bins(values_a, values_b, bins=32):
    """Bin edges spanning the finite values of both inputs, for :func:`metrics.histogram`.

    Two histograms can only be compared bin by bin when they share their edges; edges taken
    from the union of both value sets also guarantee that no value of either falls outside.

    Parameters
    ----------
    values_a : array_like of float
        Any shape (flattened), e.g. the per-facet means on the reference mesh; NaN ignored.
    values_b : array_like of float
        The same on the distorted mesh.
    bins : int or str
        Number of equal-width bins, or a rule name understood by
        ``numpy.histogram_bin_edges`` (``"auto"``, ``"fd"``, ...), applied to the union.

    Returns
    -------
    edges : (nbins + 1,) float64
        Increasing edges from the smallest to the largest finite value of the union (widened
        by 0.5 on each side when they are all equal, as numpy does).

    Raises
    ------
    ValueError
        Neither input has a finite value, an input holds inf, or ``bins`` is not a positive
        integer or a rule name.
    """
    union = np.concatenate(
        [
            np.asarray(values_a, dtype=np.float64).ravel(),
            np.asarray(values_b, dtype=np.float64).ravel(),
        ]
    )
    if np.any(np.isinf(union)):
        raise ValueError("values contain inf: use NaN for a facet without an estimate")
    union = union[~np.isnan(union)]
    if union.size == 0:
        raise ValueError("no finite value in either input: there is nothing to bin")
    if not isinstance(bins, str):
        if not (np.ndim(bins) == 0 and float(bins) == int(bins) and int(bins) >= 1):
            raise ValueError(f"bins must be a positive integer or a numpy rule name, got {bins!r}")
        bins = int(bins)
    return np.histogram_bin_edges(union, bins=bins).astype(np.float64)
