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
own noise. Only the methods ``sdf`` and ``t`` enter these rows (``kind`` "paper"): named
variants (``t_vertex_normals``...) and the floor rows never do.

Beyond the paper, rows of ``kind`` "ranking" compare every registered estimator
(:func:`thickness.estimators.names`; variants are one estimator's settings, compared in the
ablation) on the same cells: per distortion and group of meshes which is the most robust
(lowest mean R), per group of reference meshes which is the most stable (lowest mean I^q),
per accuracy mesh and group which is the most accurate. Each such row gives a method's value
and its ``rank`` (1 = the lowest; ties share a rank). A deterministic estimator's instability
is 0 by construction (the seed changes nothing): its row says so and takes no rank.
"""


import numpy as np
import pandas as pd

from distortions import pose_distortions
from metrics._table import load_runs, write_table
from metrics.paper_reference import (
    FLOOR,
    METHODS,
    PAPER,
    Families,
    benchmark_rows,
    floor_rows,
    floors,
    mesh_list,
    paper_families,
    paper_meshes,
    paper_source,
)
from pipeline.workflow_step import run_step
from thickness import estimators

COLUMNS = ["quantity", "method", "paper", "ours", "unit", "family", "our_meshes",
           "paper_meshes", "comparable", "note", "kind", "rank"]
#: ``kind`` of a row: our number beside the paper's (sdf and t), or every estimator ranked.
PAPER_KIND, RANKING_KIND = "paper", "ranking"
#: ``paper_meshes`` of a ranking row: the paper compares two estimators only.
NOT_IN_PAPER = "not in the paper, which compares delta_SDF and t only"
#: The quantity of a ranking on one accuracy mesh, before the mesh's name.
PER_MESH_ACCURACY = "most accurate: global accuracy on "
#: The note of a deterministic estimator's instability, in place of a measured 0.
BY_CONSTRUCTION = "0 by construction: deterministic, the seed changes nothing"
LABELS = {"sdf": "delta_SDF", "t": "t"}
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
    acc = pd.read_csv(accuracy)
    acc = acc[acc["method"].isin(METHODS)]
    ins = pd.read_csv(instability)
    ins = ins[ins["method"].isin(METHODS)]
    rob = pd.read_csv(robustness)
    bench, floor = benchmark_rows(rob), floor_rows(rob)
    sca = pd.read_csv(scaling)
    sca = sca[sca["method"].isin(METHODS)]
    fam = Families(meshes, analytic=set(acc["mesh"]) | set(grid))
    rows = []

    def add(key, quantity, values, unit="%", notes=None, family="", our=(), floor_of=None,
            seeds=None):
        source = paper_source(key, family)
        for i, method in enumerate(METHODS):
            value = values.get(method, np.nan) if values else np.nan
            if source is not None:
                paper, where = source[1][i], source[2]
            else:
                paper, where = PAPER[key][i], paper_meshes(key)
            comparable = bool(source is not None and source[1][i] and np.isfinite(value))
            if not np.isfinite(value):
                verdict = "not measured"
            elif comparable:
                verdict = (f"comparable: our {family} meshes beside the paper's "
                           f"{source[0]} ones")
            elif source is not None:
                verdict = (f"not comparable: the paper gives no {LABELS[method]} figure for its "
                           f"{source[0]} meshes")
            else:
                verdict = (f"not comparable: ours on {family or 'mixed'} meshes, the paper's on "
                           f"{paper_families(key)}; no agreement or disagreement is claimed")
            parts = [verdict]
            if (notes or {}).get(method, "") not in ("", verdict):
                parts.append(notes[method])
            if floor_of is not None:
                parts.append(_floor_note(floor_of, method, value))
            if seeds:
                parts.append(f"distorted runs' seeds: {seeds}")
            rows.append({"quantity": quantity, "method": method, "paper": paper,
                         "ours": _round(value), "unit": unit, "family": family,
                         "our_meshes": our if isinstance(our, str) else mesh_list(our),
                         "paper_meshes": where, "comparable": comparable,
                         "note": "; ".join(p for p in parts if p), "kind": PAPER_KIND,
                         "rank": np.nan})

    def add_per_family(key, quantity, frame, make, reduce_label=None):
        """Rows of a distortion, one per group of our meshes; ``make(rows) -> (values,
        notes)`` on the group's rows. No rows at all: one empty row."""
        groups = fam.split(frame)
        if not groups:
            add(key, quantity, {}, notes={m: "not measured" for m in METHODS})
            return
        for label, family, members, part in groups:
            values, notes = make(part)
            add(key, f"{quantity} ({label})", values, notes=notes, family=family, our=members,
                floor_of=floors(floor, members), seeds=_seeds(part))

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
        add(key, label, values, unit="mesh units", notes=notes,
            family=fam.family(mesh) if mesh else "", our=[mesh] if mesh else [])

    reference = ins[ins["distortion"] == "none"]
    for key, label in (("sphere", "sphere: global instability I^q"),
                       ("torus", "torus: global instability I^q")):
        mesh = typical.get("names", {}).get(key)
        part = reference[reference["mesh"] == mesh]
        add(f"{key}_instability", label, _percent(part),
            family=fam.family(mesh) if mesh else "", our=list(dict.fromkeys(part["mesh"])))
    count = reference["mesh"].nunique()
    groups = fam.split(reference)
    add("database_instability",
        f"mean global instability over our {count} reference meshes (paper: 392-mesh database)",
        _percent(reference), family=groups[0][1] if len(groups) == 1 else "all",
        our=list(dict.fromkeys(reference["mesh"])))
    if len(groups) > 1:
        for label, family, members, part in groups:
            add("database_instability", f"reference meshes: mean global instability I^q "
                f"({label})", _percent(part), family=family, our=members,
                notes=_per_mesh(part, np.mean) if len(members) <= 12 else None)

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
    grid_family = fam.family(next(iter(grid))) if grid else ""
    add("grid_mean", f"ellipsoid grid ({cells} meshes{mirrored}): mean global accuracy",
        _percent(on_grid), notes=_wins(on_grid), family=grid_family, our=where)
    diagonal = on_grid[np.isclose(lam, mu)]
    add("grid_diagonal", "ellipsoid grid, cigar diagonal lambda = mu: mean global accuracy",
        _percent(diagonal), notes=_wins(diagonal), family=grid_family,
        our=list(dict.fromkeys(diagonal["mesh"])))
    near = on_grid[(lam >= 0.8) & (mu >= 0.8)]
    add("grid_sphere", "ellipsoid grid near the sphere (lambda, mu >= 0.8): mean global accuracy",
        _percent(near), notes=_wins(near), family=grid_family,
        our=list(dict.fromkeys(near["mesh"])))

    poses = bench[bench["distortion"].isin(POSES)]
    add_per_family("pose", "pose: largest global error R^q over the poses", poses,
                   lambda part: (_percent(part, np.max), _per_mesh(part, np.max)))
    add_per_family("pose_median", "pose: median local error over facets, mean over the poses",
                   poses, lambda part: (
                       _percent(part, np.mean, column="local_median"),
                       {m: f"mean global error (mean over facets) over the poses: "
                           f"{_fmt(_percent(part).get(m))}; per mesh: "
                           f"{_per_mesh(part, np.mean, column='local_median')[m]}"
                        for m in METHODS}))
    noise = bench[(bench["distortion"] == "noise") & (bench["level"] <= 0.001)]
    add_per_family("noise", "noise s <= 0.1%: mean global error", noise,
                   lambda part: (_percent(part), _per_mesh(part, np.mean)))
    smooth = bench[bench["distortion"] == "smoothing"]

    def smoothing(part):
        strongest = part[part["level"] == part["level"].max()]
        first = part[part["level"] == part["level"].min()]
        return _percent(strongest), {
            m: f"at {part['level'].max():g} iterations, per mesh: "
               f"{_per_mesh(strongest, np.mean)[m]}; after {part['level'].min():g}: "
               f"{_per_mesh(first, np.mean)[m]}" for m in METHODS}

    top = f"{smooth['level'].max():g}" if len(smooth) else "?"
    add_per_family("smoothing", f"Taubin smoothing, {top} iterations: mean global error",
                   smooth, smoothing)
    soup = bench[(bench["distortion"] == "soup") & (bench["level"] <= 0.3)]
    add_per_family("soup", "triangle soup r <= 30%: largest global error", soup,
                   lambda part: (_percent(part, np.max), _per_mesh(part, np.max)))
    simp = bench[bench["distortion"] == "simplification"]
    at5 = simp[np.isclose(simp["level"], 0.05)]
    add_per_family("simplification", "simplification to 5% of the edges: mean global error",
                   at5, lambda part: (_percent(part), {
                       m: "per mesh: " + _per_mesh(part, np.mean)[m] + "; smallest fraction "
                          "with R <= 5%: " + _robust_down_to(simp[simp["mesh"].isin(
                              part["mesh"])], m) for m in METHODS}))
    remesh = bench[bench["distortion"] == remeshing]
    add_per_family("remeshing", f"remeshing ({remeshing}): mean global error", remesh,
                   lambda part: (_percent(part), _per_mesh(part, np.mean)))
    add_per_family("remeshing_local", f"remeshing ({remeshing}): largest local error", remesh,
                   lambda part: (_percent(part, np.max, column="local_max"),
                                 _per_mesh(part, np.max, column="local_max")))
    scale_groups = fam.split(sca)
    add("scaling", "scaling alpha in the config: largest relative error of alpha~",
        _percent(sca, np.max, column="relative_error"), notes=_per_mesh(
            sca, np.max, column="relative_error"),
        family=scale_groups[0][1] if len(scale_groups) == 1 else ("all" if len(sca) else ""),
        our=list(dict.fromkeys(sca["mesh"])))
    add_segmentation(add, fam, segmentation, noisy_segmentation)
    rows += ranking_rows(pd.read_csv(accuracy), pd.read_csv(instability), rob, fam)
    return write_table(rows, COLUMNS, out)


