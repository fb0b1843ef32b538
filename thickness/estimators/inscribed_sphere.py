"""The radius of the largest inscribed sphere touching each facet: the shrinking sphere."""

import time

import numpy as np

from thickness.check_input import check_input
from thickness.rays.facet_frames import facet_frames
from thickness.rays.ray_caster import RayCaster
from thickness.rays.tolerances import SPHERE_CONVERGENCE, SPHERE_MAX_ROUNDS, SPHERE_TOUCH

SURFACES = ("mesh", "vertices")

#: Its name in legends and tables.
LABEL = r"inscribed sphere"
DETERMINISTIC = True
ORDER = 3


def inscribed_sphere(V, F, *, surface="mesh", seed=0, return_info=False):
    """The radius of the largest sphere inside the mesh that touches each facet's centroid.

    The paper's "mathematical thickness" (Section 2): at a point ``p`` of the surface, the
    radius of the largest ball inside the shape whose boundary passes through ``p``, with
    its centre on the inward normal (the medial ball there), which is what this benchmark's
    analytic truth is. Computed as trimesh's ``proximity.thickness(method="max_sphere")``
    computes it (``max_tangent_sphere``, the shrinking sphere of Inui, Umezu and Shimane
    2016), for all facet centroids at once: the sphere tangent at ``p`` starts with half the
    inward ray's length as radius; each round, with ``q`` the surface point nearest its
    centre, it becomes the sphere tangent at ``p`` through ``q``, radius
    ``|q - p|^2 / (2 (q - p) . n)``, until ``q`` is no nearer than the radius or the radius
    moves by less than 1e-6 of the bounding-box diagonal (at most 100 rounds). Here the
    first ray is Embree's (:class:`thickness.rays.ray_caster.RayCaster`), and so are the
    nearest points: Embree's point query over the same scene visits the facets near each
    centre, within the current radius (the ball through ``p`` holds the nearest point), and
    each facet's closest point is computed in float64 as libigl's AABB tree computes it
    (:meth:`~thickness.rays.ray_caster.RayCaster.nearest_points`), where trimesh queries an
    R-tree in Python. The distances are libigl's bit for bit, and so are the radii but where
    two facets are equally near along a shared edge, whose point either library may take
    (``tests/test_thickness_inscribed_sphere.py``).

    Deterministic (``seed`` is ignored) and without a parameter to tune. On a triangle mesh
    it is not the smooth shape's thickness: with ``surface="mesh"`` the ball must stay inside
    the polyhedron, and at a flat facet's centroid the neighbouring facets' planes cut it,
    at a radius of about ``h cot(alpha / 2)`` (``h``: the distance to the facet's edge,
    ``alpha``: the turn of the normal across it), a fixed fraction of the true radius on a
    convex surface (about 0.66 on the UV sphere and torus, at every resolution). With
    ``surface="vertices"`` the ball only has to avoid the mesh's vertices (the shrinking
    ball of a point cloud, as Ma, Bae, Choi and Kim 2012 run it on samples): where the
    vertices lie on the smooth shape, as on the analytic meshes, it comes much nearer to the
    smooth shape's ball. Both follow every bump of the surface: a small dent or spike near
    ``p`` makes the ball through it small (the weakness under noise).

    Parameters
    ----------
    V : (nv, 3) float
    F : (nf, 3) int
    surface : {"mesh", "vertices"}
        What the ball must not cross: the triangles (trimesh's definition), or the vertices.
    seed : int, ignored
        Accepted so that every estimator is called alike.
    return_info : bool
        Also return a dict of counts and timings.

    Returns
    -------
    values : (nf,) float64
        The radius per facet; NaN on degenerate facets and where the inward ray leaves the
        mesh (an open mesh), so that no finite sphere starts there.
    info : dict, only if ``return_info``
        ``n`` and ``k`` (None), ``rays`` (cast, one per facet), ``seconds``, ``rounds``,
        ``degenerate``, ``unbounded``.
    """
    began = time.perf_counter()
    V, F = check_input(V, F)
    if surface not in SURFACES:
        raise ValueError(f"surface must be one of {', '.join(SURFACES)}, got {surface!r}")
    with RayCaster(V, F) as caster:
        values, info = _shrink(V, F, caster, surface)
    info["seconds"] = time.perf_counter() - began
    return (values, info) if return_info else values


def _shrink(V, F, caster, surface):
    """The shrinking sphere of every facet: its radii ``(nf,)`` and the info's counts."""
    diagonal = caster.diagonal
    centroids, inward, _, degenerate = facet_frames(V, F, diagonal)
    cast_from = np.flatnonzero(~degenerate)
    length, _ = caster.first_hit(centroids[cast_from], inward[cast_from], cast_from)
    rays = caster.rays_cast
    P, N = centroids[cast_from], inward[cast_from]
    radius = 0.5 * length
    if surface == "mesh":
        def nearest(C, bound):
            # the ball through P is tangent there, so the surface is within its radius of C
            distance, _, Q = caster.nearest_points(C, bound)
            return distance, Q
    else:  # scipy.spatial only here: its import is 70 ms of every job of the default surface
        from scipy.spatial import cKDTree

        cloud = cKDTree(V)

        def nearest(C, _bound):
            distance, index = cloud.query(C)
            return distance, V[index]

    shrinking = np.isfinite(radius)
    rounds = 0
    while shrinking.any() and rounds < SPHERE_MAX_ROUNDS:
        rounds += 1
        which = np.flatnonzero(shrinking)
        centres = P[which] + N[which] * radius[which, None]
        distance, Q = nearest(centres, radius[which])
        touching = np.abs(distance - radius[which]) < SPHERE_TOUCH * diagonal
        towards = Q - P[which]
        with np.errstate(divide="ignore", invalid="ignore"):
            shrunk = (np.einsum("ij,ij->i", towards, towards)
                      / (2.0 * np.einsum("ij,ij->i", towards, N[which])))
        before = radius[which]
        after = np.where(touching, before, shrunk)
        radius[which] = after
        shrinking[which[touching | (before - after < SPHERE_CONVERGENCE * diagonal)]] = False
    values = np.full(len(F), np.nan)
    values[cast_from] = np.where(np.isfinite(radius) & (radius > 0), radius, np.nan)
    return values, {
        "n": None, "k": None, "rays": int(rays), "rounds": rounds,
        "degenerate": int(degenerate.sum()), "unbounded": int(np.isnan(values[cast_from]).sum()),
    }


#: The registry's entry point (thickness.estimators).
estimate = inscribed_sphere
