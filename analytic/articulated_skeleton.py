"""The fixed skeleton of the synthetic articulated figure: capsules on a kinematic tree.

A four-legged animal 3.06 units long (x from -1.54 at the tail's tip to 1.52 at the snout)
and 2.30 high (z from -1.28 under the feet to 1.02 on the head): head forward and up (+x),
legs down (-z), tail behind and up, left side towards +y. Each part is a capsule, the set of
points within ``radius`` of the segment from ``a`` to ``b``; the radii go from 0.40 (torso)
through 0.22 (head), 0.15 (neck), 0.12 (upper limbs), 0.08 (lower limbs) to 0.04 (tail), so
the figure's thickness spans a decade. A child capsule starts inside its parent (``a`` inside
the parent: the parent's ``b`` along a chain, a point inside the torso for the neck, the
limbs and the tail), so the union is one connected solid. It hangs from its ``joint``, the
point it turns about in :func:`analytic.articulated_figure_pose`: the parent's end it starts
from for the knees and the head, the point where its axis leaves the torso for the neck, the
hips and the tail's root (computed at import); the root, the torso, turns about its centre.

Parts that are not joined keep apart: the head and the torso by 0.25, the lower limbs and
the torso by 0.25, the upper limbs of a pair by 0.16, the lower ones by 0.24.
"""

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Capsule:
    """One part of the figure.

    Attributes
    ----------
    name : str
    a, b : tuple of 3 float
        Ends of the axis segment, ``a`` at the joint end.
    radius : float
        The capsule's radius: its exact thickness, away from the joints.
    parent : str or None
        The capsule it hangs from; None for the root (the torso).
    joint : tuple of 3 float
        The point it rotates about, with all its descendants.
    """

    name: str
    a: tuple[float, float, float]
    b: tuple[float, float, float]
    radius: float
    parent: str | None
    joint: tuple[float, float, float]


def _leaving(a, b, parent_a, parent_b, parent_radius):
    """The point where the segment from ``a`` (inside the parent capsule) to ``b`` leaves it."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    low, high = 0.0, 1.0
    for _ in range(100):  # bisection on the distance to the parent's axis: to the last bit
        middle = 0.5 * (low + high)
        point = a + middle * (b - a)
        axis = np.asarray(parent_b) - np.asarray(parent_a)
        t = np.clip(np.dot(point - parent_a, axis) / np.dot(axis, axis), 0.0, 1.0)
        inside = np.linalg.norm(point - (parent_a + t * axis)) < parent_radius
        low, high = (middle, high) if inside else (low, middle)
    return tuple(float(x) for x in a + low * (b - a))


def _skeleton():
    torso_a, torso_b, torso_r = (-0.6, 0.0, 0.0), (0.6, 0.0, 0.0), 0.40
    capsules = [Capsule("torso", torso_a, torso_b, torso_r, None, (0.0, 0.0, 0.0))]

    def from_torso(name, a, b, radius):
        joint = _leaving(a, b, np.array(torso_a), np.array(torso_b), torso_r)
        capsules.append(Capsule(name, a, b, radius, "torso", joint))

    from_torso("neck", (0.6, 0.0, 0.15), (0.95, 0.0, 0.8), 0.15)
    capsules.append(Capsule("head", (0.95, 0.0, 0.8), (1.3, 0.0, 0.7), 0.22, "neck",
                            (0.95, 0.0, 0.8)))
    for end, x in (("front", 0.45), ("hind", -0.45)):
        for side, y in (("left", 0.2), ("right", -0.2)):
            upper, lower = f"{end}_{side}_upper", f"{end}_{side}_lower"
            from_torso(upper, (x, y, -0.15), (x, y, -0.7), 0.12)
            capsules.append(Capsule(lower, (x, y, -0.7), (x, y, -1.2), 0.08, upper,
                                    (x, y, -0.7)))
    from_torso("tail", (-0.8, 0.0, 0.1), (-1.5, 0.0, 0.5), 0.04)
    return tuple(capsules)


SKELETON = _skeleton()
"""The figure's capsules, parents before children; an index into it is a part label."""

CAPSULE_NAMES = tuple(capsule.name for capsule in SKELETON)


def _arrays():
    """``a, b (k, 3)``, ``radius (k,)``, ``parent (k,)`` int64 (-1 for the root), ``joint``."""
    a = np.array([c.a for c in SKELETON], dtype=np.float64)
    b = np.array([c.b for c in SKELETON], dtype=np.float64)
    radius = np.array([c.radius for c in SKELETON], dtype=np.float64)
    parent = np.array([-1 if c.parent is None else CAPSULE_NAMES.index(c.parent)
                       for c in SKELETON], dtype=np.int64)
    joint = np.array([c.joint for c in SKELETON], dtype=np.float64)
    return a, b, radius, parent, joint


def _points(P, name="P"):
    """``P`` as an ``(n, 3)`` float64 array of finite coordinates, else a ValueError."""
    try:
        P = np.asarray(P, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be an (n, 3) array of numbers: give point "
                         "coordinates") from None
    if P.ndim != 2 or P.shape[1] != 3:
        raise ValueError(f"{name} must be an (n, 3) array of points, got shape {P.shape}")
    if not np.all(np.isfinite(P)):
        raise ValueError(f"{name} has non-finite (NaN or inf) coordinates: give finite points")
    return P


def _axis_points(P):
    """Closest point of every capsule's axis segment to every point of ``P``: ``(n, k, 3)``."""
    a, b, _, _, _ = _arrays()
    axis = b - a
    t = np.einsum("nkj,kj->nk", P[:, None, :] - a, axis) / np.einsum("kj,kj->k", axis, axis)
    return a + np.clip(t, 0.0, 1.0)[..., None] * axis


def _surface_distances(P):
    """Signed distance of every point to every capsule's surface, ``(n, k)``, < 0 inside."""
    _, _, radius, _, _ = _arrays()
    return np.linalg.norm(P[:, None, :] - _axis_points(P), axis=2) - radius
