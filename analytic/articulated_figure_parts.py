"""Which capsule of the articulated figure each surface point belongs to: its part label."""

import numpy as np

from .articulated_skeleton import _points, _surface_distances


def articulated_figure_parts(P):
    """Index into :data:`analytic.articulated_skeleton.SKELETON` of the part of every point.

    The part of a point is the capsule whose surface is nearest to it: the smallest
    ``| distance to the capsule's axis segment - its radius |``, the first capsule of the
    skeleton on a tie. At facet centroids it gives a segmentation ground truth.

    Parameters
    ----------
    P : (n, 3) array_like of float
        Points, typically on or near the figure's surface (facet centroids, vertices).

    Returns
    -------
    (n,) int64

    Raises
    ------
    ValueError
        ``P`` is not an ``(n, 3)`` array of finite coordinates.
    """
    P = _points(P)
    return np.argmin(np.abs(_surface_distances(P)), axis=1).astype(np.int64)
