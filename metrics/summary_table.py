"""Workflow step: every quantity of SPEC section 9, the paper's value beside ours.

Like with like. The paper measured its distortions on the five meshes of its Table 2 (four
articulated meshes and the mechanical U part), its pose robustness on an elephant's pose
series, its remeshing on a face with a hat and its database instability and scaling on a
392-mesh database; only the sphere, the torus and the ellipsoid grid are shapes we also
have. So every row names the meshes our number comes from (``our_meshes``, ``family``) and
the meshes the paper's came from (``paper_meshes``), and ``comparable`` is true only where
the two are of the same family (analytic with analytic, our organic meshes with the paper's
articulated ones, mechanical with the U part) and the paper gives a figure for the method.
A row that is not comparable says so in its note and claims neither agreement nor
disagreement. A distortion gets one row per family of our meshes (the U part, the paper's
own mesh, a group of its own), and its note gives each method's noise floor over the same
meshes (the ``floor`` rows of ``robustness.csv``: R between two independent seed sets of the
undistorted mesh), so a reader sees whether the distortion moves the estimator beyond its
own noise. Only the methods ``sdf`` and ``t`` enter these rows (``kind`` "paper",
:mod:`metrics.summary_rows`): named variants (``t_vertex_normals``...) and the floor rows
never do. Beyond the paper, rows of ``kind`` "ranking" compare every registered estimator on
the same cells (:mod:`metrics.summary_ranking`).

One function per quantity, each adding its rows in the table's order.
"""


import numpy as np
import pandas as pd

from distortions import pose_distortions
from metrics._table import load_runs, write_table
from metrics.paper_reference import (
    DATABASE,
    METHODS,
    PAPER_LEVELS,
    PAPER_SEGMENTATION,
    Families,
    benchmark_rows,
    floor_rows,
)
from metrics.summary_ranking import ranking_rows
from metrics.summary_rows import COLUMNS, PaperRows
from pipeline.read_table import read_table
from pipeline.workflow_step import run_step

__all__ = ["COLUMNS", "summary_table"]

#: The robustness rows of poses: articulated bends and skinned poses of a mesh, given pose sets.
POSES = pose_distortions()


def summary_table(accuracy, instability, robustness, scaling, typical, grid, remeshing, out,
                  meshes=None, segmentation=None, noisy_segmentation=None):
    """Write ``summary.csv``.

    The time per mesh (SPEC section 9) is left out on purpose: timings differ from run to
    run, and this table must be identical for the same config; it is in ``runtime.csv``
    and in the report.

    Parameters
    ----------
    accuracy, instability, robustness, scaling : str or Path
        The long-form tables. Only the methods sdf and t are read; ``robustness.csv``'s
        ``floor`` rows give the noise floors quoted in the notes, never a row's value.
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
    meshes : str or Path, optional
        ``meshes.csv``, whose ``family`` column groups the rows (see :class:`Families`).
        Without it the meshes of ``accuracy.csv`` are analytic and every other is "real".
    segmentation : str or Path, optional
        ``segmentation.csv``: the segment counts of the noisy mesh of Figure 17 (the paper's
        Section 5.4 verdict), with CGAL's own count of the same values in the note.
    noisy_segmentation : dict, optional
        ``{"mesh": name, "noise": level}``: that mesh and its noise level (the config's
        ``segmentation.figure``).

    Returns
    -------
    pandas.DataFrame
        One row per quantity and method: ``quantity, method, paper, ours, unit, family,
        our_meshes, paper_meshes, comparable, note``.
    """
    every_acc, every_ins = read_table(accuracy), read_table(instability)
    acc, ins, sca = _sdf_and_t(every_acc), _sdf_and_t(every_ins), _sdf_and_t(read_table(scaling))
    rob = read_table(robustness)
    bench = benchmark_rows(rob)
    families = Families(meshes, analytic=set(acc["mesh"]) | set(grid))
    rows = PaperRows(families, floor_rows(rob))
    reference = ins[ins["distortion"] == "none"]
    typical_values(rows, typical)
    analytic_instability(rows, reference, typical.get("names", {}))
    database_instability(rows, reference)
    grid_accuracy(rows, acc, grid)
    pose_errors(rows, bench)
    noise_errors(rows, bench)
    smoothing_errors(rows, bench)
    soup_errors(rows, bench)
    simplification_errors(rows, bench)
    remeshing_errors(rows, bench, remeshing)
    scaling_errors(rows, sca)
    segment_counts(rows, segmentation, noisy_segmentation)
    ranking = ranking_rows(every_acc, every_ins, rob, families)
    return write_table(rows.rows + ranking, COLUMNS, out)


