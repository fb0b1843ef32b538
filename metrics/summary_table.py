"""Workflow step: every quantity of SPEC section 9, the paper's value beside ours."""

import numpy as np
import pandas as pd

from analytic.workflow_step import run_step
from metrics._table import load_runs, write_table

COLUMNS = ["quantity", "method", "paper", "ours", "unit", "note"]
METHODS = ("sdf", "t")

#: SPEC section 9: quantity -> (paper's delta_SDF, paper's t). Text, as the paper states it.
PAPER = {
    "sphere": ("~0.65", "~1"),
    "torus": ("~0.48, scattered", "~0.5"),
    "sphere_instability": ("~2.5%", "~1.6%"),
    "torus_instability": ("~3.0%", "~0.03%"),
    "database_instability": ("3.4%", "0.58%"),
    "grid_mean": ("worse on average", "better on average"),
    "grid_diagonal": ("better on the cigar diagonal", ""),
    "grid_sphere": ("", "better near the sphere"),
    "pose": ("16% (upper bound)", "11% (upper bound)"),
    "noise": ("", "~0.5% (articulated), ~2% (U part)"),
    "smoothing": ("", "~3% (articulated), <0.2% (fish), >10% after 1 iteration (U)"),
    "soup": ("", "<=5% (articulated)"),
    "simplification": ("", "robust down to 5% of the edges"),
    "remeshing": ("", "0.23%"),
    "remeshing_local": ("", "~2%"),
    "scaling": ("", "<0.01%"),
    "segmentation": ("44 segments", "8 segments"),
}


def summary_table(accuracy, instability, robustness, scaling, typical, grid, remeshing, out):
    """Write ``summary.csv``.

    The time per mesh (SPEC section 9) is left out on purpose: timings differ from run to
    run, and this table must be identical for the same config; it is in ``runtime.csv``
    and in the report.

    Parameters
    ----------
    accuracy, instability, robustness, scaling : str or Path
        The long-form tables.
    typical : dict
        ``{"sphere": {"sdf": runs path, "t": ...}, "torus": {...}}`` for the typical values
        (median of the per-facet means); missing keys give empty cells.
    grid : dict
        Mesh name -> (lambda, mu) of the ellipsoid grid. Its mirrored cells (``mirror_of``
        set in ``accuracy.csv``) count with their twin's values, as in Figure 8.
    remeshing : str
        The distortion behind the paper's remeshing numbers (quad_remeshing: the paper's
        route through a quad mesh).
    out : str or Path

    Returns
    -------
    pandas.DataFrame
    """
    acc = pd.read_csv(accuracy)
    ins = pd.read_csv(instability)
    rob = pd.read_csv(robustness)
    sca = pd.read_csv(scaling)
    rows = []

    def add(key, quantity, values, unit="%", notes=None):
        for i, method in enumerate(METHODS):
            value = values.get(method, np.nan) if values else np.nan
            note = (notes or {}).get(method, "")
            rows.append({"quantity": quantity, "method": method, "paper": PAPER[key][i],
                         "ours": _round(value), "unit": unit, "note": note})

    for key, label in (("sphere", "unit sphere: typical value (median over facets)"),
                       ("torus", "torus (2.0, 0.5): typical value (median over facets)")):
        values, notes = {}, {}
        for method, path in typical.get(key, {}).items():
            mu = np.nanmean(load_runs(path), axis=0)
            values[method] = float(np.nanmedian(mu))
            low, high = np.nanquantile(mu, [0.05, 0.95])
            notes[method] = f"5-95% of facets in [{low:.3f}, {high:.3f}]"
        add(key, label, values, unit="mesh units", notes=notes)

    reference = ins[ins["distortion"] == "none"]
    for key, label in (("sphere", "sphere: global instability I^q"),
                       ("torus", "torus: global instability I^q")):
        mesh = typical.get("names", {}).get(key)
        add(f"{key}_instability", label, _percent(reference[reference["mesh"] == mesh]))
    count = reference["mesh"].nunique()
    add("database_instability",
        f"mean global instability over our {count} reference meshes (paper: 392-mesh database)",
        _percent(reference))

    on_grid = acc[acc["mesh"].isin(grid)]
    lam = on_grid["mesh"].map(lambda m: grid[m][0])
    mu = on_grid["mesh"].map(lambda m: grid[m][1])
    cells = len(set(grid))
    mirrored = 0
    if "mirror_of" in on_grid:
        mirrored = on_grid.loc[on_grid["mirror_of"].fillna("") != "", "mesh"].nunique()
    mirrored = f", {mirrored} of them mirrored" if mirrored else ""
    add("grid_mean", f"ellipsoid grid ({cells} meshes{mirrored}): mean global accuracy",
        _percent(on_grid), notes=_wins(on_grid))
    diagonal = on_grid[np.isclose(lam, mu)]
    add("grid_diagonal", "ellipsoid grid, cigar diagonal lambda = mu: mean global accuracy",
        _percent(diagonal), notes=_wins(diagonal))
    near = on_grid[(lam >= 0.8) & (mu >= 0.8)]
    add("grid_sphere", "ellipsoid grid near the sphere (lambda, mu >= 0.8): mean global accuracy",
        _percent(near), notes=_wins(near))

    poses = rob[rob["distortion"].isin(["pose", "pose_set"])]
    add("pose", "pose: largest global error R^q over the poses", _percent(poses, np.max),
        notes=_per_mesh(poses, np.max))
    noise = rob[(rob["distortion"] == "noise") & (rob["level"] <= 0.001)]
    add("noise", "noise s <= 0.1%: mean global error", _percent(noise),
        notes=_per_mesh(noise, np.mean))
    smooth = rob[rob["distortion"] == "smoothing"]
    strongest = smooth[smooth["level"] == smooth["level"].max()] if len(smooth) else smooth
    first = smooth[smooth["level"] == smooth["level"].min()] if len(smooth) else smooth
    top = f"{strongest['level'].max():g}" if len(smooth) else "?"
    add("smoothing", f"Taubin smoothing, {top} iterations: mean global error", _percent(strongest),
        notes={m: f"per mesh: {_per_mesh(strongest, np.mean)[m]}; after "
                  f"{first['level'].min():g}: {_per_mesh(first, np.mean)[m]}" for m in METHODS}
        if len(smooth) else None)
    soup = rob[(rob["distortion"] == "soup") & (rob["level"] <= 0.3)]
    add("soup", "triangle soup r <= 30%: largest global error", _percent(soup, np.max),
        notes=_per_mesh(soup, np.max))
    simp = rob[rob["distortion"] == "simplification"]
    at5 = simp[np.isclose(simp["level"], 0.05)]
    add("simplification", "simplification to 5% of the edges: mean global error",
        _percent(at5), notes={m: "per mesh: " + _per_mesh(at5, np.mean)[m] + "; smallest "
                              "fraction with R <= 5%: " + _robust_down_to(simp, m)
                              for m in METHODS} if len(simp) else None)
    remesh = rob[rob["distortion"] == remeshing]
    add("remeshing", f"remeshing ({remeshing}): mean global error", _percent(remesh),
        notes=_per_mesh(remesh, np.mean))
    add("remeshing_local", f"remeshing ({remeshing}): largest local error",
        _percent(remesh, np.max, column="local_max"))
    add("scaling", "scaling alpha in the config: largest relative error of alpha~",
        _percent(sca, np.max, column="relative_error"), notes=_per_mesh(
            sca, np.max, column="relative_error"))
    add("segmentation", "segmentation of a noisy (3%) elephant: segments", {}, unit="segments",
        notes={m: "not reproduced: segmentation is outside this benchmark" for m in METHODS})
    return write_table(rows, COLUMNS, out)


