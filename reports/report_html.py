"""Workflow step: results/report.html, one self-contained page with every result."""

import base64
import datetime
import html
import importlib.metadata
import platform
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from analytic import atomic_output
from analytic.workflow_step import run_step

PACKAGES = ("numpy", "scipy", "trimesh", "embreex", "libigl", "pymeshlab",
            "fast-simplification", "pandas", "matplotlib", "snakemake", "thickness-bench")
TITLES = {
    "fig06_gallery": "Figure 6 - the meshes coloured by t",
    "fig07_sphere_torus": "Figure 7 - accuracy on the sphere and the torus",
    "fig08_ellipsoids": "Figure 8 - accuracy over the ellipsoid grid",
    "fig09_instability": "Figure 9 - instability",
    "fig11_pose": "Figure 11 - robustness to pose",
    "fig12_noise": "Figure 12 - robustness to noise",
    "fig13_smoothing": "Figure 13 - robustness to smoothing",
    "fig14_soup": "Figure 14 - robustness to triangle soup",
    "fig15_simplification": "Figure 15 - robustness to simplification",
    "fig16_remeshing": "Figure 16 - robustness to remeshing",
    "fig_runtime": "Run time",
}


def report_html(figures, tables, config, names, out, configfiles=(), invocation_started=None):
    """Write the report: summary table, every figure with its caption, config, versions.

    Captions say what the paper found (SPEC section 9) and what we measured, with our
    numbers read from the tables, never typed in.

    Parameters
    ----------
    figures : dict
        Figure name -> PNG path (embedded as base64).
    tables : dict
        Table name (``summary``, ``robustness``...) -> CSV path.
    config : dict
        The config the workflow ran with (shown as YAML).
    names : dict
        ``sphere, torus, remeshing, instability_mesh`` from the config's ``figures``.
    out : str or Path
    configfiles : sequence of str
    invocation_started : str or Path, optional
        File holding the ISO start time of the Snakemake invocation writing the report
        (the workflow's ``onstart`` writes it); the page states the wall time since then.
    """
    t = {name: pd.read_csv(path) for name, path in tables.items()}
    captions = _captions(t, names)
    parts = [_HEAD, "<h1>thickness-bench: robust thickness estimation, reproduced</h1>",
             ("<p class='lead'>Every figure and table of the evaluation (Section 5) of "
              "<i>Robust thickness estimation</i>, recomputed by <code>snakemake</code> on "
              "this machine, next to what the paper reported. Our meshes are not the paper's "
              "(analytic shapes and public meshes): compare the shape of the results, not the "
              "digits.</p>"), _run_facts(t, config, invocation_started), "<nav>" + " &middot; ".join(
                 f"<a href='#{n}'>{html.escape(TITLES.get(n, n).split(' - ')[0])}</a>"
                 for n in figures) + "</nav>",
             "<h2 id='summary'>Summary: the paper's numbers beside ours</h2>", _summary(t)]
    for name, path in figures.items():
        data = base64.b64encode(Path(path).read_bytes()).decode("ascii")
        parts.append(f"<section id='{name}'><h2>{html.escape(TITLES.get(name, name))}</h2>"
                     f"<img alt='{name}' src='data:image/png;base64,{data}'>"
                     f"<p class='caption'>{captions.get(name, '')}</p></section>")
    parts.append("<h2>Tables</h2><p>Long form, in <code>results/tables/</code>: "
                 + ", ".join(f"<code>{n}.csv</code> ({len(f)} rows)" for n, f in t.items())
                 + ". Skipped levels:</p>" + _frame(t["skipped"]) if "skipped" in t else "")
    parts.append("<h2>Config used</h2><p>Config files: " + ", ".join(
        f"<code>{html.escape(str(c))}</code>" for c in configfiles) + " (merged, defaults from "
        "<code>config/schema.yaml</code> filled in).</p><pre>"
        + html.escape(yaml.safe_dump(_plain(config), sort_keys=False)) + "</pre>")
    parts.append("<h2>Software</h2>" + _versions() + "</body></html>")
    with atomic_output(out) as temporary:
        Path(temporary).write_text("\n".join(parts), encoding="utf-8")
    print(f"-> {out}")


