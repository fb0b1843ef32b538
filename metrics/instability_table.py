"""Workflow step: the global instability of every set of runs (Eq. 4, 5)."""

from analytic.workflow_step import run_step
from metrics import instability
from metrics._table import key_columns, load_runs, metric_columns, write_table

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
    table = []
    for row in rows:
        runs = load_runs(row["runs"])
        metric = instability(runs)
        table.append({**key_columns(row), **metric_columns(metric), "q": runs.shape[0],
                      "mirror_of": row.get("mirror_of") or ""})
    return write_table(table, COLUMNS, out)


def _main(snakemake):
    instability_table(snakemake.params.rows, snakemake.output[0])


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
