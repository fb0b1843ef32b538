"""Workflow step: the global error of every distorted mesh against its reference (Eq. 8, 9)."""

import numpy as np

from metrics import robustness
from metrics._table import load_runs, metric_columns, tabulate
from pipeline.read_array import read_array
from pipeline.workflow_step import run_step

COLUMNS = ["mesh", "distortion", "level", "method", "value", "left_out", "facets",
           "local_median", "local_p90", "local_max", "mapping", "seeds"]


def robustness_table(rows, out):
    """Write ``robustness.csv``: global error R and quantiles of the local error R(f).

    Rows whose distortion is ``floor`` compare the reference runs with a second, independent
    seed set of the same mesh: each estimator's own noise floor under the R metric.

    Parameters
    ----------
    rows : list of dict
        ``mesh, distortion, level, method, reference, distorted`` (runs paths), ``mapping``
        (path of the nearest-facet map, or None for one-to-one distortions) and ``seeds``
        ("independent" or "shared": whether the distorted runs reused the reference's seeds).
    out : str or Path

    Returns
    -------
    pandas.DataFrame
    """
    def values(row):
        mapping = read_array(row["mapping"]) if row.get("mapping") else None
        metric = robustness(load_runs(row["reference"]), load_runs(row["distorted"]), mapping)
        local = metric.local[np.isfinite(metric.local)]
        quantiles = np.quantile(local, [0.5, 0.9, 1.0]) if local.size else [np.nan] * 3
        return {**metric_columns(metric), "local_median": quantiles[0],
                "local_p90": quantiles[1], "local_max": quantiles[2],
                "mapping": "identity" if mapping is None else "nearest",
                "seeds": row.get("seeds", "")}

    return tabulate(rows, COLUMNS, out, values)


def _main(snakemake):
    robustness_table(snakemake.params.rows, snakemake.output[0])


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
