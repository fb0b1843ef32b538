"""Figure 10: delta_SDF and t on several poses of one shape, one colour scale per method."""

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import Normalize

from meshes.read_ply import read_ply
from metrics import robustness
from pipeline.read_array import read_array
from reports._data import facet_means
from reports.render import draw_mesh
from reports.style import METHOD_LABEL, THICKNESS_CMAP, save_figure


def fig10_poses(mesh, poses, methods, png, pdf):
    """One row per method, one column per pose (the reference first).

    Each method's row shares one colour scale (the 1st to 99th percentile of its values
    over every pose), so a colour means the same thickness in every pose; each posed panel
    states the global error R of that method against the reference pose (Eq. 8).

    Parameters
    ----------
    mesh : str
    poses : list of dict
        ``label``, ``ply`` and ``runs`` ({method: runs path}); the first is the reference.
    methods : list of str
    png, pdf : str or Path
    """
    meshes = [read_ply(p["ply"]) for p in poses]
    figure = plt.figure(figsize=(3.5 * len(poses) + 1.2, 3.5 * len(methods) + 0.6))
    for row, method in enumerate(methods):
        values = [facet_means(p["runs"][method]) for p in poses]
        finite = np.concatenate([v[np.isfinite(v)] for v in values])
        norm = Normalize(*np.quantile(finite, [0.01, 0.99]))
        axes = []
        for column, (pose, (V, F), v) in enumerate(zip(poses, meshes, values)):
            ax = figure.add_subplot(len(methods), len(poses), row * len(poses) + column + 1,
                                    projection="3d")
            mappable = draw_mesh(ax, V, F, v, norm, THICKNESS_CMAP, elevation=15, azimuth=-75)
            title = f"{METHOD_LABEL[method]}, {pose['label']}"
            if column:
                error = robustness(read_array(poses[0]["runs"][method]),
                                   read_array(pose["runs"][method])).global_value
                title += f"\nR = {100 * error:.2f}%"
            ax.set_title(title, fontsize=9)
            axes.append(ax)
        bar = figure.colorbar(mappable, ax=axes, shrink=0.6, pad=0.01)
        bar.set_label(f"{METHOD_LABEL[method]} (units of the mesh)")
    figure.suptitle(f"Figure 10: thickness on {len(poses)} poses of {mesh} (same facets in "
                    "every pose), one colour scale per method")
    save_figure(figure, png, pdf)
