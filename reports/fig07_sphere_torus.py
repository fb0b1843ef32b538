"""Figure 7: distribution of delta_SDF and t on the sphere and the torus."""

import matplotlib.pyplot as plt
import numpy as np

from metrics import histogram, instability, shared_bins
from pipeline.read_array import read_array
from reports.style import (
    METHOD_COLOR,
    METHOD_LABEL,
    THICKNESS_UNIT,
    deterministic,
    legend_below,
    linestyle,
    save_figure,
)


def fig07_sphere_torus(panels, png, pdf):
    """Normalised per-facet histograms of every method, the exact thickness marked.

    Each method is a light fill under an outline in its colour and line style, so that four
    to six overlapping distributions stay apart; a deterministic method's instability reads
    "0 by construction" in the legend.

    Parameters
    ----------
    panels : list of dict
        ``title, truth`` (path of g(f)), ``runs`` ({method: runs path}).
    png, pdf : str or Path
    """
    figure, axes = plt.subplots(1, len(panels), figsize=(7.4 * len(panels), 4.6), squeeze=False)
    for ax, panel in zip(axes[0], panels):
        truth = read_array(panel["truth"])
        means = {m: np.nanmean(read_array(p), axis=0) for m, p in panel["runs"].items()}
        edges = shared_bins(np.concatenate(list(means.values())), truth, bins=48)
        for method, mu in means.items():
            mass, _ = histogram(mu, edges)
            if deterministic(method):
                spread = "$I^q$ 0 by construction"
            else:
                spread = (f"$I^q$ = "
                          f"{100 * instability(read_array(panel['runs'][method])).global_value:.2f}%")
            ax.stairs(100 * mass, edges, fill=True, alpha=0.18, color=METHOD_COLOR[method])
            ax.stairs(100 * mass, edges, lw=1.6, color=METHOD_COLOR[method],
                      ls=linestyle(method),
                      label=f"{METHOD_LABEL[method]}: median {np.nanmedian(mu):.3f}, {spread}")
        low, high = truth.min(), truth.max()
        if np.isclose(low, high):
            ax.axvline(low, color="k", ls="--", lw=1.5, label=f"exact thickness {low:g}")
        else:
            ax.axvspan(low, high, color="k", alpha=0.12, label=f"exact thickness {low:.3g}-{high:.3g}")
        ax.set_xlabel(THICKNESS_UNIT)
        ax.set_ylabel("facets (% per bin)")
        ax.set_title(panel["title"])
        legend_below(ax, columns=2, offset=0.2, fontsize=7.5)
    figure.suptitle("Figure 7: per-facet distribution of the estimates against the exact thickness")
    figure.tight_layout()
    save_figure(figure, png, pdf)