def ranking_rows(accuracy, instability, robustness, families):
    """The ``kind`` "ranking" rows: every registered estimator compared on the same cells.

    Parameters
    ----------
    accuracy, instability, robustness : pandas.DataFrame
        The long-form tables, every method (variants are left out here).
    families : metrics.paper_reference.Families

    Returns
    -------
    list of dict
        Rows of :data:`COLUMNS`, in this order: per group of reference meshes the most
        stable, per group and per accuracy mesh the most accurate, per distortion (table
        order) and group the most robust. Each quantity has a row for every estimator of
        the table it reads, ``rank`` 1 for the lowest mean over the cells (a mesh, or a
        (mesh, level) pair) where every ranked estimator has a value.
    """
    rows = []
    reference = _estimator_rows(instability[instability["distortion"] == "none"])
    for label, family, members, part in families.split(reference):
        rows += _ranked(f"most stable: mean global instability I^q of the reference meshes "
                        f"({label})", _cells(part, ["mesh"], _present(reference)), family,
                        members, "instability", deterministic_zero=True)
    clean = accuracy[accuracy["distortion"] == "none"] if "distortion" in accuracy else accuracy
    clean = _estimator_rows(clean)
    for label, family, members, part in families.split(clean):
        rows += _ranked(f"most accurate: mean global accuracy over {len(members)} analytic "
                        f"meshes ({label})", _cells(part, ["mesh"], _present(clean)), family,
                        members, "error")
    for mesh, part in clean.groupby("mesh", sort=False):
        rows += _ranked(f"{PER_MESH_ACCURACY}{mesh}",
                        _cells(part, ["mesh"], _present(clean)), families.family(mesh), [mesh],
                        "error")
    bench = _estimator_rows(robustness[robustness["distortion"] != FLOOR])
    floor = _estimator_rows(robustness[robustness["distortion"] == FLOOR])
    for distortion in dict.fromkeys(bench["distortion"]):
        part = bench[bench["distortion"] == distortion]
        for label, family, members, group in families.split(part):
            rows += _ranked(f"most robust, {distortion}: mean global error R^q over its levels "
                            f"({label})", _cells(group, ["mesh", "level"], _present(bench)),
                            family, members, "R", floor=floor[floor["mesh"].isin(members)])
    return rows


