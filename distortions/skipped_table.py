"""Workflow step: the meshes and distortion levels left out while the DAG was built, and why."""

import pandas as pd

from pipeline import atomic_output
from pipeline.workflow_step import run_step

COLUMNS = ["mesh", "distortion", "level", "facets", "reason"]


def skipped_table(skipped, out):
    """Write ``skipped.csv`` (one row per skipped mesh or level; header only when none was).

    Parameters
    ----------
    skipped : list of dict
        From :func:`meshes.mesh_collections` (a collection's file left out: ``distortion``
        and ``level`` empty) and :func:`distortions.plan.plan`.
    out : str or Path
    """
    frame = pd.DataFrame(list(skipped), columns=COLUMNS)
    with atomic_output(out) as temporary:
        frame.to_csv(temporary, index=False)
    for row in skipped:
        what = f"{row['distortion']} at {row['level']} on" if row["distortion"] else "mesh"
        print(f"skipped {what} {row['mesh']}: {row['reason']}")
    return frame


def _main(snakemake):
    skipped_table(snakemake.params.skipped, snakemake.output[0])


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
