"""Workflow step: results/tables/claims.csv, whether "t is more robust than delta_SDF" holds.

The paper's claim (abstract, Section 5.3), tested per distortion and group of our meshes
(the summary's groups: the families, the U part on its own) from ``robustness.csv``: the mean
global error R of each method over the (mesh, level) cells where both were measured, each
method's own floor (R between two independent seed sets of the same undistorted meshes),
how many cells t has the smaller R, and a verdict. Only the methods sdf and t count; a
family that is not the paper's says nothing about the paper's meshes, and the row says
which meshes the paper measured the distortion on.
"""

import numpy as np
import pandas as pd

from metrics._table import write_table
from metrics.method_names import text_label
from metrics.paper_reference import (
    Families,
    benchmark_rows,
    floor_rows,
    floors,
    mesh_list,
    paper_meshes,
    paper_source,
)
from pipeline.read_table import read_table
from pipeline.workflow_step import run_step

COLUMNS = ["distortion", "family", "group", "meshes", "levels", "cells", "sdf", "t",
           "sdf_floor", "t_floor", "t_wins", "verdict", "floor_note", "paper_meshes",
           "paper_family"]
#: Distortion -> the SPEC section 9 quantity whose meshes the paper measured it on.
PAPER_EXPERIMENT = {"noise": "noise", "smoothing": "smoothing", "soup": "soup",
                    "simplification": "simplification", "remeshing": "remeshing",
                    "quad_remeshing": "remeshing", "pose": "pose", "skeletal_pose": "pose",
                    "pose_set": "pose"}
#: The row of a distortion the paper did not measure.
NOT_IN_PAPER = "not in the paper"


def claims_table(robustness, meshes, out):
    """Write ``claims.csv``: :func:`robustness_claims` of ``robustness.csv``.

    Parameters
    ----------
    robustness : str or Path
        ``robustness.csv``.
    meshes : str or Path
        ``meshes.csv``: the family of every mesh (:class:`metrics.paper_reference.Families`).
    out : str or Path

    Returns
    -------
    pandas.DataFrame
        The table as written.
    """
    claims = robustness_claims(read_table(robustness), Families(meshes))
    return write_table(claims.to_dict("records"), COLUMNS, out)


def robustness_claims(robustness, families):
    """Whether "t is more robust than delta_SDF" holds, per distortion and family of meshes.

    Parameters
    ----------
    robustness : pandas.DataFrame
        ``robustness.csv``. Only methods sdf and t count; the floor rows give the floors.
    families : metrics.paper_reference.Families

    Returns
    -------
    pandas.DataFrame
        One row per distortion (in table order) and group of meshes (the summary's: the
        families, the U part on its own): ``distortion, family, group, meshes, levels,
        cells`` (the (mesh, level) cells with both methods), ``sdf, t`` (mean R over those
        cells, fractions), ``sdf_floor, t_floor`` (mean floor R over the group's meshes),
        ``t_wins`` (cells where t's R is the smaller), ``verdict`` (:func:`verdict`),
        ``floor_note`` (:func:`beyond_floors`), ``paper_meshes`` and ``paper_family``
        ("yes" when the paper measured that distortion on meshes of this family).
    """
    bench, floor = benchmark_rows(robustness), floor_rows(robustness)
    out = []
    for distortion in dict.fromkeys(bench["distortion"]):
        part = bench[bench["distortion"] == distortion]
        for label, family, members, rows in families.split(part):
            out.append({"distortion": distortion, "family": family, "group": label,
                        **_claim(distortion, family, members, rows, floor)})
    return pd.DataFrame(out, columns=COLUMNS)


def _claim(distortion, family, members, rows, floor):
    """The columns after ``group`` of one distortion's row for one group of meshes."""
    level = rows["level"].fillna(-np.inf)
    cells = rows.assign(level=level).pivot_table(
        index=["mesh", "level"], columns="method", values="value", aggfunc="mean")
    both = (cells.dropna(subset=["sdf", "t"]) if {"sdf", "t"} <= set(cells.columns)
            else cells.iloc[0:0])
    n = len(both)
    sdf, t = (float(both["sdf"].mean()), float(both["t"].mean())) if n else (np.nan, np.nan)
    wins = int((both["t"] < both["sdf"]).sum()) if n else 0
    floor_of = floors(floor, members)
    key = PAPER_EXPERIMENT.get(distortion)
    source = paper_source(key, family) if key else None
    levels = sorted({lv for lv in rows["level"].dropna()})
    return {"meshes": mesh_list(members), "levels": ", ".join(f"{v:g}" for v in levels),
            "cells": n, "sdf": sdf, "t": t, "sdf_floor": floor_of.get("sdf", np.nan),
            "t_floor": floor_of.get("t", np.nan), "t_wins": wins,
            "verdict": verdict(sdf, t, wins, n), "floor_note": beyond_floors(sdf, t, floor_of),
            "paper_meshes": (source[2] if source else paper_meshes(key) if key
                             else NOT_IN_PAPER),
            "paper_family": "yes" if source else "no"}


def verdict(sdf, t, wins, cells):
    """"holds" when t's mean R is the smaller and t wins more than half the cells, "does not
    hold" for the reverse, "mixed" otherwise, "not measured" without a cell."""
    if not cells:
        return "not measured"
    if t < sdf and 2 * wins > cells:
        return "holds"
    if t > sdf and 2 * wins < cells:
        return "does not hold"
    return "mixed"


def beyond_floors(sdf, t, floor_of):
    """Whether each method's mean R moves beyond its own floor (``floor_of``: method -> mean
    floor over the same meshes)."""
    if not {"sdf", "t"} <= set(floor_of):
        return "floors not measured"
    within = [text_label(method) for method, value in (("sdf", sdf), ("t", t))
              if np.isfinite(value) and value <= floor_of[method]]
    if len(within) == 2:
        return ("neither moves beyond its own floor: the difference is each estimator's own "
                "noise, not its robustness")
    if within:
        return f"{within[0]} stays within its own floor"
    return "both move beyond their own floors"


def _main(snakemake):
    claims_table(snakemake.input.robustness, snakemake.input.meshes, snakemake.output[0])


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
