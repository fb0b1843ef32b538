"""Figure 11: robustness to pose, delta_SDF against t, every method per pose, the worst pose."""

import matplotlib.pyplot as plt
import numpy as np

from distortions import pose_distortions
from pipeline.read_table import read_table
from reports._data import floor_by_mesh, local_error, positive
from reports.style import (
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


def fig11_pose(table, poses, png, pdf):
    """The paper's delta_SDF-against-t panel, then every method's error per pose.

    With both sdf and t in the run: (a) global error per pose, delta_SDF against t, each
    mesh's floors (R between two independent seed sets of its undistorted mesh) a dashed
    box: a pose inside it moves neither estimator beyond its own seed-to-seed noise.
    Always: the global error of every method per pose (colour = method, a dashed line at
    each seeded method's largest floor over the pose meshes; a deterministic method's floor
    is 0 by construction), and the local error of the worst pose (the largest mean R over
    the methods) for every method.

    Parameters
    ----------
    table : str or Path
        ``robustness.csv``.
    poses : list of dict
        ``mesh, distortion, level`` and ``runs``: {method: {"reference": path,
        "distorted": path}} of every pose.
    png, pdf : str or Path
    """
    everything = read_table(table)
    floor = floor_by_mesh(everything)
    data = everything[everything["distortion"].isin(pose_distortions())]
    pivot = data.pivot_table(index=["mesh", "distortion", "level"], columns="method",
                             values="value") * 100
    methods = [m for m in METHOD_COLOR if m in pivot.columns]  # registry, then variants
    paper = {"sdf", "t"} <= set(methods)
    figure, axes = plt.subplots(1, 3 if paper else 2, figsize=(19, 5.8) if paper else (13, 5.8),
                                squeeze=False)
    if paper:
        _paper_panel(axes[0, 0], pivot, floor)
    _every_method(axes[0, -2], pivot, methods, floor, "(b)" if paper else "(a)")
    _worst_pose(axes[0, -1], pivot, poses, "(c)" if paper else "(b)")
    figure.suptitle("Figure 11: robustness to pose" + (
        " (a: above the diagonal, t more consistent), every method" if paper else
        ", every method"))
    figure.tight_layout()
    save_figure(figure, png, pdf)


def _pose_tag(distortion, level):
    return f"pose {level:g}" if distortion == "pose_set" else f"{distortion} {level:g} deg"


def _paper_panel(a, pivot, floor):
    """The paper's Figure 11a: global error per pose, delta_SDF against t."""
    pair = pivot[["t", "sdf"]].dropna()
    for i, (mesh, group) in enumerate(pair.groupby(level=0, sort=False)):
        a.scatter(group["t"], group["sdf"], s=40, marker=MARKERS[i % len(MARKERS)],
                  color=METHOD_COLOR["t"], label=mesh)
        for (_, distortion, level), row in group.iterrows():
            tag = f"pose {level:g}" if distortion == "pose_set" else f"{level:g} deg"
            a.annotate(tag, (row["t"], row["sdf"]), fontsize=7, xytext=(3, 3),
                       textcoords="offset points")
        # each method's floor on this mesh: a pose inside the box is within the seed noise
        if (mesh, "t") in floor and (mesh, "sdf") in floor:
            x, y = 100 * floor[(mesh, "t")], 100 * floor[(mesh, "sdf")]
            a.plot([0, x, x], [y, y, 0], color="0.35", lw=0.9, ls=(0, (4, 3)))
            a.annotate(f"{mesh} floor", (x, y), fontsize=7, color="0.35", xytext=(3, -9),
                       textcoords="offset points")
    shown = [v for (mesh, method), v in floor.items() if method in ("t", "sdf")
             and mesh in pair.index.get_level_values(0)]
    values = np.concatenate([pair.to_numpy().ravel(), 100 * np.array(shown)])
    low, high = 0.0, np.nanmax(values) * 1.15 if values.size else 1.0
    a.plot([low, high], [low, high], "k--", lw=1, label="y = x")
    if shown:
        a.plot([], [], color="0.35", lw=0.9, ls=(0, (4, 3)),
               label="floor: two seed sets of the undistorted mesh (t, " + r"$\delta_{SDF}$)")
    a.set_xlim(low, high)
    a.set_ylim(low, high)
    a.set_xlabel(f"global error of {METHOD_LABEL['t']} (%)")
    a.set_ylabel(f"global error of {METHOD_LABEL['sdf']} (%)")
    a.set_title(f"(a) global error $R^q$ per pose: at most {pair['t'].max():.2f}% (t), "
                f"{pair['sdf'].max():.2f}% (" + r"$\delta_{SDF}$)")
    legend_below(a, columns=2, offset=0.2)


def _every_method(ax, pivot, methods, floor, tag):
    """The global error of every method per pose, side by side, and the seeded floors."""
    width = 0.8 / max(1, len(methods))
    for i, method in enumerate(methods):
        x = np.arange(len(pivot)) + (i - (len(methods) - 1) / 2) * width
        ax.bar(x, pivot[method].to_numpy(), width, color=METHOD_COLOR[method],
               label=f"{METHOD_LABEL[method]}: at most {pivot[method].max():.2f}%")
        meshes = set(pivot.index.get_level_values(0))
        own = [floor[(mesh, method)] for mesh in meshes if (mesh, method) in floor]
        if deterministic(method):
            ax.plot([], [], ls="none", label=f"floor of {METHOD_LABEL[method]}: "
                                             f"{SHORT_BY_CONSTRUCTION}")
        elif own:
            ax.axhline(100 * max(own), color=METHOD_COLOR[method], lw=0.9, ls=(0, (4, 3)),
                       label=f"floor of {METHOD_LABEL[method]} (largest over the meshes): "
                             f"{100 * max(own):.2f}%")
    ax.set_xticks(range(len(pivot)), [f"{mesh}\n{_pose_tag(d, lv)}"
                                      for mesh, d, lv in pivot.index], fontsize=8)
    ax.set_ylabel(f"global error $R^q$, {ERROR_UNIT}")
    ax.set_title(f"{tag} global error $R^q$ per pose, every method")
    legend_below(ax, columns=2, offset=0.22, fontsize=7.5)


def _worst_pose(b, pivot, poses, tag):
    """The local error of every method on the pose with the largest mean global error."""
    worst = pivot.mean(axis=1).idxmax()
    entry = next(p for p in poses if (p["mesh"], p["distortion"], float(p["level"])) == worst)
    local = {m: 100 * local_error(r["reference"], r["distorted"]) for m, r in entry["runs"].items()
             if m in pivot.columns}
    shown = np.concatenate([positive(v) for v in local.values()])
    edges = np.logspace(np.log10(shown.min()), np.log10(shown.max()), 40)
    for method, values in local.items():
        b.hist(positive(values), bins=edges, histtype="step", lw=1.6, ls=linestyle(method),
               color=METHOD_COLOR[method], weights=np.full(positive(values).size,
                                                           100.0 / max(1, values.size)),
               label=f"{METHOD_LABEL[method]}: mean {np.nanmean(values):.2f}%, "
                     f"max {np.nanmax(values):.1f}%")
    b.set_xscale("log")
    b.set_xlabel(f"local error $R^q(f)$, {ERROR_UNIT}")
    b.set_ylabel("facets (% per bin)")
    mesh, distortion, level = worst
    b.set_title(f"{tag} local error of the worst pose: {mesh}, {_pose_tag(distortion, level)}")
    legend_below(b, columns=1, offset=0.2, fontsize=7.5)
