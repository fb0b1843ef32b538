"""Figures 12 to 15: global error against level, local-error curves, the coloured mesh."""

import matplotlib.pyplot as plt
import numpy as np
from matplotlib import colormaps
from matplotlib.colors import LogNorm

import distortions
from meshes.read_ply import read_ply
from pipeline.read_table import read_table
from reports._data import floor_by_mesh, local_error, positive
from reports.render import draw_mesh
from reports.style import (
    ERROR_CMAP,
    ERROR_UNIT,
    MARKERS,
    METHOD_COLOR,
    METHOD_LABEL,
    SHORT_BY_CONSTRUCTION,
    deterministic,
    legend_below,
    linestyle,
    save_figure,
)
from thickness.write_colored_ply import write_colored_ply


def fig_distortion(title, distortion, table, closeup, png, pdf, colored):
    """The three panels of a distortion benchmark figure (Figures 12 to 15 of the paper).

    (a) global error against level for every benchmark mesh and every method, colour and
    line style = method, marker = mesh (two legends under the panel), each mesh's floor (R
    between two independent seed sets of the undistorted mesh) a thin dashed line in the
    method's colour, marked by the mesh's marker at the right; a deterministic method's
    floor is 0 by construction, named in the legend, not drawn. (b) sorted local error of
    the close-up method (t, the paper's, when it ran) per level on the close-up mesh, log
    axis; (c) the close-up mesh at the strongest level (the last level of the config)
    coloured by that method's local error (on the reference mesh when the distortion
    re-tessellates).

    Parameters
    ----------
    title : str
    distortion : str
    table : str or Path
        ``robustness.csv``.
    closeup : dict
        ``mesh, reference_ply``, ``method`` (of panels b and c; default t) and ``levels``:
        list of {``level, ply, reference, distorted, mapping``} of that method, mildest first.
    png, pdf : str or Path
    colored : str or Path
        PLY of panel (c), for MeshLab.
    """
    everything = read_table(table)
    floor = floor_by_mesh(everything)
    data = everything[everything["distortion"] == distortion]
    figure = plt.figure(figsize=(17, 5.3))
    a = figure.add_subplot(1, 3, 1)
    levels = data["level"].to_numpy()
    methods = [m for m in METHOD_COLOR if m in set(data["method"])]  # registry, then variants
    mesh_names = list(dict.fromkeys(data["mesh"]))
    drawn_floors = []
    for i, mesh in enumerate(mesh_names):
        for method in methods:
            rows = data[(data["mesh"] == mesh) & (data["method"] == method)].sort_values("level")
            a.plot(rows["level"], 100 * rows["value"], marker=MARKERS[i % len(MARKERS)],
                   color=METHOD_COLOR[method], ls=linestyle(method), ms=4.5)
            if (mesh, method) in floor and not deterministic(method):
                drawn_floors.append(floor[(mesh, method)])
                a.axhline(100 * floor[(mesh, method)], color=METHOD_COLOR[method], lw=0.8,
                          ls=(0, (4, 3)), alpha=0.7)
                a.plot([levels.max()], [100 * floor[(mesh, method)]], ls="none",
                       marker=MARKERS[i % len(MARKERS)], mfc="none", ms=5,
                       color=METHOD_COLOR[method])
    if levels.size and levels.min() > 0 and levels.max() / levels.min() > 20:
        a.set_xscale("log")
    if len(data) and (data["value"] > 0).all() and all(v > 0 for v in drawn_floors):
        a.set_yscale("log")
    a.set_xlabel(distortions.level_label(distortion))
    a.set_ylabel(f"global error $R^q$, {ERROR_UNIT}")
    a.set_title("(a) global error against level, every method")
    _methods_and_meshes_legend(a, methods, mesh_names, drawn_floors)

    focus = closeup.get("method", "t")
    b = figure.add_subplot(1, 3, 2)
    ramp = colormaps["viridis"]
    locals_ = []
    for i, entry in enumerate(closeup["levels"]):
        local = 100 * local_error(entry["reference"], entry["distorted"], entry.get("mapping"))
        locals_.append(local)
        values = np.sort(positive(local))
        b.plot(100 * np.arange(1, values.size + 1) / values.size, values,
               color=ramp(i / max(1, len(closeup["levels"]) - 1)),
               label=f"level {entry['level']}: mean {np.nanmean(local):.2f}%")
    b.set_yscale("log")
    b.set_xlabel("facets sorted by local error (% of the facets)")
    b.set_ylabel(f"local error $R^q(f)$ of {METHOD_LABEL[focus]}, {ERROR_UNIT}")
    own_floor = floor.get((closeup["mesh"], focus))
    if own_floor is not None and not deterministic(focus):
        b.axhline(100 * own_floor, color="0.3", lw=0.9, ls=(0, (4, 3)),
                  label=f"floor of {METHOD_LABEL[focus]} (global): {100 * own_floor:.2f}%")
    b.set_title(f"(b) local error of {METHOD_LABEL[focus]} per level on {closeup['mesh']}")
    legend_below(b, columns=1, offset=0.14, fontsize=7.5)

    c = figure.add_subplot(1, 3, 3, projection="3d")
    last = closeup["levels"][-1]
    local = locals_[-1]
    if distortions.one_to_one(distortion):
        V, F = read_ply(last["ply"])
        where = f"the distorted mesh at level {last['level']}"
    else:
        V, F = read_ply(closeup["reference_ply"])
        where = f"the reference mesh (level {last['level']} re-tessellates)"
    shown = positive(local)
    norm = LogNorm(max(shown.min(), shown.max() * 1e-4), shown.max()) if shown.size else None
    write_colored_ply(colored, V, F, np.log10(np.maximum(local, norm.vmin)) if norm else local,
                      colormap=ERROR_CMAP)
    mappable = draw_mesh(c, V, F, np.maximum(local, norm.vmin), norm, ERROR_CMAP)
    bar = figure.colorbar(mappable, ax=c, shrink=0.7, pad=0.05)
    bar.set_label(f"local error of {METHOD_LABEL[focus]}, {ERROR_UNIT}")
    c.set_title(f"(c) {closeup['mesh']}: local error of {METHOD_LABEL[focus]} on\n{where}",
                fontsize=10)
    figure.suptitle(title)
    figure.tight_layout()
    save_figure(figure, png, pdf)


def _methods_and_meshes_legend(a, methods, mesh_names, drawn_floors):
    """Panel (a)'s legend under it: a line per method, a marker per mesh, the floors' style."""
    handles = [plt.Line2D([], [], color=METHOD_COLOR[m], ls=linestyle(m), lw=1.6)
               for m in methods]
    labels = [METHOD_LABEL[m] + (f" (floor {SHORT_BY_CONSTRUCTION})" if deterministic(m) else "")
              for m in methods]
    handles += [plt.Line2D([], [], color="0.3", ls="none", marker=MARKERS[i % len(MARKERS)])
                for i in range(len(mesh_names))]
    labels += [f"mesh {mesh}" for mesh in mesh_names]
    if drawn_floors:
        handles.append(plt.Line2D([], [], color="0.4", lw=0.8, ls=(0, (4, 3))))
        labels.append("floor: two seed sets of the undistorted mesh")
    legend_below(a, handles, labels, columns=2, offset=0.14, fontsize=7.5)
