"""Workflow step: results/report.html, one self-contained page with every result.

The page is ``templates/report.html.j2`` with ``templates/report.css`` inlined and every
figure embedded as a base64 PNG: the summary (the paper's numbers beside ours), every
estimator ranked, the claims (``claims.csv``), each figure with its caption
(:mod:`reports.figures`) and a link to its documentation, the tables, the config and the
software. Every number comes from the tables; none is typed in.
"""

import base64
import datetime
import html
import platform
from pathlib import Path

import yaml

from metrics.method_names import html_label
from pipeline import atomic_output
from pipeline.read_table import read_table
from pipeline.software_environment import LOCK
from pipeline.workflow_step import run_step
from reports.caption_text import CaptionData
from reports.figures import figure, html_caption, nav_label
from reports.report_sections import (
    claims_rows,
    ranking_rows,
    ranking_section,
    summary_rows,
)
from reports.report_software import software

TEMPLATES = Path(__file__).with_name("templates")
#: The template and the style sheet the page is made of: their text is part of this step's
#: code fingerprint, so that a change of either rewrites the page.
__native__ = {"sources": ["templates/report.html.j2", "templates/report.css"]}


def report_html(figures, tables, config, names, out, configfiles=(), invocation_started=None,
                lock=LOCK, logs=None, viewers=None):
    """Write the report: summary table, every figure with its caption, config, versions.

    Captions say what the paper found (SPEC section 9) and what we measured, with our
    numbers read from the tables, never typed in.

    Parameters
    ----------
    figures : dict
        Figure name -> PNG path (embedded as base64).
    tables : dict
        Table name (``summary``, ``claims``, ``robustness``...) -> CSV path.
    config : dict
        The config the workflow ran with (shown as YAML).
    names : dict
        ``sphere, torus, remeshing, instability_mesh, poses, k_sweep`` from the config's
        ``figures`` and ``segmentation_figure`` (the config's ``segmentation.figure``).
    out : str or Path
    configfiles : sequence of str
    invocation_started : str or Path, optional
        File holding the ISO start time of the Snakemake invocation writing the report
        (the workflow's ``onstart`` writes it); the page states the wall time since then.
    lock : str or Path
        The ``uv.lock`` the environment is compared with; the page gives its SHA-256.
    logs : str or Path, optional
        The jobs' log folder (``results/logs``): the page says which locks their first lines
        name, so results computed under another environment show.
    viewers : dict, optional
        Figure name -> ``[mesh, page]`` pairs: the 3D viewer pages (relative to the report)
        of the meshes the figure shows, linked under it; the navigation links their index.
    """
    t = {name: read_table(path) for name, path in tables.items()}
    ranking = ranking_rows(t.get("summary"))
    claims = claims_rows(t.get("claims"))
    page = render(
        run=_run_facts(t, config, invocation_started),
        nav=_navigation(figures, len(ranking) > 0, bool(claims)),
        viewer_index="viewer/index.html" if viewers is not None else None,
        sdf=html_label("sdf"),
        summary=summary_rows(t["summary"], t.get("runtime")) if "summary" in t else None,
        ranking=ranking_section(ranking) if len(ranking) else None,
        claims=claims,
        figures=_figures(figures, CaptionData(t, names, config), viewers or {}),
        tables={"listing": [(n, len(f)) for n, f in t.items()],
                "skipped": _frame(t["skipped"])} if "skipped" in t else None,
        configfiles=configfiles,
        config_yaml=yaml.safe_dump(_plain(config), sort_keys=False),
        software=software(lock, logs))
    with atomic_output(out) as temporary:
        Path(temporary).write_text(page, encoding="utf-8")
    print(f"-> {out}")


def render(**context):
    """The page: the template filled in with ``context``, the style sheet inlined."""
    import jinja2

    environment = jinja2.Environment(
        loader=jinja2.FileSystemLoader(TEMPLATES), autoescape=False, trim_blocks=True,
        lstrip_blocks=True, undefined=jinja2.StrictUndefined, keep_trailing_newline=True)
    environment.filters["e"] = lambda value: html.escape(str(value))
    css = (TEMPLATES / "report.css").read_text(encoding="utf-8")
    return environment.get_template("report.html.j2").render(css=css, **context)


def _figures(figures, data, viewers):
    """Each figure of the page: name, title, PNG (base64), caption (HTML), documentation, the
    viewer pages of its meshes."""
    out = []
    for name, path in figures.items():
        entry = figure(name)
        caption = html_caption(name, data) if entry else ""
        out.append({"name": name, "title": entry.title if entry else name,
                    "png": base64.b64encode(Path(path).read_bytes()).decode("ascii"),
                    "caption": caption, "docs": entry.docs if entry else None,
                    "viewers": viewers.get(name, [])})
    return out


def _navigation(figures, ranking, claims):
    """(anchor, label as HTML) of every link of the page's navigation."""
    return ([("summary", "Summary")] + ([("ranking", "Every estimator")] if ranking else [])
            + ([("claims", f"t against {html_label('sdf')}")] if claims else [])
            + [(name, html.escape(nav_label(name) if figure(name) else name))
               for name in figures])


def _run_facts(t, config, invocation_started):
    """The facts under the page's title: wall time, job time, runs, where and when."""
    runtime = t.get("runtime")
    jobs = runtime is not None and len(runtime)
    return {
        "wall": _wall_time(invocation_started),
        "jobs": len(runtime) if jobs else 0,
        "minutes": f"{runtime['job_seconds'].sum() / 60:.1f}" if jobs else "",
        "methods": [(html_label(method), f"{rows['seconds_per_run'].median():.2f}",
                     f"{rows['seconds_per_run'].max():.2f}")
                    for method, rows in runtime.groupby("method", sort=False)] if jobs else [],
        "q": config["q"],
        "written": datetime.datetime.now().isoformat(timespec="seconds"),
        "node": platform.node(), "processor": platform.processor() or platform.machine()}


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


def _plain(value):
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


def _frame(frame):
    if not len(frame):
        return "<p>none</p>"
    return frame.to_html(index=False, border=0, classes="small", na_rep="")


def _main(snakemake):
    tables = {Path(p).stem: p for p in snakemake.input.tables}
    figures = dict(zip(snakemake.params.figures, snakemake.input.figures))
    report_html(figures, tables, snakemake.params.config, snakemake.params.names,
                snakemake.output[0], snakemake.params.configfiles,
                snakemake.params.invocation_started, logs=snakemake.params.logs,
                viewers=snakemake.params.viewers)


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