def _plain(value):
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


def _run_facts(t, config, invocation_started):
    runtime = t.get("runtime")
    facts = []
    wall = _wall_time(invocation_started)
    if wall is not None:
        facts.append(f"wall time of the snakemake invocation that wrote this page: <b>{wall}</b>")
    if runtime is not None and len(runtime):
        facts.append(f"{len(runtime)} estimate jobs, {runtime['job_seconds'].sum() / 60:.1f} "
                     "min of job time in all")
        for method, rows in runtime.groupby("method", sort=False):
            facts.append(f"{_LABEL.get(method, method)}: median "
                         f"{rows['seconds_per_run'].median():.2f} s per run, "
                         f"max {rows['seconds_per_run'].max():.2f} s")
    facts.append(f"q = {config['q']} seeded runs per estimate")
    facts.append(f"written {datetime.datetime.now().isoformat(timespec='seconds')} on "
                 f"{html.escape(platform.node())} ({platform.processor() or platform.machine()})")
    return "<ul class='facts'>" + "".join(f"<li>{f}</li>" for f in facts) + "</ul>"


def _wall_time(invocation_started):
    """Elapsed time since the ISO timestamp in the file ``invocation_started``, if any."""
    if invocation_started is None:
        return None
    try:
        began = datetime.datetime.fromisoformat(Path(invocation_started).read_text().strip())
    except (OSError, ValueError):
        return None
    seconds = (datetime.datetime.now() - began).total_seconds()
    return f"{int(seconds // 60)} min {seconds % 60:.0f} s (since {began:%H:%M:%S})"


_LABEL = {"t": "t", "sdf": "&delta;<sub>SDF</sub>"}


def _summary(t):
    if "summary" not in t:
        return ""
    s = t["summary"].copy()
    rows = []
    for quantity, group in s.groupby("quantity", sort=False):
        cells = [f"<td class='q'>{html.escape(quantity)}</td>"]
        for method in ("sdf", "t"):
            row = group[group["method"] == method]
            if not len(row):
                cells += ["<td></td>"] * 2
                continue
            row = row.iloc[0]
            paper = "" if pd.isna(row["paper"]) else html.escape(str(row["paper"]))
            unit = "" if row["unit"] in ("mesh units", "segments") else "%"
            ours = "&ndash;" if pd.isna(row["ours"]) else f"{row['ours']:.3g}{unit}"
            note = "" if pd.isna(row["note"]) else html.escape(str(row["note"]))
            cells.append(f"<td class='paper'>{paper}</td>")
            cells.append(f"<td class='ours' title='{note}'><b>{ours}</b>"
                         + (f"<div class='note'>{note}</div>" if note else "") + "</td>")
        rows.append("<tr>" + "".join(cells) + "</tr>")
    runtime = t.get("runtime")
    if runtime is not None and len(runtime):
        med = runtime.groupby("method")["seconds_per_run"].median()
        rows.append("<tr><td class='q'>time per run (paper: per mesh, 8 cores, 2.93 GHz; "
                    "ours: median, one core; not in summary.csv, see runtime.csv)</td>"
                    f"<td class='paper'>~10 s</td><td class='ours'><b>{med.get('sdf', np.nan):.2f} s</b></td>"
                    f"<td class='paper'>~30 s</td><td class='ours'><b>{med.get('t', np.nan):.2f} s</b></td></tr>")
    head = ("<tr><th rowspan=2>quantity (SPEC section 9)</th><th colspan=2>&delta;<sub>SDF</sub>"
            "</th><th colspan=2>t</th></tr><tr><th>paper</th><th>ours</th><th>paper</th>"
            "<th>ours</th></tr>")
    return f"<table class='summary'>{head}{''.join(rows)}</table>"


