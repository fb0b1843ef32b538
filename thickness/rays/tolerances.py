"""Every tolerance of the estimators, in one place, relative to the bounding-box diagonal b.

The compiled core takes those of the ray caster from here (``thickness._core.Tolerances``, built
in :class:`thickness.rays.ray_caster.RayCaster`) and holds no tolerance of its own.
"""

#: Hits closer than ``RAY_EPSILON * b`` to a ray's origin (or to a segment's ends) are ignored.
RAY_EPSILON = 1e-6

#: A facet whose area is below ``DEGENERATE_AREA * b**2`` is degenerate: never sampled, NaN.
DEGENERATE_AREA = 1e-14

#: How many times a ray that hit its own facet (a float32 rounding artefact) is cast again
#: from just past that hit before the hit is accepted as a miss of the rest of the surface.
#: A ray grazing its own facet advances only a little per re-cast: with 4, segments of the
#: lion's poses that cross another facet were declared clear (t, seed 0, moved on 39 facets
#: of lion_pose0 between 4 and 64 re-casts, on none of lion_pose0 or lion_pose2 between 64
#: and 1000); re-casts are rare, so the larger bound costs nothing measurable.
MAX_RECASTS = 64

#: Below this cosine between a ray and the plane normal of the facet it hits, the distance
#: to that plane is ill-conditioned, and Embree's own (float32) hit distance is used instead.
#: An occluded segment that does not leave its own facet's plane at a cosine above it is cast
#: again to skip that facet (``OWN_PLANE_CLEARANCE``): it may have grazed it.
GRAZING_COSINE = 1e-3

#: An occlusion query whose float32 start lies farther than ``OWN_PLANE_CLEARANCE * RAY_EPSILON``
#: from the plane of its origin's own facet (and heads away from it) cannot have hit that
#: facet, so it is not cast again to skip it. A quarter of the offset at which rays start:
#: rounding moves a start by at most about a twentieth of it in local coordinates.
OWN_PLANE_CLEARANCE = 0.25

#: A generous bound on Embree's float32 error in a signed distance to a facet's plane, per unit
#: of the facet's longest edge: 32 units of float32 rounding (2**-24). A facet's own-plane
#: clearance is the larger of ``OWN_PLANE_CLEARANCE * RAY_EPSILON`` and this times its longest
#: float32 edge, so that on a large facet too rounding alone cannot lift a start past it.
FLOAT32_ERROR = 32 * 2.0**-24

#: The inscribed sphere (``thickness.estimators.inscribed_sphere``) stops shrinking once its radius moves
#: by less than ``SPHERE_CONVERGENCE * b`` in a round (trimesh's ``max_tangent_sphere`` default).
SPHERE_CONVERGENCE = 1e-6

#: ... or once the surface point nearest its centre is no nearer than its radius, within
#: ``SPHERE_TOUCH * b``: then it touches the surface at its own point and nowhere closer.
#: trimesh's ``tol.planar`` (1e-5, a length there), made relative: with 1e-9 instead the
#: spheres shrink further, by up to 0.17% of b on the 1,740-facet unit sphere.
SPHERE_TOUCH = 1e-5

#: Rounds of shrinking at most (trimesh's ``max_iter``).
SPHERE_MAX_ROUNDS = 100

#: t's vertex normals (``thickness.estimators.t.point_normals``): an interpolated normal
#: whose component along its facet's normal is at most this (the vertex normals nearly
#: cancel, or lean past the facet's plane) has no usable direction: the facet normal is taken
#: instead. Vertex normals are unit, so the test is scale-free.
FALLBACK_COMPONENT = 1e-6

#: Where all three vertex normals of a facet equal its own normal to this (a flat region, a
#: facet on its own as in a soup), the facet normal is used as it is, so that such facets
#: give exactly the "facet" results rather than differ from them by rounding.
FLAT_TOLERANCE = 1e-12
