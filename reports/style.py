"""The look shared by every figure: method colours and names, units, saving."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt

from pipeline import atomic_output
from pipeline.workflow_step import run_step

#: One colour per method, the same in every figure of the project; variants are added by
#: :func:`use_variants` in config order.
METHOD_COLOR = {"t": "#1f77b4", "sdf": "#d95f02"}
#: How a method is named in legends and axis labels.
METHOD_LABEL = {"t": r"$t$ (robust)", "sdf": r"$\delta_{SDF}$"}
#: Colours of the variants, in the order the config names them (none is a base's colour).
VARIANT_COLORS = ("#2ca02c", "#9467bd", "#e7298a", "#17becf", "#8c564b", "#bcbd22",
                  "#7f7f7f", "#e6ab02")
#: Line style of each base method, which its variants share.
BASE_LINESTYLE = {"t": "-", "sdf": ":"}
METHOD_BASE = {"t": "t", "sdf": "sdf"}
#: Markers that tell meshes apart where colour tells methods apart.
MARKERS = ("o", "s", "^", "D", "v", "P", "X", "<", ">", "*")
#: Colormap of thickness values, and of errors / instabilities.
THICKNESS_CMAP = "viridis"
ERROR_CMAP = "magma"

THICKNESS_UNIT = "thickness (units of the mesh)"
ERROR_UNIT = "relative error (%)"

plt.rcParams.update({
    "figure.dpi": 100,
    "savefig.dpi": 110,
    "font.size": 10,
    "axes.titlesize": 11,
    "axes.labelsize": 10,
    "legend.fontsize": 8.5,
    "axes.grid": True,
    "grid.alpha": 0.3,
})


def use_variants(variants):
    """Give every variant of the config its colour, label and base method.

    Parameters
    ----------
    variants : dict
        The config's ``variants``: name -> ``{base, parameters, label}``. A variant without
        a label is named by its base and its overrides, e.g. "t: normals=vertex".
    """
    for i, (name, variant) in enumerate(variants.items()):
        METHOD_COLOR[name] = VARIANT_COLORS[i % len(VARIANT_COLORS)]
        overrides = ", ".join(f"{k}={v}" for k, v in (variant.get("parameters") or {}).items())
        METHOD_LABEL[name] = variant.get("label") or (
            f"{METHOD_LABEL[variant['base']]}: {overrides}" if overrides else name)
        METHOD_BASE[name] = variant["base"]


def linestyle(method):
    """The line style of a method: its base's (solid for t, dotted for delta_SDF)."""
    return BASE_LINESTYLE[METHOD_BASE.get(method, "t")]


def figure_step(snakemake, main):
    """:func:`pipeline.workflow_step.run_step` for a figure: the config's variants styled first."""
    use_variants(snakemake.config.get("variants") or {})
    run_step(snakemake, main)


def save_figure(figure, png, pdf):
    """Write ``figure`` as PNG and PDF, each atomically, then close it."""
    for path in (png, pdf):
        with atomic_output(path) as temporary:
            figure.savefig(temporary, bbox_inches="tight")
    plt.close(figure)
    print(f"-> {png}, {pdf}")
