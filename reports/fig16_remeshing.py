"""Figure 16: robustness of t to remeshing: local error distribution and the coloured mesh."""

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import Normalize

from meshes.read_ply import read_ply
from pipeline.read_table import read_table
from reports._data import floor_by_mesh, local_error, positive
from reports.render import draw_mesh
from reports.style import (
    ERROR_CMAP,
    ERROR_UNIT,
    METHOD_COLOR,
    METHOD_LABEL,
    deterministic,
    legend_below,
    save_figure,
)
from thickness.write_colored_ply import write_colored_ply


def fig16_remeshing(mesh, reference_ply, cases, shown, png, pdf, colored, table=None):
    """(a) distribution of the local error per remeshing of one mesh; (b) the coloured mesh.

    Panel (a) draws every method (colour = method, line style = case) and marks each
    seeded method's floor on the mesh (R between two independent seed sets of the
    undistorted mesh, from ``table``) as a vertical dashed line; a deterministic method's
    floor is 0 by construction. Panel (b) is the paper's: the local error of one method (t,
    when it ran).

    Parameters
    ----------
    mesh : str
    reference_ply : str or Path
    cases : list of dict
        ``distortion, level`` and ``runs``: {method: {"reference", "distorted", "mapping"}}.
    shown : dict
        ``distortion, level`` of the case drawn on the mesh (panel b), and its ``method``
        (default t).
    png, pdf, colored : str or Path
    table : str or Path, optional
        ``robustness.csv``, for the floors.
    """
    figure = plt.figure(figsize=(13, 6.2))
    a = figure.add_subplot(1, 2, 1)
    errors = {}
    for case in cases:
        for method, runs in case["runs"].items():
            errors[(case["distortion"], case["level"], method)] = 100 * local_error(
                runs["reference"], runs["distorted"], runs["mapping"])
    values = np.concatenate([positive(v) for v in errors.values()])
    edges = np.logspace(np.log10(max(values.min(), values.max() * 1e-5)),
                        np.log10(values.max()), 40)
    styles = ["-", "--", ":", "-."]
    for i, case in enumerate(cases):
        for method in case["runs"]:
            local = errors[(case["distortion"], case["level"], method)]
            kept = positive(local)
            a.hist(kept, bins=edges, histtype="step", lw=1.6, color=METHOD_COLOR[method],
                   ls=styles[i % len(styles)], weights=np.full(kept.size, 100.0 / local.size),
                   label=f"{METHOD_LABEL[method]}, {case['distortion']} {case['level']}: "
                         f"global {np.nanmean(local):.2f}%, max {np.nanmax(local):.1f}%")
    floor = floor_by_mesh(read_table(table)) if table else {}
    for method in dict.fromkeys(m for case in cases for m in case["runs"]):
        if (mesh, method) in floor and not deterministic(method):
            a.axvline(100 * floor[(mesh, method)], color=METHOD_COLOR[method], lw=1.0,
                      ls=(0, (4, 3)), label=f"floor of {METHOD_LABEL[method]} (global): "
                                            f"{100 * floor[(mesh, method)]:.2f}%")
    a.set_xscale("log")
    a.set_xlabel(f"local error $R^q(f)$, {ERROR_UNIT}")
    a.set_ylabel("facets (% per bin)")
    a.set_title(f"(a) local error on {mesh} per remeshing")
    legend_below(a, columns=2, offset=0.14, fontsize=7.5)
    b = figure.add_subplot(1, 2, 2, projection="3d")
    method = shown.get("method", "t")
    local = errors[(shown["distortion"], shown["level"], method)]
    V, F = read_ply(reference_ply)
    norm = Normalize(0.0, np.nanmax(local))
    write_colored_ply(colored, V, F, local, vmin=0.0, vmax=float(np.nanmax(local)),
                      colormap=ERROR_CMAP)
    mappable = draw_mesh(b, V, F, local, norm, ERROR_CMAP)
    figure.colorbar(mappable, ax=b, shrink=0.7, pad=0.05).set_label(
        f"local error of {METHOD_LABEL[method]}, {ERROR_UNIT}")
    b.set_title(f"(b) {mesh}: local error of {METHOD_LABEL[method]} after "
                f"{shown['distortion']} {shown['level']}\n"
                f"global {np.nanmean(local):.2f}%, max {np.nanmax(local):.2f}% "
                "(on the reference facets)", fontsize=10)
    figure.suptitle("Figure 16: robustness to remeshing")
    figure.tight_layout()
    save_figure(figure, png, pdf)
