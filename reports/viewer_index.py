"""The index of the viewer pages: one link per benchmark mesh."""

import html
from pathlib import Path

from pipeline import atomic_output
from pipeline.workflow_step import run_step


def viewer_index(meshes, out):
    """Write ``results/viewer/index.html``: a link to each mesh's page, with its facet count.

    Parameters
    ----------
    meshes : list of dict
        ``name, page, facets`` (the page relative to the index).
    out : str
    """
    rows = "".join(f"<li><a href='{html.escape(m['page'])}'>{html.escape(m['name'])}</a> "
                   f"({m['facets']:,} facets)</li>" for m in meshes)
    page = ("<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>thickness in 3D"
            "</title><style>body{font:15px/1.5 system-ui,sans-serif;margin:24px}</style></head>"
            "<body><h1>Thickness in 3D: every benchmark mesh</h1><p>Each page shows the mesh "
            "coloured by any estimator, side by side with linked cameras, with its segments, "
            "local errors and a histogram. <a href='../report.html'>Back to the report</a>."
            f"</p><ul>{rows}</ul></body></html>\n")
    with atomic_output(out) as temporary:
        Path(temporary).write_text(page, encoding="utf-8")


def _main(snakemake):
    viewer_index(snakemake.params.meshes, snakemake.output[0])


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
