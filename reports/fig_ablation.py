"""The ablation figure: robustness and accuracy of estimator variants beside their bases."""

import matplotlib.pyplot as plt
import numpy as np

import distortions
from pipeline.read_table import read_table
from reports.style import (
    ERROR_UNIT,
    METHOD_COLOR,
    METHOD_LABEL,
    deterministic,
    linestyle,
    save_figure,
)


def fig_ablation(table, png, pdf):
    """One panel per (distortion, mesh) of R against level, and the accuracy of every method.

    Each robustness panel draws every method of the ablation (delta_SDF, t and the variants,
    colour = method, line style = base method) and, dashed in the same colour, each method's
    floor on that mesh: R between two independent seed sets of the undistorted mesh (0 by
    construction for a deterministic method, not drawn). The
    last row is the global accuracy of each method on the analytic meshes of the ablation.

    Parameters
    ----------
    table : str or Path
        ``ablation.csv``.
    png, pdf : str or Path
    """
    data = read_table(table)
    robust = data[data["experiment"] == "robustness"]
    floor = data[data["experiment"] == "floor"]
    accurate = data[data["experiment"] == "accuracy"]
    kinds = list(dict.fromkeys(robust["distortion"]))
    meshes = list(dict.fromkeys(robust["mesh"]))
    methods = list(dict.fromkeys(data["method"]))
    columns = max(1, len(meshes))
    rows = len(kinds) + (1 if len(accurate) else 0)
    figure = plt.figure(figsize=(max(3.5 * columns, 7.5), 3.1 * rows + 0.9))  # the legend's width
    grid = figure.add_gridspec(rows, columns)
    for r, kind in enumerate(kinds):
        for c, mesh in enumerate(meshes):
            axis = figure.add_subplot(grid[r, c])
            part = robust[(robust["distortion"] == kind) & (robust["mesh"] == mesh)]
            for method in methods:
                cells = part[part["method"] == method].sort_values("level")
                if len(cells):
                    axis.plot(cells["level"], 100 * cells["value"], marker="o", ms=3.5,
                              color=METHOD_COLOR[method], ls=linestyle(method),
                              label=METHOD_LABEL[method])
                own = floor[(floor["mesh"] == mesh) & (floor["method"] == method)]
                if len(own) and not deterministic(method):
                    axis.axhline(100 * own["value"].iloc[0], color=METHOD_COLOR[method],
                                 lw=0.8, ls=(0, (4, 3)), alpha=0.8)
            levels = part["level"].to_numpy()
            if levels.size and levels.min() > 0 and levels.max() / levels.min() > 20:
                axis.set_xscale("log")
            if len(set(levels)) == 1:  # one level: one tick, not a crowded linear axis
                axis.set_xticks([levels[0]], [f"{levels[0]:g}"])
            if not len(part):
                axis.text(0.5, 0.5, "no level on this mesh\n(see skipped.csv)", ha="center",
                          va="center", transform=axis.transAxes, color="0.4")
            if len(part) and (part["value"] > 0).all():
                axis.set_yscale("log")
            axis.set_title(f"{mesh}: {kind}", fontsize=10)
            axis.set_xlabel(distortions.level_label(kind), fontsize=8)
            if c == 0:
                axis.set_ylabel(f"global error $R^q$, {ERROR_UNIT}")
    if len(accurate):
        axis = figure.add_subplot(grid[rows - 1, :])
        shown = list(dict.fromkeys(accurate["mesh"]))
        width = 0.8 / max(1, len(methods))
        for i, method in enumerate(methods):
            values = [accurate.loc[(accurate["mesh"] == m) & (accurate["method"] == method),
                                   "value"] for m in shown]
            heights = [100 * v.iloc[0] if len(v) else np.nan for v in values]
            axis.bar(np.arange(len(shown)) + (i - (len(methods) - 1) / 2) * width, heights,
                     width, color=METHOD_COLOR[method], label=METHOD_LABEL[method])
        axis.set_xticks(np.arange(len(shown)), shown, rotation=30, ha="right", fontsize=8)
        axis.set_ylabel(f"global accuracy error, {ERROR_UNIT}")
        axis.set_title("accuracy against the exact thickness (lower is better)", fontsize=10)
    handles = [plt.Line2D([], [], color=METHOD_COLOR[m], ls=linestyle(m), marker="o", ms=3.5)
               for m in methods]
    handles.append(plt.Line2D([], [], color="0.4", lw=0.8, ls=(0, (4, 3))))
    figure.legend(handles, [METHOD_LABEL[m] for m in methods]
                  + ["dashed: floor, two seed sets of the undistorted mesh"],
                  loc="upper center", ncol=min(5, len(handles)), fontsize=8.5,
                  bbox_to_anchor=(0.5, 1.0))
    figure.suptitle("Ablation: the choices the paper leaves open, measured", y=1.04)
    figure.tight_layout(rect=(0, 0, 1, 0.96))
    save_figure(figure, png, pdf)
