"""Workflow step: seconds per run of every estimate job (not deterministic: timings)."""

import numpy as np
import pandas as pd

from metrics._table import load_json, tabulate
from pipeline.read_table import read_table
from pipeline.workflow_step import run_step

COLUMNS = ["mesh", "distortion", "level", "method", "facets", "q", "n", "seconds_per_run",
           "job_seconds", "max_rss_mb"]


def runtime_table(rows, out):
    """Write ``runtime.csv`` from the estimate jobs' info JSON and ``benchmark:`` files.

    ``seconds_per_run`` is the estimator's own mean time per seeded run; ``job_seconds`` is
    the whole job's wall time from Snakemake's benchmark file (start-up and I/O included).

    Parameters
    ----------
    rows : list of dict
        ``mesh, distortion, level, method, info`` (JSON path), ``benchmark`` (TSV path).
    out : str or Path

    Returns
    -------
    pandas.DataFrame
    """
    def values(row):
        info = load_json(row["info"])
        bench = read_table(row["benchmark"], sep="\t")
        return {"facets": info["facets"], "q": info["q"], "n": info["n"],
                # a refused mesh (its reason in skipped.csv) has no run to time
                "seconds_per_run": float(np.mean(info["seconds"])) if "seconds" in info
                else np.nan,
                "job_seconds": float(bench["s"].iloc[-1]),
                "max_rss_mb": float(pd.to_numeric(bench["max_rss"], errors="coerce").iloc[-1])}

    return tabulate(rows, COLUMNS, out, values)


def _main(snakemake):
    runtime_table(snakemake.params.rows, snakemake.output[0])


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
