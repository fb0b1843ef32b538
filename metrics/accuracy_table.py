"""Workflow step: the global accuracy of every analytic reference mesh (Eq. 6, 7)."""


from metrics import accuracy
from metrics._table import load_runs, metric_columns, tabulate
from pipeline.read_array import read_array
from pipeline.workflow_step import run_step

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
    def values(row):
        metric = accuracy(load_runs(row["runs"]), read_array(row["truth"]))
        return {**metric_columns(metric), "mirror_of": row.get("mirror_of") or ""}

    # the rows do not name a distortion: every one is of an undistorted reference mesh
    references = ({**row, "distortion": "none", "level": ""} for row in rows)
    return tabulate(references, COLUMNS, out, values)


def _main(snakemake):
    accuracy_table(snakemake.params.rows, snakemake.output[0])


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
