"""Figure 18: how the number of segments changes under smoothing and simplification."""

import matplotlib.pyplot as plt

from distortions import level_label
from metrics.paper_reference import PAPER_FIGURES, in_words
from pipeline.read_table import read_table
from reports.style import (
    MARKERS,
    METHOD_COLOR,
    METHOD_LABEL,
    legend_below,
    linestyle,
    save_figure,
)


def fig18_segment_counts(table, meshes, distortions, png, pdf):
    """Median over ``meshes`` of ``|s - s_0| / s_0`` against each distortion's level, and
    each mesh's own curve (a median over a handful of meshes hides which one moves), for
    every method: colour and line style = method, marker = mesh.

    Parameters
    ----------
    table : str or Path
        ``segmentation.csv``.
    meshes : list of str
        The meshes the median runs over (the benchmark meshes).
    distortions : list of str
        One panel each (the paper: smoothing and simplification).
    png, pdf : str or Path
    """
    data = read_table(table)
    data = data[data["mesh"].isin(meshes)]
    figure, axes = plt.subplots(1, len(distortions), figsize=(6 * len(distortions), 5.2),
                                squeeze=False)
    for ax, distortion in zip(axes[0], distortions):
        rows = data[data["distortion"] == distortion]
        mesh_names = list(dict.fromkeys(rows["mesh"]))
        for method, group in rows.groupby("method", sort=False):
            median = group.groupby("level")["segment_change"].median() * 100
            ax.plot(median.index, median.to_numpy(), marker="o", lw=2.2,
                    color=METHOD_COLOR[method], ls=linestyle(method),
                    label=f"{METHOD_LABEL[method]}: median over {group['mesh'].nunique()} meshes")
            for mesh, one in group.groupby("mesh", sort=False):
                one = one.sort_values("level")
                ax.plot(one["level"], one["segment_change"] * 100, lw=0.8, alpha=0.5,
                        color=METHOD_COLOR[method],
                        marker=MARKERS[mesh_names.index(mesh) % len(MARKERS)], markersize=3.5)
        for i, mesh in enumerate(mesh_names):  # the markers, once for every method
            ax.plot([], [], ls="none", color="0.4", marker=MARKERS[i % len(MARKERS)],
                    markersize=3.5, label=mesh)
        if distortion == "simplification":
            ax.set_xscale("log")
            ax.invert_xaxis()
        ax.set_xlabel(level_label(distortion))
        ax.set_ylabel("relative change of the number of segments (%)")
        ax.set_title(f"{distortion}: median (thick) and each mesh (thin, markers)")
        legend_below(ax, columns=2, offset=0.2, fontsize=7.5)  # clear of the x label
    change = PAPER_FIGURES["segment_change"]
    figure.suptitle("Figure 18: variation of the number of segments (paper: "
                    f"{in_words(change['change'])} for t after "
                    f"{change['iterations']} smoothing iterations; both close under "
                    "simplification);\n"
                    "segmented as CGAL 5.5's segmentation_from_sdf_values")
    figure.tight_layout()
    save_figure(figure, png, pdf)