def typical_values(rows, typical):
    """The typical value (median over facets of the per-facet means) on the sphere and the
    torus, with the 5-95% range of the facets in the note."""
    for key, label in (("sphere", "unit sphere: typical value (median over facets)"),
                       ("torus", "torus (2.0, 0.5): typical value (median over facets)")):
        values, notes = {}, {}
        for method, path in typical.get(key, {}).items():
            if method not in METHODS:
                continue
            mu = np.nanmean(load_runs(path), axis=0)
            values[method] = float(np.nanmedian(mu))
            low, high = np.nanquantile(mu, [0.05, 0.95])
            notes[method] = f"5-95% of facets in [{low:.3f}, {high:.3f}]"
        mesh = typical.get("names", {}).get(key)
        rows.add(key, label, values, unit="mesh units", notes=notes,
                 family=rows.families.family(mesh) if mesh else "", our=[mesh] if mesh else [])


def analytic_instability(rows, reference, names):
    """The global instability of the sphere and the torus (``names``: their meshes)."""
    for key, label in (("sphere", "sphere: global instability I^q"),
                       ("torus", "torus: global instability I^q")):
        mesh = names.get(key)
        part = reference[reference["mesh"] == mesh]
        rows.add(f"{key}_instability", label, _percent(part),
                 family=rows.families.family(mesh) if mesh else "",
                 our=list(dict.fromkeys(part["mesh"])))


def database_instability(rows, reference):
    """The mean global instability over our reference meshes, then per family (the paper's
    database mean compares with none of them)."""
    count = reference["mesh"].nunique()
    groups = rows.families.split(reference)
    rows.add("database_instability",
             f"mean global instability over our {count} reference meshes (paper: {DATABASE})",
             _percent(reference), family=groups[0][1] if len(groups) == 1 else "all",
             our=list(dict.fromkeys(reference["mesh"])))
    if len(groups) > 1:
        for label, family, members, part in groups:
            rows.add("database_instability", f"reference meshes: mean global instability I^q "
                     f"({label})", _percent(part), family=family, our=members,
                     notes=_per_mesh(part, np.mean) if len(members) <= 12 else None)


def grid_accuracy(rows, acc, grid):
    """The mean global accuracy over the ellipsoid grid, its cigar diagonal and its cells
    near the sphere; mirrored cells count with their twin's values."""
    on_grid = acc[acc["mesh"].isin(grid)]
    # float even when the config has no grid (an empty column would be of object dtype)
    lam = on_grid["mesh"].map(lambda m: grid[m][0]).astype(np.float64)
    mu = on_grid["mesh"].map(lambda m: grid[m][1]).astype(np.float64)
    cells = len(set(grid))
    mirrored = 0
    if "mirror_of" in on_grid:
        twin = on_grid["mirror_of"]
        mirrored = on_grid.loc[twin.notna() & (twin.astype(str) != ""), "mesh"].nunique()
    mirrored = f", {mirrored} of them mirrored" if mirrored else ""
    values = [v for cell in grid.values() for v in cell]
    where = (f"ellipsoid grid: {cells} meshes (lambda, mu, 1), lambda and mu in "
             f"{min(values):g} ... {max(values):g}{mirrored}") if values else ""
    family = rows.families.family(next(iter(grid))) if grid else ""
    rows.add("grid_mean", f"ellipsoid grid ({cells} meshes{mirrored}): mean global accuracy",
             _percent(on_grid), notes=_wins(on_grid), family=family, our=where)
    diagonal = on_grid[np.isclose(lam, mu)]
    rows.add("grid_diagonal", "ellipsoid grid, cigar diagonal lambda = mu: mean global accuracy",
             _percent(diagonal), notes=_wins(diagonal), family=family,
             our=list(dict.fromkeys(diagonal["mesh"])))
    near = on_grid[(lam >= 0.8) & (mu >= 0.8)]
    rows.add("grid_sphere",
             "ellipsoid grid near the sphere (lambda, mu >= 0.8): mean global accuracy",
             _percent(near), notes=_wins(near), family=family,
             our=list(dict.fromkeys(near["mesh"])))


