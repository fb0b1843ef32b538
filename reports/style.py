"""The look shared by every figure: method colours and names, units, saving."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt

from analytic import atomic_output

#: One colour per method, the same in every figure of the project.
METHOD_COLOR = {"t": "#1f77b4", "sdf": "#d95f02"}
#: How a method is named in legends and axis labels.
METHOD_LABEL = {"t": r"$t$ (robust)", "sdf": r"$\delta_{SDF}$"}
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


def save_figure(figure, png, pdf):
    """Write ``figure`` as PNG and PDF, each atomically, then close it."""
    for path in (png, pdf):
        with atomic_output(path) as temporary:
            figure.savefig(temporary, bbox_inches="tight")
    plt.close(figure)
    print(f"-> {png}, {pdf}")
