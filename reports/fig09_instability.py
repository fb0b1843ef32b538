"""Figure 9: global instability per mesh, and local instability per facet of one mesh."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from metrics import instability
from reports.style import METHOD_COLOR, METHOD_LABEL, figure_step, save_figure


def _diagonal(ax, values):
    low, high = np.min(values), np.max(values)
    low, high = low / 1.5, high * 1.5
    ax.plot([low, high], [low, high], "k--", lw=1, label="y = x")
    ax.set_xlim(low, high)
    ax.set_ylim(low, high)


def fig09_instability(table, mesh, runs, png, pdf, meshes=None):
    """(a) delta_SDF against t global instability of every reference mesh; (b) per facet.

    Parameters
    ----------
    table : str or Path
        ``instability.csv``. Its mirrored ellipsoid-grid cells (``mirror_of`` set) carry
        their twin's values: panel (a) counts them, each on its twin's point.
    mesh : str
        The mesh of panel (b).
    runs : dict
        ``{"t": path, "sdf": path}``: the reference runs of ``mesh``.
    png, pdf : str or Path
    meshes : str or Path, optional
        ``meshes.csv``: panel (a) colours each mesh by its collection, else its family
        (analytic, mechanical, organic, ...), one colour of the tab10 map per group.
    """
    data = pd.read_csv(table)
    data = data[data["distortion"] == "none"]
    pivot = data.pivot_table(index="mesh", columns="method", values="value") * 100
    mirrored = 0
    if "mirror_of" in data:
        mirrored = data.loc[data["mirror_of"].fillna("") != "", "mesh"].nunique()
    figure, (a, b) = plt.subplots(1, 2, figsize=(12, 5.2))
    groups = _groups(meshes, pivot.index)
    colours = plt.get_cmap("tab10")
    for i, (group, members) in enumerate(groups.items()):
        note = ""
        if mirrored and group == "analytic":
            note = f", {mirrored} mirrored grid cells on their twin's point"
        a.scatter(pivot.loc[members, "t"], pivot.loc[members, "sdf"], s=18, alpha=0.8,
                  color=colours(i % 10), label=f"{group}: {len(members)} meshes{note}")
    if mesh in pivot.index:
        a.scatter(pivot.loc[mesh, "t"], pivot.loc[mesh, "sdf"], s=60, facecolor="none",
                  edgecolor="k", label=f"{mesh} (panel b)")
    _diagonal(a, pivot.to_numpy().ravel())
    a.set_xscale("log")
    a.set_yscale("log")
    a.set_xlabel(f"global instability of {METHOD_LABEL['t']} (%)")
    a.set_ylabel(f"global instability of {METHOD_LABEL['sdf']} (%)")
    a.set_title(f"(a) global instability $I^q$ per mesh: mean {pivot['t'].mean():.2f}% (t), "
                f"{pivot['sdf'].mean():.2f}% (" + r"$\delta_{SDF}$)")
    a.legend(loc="best")
    local = {m: 100 * instability(np.load(p)).local for m, p in runs.items()}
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
    b.legend(loc="upper left")
    figure.suptitle("Figure 9: instability of " + r"$\delta_{SDF}$" + " against t "
                    "(above the diagonal: " + r"$\delta_{SDF}$" + " less stable)")
    figure.tight_layout()
    save_figure(figure, png, pdf)


def _groups(meshes, names):
    """Group label -> meshes of ``names``: the collection, else the family, else "meshes"."""
    label = {}
    if meshes is not None:
        table = pd.read_csv(meshes, keep_default_na=False)
        for _, row in table.iterrows():
            label[row["mesh"]] = (f"collection {row['collection']}" if row.get("collection")
                                  else row.get("family") or "meshes")
    groups = {}
    for name in names:
        groups.setdefault(label.get(name, "meshes"), []).append(name)
    return groups


def _main(snakemake):
    fig09_instability(snakemake.input.table, snakemake.params.mesh, snakemake.params.runs,
                      snakemake.output.png, snakemake.output.pdf, snakemake.input.meshes)


if "snakemake" in globals():
    figure_step(snakemake, _main)  # noqa: F821