def pose_errors(rows, bench):
    """The largest global error over the poses, and the median local error beside the
    paper's mean over facets (it gives no median)."""
    poses = bench[bench["distortion"].isin(POSES)]
    rows.per_family("pose", "pose: largest global error R^q over the poses", poses,
                    lambda part: (_percent(part, np.max), _per_mesh(part, np.max)))

    def median(part):
        per_mesh = _per_mesh(part, np.mean, column="local_median")
        return _percent(part, np.mean, column="local_median"), {
            m: f"mean global error (mean over facets) over the poses: "
               f"{_fmt(_percent(part).get(m))}; per mesh: {per_mesh[m]}" for m in METHODS}

    rows.per_family("pose_median", "pose: median local error over facets, mean over the poses",
                    poses, median)


def noise_errors(rows, bench):
    """The mean global error under noise up to the paper's amplitude."""
    bound = PAPER_LEVELS["noise"]
    noise = bench[(bench["distortion"] == "noise") & (bench["level"] <= bound)]
    rows.per_family("noise", f"noise s <= {100 * bound:g}%: mean global error", noise,
                    lambda part: (_percent(part), _per_mesh(part, np.mean)))


def smoothing_errors(rows, bench):
    """The mean global error at the strongest smoothing, with the first level's in the note."""
    smooth = bench[bench["distortion"] == "smoothing"]

    def strongest(part):
        last = part[part["level"] == part["level"].max()]
        first = part[part["level"] == part["level"].min()]
        return _percent(last), {
            m: f"at {part['level'].max():g} iterations, per mesh: "
               f"{_per_mesh(last, np.mean)[m]}; after {part['level'].min():g}: "
               f"{_per_mesh(first, np.mean)[m]}" for m in METHODS}

    top = f"{smooth['level'].max():g}" if len(smooth) else "?"
    rows.per_family("smoothing", f"Taubin smoothing, {top} iterations: mean global error",
                    smooth, strongest)


def soup_errors(rows, bench):
    """The largest global error of a triangle soup up to the paper's shrink ratio."""
    bound = PAPER_LEVELS["soup"]
    soup = bench[(bench["distortion"] == "soup") & (bench["level"] <= bound)]
    rows.per_family("soup", f"triangle soup r <= {100 * bound:g}%: largest global error", soup,
                    lambda part: (_percent(part, np.max), _per_mesh(part, np.max)))


def simplification_errors(rows, bench):
    """The mean global error at the paper's fraction of the edges, with each mesh's smallest
    fraction of R <= 5% in the note."""
    fraction = PAPER_LEVELS["simplification"]
    simp = bench[bench["distortion"] == "simplification"]
    at = simp[np.isclose(simp["level"], fraction)]
    rows.per_family(
        "simplification", f"simplification to {100 * fraction:g}% of the edges: mean global "
        "error", at, lambda part: (_percent(part), {
            m: "per mesh: " + _per_mesh(part, np.mean)[m] + "; smallest fraction with R <= 5%: "
               + _robust_down_to(simp[simp["mesh"].isin(part["mesh"])], m) for m in METHODS}))


def remeshing_errors(rows, bench, remeshing):
    """The mean global error and the largest local error of the distortion ``remeshing``."""
    remesh = bench[bench["distortion"] == remeshing]
    rows.per_family("remeshing", f"remeshing ({remeshing}): mean global error", remesh,
                    lambda part: (_percent(part), _per_mesh(part, np.mean)))
    rows.per_family("remeshing_local", f"remeshing ({remeshing}): largest local error", remesh,
                    lambda part: (_percent(part, np.max, column="local_max"),
                                  _per_mesh(part, np.max, column="local_max")))


def scaling_errors(rows, sca):
    """The largest relative error of the estimated scale factor over our scaled meshes."""
    groups = rows.families.split(sca)
    rows.add("scaling", "scaling alpha in the config: largest relative error of alpha~",
             _percent(sca, np.max, column="relative_error"),
             notes=_per_mesh(sca, np.max, column="relative_error"),
             family=groups[0][1] if len(groups) == 1 else ("all" if len(sca) else ""),
             our=list(dict.fromkeys(sca["mesh"])))


