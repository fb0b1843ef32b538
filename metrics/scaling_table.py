"""Workflow step: the scale estimate alpha~ of every scaled mesh (Section 5.3.1)."""

from metrics import scale_estimate
from metrics._table import load_runs, tabulate
from pipeline.workflow_step import run_step

COLUMNS = ["mesh", "distortion", "level", "method", "alpha", "alpha_estimate",
           "relative_error", "left_out"]


def scaling_table(rows, out):
    """Write ``scaling.csv``: alpha, alpha~ = mean mu(f')/mu(f) and |alpha~ - alpha| / alpha.

    Parameters
    ----------
    rows : list of dict
        ``mesh, distortion, level`` (alpha as a string), ``method, reference, distorted``.
    out : str or Path

    Returns
    -------
    pandas.DataFrame
    """
    def values(row):
        alpha = float(row["level"])
        metric = scale_estimate(load_runs(row["reference"]), load_runs(row["distorted"]))
        return {"alpha": alpha, "alpha_estimate": metric.global_value,
                "relative_error": abs(metric.global_value - alpha) / alpha,
                "left_out": metric.left_out}

    return tabulate(rows, COLUMNS, out, values)


def _main(snakemake):
    scaling_table(snakemake.params.rows, snakemake.output[0])


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
