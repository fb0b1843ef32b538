"""Loading runs and local metrics for the figures."""

import numpy as np

from metrics import robustness
from pipeline.read_array import read_array


def facet_means(path):
    """Per-facet mean over the runs of a ``(q, nf)`` runs file."""
    runs = read_array(path)
    with np.errstate(invalid="ignore"):
        return np.nanmean(runs, axis=0) if np.isfinite(runs).any() else runs[0]


def local_error(reference, distorted, mapping=None):
    """Local error R(f) (fraction) over the reference facets, NaN where left out."""
    m = read_array(mapping) if mapping else None
    return robustness(read_array(reference), read_array(distorted), m).local


def floor_by_mesh(robustness_table):
    """``{(mesh, method): R}`` of the floor rows of a robustness table (a pandas frame).

    The floor is R between two independent seed sets of the undistorted mesh: what the
    estimator's own randomness alone gives, below which no distortion can be told apart.
    """
    rows = robustness_table[robustness_table["distortion"] == "floor"]
    return {(r.mesh, r.method): float(r.value) for r in rows.itertuples()}


def positive(values):
    """The finite, strictly positive entries (what a log axis can show)."""
    values = np.asarray(values, dtype=np.float64)
    return values[np.isfinite(values) & (values > 0)]
