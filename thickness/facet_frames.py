"""Per-facet centroids, inward normals, areas and tangent frames."""

import numpy as np

from .tolerances import DEGENERATE_AREA


def facet_frames(V, F, diagonal):
    """Geometry of every facet that the estimators cast rays from.

    Parameters
    ----------
    V : (nv, 3) float
    F : (nf, 3) int
    diagonal : float
        Bounding-box diagonal ``b``; facets with area below ``DEGENERATE_AREA * b**2`` are
        flagged degenerate.

    Returns
    -------
    centroids : (nf, 3) float64
    inward : (nf, 3) float64
        Unit inward normals (zero for degenerate facets).
    areas : (nf,) float64
    degenerate : (nf,) bool
    """
    corners = V[F]
    centroids = corners.mean(axis=1)
    cross = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    double_area = np.linalg.norm(cross, axis=1)
    degenerate = double_area <= 2.0 * DEGENERATE_AREA * diagonal**2
    safe = np.where(degenerate, 1.0, double_area)
    inward = np.where(degenerate[:, None], 0.0, -cross / safe[:, None])
    return centroids, inward, 0.5 * double_area, degenerate


def tangent_frames(normals):
    """Two unit tangents ``(x, y)`` completing each unit normal into an orthonormal frame.

    The helper axis is the coordinate axis least aligned with the normal, so the frame is a
    deterministic, well-conditioned function of the normal.

    Parameters
    ----------
    normals : (n, 3) float
        Unit vectors.

    Returns
    -------
    x, y : (n, 3) float64
    """
    helper = np.zeros_like(normals)
    helper[np.arange(len(normals)), np.argmin(np.abs(normals), axis=1)] = 1.0
    x = np.cross(normals, helper)
    x /= np.linalg.norm(x, axis=1, keepdims=True)
    return x, np.cross(normals, x)
