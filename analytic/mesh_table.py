"""Workflow step: one row per reference mesh (what it is, its size), for tables and figures."""

import pandas as pd

from meshes import bounding_box_diagonal
from meshes.read_ply import read_ply
from pipeline import atomic_output
from pipeline.workflow_step import run_step

COLUMNS = ["mesh", "kind", "family", "collection", "shape", "a", "b", "c", "radius", "R", "r", "lambda", "mu",
           "mirror_of", "source", "facets", "vertices", "diagonal"]


def mesh_table(catalog, paths, out):
    """Write ``meshes.csv`` from the mesh catalog and the reference mesh files.

    Parameters
    ----------
    catalog : dict
        :func:`analytic.mesh_catalog.mesh_catalog`.
    paths : list of str
        The reference PLY of each computed mesh of ``catalog`` (those without
        ``mirror_of``), in its order. A mirrored ellipsoid-grid cell has no file: its row
        names the twin in ``mirror_of`` and takes the twin's facets, vertices and diagonal
        (the same mesh turned 90 degrees about z).
    out : str or Path

    Returns
    -------
    pandas.DataFrame
    """
    computed = [name for name, entry in catalog.items() if not entry.get("mirror_of")]
    if len(computed) != len(paths):
        raise ValueError(f"{len(paths)} mesh files for {len(computed)} computed meshes")
    sizes = {}
    for name, path in zip(computed, paths):
        V, F = read_ply(path)
        sizes[name] = {"facets": len(F), "vertices": len(V), "diagonal": bounding_box_diagonal(V)}
    rows = []
    for name, entry in catalog.items():
        twin = entry.get("mirror_of") or ""
        row = {"mesh": name, "kind": entry["kind"], "family": entry["family"],
               "collection": entry.get("collection", ""), "shape": entry.get("shape", ""),
               "mirror_of": twin, **sizes[twin or name]}
        row.update(entry.get("params", {}))
        if entry.get("grid"):
            row["lambda"], row["mu"] = entry["grid"]
        row["source"] = ", ".join(_origin(given, source) for given, source in zip(
            entry["given"] if entry["kind"] == "pose_set" else [entry["given"]],
            entry["sources"])) if entry["kind"] != "analytic" else "analytic"
        rows.append(row)
    frame = pd.DataFrame(rows, columns=COLUMNS)
    with atomic_output(out) as temporary:
        frame.to_csv(temporary, index=False, float_format="%.10g")
    print(f"{len(frame)} meshes -> {out}")
    return frame


def _origin(given, source):
    """The path as the config gives it, or the URL of a remote file."""
    return source["url"] or given


def _main(snakemake):
    mesh_table(snakemake.params.catalog, list(snakemake.input.meshes), snakemake.output[0])


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
