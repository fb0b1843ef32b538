"""Figure 9: global instability per mesh, local instability per facet of one mesh, every method."""

import matplotlib.pyplot as plt
import numpy as np

from metrics import instability
from pipeline.read_array import read_array
from pipeline.read_table import read_table
from reports._data import positive
from reports.style import (
    BY_CONSTRUCTION,
    METHOD_COLOR,
    METHOD_LABEL,
    deterministic,
    legend_below,
    save_figure,
)


def _diagonal(ax, values):
    low, high = np.min(values), np.max(values)
    low, high = low / 1.5, high * 1.5
    ax.plot([low, high], [low, high], "k--", lw=1, label="y = x")
    ax.set_xlim(low, high)
    ax.set_ylim(low, high)


def fig09_instability(table, mesh, runs, png, pdf, meshes=None):
    """The paper's delta_SDF-against-t panels, then every method's instability per mesh.

    With both sdf and t in the run: (a) delta_SDF against t global instability of every
    reference mesh; (b) the same per facet of ``mesh``. Always, last: the global instability
    of every reference mesh for each seeded method (a point per mesh, a box per method, log
    axis). A deterministic method's instability is 0 by construction: it is named in that
    panel's note, not plotted.

    Parameters
    ----------
    table : str or Path
        ``instability.csv``. Its mirrored ellipsoid-grid cells (``mirror_of`` set) carry
        their twin's values: the panels count them, each on its twin's point.
    mesh : str
        The mesh of panel (b).
    runs : dict
        Method -> the reference runs of ``mesh`` (panel b reads sdf's and t's).
    png, pdf : str or Path
    meshes : str or Path, optional
        ``meshes.csv``: panel (a) colours each mesh by its collection, else its family
        (analytic, mechanical, organic, ...), one colour of the tab10 map per group.
    """
    data = read_table(table)
    data = data[data["distortion"] == "none"]
    pivot = data.pivot_table(index="mesh", columns="method", values="value") * 100
    methods = [m for m in METHOD_COLOR if m in pivot.columns]  # registry, then variants
    paper = {"sdf", "t"} <= set(methods) and {"sdf", "t"} <= set(runs)
    figure, axes = plt.subplots(1, 3 if paper else 1, figsize=(19, 5.6) if paper else (7.5, 5.6),
                                squeeze=False)
    if paper:
        _paper_panels(axes[0, 0], axes[0, 1], data, pivot, mesh, runs, meshes)
    _every_method(axes[0, -1], pivot, methods, "(c)" if paper else "")
    figure.suptitle("Figure 9: instability" + (
        " of " + r"$\delta_{SDF}$" + " against t (above the diagonal: " + r"$\delta_{SDF}$"
        + " less stable), and of every method" if paper else " of every method"))
    figure.tight_layout()
    save_figure(figure, png, pdf)


