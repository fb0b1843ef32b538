"""Beyond the paper: how well segmentation recovers the articulated figure's parts, per distortion."""

import matplotlib.pyplot as plt
import numpy as np

from distortions import level_label
from pipeline.read_table import read_table
from reports.style import METHOD_COLOR, METHOD_LABEL, linestyle, save_figure


def fig_segmentation_parts(table, mesh, png, pdf):
    """Rand index against the ground-truth parts, one panel per distortion of ``mesh``.

    Every method is drawn in its colour and line style; one legend for all panels, under
    them.

    Parameters
    ----------
    table : str or Path
        ``segmentation.csv``.
    mesh : str
        The mesh with ground-truth parts.
    png, pdf : str or Path
    """
    data = read_table(table)
    data = data[(data["mesh"] == mesh) & data["rand_index_parts"].notna()]
    clean = data[data["distortion"] == "none"].set_index("method")["rand_index_parts"]
    distortions = [d for d in data["distortion"].unique() if d != "none"]
    columns = min(4, len(distortions))
    rows = int(np.ceil(len(distortions) / columns))
    figure, axes = plt.subplots(rows, columns, figsize=(4.2 * columns, 3.4 * rows),
                                squeeze=False, sharey=True)
    for ax, distortion in zip(axes.ravel(), distortions):
        for method, group in data[data["distortion"] == distortion].groupby("method", sort=False):
            group = group.sort_values("level")
            ax.plot(group["level"], group["rand_index_parts"], marker="o",
                    color=METHOD_COLOR[method], ls=linestyle(method), label=METHOD_LABEL[method])
            ax.axhline(clean.get(method, np.nan), color=METHOD_COLOR[method], ls="--", lw=0.8)
        if distortion in ("noise", "scaling", "simplification"):
            ax.set_xscale("log")
        ax.set_xlabel(level_label(distortion), fontsize=7)
        ax.set_title(distortion)
    for ax in axes.ravel()[len(distortions):]:
        ax.set_axis_off()
    for ax in axes[:, 0]:
        ax.set_ylabel("Rand index against the parts")
    labelled = {}
    for ax in axes.ravel():  # every method once, whichever panels it appears in
        for handle, label in zip(*ax.get_legend_handles_labels()):
            labelled.setdefault(label, handle)
    figure.suptitle(f"Segmentation of {mesh} against its ground-truth parts (Rand index over "
                    "facet pairs, 1 = the parts exactly; dashed: the clean mesh)")
    figure.tight_layout()
    figure.legend(list(labelled.values()), list(labelled), loc="upper center",
                  bbox_to_anchor=(0.5, 0.0), ncol=min(6, max(1, len(labelled))))
    save_figure(figure, png, pdf)