def _frame(frame):
    if not len(frame):
        return "<p>none</p>"
    return frame.to_html(index=False, border=0, classes="small", na_rep="")


def _pct(value):
    return "n/a" if value is None or not np.isfinite(value) else f"{100 * value:.3g}%"


def _mean(frame, method, column="value"):
    values = frame.loc[frame["method"] == method, column].dropna()
    return float(values.mean()) if len(values) else np.nan


def _mirrored(frame):
    """How many meshes of ``frame`` are mirrored ellipsoid-grid cells (``mirror_of`` set)."""
    if "mirror_of" not in frame:
        return 0
    return int(frame.loc[frame["mirror_of"].fillna("") != "", "mesh"].nunique())


def _captions(t, names):
    acc, ins, rob = t.get("accuracy"), t.get("instability"), t.get("robustness")
    sca, meshes = t.get("scaling"), t.get("meshes")
    c = {}
    c["fig06_gallery"] = ("The paper shows a subset of its 392-mesh database coloured by t on a "
                          "blue-to-red ramp, each mesh on its own scale. We show our analytic and "
                          "(when configured) real meshes the same way; thin parts are dark, "
                          "thick parts bright. Coloured PLYs for MeshLab are in "
                          "<code>results/colored/gallery/</code>.")
    if ins is not None and acc is not None:
        ref = ins[ins["distortion"] == "none"]
        sphere, torus = names.get("sphere"), names.get("torus")

        def inst(mesh, method):
            return _mean(ref[ref["mesh"] == mesh], method)

        def accu(mesh, method):
            return _mean(acc[acc["mesh"] == mesh], method)

        c["fig07_sphere_torus"] = (
            "Paper: on the unit sphere &delta;<sub>SDF</sub> is about 0.65 everywhere (averaging "
            "chords shorter than the diameter) and t about 1, with global instability 2.5% "
            "against 1.6%; on the torus &delta;<sub>SDF</sub> scatters around 0.48 and t sits "
            "near 0.5, instability 3.0% against 0.03%. "
            f"Measured: on the sphere global accuracy (mean relative error) {_pct(accu(sphere, 'sdf'))} "
            f"for &delta;<sub>SDF</sub> and {_pct(accu(sphere, 't'))} for t, instability "
            f"{_pct(inst(sphere, 'sdf'))} against {_pct(inst(sphere, 't'))}; on the torus accuracy "
            f"{_pct(accu(torus, 'sdf'))} against {_pct(accu(torus, 't'))}, instability "
            f"{_pct(inst(torus, 'sdf'))} against {_pct(inst(torus, 't'))}.")
    if acc is not None and meshes is not None:
        grid = meshes.dropna(subset=["lambda", "mu"])
        on = acc.merge(grid[["mesh", "lambda", "mu"]], on="mesh")
        if len(on):
            pivot = on.pivot_table(index="mesh", columns="method", values="value")
            diag = on[np.isclose(on["lambda"], on["mu"])]
            wins = int((pivot.get("t") < pivot.get("sdf")).sum()) if {"t", "sdf"} <= set(pivot) else 0
            mirrored = _mirrored(on)
            c["fig08_ellipsoids"] = (
                "Paper: t is closer to the mathematical thickness on average and near the sphere, "
                "&delta;<sub>SDF</sub> is better on the cigar diagonal &lambda; = &mu;, and both "
                "degrade towards plates (&lambda; or &mu; = 1 with the other small), t less. "
                f"Measured over {len(pivot)} ellipsoids: mean global accuracy "
                f"{_pct(_mean(on, 't'))} for t and {_pct(_mean(on, 'sdf'))} for "
                f"&delta;<sub>SDF</sub>; t is the more accurate on {wins} of {len(pivot)}; on "
                f"the diagonal {_pct(_mean(diag, 't'))} against {_pct(_mean(diag, 'sdf'))}."
                + (f" Mirrored, not computed: {mirrored} of the {len(pivot)} cells (hatched; "
                   "their rows name the twin in the <code>mirror_of</code> column of "
                   "<code>accuracy.csv</code>). The ellipsoid (&lambda;, &mu;, 1) is the mesh of "
                   "its twin (&mu;, &lambda;, 1) turned 90&deg; about z, facet for facet (the "
                   "grid's n_lon is a multiple of 4), and both estimators are invariant under "
                   "rigid motions up to their seeded randomness, so the cell shows its twin's "
                   "values. The twin computed is the one with &lambda; &lt; &mu;, or the named "
                   "mesh when one of the pair is one (the plate); "
                   "<code>ellipsoid_grid.mirror: false</code> computes every cell."
                   if mirrored else ""))
    if ins is not None:
        ref = ins[ins["distortion"] == "none"]
        pivot = ref.pivot_table(index="mesh", columns="method", values="value")
        above = int((pivot.get("sdf") > pivot.get("t")).sum()) if {"t", "sdf"} <= set(pivot) else 0
        mirrored = _mirrored(ref)
        mirrored = (f" (mirrored ellipsoid-grid cells among them: {mirrored}, each with its "
                    "twin's values; see Figure 8)" if mirrored else "")
        c["fig09_instability"] = (
            "Paper: over 392 meshes the global instability averages 3.4% for "
            "&delta;<sub>SDF</sub> and 0.58% for t, t below 3% everywhere; per facet (Armadillo) "
            "t is mostly below &delta;<sub>SDF</sub> (points above the diagonal). "
            f"Measured over our {len(pivot)} reference meshes{mirrored}: mean "
            f"{_pct(_mean(ref, 'sdf'))} for &delta;<sub>SDF</sub> and {_pct(_mean(ref, 't'))} for "
            f"t; &delta;<sub>SDF</sub> is the less stable on {above} of {len(pivot)} meshes. "
            f"Panel (b) shows {html.escape(str(names.get('instability_mesh')))}.")
    if rob is not None:
        pose = rob[rob["distortion"].isin(["pose", "pose_set"])]
        if len(pose):
            c["fig11_pose"] = (
                "Paper: on the elephant's poses the global error is at most 16% for "
                "&delta;<sub>SDF</sub> and 11% for t, t more consistent for almost all poses. "
                f"Measured over {pose[['mesh', 'distortion', 'level']].drop_duplicates().shape[0]} "
                f"poses (articulated bends of an analytic cigar, and pose sets when configured): at "
                f"most {_pct(pose.loc[pose['method'] == 'sdf', 'value'].max())} for "
                f"&delta;<sub>SDF</sub> and {_pct(pose.loc[pose['method'] == 't', 'value'].max())} for t.")
        paper = {
            "noise": ("Paper: for articulated meshes and s &le; 0.1% t stays consistent (global "
                      "error about 0.5%; the U part about 2%); above 0.5% the error grows fast."),
            "smoothing": ("Paper: after 20 Taubin iterations the global error of t is about 3% "
                          "on articulated meshes and below 0.2% on the smooth fish, while the "
                          "sharp U part is above 10% after one iteration."),
            "soup": ("Paper: t stays consistent up to r = 30% on articulated meshes (global "
                     "error at most about 5%): it hardly depends on the connectivity."),
            "simplification": ("Paper: t is robust down to 5% of the edges on the Armadillo, "
                               "the Fish and the Giraffe; the U and the elephant break down earlier."),
        }
        for name, distortion in (("fig12_noise", "noise"), ("fig13_smoothing", "smoothing"),
                                 ("fig14_soup", "soup"),
                                 ("fig15_simplification", "simplification")):
            part = rob[rob["distortion"] == distortion]
            if not len(part):
                continue
            levels = sorted(part["level"].unique())
            first, last = part[part["level"] == levels[0]], part[part["level"] == levels[-1]]
            c[name] = (paper[distortion] + f" Measured on {part['mesh'].nunique()} meshes: mean "
                       f"global error of t {_pct(_mean(first, 't'))} at level {levels[0]:g} and "
                       f"{_pct(_mean(last, 't'))} at level {levels[-1]:g} (&delta;<sub>SDF</sub>: "
                       f"{_pct(_mean(first, 'sdf'))} and {_pct(_mean(last, 'sdf'))}). Local-error "
                       "panels: t only.")
        remesh = rob[rob["distortion"] == names.get("remeshing")]
        if len(remesh):
            c["fig16_remeshing"] = (
                "Paper: after re-tessellating the face-with-hat through a quad mesh the global "
                "error of t is about 0.23%, the local error below 2% everywhere. Measured "
                f"({html.escape(str(names.get('remeshing')))}, mean over {remesh['mesh'].nunique()} "
                f"meshes): global error {_pct(_mean(remesh, 't'))} for t, largest local error "
                f"{_pct(remesh.loc[remesh['method'] == 't', 'local_max'].max())}; "
                f"&delta;<sub>SDF</sub> {_pct(_mean(remesh, 'sdf'))}.")
    if sca is not None and len(sca):
        c.setdefault("fig16_remeshing", "")
        c["fig16_remeshing"] += (f" Scaling (Section 5.3.1): the relative error of "
                                 f"&alpha;&#771; is at most {_pct(sca['relative_error'].max())} "
                                 "(paper: below 0.01%).")
    c["fig_runtime"] = ("Paper: about 10 s per mesh for &delta;<sub>SDF</sub> and 30 s for t "
                        "(8 cores at 2.93 GHz), t 2 to 5 times slower. Measured: seconds per "
                        "seeded run of each estimate job on this machine, one ray-casting thread "
                        "per job; t's cost follows the sample count n, not the facet count.")
    return c