def _estimator_rows(frame):
    """The rows of registered estimators (no variant)."""
    return frame[frame["method"].isin(estimators.names())]


def _present(frame):
    """The registered estimators with rows in ``frame``, in registry order."""
    return [m for m in estimators.names() if m in set(frame["method"])]


def _cells(frame, keys, methods):
    """``(cells, methods)`` values (fractions): one row per cell (a missing level is -inf, so
    an undistorted row keeps its cell), one column per method of ``methods`` (NaN where a
    method has no row: its jobs were skipped on these meshes)."""
    frame = frame.assign(level=frame["level"].fillna(-np.inf)) if "level" in keys else frame
    cells = frame.pivot_table(index=keys, columns="method", values="value", aggfunc="mean")
    return cells.reindex(columns=methods)


def _ranked(quantity, cells, family, members, what, deterministic_zero=False, floor=None):
    """One row per estimator of ``cells`` ranking their means over the cells all of them have.

    Parameters
    ----------
    quantity : str
    cells : (cells, methods) pandas.DataFrame
        Values as fractions, NaN where a method has none.
    family : str
    members : list of str
        The meshes behind the cells.
    what : str
        The value's name in the notes ("R", "error", "instability").
    deterministic_zero : bool
        The value is an instability: a deterministic estimator's is 0 by construction, stated
        as such and not ranked.
    floor : pandas.DataFrame, optional
        The floor rows of ``members``: each method's mean floor goes into its note.

    Returns
    -------
    list of dict
    """
    unranked = [m for m in cells.columns if deterministic_zero and estimators.deterministic(m)]
    ranked = [m for m in cells.columns if m not in unranked and cells[m].notna().any()]
    common = cells[ranked].dropna()
    means, ranks = common.mean(), common.mean().rank(method="min")
    # ties at the lowest value count for every method that reaches it
    lowest = common.eq(common.min(axis=1), axis=0).sum()
    one, many = ("cell", "(mesh, level) cells") if len(cells.index.names) > 1 else ("mesh",
                                                                                  "meshes")
    rows = []
    for method in cells.columns:
        base = {"quantity": quantity, "method": method, "paper": "", "unit": "%",
                "family": family, "our_meshes": mesh_list(members), "paper_meshes": NOT_IN_PAPER,
                "comparable": False, "kind": RANKING_KIND}
        if method in unranked:
            rows.append({**base, "ours": 0.0, "rank": np.nan, "note": BY_CONSTRUCTION})
            continue
        if method not in ranked or not len(common):
            rows.append({**base, "ours": np.nan, "rank": np.nan,
                         "note": "not measured" if method not in ranked else
                         f"no {one} where every estimator has a value"})
            continue
        place = int(ranks[method])
        parts = [(f"the lowest mean {what} of {len(ranked)} estimators" if place == 1 else
                  f"rank {place} of {len(ranked)}")
                 + f" over the {len(common)} {many} all of them have",
                 f"the lowest {what} on {int(lowest[method])} of {len(common)} {many}"]
        if floor is not None:
            parts.append(_ranking_floor(floor, method))
        rows.append({**base, "ours": _round(100.0 * float(means[method])), "rank": place,
                     "note": "; ".join(parts)})
    return rows


