"""Workflow step: what was left out, and why: meshes and levels while the DAG was built,
estimators that cannot run here, and meshes an estimator refused."""

import json

import pandas as pd

from pipeline import atomic_output
from pipeline.workflow_step import run_step

COLUMNS = ["mesh", "distortion", "level", "method", "facets", "reason"]


def skipped_table(skipped, out, refusals=()):
    """Write ``skipped.csv`` (one row per skipped mesh, level, method or run; header only
    when none was).

    Parameters
    ----------
    skipped : list of dict
        From :func:`meshes.mesh_collections` (a collection's file left out: ``distortion``
        and ``level`` empty), :func:`distortions.plan.plan`, and the Snakefile (an estimator
        that cannot run here: ``mesh`` empty, ``method`` set).
    out : str or Path
    refusals : iterable of (dict, str or Path)
        ``(row, info)``: an estimate job's ``mesh, distortion, level, method`` and its info
        JSON; a row is written when the info holds ``refused`` (the estimator's reason).
    """
    rows = [dict(row) for row in skipped]
    for row, info in refusals:
        with open(info) as handle:
            record = json.load(handle)
        if "refused" in record:
            rows.append({**row, "facets": record["facets"],
                         "reason": f"{row['method']} refused it: {record['refused']}"})
    frame = pd.DataFrame(rows, columns=COLUMNS)
    with atomic_output(out) as temporary:
        frame.to_csv(temporary, index=False)
    for row in rows:
        what = f"{row['distortion']} at {row['level']} on" if row.get("distortion") else "mesh"
        print(f"skipped {what} {row.get('mesh') or row.get('method')}: {row['reason']}")
    return frame


def _main(snakemake):
    skipped_table(snakemake.params.skipped, snakemake.output[0],
                  zip(snakemake.params.refusal_rows, snakemake.input.infos))


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