def _round(value):
    return float(f"{value:.6g}") if np.isfinite(value) else np.nan


def _percent(frame, reduce=np.mean, column="value"):
    values = {}
    for method in METHODS:
        selected = frame.loc[frame["method"] == method, column].dropna()
        if len(selected):
            values[method] = 100.0 * float(reduce(selected.to_numpy()))
    return values


def _per_mesh(frame, reduce, column="value"):
    notes = {}
    for method in METHODS:
        part = frame[frame["method"] == method]
        items = [f"{mesh} {100 * reduce(group[column].to_numpy()):.3g}%"
                 for mesh, group in part.groupby("mesh", sort=False)]
        notes[method] = ", ".join(items) if items else "not measured"
    return notes


def _wins(frame):
    """How many meshes each method is the more accurate on (the note of the grid rows)."""
    pivot = frame.pivot_table(index="mesh", columns="method", values="value")
    if not set(METHODS) <= set(pivot.columns) or not len(pivot):
        return None
    t_better = int((pivot["t"] < pivot["sdf"]).sum())
    return {"sdf": f"more accurate on {len(pivot) - t_better} of {len(pivot)} meshes",
            "t": f"more accurate on {t_better} of {len(pivot)} meshes"}


def _robust_down_to(simp, method):
    items = []
    for mesh, group in simp[simp["method"] == method].groupby("mesh", sort=False):
        ok = group[group["value"] <= 0.05]["level"]
        items.append(f"{mesh} {ok.min():g}" if len(ok) else f"{mesh} none")
    return ", ".join(items) if items else "not measured"


def _main(snakemake):
    i = snakemake.input
    summary_table(i.accuracy, i.instability, i.robustness, i.scaling, snakemake.params.typical,
                  snakemake.params.grid, snakemake.params.remeshing, snakemake.output[0])


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
