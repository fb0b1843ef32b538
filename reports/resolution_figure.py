"""The figure of the resolution study: ``python -m reports.resolution_figure CSV PNG``.

Left, the global R of noise per facet count for every variant of
:mod:`metrics.resolution_study`, with independent seeds (solid), shared seeds (dashed) and
the floor (dotted); the ``k`` Eq. 12 gives t is written at its points. Right, the wall time of
one run.
"""

import argparse
import csv
from pathlib import Path

import matplotlib.pyplot as plt

from .style import METHOD_COLOR, VARIANT_COLORS, legend_below, save_figure

COLORS = {"sdf": METHOD_COLOR["sdf"], "t": METHOD_COLOR["t"], "t, k held": VARIANT_COLORS[0],
          "t, vertex normals": VARIANT_COLORS[1]}
LABELS = {"sdf": "δ_SDF", "t": "t (k from Eq. 12)", "t, k held": "t, k held",
          "t, vertex normals": "t, vertex normals"}
PROTOCOLS = (("r_independent", "-", "independent seeds"), ("r_shared", "--", "shared seeds"),
             ("r_floor", ":", "floor (no noise)"))


def resolution_figure(rows, png, pdf=None):
    """Draw the rows of a resolution study's CSV into ``png`` (and ``pdf``, if given).

    Parameters
    ----------
    rows : list of dict
        Rows of :data:`metrics.resolution_study.COLUMNS`, as read from the CSV.
    png : str or Path
    pdf : str or Path, optional
    """
    variants = [v for v in COLORS if any(r["variant"] == v for r in rows)]
    unknown = {r["variant"] for r in rows} - set(COLORS)
    if unknown or not variants:
        raise ValueError(f"rows must hold the variants {sorted(COLORS)}, got {sorted(unknown)}")
    noise, q = float(rows[0]["noise"]), int(rows[0]["q"])
    held = next((r["k"] for r in rows if r["variant"] == "t, k held"), None)
    labels = {**LABELS, "t, k held": f"t, k held at {held}"}
    figure, (left, right) = plt.subplots(1, 2, figsize=(12, 4.6))
    for variant in variants:
        mine = sorted((r for r in rows if r["variant"] == variant), key=lambda r: int(r["facets"]))
        facets = [int(r["facets"]) for r in mine]
        for column, style, protocol in PROTOCOLS:
            left.plot(facets, [100 * float(r[column]) for r in mine], style, marker="o",
                      markersize=4, color=COLORS[variant], label=f"{labels[variant]}: {protocol}")
        if variant == "t":
            for x, r in zip(facets, mine):
                left.annotate(f"k={r['k']}", (x, 100 * float(r["r_independent"])),
                              textcoords="offset points", xytext=(5, -12), fontsize=7.5,
                              color=COLORS[variant])
        right.plot(facets, [float(r["seconds_per_run"]) for r in mine], "-", marker="o",
                   color=COLORS[variant], label=labels[variant])
    left.set(xscale="log", yscale="log", xlabel="facets of the subdivided armadillo",
             ylabel="global R (%)",
             title=f"R of noise s = {100 * noise:g}% of the diagonal, q = {q} runs per seed set")
    right.set(xscale="log", yscale="log", xlabel="facets of the subdivided armadillo",
              ylabel="wall time of one run (s)", title="Cost of one run")
    levels = sorted({int(r["facets"]) for r in rows})
    for axis in (left, right):
        axis.set_xticks(levels, [f"{f:,}" for f in levels], rotation=20)
        axis.minorticks_off()
        axis.set_xlim(levels[0] / 1.6, levels[-1] * 1.6)
    legend_below(left, columns=4, fontsize=7, offset=0.34)
    right.legend(fontsize=8)
    figure.tight_layout()
    save_figure(figure, png, pdf)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m reports.resolution_figure",
                                     description=__doc__)
    parser.add_argument("csv", type=Path, help="the CSV of python -m metrics.resolution_study")
    parser.add_argument("png", type=Path, help="the PNG to write")
    parser.add_argument("--pdf", type=Path, help="also a PDF")
    args = parser.parse_args(argv)
    if not args.csv.is_file():
        parser.error(f"{args.csv} does not exist: run python -m metrics.resolution_study first")
    with args.csv.open() as handle:
        rows = list(csv.DictReader(handle))
    resolution_figure(rows, args.png, args.pdf)


if __name__ == "__main__":
    main()
