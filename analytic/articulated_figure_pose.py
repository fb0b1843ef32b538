"""A new pose of the articulated figure: linear blend skinning on its skeleton."""

import math
from collections.abc import Mapping

import numpy as np

from .articulated_figure_parts import articulated_figure_parts
from .articulated_skeleton import CAPSULE_NAMES, _arrays, _points, _surface_distances

BLEND = 2.0
"""Default blend length, as a multiple of the smaller radius of a child and its parent."""


def articulated_figure_pose(V, angles, blend=BLEND):
    """The figure's vertices moved to a new pose; its facets ``F`` stay as they are.

    Every capsule named in ``angles`` turns, with all its descendants, about its joint
    point; the rotations compose down the kinematic tree, so a child's is applied in its
    parent's moved frame: the global motion of capsule ``c`` is
    ``G_c(x) = G_parent(J_c + R_c (x - J_c))``, with ``G`` of the root's parent the identity.
    Each vertex belongs to its part ``k`` (:func:`articulated_figure_parts`) and follows the
    chain from the root to ``k``: starting from the root's motion, at each capsule ``c`` of
    the chain ``p <- (1 - w) p + w G_c(v)`` with the weight
    ``w = smoothstep(d_parent(c)(v) / L_c)``, ``smoothstep(x) = 3 x^2 - 2 x^3`` on
    ``x`` clipped to ``[0, 1]``, ``d`` the distance from the vertex to the parent capsule's
    surface and ``L_c = blend * min(r_c, r_parent)`` the blend length. So a vertex at the
    crease where a child leaves its parent moves with the parent, one at least ``L_c`` from
    the parent's surface is rigid with the child (exactly: ``w = 1``), and the deformation
    is continuous across every crease. At the default ``blend = 2`` the blend lengths are
    0.30 at the neck's base and the head, 0.24 at the hips, 0.16 at the knees and 0.08 at
    the tail's root; bending any joint by 30 degrees changes no edge length by a factor of 2
    (at 90 degrees, as linear blend skinning does, the inside of the bend is squeezed:
    edges down to 0.28 of their length at a knee). Vertices whose chain holds no rotated
    capsule are returned bit for bit, and an empty ``angles`` returns a copy of ``V``.

    Parameters
    ----------
    V : (nv, 3) array_like of float
        Vertices of the figure in its reference pose (:func:`articulated_figure`).
    angles : mapping of str to float or (3,) array_like of float
        Capsule name (see :data:`analytic.articulated_skeleton.CAPSULE_NAMES`) -> its rotation:
        a number is degrees about the +y axis (the figure's left; right-handed, so a
        positive angle turns +z towards +x: a lower limb swings its foot backwards), a
        3-vector a rotation vector in degrees (axis times angle), in the reference pose's
        coordinates. A capsule turns about its ``joint`` (the knees and the head about the
        end of their parent, the neck, the hips and the tail about the point where their
        axis leaves the torso, the torso about its centre).
    blend : float
        Blend length as a multiple of the smaller radius of the child and its parent,
        ``> 0``.

    Returns
    -------
    (nv, 3) float64

    Raises
    ------
    ValueError
        ``V`` is not an ``(n, 3)`` array of finite coordinates, ``angles`` is not a mapping,
        names an unknown capsule or gives an angle that is not a finite number or 3-vector,
        ``blend`` is not a finite positive number.
    """
    V = _points(V, "V")
    if not isinstance(angles, Mapping):
        raise ValueError(  # noqa: TRY004 - the project refuses every bad input with ValueError
            f"angles must be a mapping of capsule name to angle, got {type(angles).__name__}")
    unknown = sorted(set(angles) - set(CAPSULE_NAMES))
    if unknown:
        raise ValueError(f"unknown joint(s) {', '.join(map(repr, unknown))}: choose from "
                         f"{', '.join(CAPSULE_NAMES)}")
    rotations = {name: _rotation(name, value) for name, value in angles.items()}
    number = isinstance(blend, (int, float, np.integer, np.floating))
    if isinstance(blend, bool) or not number or not math.isfinite(blend) or blend <= 0:
        raise ValueError(f"blend must be a finite number > 0 (a multiple of the radii), "
                         f"got {blend!r}")
    if not rotations:
        return V.copy()

    _, _, radius, parent, joint = _arrays()
    motions, moved = [], []
    for k, name in enumerate(CAPSULE_NAMES):
        R = rotations.get(name, np.eye(3))
        local_t = joint[k] - R @ joint[k]
        if parent[k] < 0:
            motions.append((R, local_t))
            moved.append(name in rotations)
        else:
            parent_R, parent_t = motions[parent[k]]
            motions.append((parent_R @ R, parent_R @ local_t + parent_t))
            moved.append(name in rotations or moved[parent[k]])

    part = articulated_figure_parts(V)
    surface = _surface_distances(V)
    posed = V.copy()
    for k in range(len(CAPSULE_NAMES)):
        rows = np.flatnonzero(part == k)
        if not len(rows) or not moved[k]:
            continue
        chain = [k]
        while parent[chain[-1]] >= 0:
            chain.append(int(parent[chain[-1]]))
        chain.reverse()
        v = V[rows]
        p = v.copy()
        for c in chain:
            if not moved[c]:
                continue
            R, t = motions[c]
            moved_v = v @ R.T + t
            if parent[c] < 0:
                p = moved_v
                continue
            length = blend * min(radius[c], radius[parent[c]])
            x = np.clip(surface[rows, parent[c]] / length, 0.0, 1.0)[:, None]
            w = x * x * (3.0 - 2.0 * x)
            p = (1.0 - w) * p + w * moved_v
        posed[rows] = p
    return posed


def _rotation(name, value):
    vector = np.asarray(value, dtype=np.float64) if _numeric(value) else None
    if vector is not None and vector.shape == ():
        vector = np.array([0.0, float(vector), 0.0])
    if vector is None or vector.shape != (3,) or not np.all(np.isfinite(vector)):
        raise ValueError(f"angles[{name!r}] must be a finite angle in degrees (about +y) or a "
                         f"rotation vector of 3 finite numbers in degrees, got {value!r}")
    # imported here: planning the DAG imports this package, and needs no scipy.spatial
    from scipy.spatial.transform import Rotation

    return Rotation.from_rotvec(np.radians(vector)).as_matrix()


def _numeric(value):
    try:
        array = np.asarray(value)
    except (TypeError, ValueError):
        return False
    return array.dtype.kind in "iuf" and not isinstance(value, bool)
