"""Workflow step: the global instability of every set of runs (Eq. 4, 5)."""

from metrics import instability
from metrics._table import load_runs, metric_columns, tabulate
from pipeline.workflow_step import run_step

COLUMNS = ["mesh", "distortion", "level", "method", "value", "left_out", "facets", "q",
           "mirror_of"]


def instability_table(rows, out):
    """Write ``instability.csv``: one row per (mesh, distortion, level, method).

    Parameters
    ----------
    rows : list of dict
        ``mesh, distortion`` ("none" for the reference), ``level`` (string, "" for the
        reference), ``method, runs``, and optionally ``mirror_of``: for a mirrored
        ellipsoid-grid cell the name of its twin, whose runs the row reads; empty otherwise.
    out : str or Path

    Returns
    -------
    pandas.DataFrame
    """
    def values(row):
        runs = load_runs(row["runs"])
        return {**metric_columns(instability(runs)), "q": runs.shape[0],
                "mirror_of": row.get("mirror_of") or ""}

    return tabulate(rows, COLUMNS, out, values)


def _main(snakemake):
    instability_table(snakemake.params.rows, snakemake.output[0])


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