def _ranking_floor(floor, method):
    """The floor part of a ranking row's note (a deterministic estimator's is 0 by
    construction: two seed sets give the same values)."""
    if estimators.deterministic(method):
        return "own floor 0 by construction (deterministic)"
    values = floor.loc[floor["method"] == method, "value"].dropna()
    return (f"own floor {100 * values.mean():.3g}% (same meshes, two independent seed sets)"
            if len(values) else "own floor not measured")


def _round(value):
    return float(f"{value:.6g}") if np.isfinite(value) else np.nan


def _fmt(percent):
    return "not measured" if percent is None or not np.isfinite(percent) else f"{percent:.3g}%"


def _floor_note(floor_of, method, value):
    """The note part quoting ``method``'s floor; ``value`` is the row's number (percent)."""
    if method not in floor_of:
        return "own floor not measured"
    level = 100.0 * floor_of[method]
    note = f"own floor {level:.3g}% (same meshes, two independent seed sets)"
    if np.isfinite(value) and level > 0:
        note += f": {value / level:.3g}x the floor"
    return note


def _seeds(frame):
    if "seeds" not in frame:
        return ""
    return ", ".join(str(s) for s in dict.fromkeys(frame["seeds"].dropna()))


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
    frame = frame[frame["method"].isin(METHODS)]
    pivot = frame.pivot_table(index="mesh", columns="method", values="value")
    if not set(METHODS) <= set(pivot.columns) or not len(pivot):
        return None
    pivot = pivot.dropna(subset=list(METHODS))
    t_better = int((pivot["t"] < pivot["sdf"]).sum())
    return {"sdf": f"more accurate on {len(pivot) - t_better} of {len(pivot)} meshes",
            "t": f"more accurate on {t_better} of {len(pivot)} meshes"}


