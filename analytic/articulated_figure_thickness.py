"""Mathematical thickness of the articulated figure, exact away from its joints."""

import math

import numpy as np

from .articulated_figure_parts import articulated_figure_parts
from .articulated_skeleton import _arrays, _axis_points, _points, _surface_distances

MARGIN = 0.25
"""Default blend margin, as a multiple of the larger radius of two capsules."""


def articulated_figure_thickness(P, margin=MARGIN):
    """Mathematical thickness of the figure at the surface point closest to each of ``P``.

    Each point belongs to its part (:func:`articulated_figure_parts`, the capsule of radius
    ``r_i`` whose surface is nearest) and is projected onto that capsule's surface. On a
    capsule's surface, cylinder and hemispherical caps alike, the maximal inscribed ball is
    the ball of radius ``r_i`` centred on the axis, so the thickness is ``r_i`` wherever no
    other capsule is near. Near a joint the shapes blend (and the remeshed surface rounds
    the crease), so no exact value is given: the thickness is NaN when the projection lies
    inside another capsule ``j`` or within ``margin * max(r_i, r_j)`` of its surface. At the
    default ``margin = 0.25`` the excluded bands are 0.10 wide where the neck, the upper
    limbs and the tail meet the torso (on both sides of each crease), 0.055 where the neck
    meets the head and 0.03 at the knees; parts that are not joined are farther apart than
    their margin (the head and the torso by 0.25, the upper limbs of a pair by 0.16). About
    19% of the facets of the default :func:`articulated_figure` (and of its area) get NaN:
    half the neck's, a third of the upper limbs', 17% of the torso's, 15% of the tail's, 9%
    of the head's, 8% of the lower limbs'; every part keeps most of its facets exact.

    Parameters
    ----------
    P : (n, 3) array_like of float
    margin : float
        Width of the excluded blend zone around every other capsule, as a multiple of the
        larger radius of the two, ``>= 0``; 0 leaves out only the points inside another
        capsule.

    Returns
    -------
    thickness : (n,) float64
        The radius of the point's capsule, or NaN in a blend zone.
    closest : (n, 3) float64
        The projection onto the surface of the point's capsule (from its axis; a point on
        the axis goes along the first axis perpendicular to it).

    Raises
    ------
    ValueError
        ``P`` is not an ``(n, 3)`` array of finite coordinates, or ``margin`` is negative or
        not finite.
    """
    P = _points(P)
    number = isinstance(margin, (int, float, np.integer, np.floating))
    if isinstance(margin, bool) or not number or not math.isfinite(margin) or margin < 0:
        raise ValueError(f"margin must be a finite number >= 0 (a multiple of the radii), "
                         f"got {margin!r}")
    a, b, radius, _, _ = _arrays()
    part = articulated_figure_parts(P)
    rows = np.arange(len(P))
    centre = _axis_points(P)[rows, part]
    offset = P - centre
    length = np.linalg.norm(offset, axis=1)
    on_axis = length == 0
    if np.any(on_axis):
        axis = (b - a)[part[on_axis]]
        offset[on_axis] = _perpendicular(axis)
        length[on_axis] = 1.0
    closest = centre + offset * (radius[part] / length)[:, None]
    clearance = _surface_distances(closest) - margin * np.maximum(radius, radius[part][:, None])
    clearance[rows, part] = np.inf
    thickness = np.where(clearance.min(axis=1, initial=np.inf) < 0, np.nan, radius[part])
    return thickness, closest


def _perpendicular(axis):
    """A unit vector perpendicular to each row of ``axis``: ``axis x e`` for the first of x, y
    that is not parallel to it."""
    cross = np.cross(axis, [1.0, 0.0, 0.0])
    parallel = np.linalg.norm(cross, axis=1) < 1e-12 * np.linalg.norm(axis, axis=1)
    cross[parallel] = np.cross(axis[parallel], [0.0, 1.0, 0.0])
    return cross / np.linalg.norm(cross, axis=1, keepdims=True)
