"""Workflow step: one row per reference mesh (what it is, its size), for tables and figures."""

import pandas as pd

from analytic import atomic_output, bounding_box_diagonal
from analytic.read_ply import read_ply
from analytic.workflow_step import run_step

COLUMNS = ["mesh", "kind", "shape", "a", "b", "c", "radius", "R", "r", "lambda", "mu",
           "source", "facets", "vertices", "diagonal"]


def mesh_table(catalog, paths, out):
    """Write ``meshes.csv`` from the mesh catalog and the reference mesh files.

    Parameters
    ----------
    catalog : dict
        :func:`analytic.mesh_catalog.mesh_catalog`.
    paths : list of str
        The reference PLY of each mesh of ``catalog``, in its order.
    out : str or Path

    Returns
    -------
    pandas.DataFrame
    """
    rows = []
    for (name, entry), path in zip(catalog.items(), paths):
        V, F = read_ply(path)
        row = {"mesh": name, "kind": entry["kind"], "shape": entry.get("shape", ""),
               "facets": len(F), "vertices": len(V), "diagonal": bounding_box_diagonal(V)}
        row.update(entry.get("params", {}))
        if entry.get("grid"):
            row["lambda"], row["mu"] = entry["grid"]
        row["source"] = entry.get("given", "") if entry["kind"] == "file" else (
            ", ".join(entry.get("given", [])) if entry["kind"] == "pose_set" else "analytic")
        rows.append(row)
    frame = pd.DataFrame(rows, columns=COLUMNS)
    with atomic_output(out) as temporary:
        frame.to_csv(temporary, index=False, float_format="%.10g")
    print(f"{len(frame)} meshes -> {out}")
    return frame


def _main(snakemake):
    mesh_table(snakemake.params.catalog, list(snakemake.input.meshes), snakemake.output[0])


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