def _paper_panels(a, b, data, pivot, mesh, runs, meshes):
    """The paper's Figure 9: (a) per mesh and (b) per facet, delta_SDF against t."""
    mirrored = 0
    if "mirror_of" in data:
        twin = data["mirror_of"]
        mirrored = data.loc[twin.notna() & (twin.astype(str) != ""), "mesh"].nunique()
    pair = pivot[["t", "sdf"]].dropna()
    colours = plt.get_cmap("tab10")
    for i, (group, members) in enumerate(_groups(meshes, pair.index).items()):
        note = ""
        if mirrored and group == "analytic":
            note = f", {mirrored} mirrored grid cells on their twin's point"
        a.scatter(pair.loc[members, "t"], pair.loc[members, "sdf"], s=18, alpha=0.8,
                  color=colours(i % 10), label=f"{group}: {len(members)} meshes{note}")
    if mesh in pair.index:
        a.scatter(pair.loc[mesh, "t"], pair.loc[mesh, "sdf"], s=60, facecolor="none",
                  edgecolor="k", label=f"{mesh} (panel b)")
    _diagonal(a, pair.to_numpy().ravel())
    a.set_xscale("log")
    a.set_yscale("log")
    a.set_xlabel(f"global instability of {METHOD_LABEL['t']} (%)")
    a.set_ylabel(f"global instability of {METHOD_LABEL['sdf']} (%)")
    a.set_title(f"(a) global instability $I^q$ per mesh: mean {pair['t'].mean():.2f}% (t), "
                f"{pair['sdf'].mean():.2f}% (" + r"$\delta_{SDF}$)")
    legend_below(a, columns=1, offset=0.13)
    local = {m: 100 * instability(read_array(runs[m])).local for m in ("t", "sdf")}
    keep = np.isfinite(local["t"]) & np.isfinite(local["sdf"]) & (local["t"] > 0) & (local["sdf"] > 0)
    above = np.mean(local["sdf"][keep] > local["t"][keep]) * 100 if keep.any() else np.nan
    b.scatter(local["t"][keep], local["sdf"][keep], s=3, alpha=0.35, color=METHOD_COLOR["sdf"],
              label=f"{keep.sum():,} facets; {above:.0f}% above y = x")
    _diagonal(b, np.concatenate([local["t"][keep], local["sdf"][keep]]))
    b.set_xscale("log")
    b.set_yscale("log")
    b.set_xlabel(f"local instability of {METHOD_LABEL['t']} (%)")
    b.set_ylabel(f"local instability of {METHOD_LABEL['sdf']} (%)")
    b.set_title(f"(b) local instability per facet of {mesh}")
    legend_below(b, columns=1, offset=0.13)


def _every_method(ax, pivot, methods, tag):
    """Each seeded method's global instability per mesh: jittered points over a box, log axis.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    pivot : pandas.DataFrame
        Mesh -> method -> global instability (%).
    methods : list of str
        In the order drawn; the deterministic ones are named in a note, not drawn.
    tag : str
        The panel's letter, e.g. "(c)".
    """
    seeded = [m for m in methods if not deterministic(m)]
    fixed = [m for m in methods if deterministic(m)]
    jitter = np.random.default_rng(0)  # fixed: the same figure for the same table
    for x, method in enumerate(seeded):
        values = positive(pivot[method])
        if values.size:
            ax.boxplot(values, positions=[x], widths=0.55, showfliers=False,
                       medianprops={"color": METHOD_COLOR[method], "lw": 2},
                       boxprops={"color": "0.45"}, whiskerprops={"color": "0.45"},
                       capprops={"color": "0.45"})
        ax.scatter(x + jitter.uniform(-0.18, 0.18, values.size), values, s=12, alpha=0.7,
                   color=METHOD_COLOR[method], zorder=3,
                   label=f"{METHOD_LABEL[method]}: mean {np.nanmean(pivot[method]):.3g}%, "
                         f"{pivot[method].notna().sum()} meshes")
    for method in fixed:
        ax.plot([], [], ls="none", marker="o", mfc="none", color=METHOD_COLOR[method],
                label=f"{METHOD_LABEL[method]}: {BY_CONSTRUCTION}, not plotted")
    ax.set_xticks(range(len(seeded)), [METHOD_LABEL[m] for m in seeded])
    ax.set_xlim(-0.6, max(len(seeded), 1) - 0.4)
    if any(positive(pivot[m]).size for m in seeded):
        ax.set_yscale("log")
    ax.set_ylabel("global instability $I^q$ (%)")
    ax.set_title(f"{tag} global instability $I^q$ of each reference mesh, every method".strip())
    legend_below(ax, columns=1, offset=0.1)


def _groups(meshes, names):
    """Group label -> meshes of ``names``: the family the config gives the mesh (analytic,
    mechanical, organic, ...), else its collection, else "real" or "meshes"."""
    label = {}
    if meshes is not None:
        table = read_table(meshes, keep_default_na=False)
        for _, row in table.iterrows():
            family = row.get("family") or ""
            label[row["mesh"]] = (family if family not in ("", "real") else
                                  f"collection {row['collection']}" if row.get("collection")
                                  else family or "meshes")
    groups = {}
    for name in names:
        groups.setdefault(label.get(name, "meshes"), []).append(name)
    return groups