def segment_counts(rows, segmentation, noisy):
    """Section 5.4's verdict: the segments of the noisy mesh of Figure 17 per method.

    Parameters
    ----------
    rows : metrics.summary_rows.PaperRows
    segmentation : str or Path or None
        ``segmentation.csv``.
    noisy : dict or None
        ``{"mesh": name, "noise": level}``.
    """
    found = pd.DataFrame()
    if segmentation is not None and noisy:
        table = read_table(segmentation)
        found = table[(table["mesh"] == noisy["mesh"]) & (table["distortion"] == "noise")
                      & np.isclose(table["level"], float(noisy["noise"]))]
    if found.empty:
        rows.add("segmentation", "segmentation of a noisy "
                 f"({PAPER_SEGMENTATION['noise']:.0%}) mesh: segments", {},
                 unit="segments", notes={m: "not measured: no segmentation of the noisy mesh "
                                            "in this run" for m in METHODS})
        return
    by_method = found.set_index("method")
    values = {m: float(by_method.loc[m, "segments"]) for m in METHODS if m in by_method.index}
    notes = {}
    for method in METHODS:
        if method in by_method.index and "cgal_segments" in by_method:
            cgal = by_method.loc[method, "cgal_segments"]
            notes[method] = (f"CGAL's own segmentation of the same values: {cgal:g} segments"
                             if np.isfinite(cgal) else "CGAL's segmentation not run here")
    mesh = noisy["mesh"]
    rows.add("segmentation",
             f"segmentation of {mesh} with {float(noisy['noise']):.0%} noise: segments", values,
             unit="segments", notes=notes, family=rows.families.family(mesh), our=[mesh])


def _sdf_and_t(frame):
    return frame[frame["method"].isin(METHODS)]


def _fmt(percent):
    return "not measured" if percent is None or not np.isfinite(percent) else f"{percent:.3g}%"


def _percent(frame, reduce=np.mean, column="value"):
    """Method (sdf, t) -> ``reduce`` of its values in ``frame``, in percent."""
    values = {}
    for method in METHODS:
        selected = frame.loc[frame["method"] == method, column].dropna()
        if len(selected):
            values[method] = 100.0 * float(reduce(selected.to_numpy()))
    return values


def _per_mesh(frame, reduce, column="value"):
    """Method (sdf, t) -> "mesh 1.2%, mesh 3%...": ``reduce`` of its values per mesh."""
    notes = {}
    for method in METHODS:
        part = frame[frame["method"] == method]
        items = [f"{mesh} {100 * reduce(group[column].to_numpy()):.3g}%"
                 for mesh, group in part.groupby("mesh", sort=False)]
        notes[method] = ", ".join(items) if items else "not measured"
    return notes


def _wins(frame):
    """How many meshes each method is the more accurate on (the note of the grid rows)."""
    frame = frame[frame["method"].isin(METHODS)]
    pivot = frame.pivot_table(index="mesh", columns="method", values="value")
    if not set(METHODS) <= set(pivot.columns) or not len(pivot):
        return None
    pivot = pivot.dropna(subset=list(METHODS))
    t_better = int((pivot["t"] < pivot["sdf"]).sum())
    return {"sdf": f"more accurate on {len(pivot) - t_better} of {len(pivot)} meshes",
            "t": f"more accurate on {t_better} of {len(pivot)} meshes"}


def _robust_down_to(simp, method):
    """Each mesh's smallest fraction of the edges where ``method``'s R is at most 5%."""
    items = []
    for mesh, group in simp[simp["method"] == method].groupby("mesh", sort=False):
        ok = group[group["value"] <= 0.05]["level"]
        items.append(f"{mesh} {ok.min():g}" if len(ok) else f"{mesh} none")
    return ", ".join(items) if items else "not measured"


def _main(snakemake):
    i = snakemake.input
    summary_table(i.accuracy, i.instability, i.robustness, i.scaling, snakemake.params.typical,
                  snakemake.params.grid, snakemake.params.remeshing, snakemake.output[0],
                  meshes=i.meshes, segmentation=i.segmentation,
                  noisy_segmentation=snakemake.params.noisy_segmentation)


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