def _versions():
    rows = [("python", platform.python_version())]
    for package in PACKAGES:
        try:
            rows.append((package, importlib.metadata.version(package)))
        except importlib.metadata.PackageNotFoundError:
            rows.append((package, "not installed"))
    rows.append(("platform", platform.platform()))
    return "<table class='small'>" + "".join(
        f"<tr><td>{html.escape(a)}</td><td>{html.escape(b)}</td></tr>" for a, b in rows) + "</table>"


_HEAD = """<!DOCTYPE html><html lang="en"><head><meta charset="utf-8">
<title>thickness-bench report</title><style>
body{font-family:system-ui,-apple-system,Segoe UI,Helvetica,Arial,sans-serif;max-width:1250px;
margin:2em auto;padding:0 1.5em;color:#222;line-height:1.45}
h1{font-size:1.7em;margin-bottom:.2em}h2{margin-top:1.8em;border-bottom:1px solid #ddd;padding-bottom:.2em}
.lead{font-size:1.05em;color:#444}nav{margin:1em 0;font-size:.92em}
img{max-width:100%;border:1px solid #eee}.caption{color:#333;max-width:1100px}
table{border-collapse:collapse;font-size:.9em}td,th{border:1px solid #ddd;padding:4px 8px;vertical-align:top}
th{background:#f3f3f3}.summary td.q{max-width:330px}.summary td.paper{color:#555;max-width:170px}
.summary td.ours{max-width:230px}.note{font-size:.78em;color:#666;font-weight:normal}
.small{font-size:.82em}pre{background:#f7f7f7;padding:1em;font-size:.8em;overflow-x:auto}
ul.facts{color:#333}code{background:#f3f3f3;padding:0 3px}
</style></head><body>"""


def _main(snakemake):
    tables = {Path(p).stem: p for p in snakemake.input.tables}
    figures = dict(zip(snakemake.params.figures, snakemake.input.figures))
    report_html(figures, tables, snakemake.params.config, snakemake.params.names,
                snakemake.output[0], snakemake.params.configfiles,
                snakemake.params.invocation_started)


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
