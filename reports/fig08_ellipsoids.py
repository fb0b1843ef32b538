"""Figure 8: global accuracy over the (lambda, mu) ellipsoid grid, for every method."""

import textwrap

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.patches import Patch, Rectangle

from pipeline.read_table import read_table
from reports.style import ERROR_CMAP, METHOD_COLOR, METHOD_LABEL, save_figure

#: Maps per row of the figure: a run of 4 to 6 methods keeps its maps legible.
COLUMNS = 3


def fig08_ellipsoids(accuracy, meshes, png, pdf, methods=("t", "sdf")):
    """A map of the global accuracy (%) per method on one colour scale, the values in the
    cells, and a map of which method is the most accurate in each cell (its colour).

    The maps run ``COLUMNS`` to a row; a method without rows in ``accuracy.csv`` (its jobs
    were skipped) gets no map.

    A mirrored cell (``mirror_of`` set in ``accuracy.csv``: the ellipsoid (lambda, mu, 1)
    whose twin (mu, lambda, 1) is the same mesh turned 90 degrees about z, so only the twin
    is computed) is hatched, its value in italics, and a note under the maps says so.

    Parameters
    ----------
    accuracy, meshes : str or Path
        ``accuracy.csv`` and ``meshes.csv``.
    png, pdf : str or Path
    methods : sequence of str
        The run's methods, in the order drawn.
    """
    acc = read_table(accuracy)
    if "mirror_of" not in acc:
        acc["mirror_of"] = ""
    acc["mirror_of"] = acc["mirror_of"].astype(object).where(acc["mirror_of"].notna(), "")
    grid = read_table(meshes).dropna(subset=["lambda", "mu"])[["mesh", "lambda", "mu"]]
    data = acc.merge(grid, on="mesh")
    methods = [m for m in methods if (data["method"] == m).any()]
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
    high = np.nanmax([np.nanmax(t) for t in maps.values()]) if maps else 1.0
    size = max(4.2, 0.62 * len(lams) + 1.5)
    panels = len(methods) + (1 if len(methods) > 1 else 0)
    columns = min(COLUMNS, max(1, panels))
    rows = int(np.ceil(panels / columns)) if panels else 1
    figure, axes = plt.subplots(rows, columns, figsize=(size * columns + 1.2, size * rows),
                                squeeze=False, constrained_layout=True)
    flat = axes.ravel()
    for ax, method in zip(flat, methods):
        image = ax.imshow(maps[method], origin="lower", cmap=ERROR_CMAP, vmin=0, vmax=high)
        for (i, j), value in np.ndenumerate(maps[method]):
            if mirrored[i, j]:
                ax.add_patch(Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, hatch="///",
                                       edgecolor="0.75", linewidth=0))
            if np.isfinite(value):
                ax.text(j, i, f"{value:.1f}", ha="center", va="center", fontsize=7.5,
                        style="italic" if mirrored[i, j] else "normal",
                        color="white" if value < 0.6 * high else "black")
        _axes(ax, lams, mus)
        mean = np.nanmean(maps[method])
        ax.set_title(f"{METHOD_LABEL[method]}: mean {mean:.2f}%")
    if methods:
        bar = figure.colorbar(image, ax=flat[:len(methods)].tolist(), shrink=0.85)
        bar.set_label("global accuracy: mean relative error to the exact thickness (%)")
    if len(methods) > 1:
        _most_accurate(flat[len(methods)], maps, methods, lams, mus)
    for ax in flat[panels:]:
        ax.set_axis_off()
    figure.suptitle(f"Figure 8: accuracy on the {len(grid)} ellipsoids "
                    r"$(\lambda, \mu, 1)$, one colour scale for every method")
    if mirrored.any():
        note = (f"Hatched, in italics: {int(mirrored.sum())} of {len(grid)} cells mirrored, not "
                "computed. The ellipsoid (λ, μ, 1) is the mesh of its twin (μ, λ, 1) turned 90° "
                "about z, facet for facet (n_lon a multiple of 4), and the estimators are "
                "invariant under rigid motions: the cell shows its twin's values.")
        width = int(11 * figure.get_figwidth())  # characters per line at this font size
        figure.supxlabel("\n".join(textwrap.wrap(note, width)), fontsize=8.5)
    save_figure(figure, png, pdf)


def _axes(ax, lams, mus):
    ax.set_xticks(range(len(lams)), [f"{v:g}" for v in lams])
    ax.set_yticks(range(len(mus)), [f"{v:g}" for v in mus])
    ax.set_xlabel(r"semi-axis $\lambda$ along x (c = 1)")
    ax.set_ylabel(r"semi-axis $\mu$ along y")
    ax.grid(False)


def _most_accurate(ax, maps, methods, lams, mus):
    """Each cell in the colour of the method with the lowest error there (grey: none)."""
    stack = np.stack([maps[m] for m in methods])
    measured = np.isfinite(stack).any(axis=0)
    best = np.where(measured, np.argmin(np.where(np.isfinite(stack), stack, np.inf), axis=0),
                    -1)
    colours = ListedColormap(["0.85"] + [METHOD_COLOR[m] for m in methods])
    ax.imshow(best + 1, origin="lower", cmap=colours, vmin=0, vmax=len(methods))
    _axes(ax, lams, mus)
    wins = {m: int((best == i).sum()) for i, m in enumerate(methods)}
    ax.set_title("most accurate method per cell")
    ax.legend([Patch(color=METHOD_COLOR[m]) for m in methods],
              [f"{METHOD_LABEL[m]}: {wins[m]} cells" for m in methods], loc="upper center",
              bbox_to_anchor=(0.5, -0.16), ncol=2, fontsize=8)
