"""Workflow step: the ablation table - robustness, floors and accuracy of estimator variants."""

import numpy as np

from metrics import accuracy, robustness
from metrics._table import load_runs, metric_columns, tabulate
from pipeline.read_array import read_array
from pipeline.workflow_step import run_step

COLUMNS = ["experiment", "mesh", "distortion", "level", "method", "base", "value", "left_out",
           "facets", "local_median", "seeds"]


def ablation_table(rows, bases, out):
    """Write ``ablation.csv``: one row per (experiment, mesh, distortion, level, method).

    ``experiment`` is ``robustness`` (R of a distorted mesh against the reference, Eq. 8, 9),
    ``floor`` (R between two independent seed sets of the undistorted mesh) or ``accuracy``
    (the global accuracy against the exact thickness, Eq. 6, 7).

    Parameters
    ----------
    rows : list of dict
        ``mesh, distortion, level, method, seeds, reference`` (runs path) and either
        ``distorted`` (runs path) with ``mapping`` (nearest-facet map path or None), or
        ``truth`` (path of g(f)) for an accuracy row.
    bases : dict
        Method -> its base method (``sdf`` or ``t``; a base method is its own).
    out : str or Path

    Returns
    -------
    pandas.DataFrame
    """
    def values(row):
        reference = load_runs(row["reference"])
        if row.get("truth"):
            experiment = "accuracy"
            metric = accuracy(reference, read_array(row["truth"]))
        else:
            experiment = "floor" if row["distortion"] == "floor" else "robustness"
            mapping = read_array(row["mapping"]) if row.get("mapping") else None
            metric = robustness(reference, load_runs(row["distorted"]), mapping)
        local = metric.local[np.isfinite(metric.local)]
        return {"experiment": experiment, "base": bases[row["method"]], **metric_columns(metric),
                "local_median": float(np.median(local)) if local.size else np.nan,
                "seeds": row.get("seeds", "")}

    return tabulate(rows, COLUMNS, out, values)


def _main(snakemake):
    ablation_table(snakemake.params.rows, snakemake.params.bases, snakemake.output[0])


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
