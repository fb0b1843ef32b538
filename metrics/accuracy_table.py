"""Workflow step: the global accuracy of every analytic reference mesh (Eq. 6, 7)."""

import numpy as np

from analytic.workflow_step import run_step
from metrics import accuracy
from metrics._table import key_columns, load_runs, metric_columns, write_table

COLUMNS = ["mesh", "distortion", "level", "method", "value", "left_out", "facets", "mirror_of"]


def accuracy_table(rows, out):
    """Write ``accuracy.csv``: one row per (mesh, method), ``value`` the global accuracy.

    Parameters
    ----------
    rows : list of dict
        ``mesh, method, runs`` (path of the (q, nf) runs), ``truth`` (path of g(f)), and
        optionally ``mirror_of``: for a mirrored ellipsoid-grid cell the name of its twin,
        whose runs and truth the row reads (the same mesh turned 90 degrees about z: the
        global accuracy, a mean over facets, is the twin's); empty otherwise.
    out : str or Path

    Returns
    -------
    pandas.DataFrame
    """
    table = []
    for row in rows:
        metric = accuracy(load_runs(row["runs"]), np.load(row["truth"]))
        table.append({**key_columns({**row, "distortion": "none", "level": ""}),
                      **metric_columns(metric), "mirror_of": row.get("mirror_of") or ""})
    return write_table(table, COLUMNS, out)


def _main(snakemake):
    accuracy_table(snakemake.params.rows, snakemake.output[0])


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
