"""Draw a triangle mesh coloured per facet in a matplotlib 3-D axes (no external renderer)."""

import numpy as np
from matplotlib import colormaps
from mpl_toolkits.mplot3d.art3d import Poly3DCollection


def draw_mesh(ax, V, F, values, norm, cmap, *, elevation=20.0, azimuth=-60.0):
    """Fill ``ax`` (a 3-D axes) with the facets of ``(V, F)`` coloured by ``values``.

    Facets are shaded a little by their normal's angle to the view, so the shape reads;
    NaN facets are grey. The axes box is equal in x, y and z and hidden.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.Axes3D
    V : (nv, 3) float
    F : (nf, 3) int
    values : (nf,) float
    norm : matplotlib.colors.Normalize
    cmap : str
    elevation, azimuth : float
        View angles in degrees.

    Returns
    -------
    matplotlib.cm.ScalarMappable
        For a colour bar.
    """
    from matplotlib import cm

    V = np.asarray(V, dtype=np.float64)
    triangles = V[F]
    colors = colormaps[cmap](norm(np.where(np.isfinite(values), values, np.nan)))
    colors[~np.isfinite(values)] = (0.6, 0.6, 0.6, 1.0)
    normals = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-300)
    e, a = np.radians(elevation), np.radians(azimuth)
    view = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    shade = 0.55 + 0.45 * np.abs(normals @ view)
    colors[:, :3] *= shade[:, None]
    ax.add_collection3d(Poly3DCollection(triangles, facecolors=colors, edgecolors="none",
                                         linewidths=0))
    low, high = V.min(axis=0), V.max(axis=0)
    centre, half = 0.5 * (low + high), 0.5 * (high - low).max()
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=elevation, azim=azimuth)
    ax.set_axis_off()
    mappable = cm.ScalarMappable(norm=norm, cmap=cmap)
    mappable.set_array([])
    return mappable
