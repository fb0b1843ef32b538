"""Figure 17: segmentation of a noisy mesh from delta_SDF and from t, beside the clean mesh's."""

import json

import matplotlib.pyplot as plt
from matplotlib.colors import Normalize

from meshes.read_ply import read_ply
from metrics.paper_reference import PAPER_SEGMENTATION
from pipeline.read_array import read_array
from reports.render import draw_mesh
from reports.style import METHOD_LABEL, save_figure
from segmentation.write_segment_ply import write_segment_ply

#: One qualitative colormap for every panel: a segment's colour is its label modulo 20.
SEGMENT_CMAP = "tab20"


def fig17_segmentation(mesh, noise, cases, methods, png, pdf, colored=None):
    """Rows: the clean mesh and the noisy one; columns: the methods; facets coloured by segment.

    Parameters
    ----------
    mesh : str
    noise : float
        The noise level ``s`` (a fraction of the bounding-box diagonal).
    cases : dict
        ``"clean"`` and ``"noisy"`` -> ``ply`` and ``segments`` ({method: {"labels": path,
        "info": path}}).
    methods : list of str
    png, pdf : str or Path
    colored : dict, optional
        ``"clean"`` and ``"noisy"`` -> {method: PLY path}: each segmentation as a PLY for
        MeshLab, one colour per segment.
    """
    norm = Normalize(0, 19)
    figure = plt.figure(figsize=(5.2 * len(methods), 9.0))
    counts = {}
    for row, (case, title) in enumerate([("clean", "clean mesh"),
                                         ("noisy", f"noise s = {100 * noise:g}%")]):
        V, F = read_ply(cases[case]["ply"])
        for column, method in enumerate(methods):
            labels = read_array(cases[case]["segments"][method]["labels"])
            if colored:
                write_segment_ply(colored[case][method], V, F, labels)
            with open(cases[case]["segments"][method]["info"]) as handle:
                counts[case, method] = json.load(handle)["segments"]
            ax = figure.add_subplot(2, len(methods), row * len(methods) + column + 1,
                                    projection="3d")
            draw_mesh(ax, V, F, (labels % 20).astype(float), norm, SEGMENT_CMAP,
                      elevation=15, azimuth=-75)
            ax.set_title(f"{title}, from {METHOD_LABEL[method]}: "
                         f"{counts[case, method]} segments", fontsize=10)
    noisy = ", ".join(f"{counts['noisy', m]} from {METHOD_LABEL[m]}" for m in methods)
    sdf, t = PAPER_SEGMENTATION["segments"]
    figure.suptitle(f"Figure 17: segmentation of {mesh} with {100 * noise:g}% noise: {noisy}\n"
                    f"(paper: {sdf} from " + r"$\delta_{SDF}$" + f" against {t} from t on a noisy "
                    f"{PAPER_SEGMENTATION['facets']}-facet elephant); segmented as CGAL 5.5's "
                    "segmentation_from_sdf_values; "
                    "colour = segment label modulo 20")
    save_figure(figure, png, pdf)
