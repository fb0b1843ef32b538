"""Figure 8: global accuracy over the (lambda, mu) ellipsoid grid, for t and delta_SDF."""

import textwrap

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.patches import Rectangle

from reports.style import ERROR_CMAP, METHOD_LABEL, figure_step, save_figure


def fig08_ellipsoids(accuracy, meshes, png, pdf, methods=("t", "sdf")):
    """Two maps of the global accuracy (%) on one colour scale, the values in the cells.

    A mirrored cell (``mirror_of`` set in ``accuracy.csv``: the ellipsoid (lambda, mu, 1)
    whose twin (mu, lambda, 1) is the same mesh turned 90 degrees about z, so only the twin
    is computed) is hatched, its value in italics, and a note under the maps says so.

    Parameters
    ----------
    accuracy, meshes : str or Path
        ``accuracy.csv`` and ``meshes.csv``.
    png, pdf : str or Path
    methods : sequence of str
    """
    acc = pd.read_csv(accuracy)
    if "mirror_of" not in acc:
        acc["mirror_of"] = ""
    acc["mirror_of"] = acc["mirror_of"].fillna("")
    grid = pd.read_csv(meshes).dropna(subset=["lambda", "mu"])[["mesh", "lambda", "mu"]]
    data = acc.merge(grid, on="mesh")
    lams, mus = np.sort(grid["lambda"].unique()), np.sort(grid["mu"].unique())
    maps = {}
    mirrored = np.zeros((len(mus), len(lams)), dtype=bool)
    for method in methods:
        table = np.full((len(mus), len(lams)), np.nan)
        for _, row in data[data["method"] == method].iterrows():
            cell = np.searchsorted(mus, row["mu"]), np.searchsorted(lams, row["lambda"])
            table[cell] = 100 * row["value"]
            mirrored[cell] |= bool(row["mirror_of"])
        maps[method] = table
    high = np.nanmax([np.nanmax(t) for t in maps.values()]) if data.size else 1.0
    size = max(4.2, 0.62 * len(lams) + 1.5)
    figure, axes = plt.subplots(1, len(methods), figsize=(size * len(methods) + 1.2, size),
                                squeeze=False, constrained_layout=True)
    for ax, method in zip(axes[0], methods):
        image = ax.imshow(maps[method], origin="lower", cmap=ERROR_CMAP, vmin=0, vmax=high)
        for (i, j), value in np.ndenumerate(maps[method]):
            if mirrored[i, j]:
                ax.add_patch(Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, hatch="///",
                                       edgecolor="0.75", linewidth=0))
            if np.isfinite(value):
                ax.text(j, i, f"{value:.1f}", ha="center", va="center", fontsize=7.5,
                        style="italic" if mirrored[i, j] else "normal",
                        color="white" if value < 0.6 * high else "black")
        ax.set_xticks(range(len(lams)), [f"{v:g}" for v in lams])
        ax.set_yticks(range(len(mus)), [f"{v:g}" for v in mus])
        ax.set_xlabel(r"semi-axis $\lambda$ along x (c = 1)")
        ax.set_ylabel(r"semi-axis $\mu$ along y")
        ax.grid(False)
        mean = np.nanmean(maps[method])
        ax.set_title(f"{METHOD_LABEL[method]}: mean {mean:.2f}%")
    bar = figure.colorbar(image, ax=axes[0].tolist(), shrink=0.85)
    bar.set_label("global accuracy: mean relative error to the exact thickness (%)")
    figure.suptitle(f"Figure 8: accuracy on the {len(grid)} ellipsoids "
                    r"$(\lambda, \mu, 1)$, one colour scale for both methods")
    if mirrored.any():
        note = (f"Hatched, in italics: {int(mirrored.sum())} of {len(grid)} cells mirrored, not "
                "computed. The ellipsoid (λ, μ, 1) is the mesh of its twin (μ, λ, 1) turned 90° "
                "about z, facet for facet (n_lon a multiple of 4), and both estimators are "
                "invariant under rigid motions: the cell shows its twin's values.")
        width = int(11 * figure.get_figwidth())  # characters per line at this font size
        figure.supxlabel("\n".join(textwrap.wrap(note, width)), fontsize=8.5)
    save_figure(figure, png, pdf)


def _main(snakemake):
    fig08_ellipsoids(snakemake.input.accuracy, snakemake.input.meshes, snakemake.output.png,
                     snakemake.output.pdf, methods=snakemake.params.methods)


if "snakemake" in globals():
    figure_step(snakemake, _main)  # noqa: F821
