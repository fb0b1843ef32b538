"""Figure 11: robustness to pose, delta_SDF against t, and the worst pose's local error."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from distortions import pose_distortions
from reports._data import floor_by_mesh, local_error, positive
from reports.style import ERROR_UNIT, MARKERS, METHOD_COLOR, METHOD_LABEL, figure_step, save_figure


def fig11_pose(table, poses, png, pdf):
    """(a) global error per pose, delta_SDF against t; (b) local error of the worst pose.

    Panel (a) draws each mesh's floors (R between two independent seed sets of its
    undistorted mesh) as a dashed box: a pose inside it moves neither estimator beyond its
    own seed-to-seed noise.

    Parameters
    ----------
    table : str or Path
        ``robustness.csv``.
    poses : list of dict
        ``mesh, distortion, level`` and ``runs``: {method: {"reference": path,
        "distorted": path}} of every pose.
    png, pdf : str or Path
    """
    everything = pd.read_csv(table)
    floor = floor_by_mesh(everything)
    data = everything[everything["distortion"].isin(pose_distortions())]
    pivot = data.pivot_table(index=["mesh", "distortion", "level"], columns="method",
                             values="value") * 100
    figure, (a, b) = plt.subplots(1, 2, figsize=(12, 5.2))
    for i, (mesh, group) in enumerate(pivot.groupby(level=0, sort=False)):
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
    values = np.concatenate([pivot.to_numpy().ravel(), 100 * np.array(list(floor.values()))])
    low, high = 0.0, np.nanmax(values) * 1.15 if values.size else 1.0
    a.plot([low, high], [low, high], "k--", lw=1, label="y = x")
    if floor:
        a.plot([], [], color="0.35", lw=0.9, ls=(0, (4, 3)),
               label="floor: two seed sets of the undistorted mesh (t, " + r"$\delta_{SDF}$)")
    a.set_xlim(low, high)
    a.set_ylim(low, high)
    a.set_xlabel(f"global error of {METHOD_LABEL['t']} (%)")
    a.set_ylabel(f"global error of {METHOD_LABEL['sdf']} (%)")
    a.set_title(f"(a) global error $R^q$ per pose: at most {pivot['t'].max():.2f}% (t), "
                f"{pivot['sdf'].max():.2f}% (" + r"$\delta_{SDF}$)")
    a.legend(loc="upper left")
    worst = pivot.mean(axis=1).idxmax()
    entry = next(p for p in poses if (p["mesh"], p["distortion"], float(p["level"])) == worst)
    local = {m: 100 * local_error(r["reference"], r["distorted"]) for m, r in entry["runs"].items()}
    shown = np.concatenate([positive(v) for v in local.values()])
    edges = np.logspace(np.log10(shown.min()), np.log10(shown.max()), 40)
    for method, values in local.items():
        b.hist(positive(values), bins=edges, histtype="stepfilled", alpha=0.45,
               color=METHOD_COLOR[method], weights=np.full(positive(values).size,
                                                           100.0 / max(1, values.size)),
               label=f"{METHOD_LABEL[method]}: mean {np.nanmean(values):.2f}%, "
                     f"max {np.nanmax(values):.1f}%")
    b.set_xscale("log")
    b.set_xlabel(f"local error $R^q(f)$, {ERROR_UNIT}")
    b.set_ylabel("facets (% per bin)")
    mesh, distortion, level = worst
    b.set_title(f"(b) local error of the worst pose: {mesh}, "
                + (f"pose {level:g}" if distortion == "pose_set" else f"{distortion} {level:g} deg"))
    b.legend(loc="upper left")
    figure.suptitle("Figure 11: robustness to pose (above the diagonal: t more consistent)")
    figure.tight_layout()
    save_figure(figure, png, pdf)


def _main(snakemake):
    fig11_pose(snakemake.input.table, snakemake.params.poses, snakemake.output.png,
               snakemake.output.pdf)


if "snakemake" in globals():
    figure_step(snakemake, _main)  # noqa: F821