def _robust_down_to(simp, method):
    items = []
    for mesh, group in simp[simp["method"] == method].groupby("mesh", sort=False):
        ok = group[group["value"] <= 0.05]["level"]
        items.append(f"{mesh} {ok.min():g}" if len(ok) else f"{mesh} none")
    return ", ".join(items) if items else "not measured"


def add_segmentation(add, families, segmentation, noisy):
    """The rows of Section 5.4's verdict: segments of the noisy mesh of Figure 17 per method.

    Parameters
    ----------
    add : callable
        :func:`summary_table`'s row writer.
    families : Families
    segmentation : str or Path or None
        ``segmentation.csv``.
    noisy : dict or None
        ``{"mesh": name, "noise": level}``.
    """
    rows = pd.DataFrame()
    if segmentation is not None and noisy:
        table = pd.read_csv(segmentation)
        rows = table[(table["mesh"] == noisy["mesh"]) & (table["distortion"] == "noise")
                     & np.isclose(table["level"], float(noisy["noise"]))]
    if rows.empty:
        add("segmentation", "segmentation of a noisy (3%) mesh: segments", {}, unit="segments",
            notes={m: "not measured: no segmentation of the noisy mesh in this run"
                   for m in METHODS})
        return
    by_method = rows.set_index("method")
    values = {m: float(by_method.loc[m, "segments"]) for m in METHODS if m in by_method.index}
    notes = {}
    for method in METHODS:
        if method in by_method.index and "cgal_segments" in by_method:
            cgal = by_method.loc[method, "cgal_segments"]
            notes[method] = (f"CGAL's own segmentation of the same values: {cgal:g} segments"
                             if np.isfinite(cgal) else "CGAL's segmentation not run here")
    mesh = noisy["mesh"]
    add("segmentation",
        f"segmentation of {mesh} with {float(noisy['noise']):.0%} noise: segments", values,
        unit="segments", notes=notes, family=families.family(mesh), our=[mesh])


def _main(snakemake):
    i = snakemake.input
    summary_table(i.accuracy, i.instability, i.robustness, i.scaling, snakemake.params.typical,
                  snakemake.params.grid, snakemake.params.remeshing, snakemake.output[0],
                  meshes=i.meshes, segmentation=i.segmentation,
                  noisy_segmentation=snakemake.params.noisy_segmentation)


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
