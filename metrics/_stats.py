"""Validation and the per-facet mean / NaN bookkeeping shared by every metric.

Each public metric is a ratio ``numerator / divisor`` per facet followed by a mean over the
facets; the rules about what is left out live here only, so that every metric applies the
same policy:

* a facet is left out when any input it depends on is NaN (a run, the truth, or a mapped
  facet of the distorted mesh in any of its runs);
* a facet is left out when its divisor is zero (no relative error is defined there);
* left-out facets are NaN in the local array and are counted in ``Metric.left_out``.
"""

import numpy as np

from .result import Metric


def as_runs(runs, name="runs"):
    """Coerce ``runs`` to a ``(q, nf)`` float64 array of non-negative values or NaN."""
    try:
        runs = np.asarray(runs, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise ValueError(f"{name} must be a (q, nf) array of floats: {error}") from None
    if runs.ndim != 2 or runs.shape[0] < 1 or runs.shape[1] < 1:
        raise ValueError(
            f"{name} must be a (q, nf) array with q >= 1 runs and nf >= 1 facets, "
            f"got shape {runs.shape} (for a single run pass runs[None, :])"
        )
    check_values(runs, name)
    return runs


def as_per_facet(values, name, nf=None):
    """Coerce a per-facet array to ``(nf,)`` float64 of non-negative values or NaN."""
    try:
        values = np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise ValueError(f"{name} must be an (nf,) array of floats: {error}") from None
    if values.ndim != 1 or values.size < 1:
        raise ValueError(f"{name} must be an (nf,) array with nf >= 1, got shape {values.shape}")
    if nf is not None and values.size != nf:
        raise ValueError(f"{name} has {values.size} facets, the runs have {nf}")
    check_values(values, name)
    return values


def check_values(values, name):
    # NaN is a legitimate "no estimate" marker; inf or a negative radius means a bug upstream,
    # and averaging it would hide the bug in a global figure.
    if np.any(np.isinf(values)):
        raise ValueError(
            f"{name} contains {int(np.count_nonzero(np.isinf(values)))} infinite values: "
            "use NaN for a facet without an estimate"
        )
    if np.any(values < 0):
        raise ValueError(
            f"{name} contains {int(np.count_nonzero(values < 0))} negative values: "
            "a thickness is a non-negative radius"
        )


def as_mapping(mapping, nf_ref, nf_dist):
    """Coerce a facet mapping to ``(nf_ref,)`` int64 indices into the distorted mesh."""
    if mapping is None:
        if nf_ref != nf_dist:
            raise ValueError(
                f"the reference has {nf_ref} facets and the distorted mesh {nf_dist}: without "
                "a one-to-one distortion give mapping=nearest_facets(V, F, V2, F2)"
            )
        return np.arange(nf_ref, dtype=np.int64)
    mapping = np.asarray(mapping)
    if mapping.ndim != 1 or mapping.size != nf_ref:
        raise ValueError(
            f"mapping must be an ({nf_ref},) array, one index per reference facet, "
            f"got shape {mapping.shape}"
        )
    if not np.issubdtype(mapping.dtype, np.integer):
        raise ValueError(f"mapping must hold integer facet indices, got dtype {mapping.dtype}")
    if mapping.size and (mapping.min() < 0 or mapping.max() >= nf_dist):
        raise ValueError(
            f"mapping indices must lie in [0, {nf_dist - 1}], "
            f"found {mapping.min()} to {mapping.max()}"
        )
    return mapping.astype(np.int64, copy=False)


def mean_std(runs):
    """Per-facet mean and population standard deviation (ddof 0) over the runs.

    A facet with a NaN in any run gets NaN for both: it is not averaged over fewer runs,
    which would silently give it a different q from the others.
    """
    return runs.mean(axis=0), runs.std(axis=0, ddof=0)


def ratio_metric(numerator, divisor):
    """``numerator / divisor`` per facet and its mean, leaving out NaN and zero divisors."""
    nan = np.isnan(numerator) | np.isnan(divisor)
    zero = ~nan & (divisor == 0)
    keep = ~(nan | zero)
    local = np.full(numerator.shape, np.nan)
    local[keep] = numerator[keep] / divisor[keep]
    # An empty mean is reported as NaN with left_out == nf: explicit, and without numpy's
    # "mean of empty slice" warning.
    global_value = float(np.mean(local[keep])) if np.any(keep) else np.nan
    left_out = int(np.count_nonzero(~keep))
    return Metric(local, global_value, left_out, int(np.count_nonzero(zero)))
