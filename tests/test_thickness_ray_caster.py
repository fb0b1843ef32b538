"""The ray caster: occlusion of segments, and when it is worth casting again, on rough meshes."""

import numpy as np
import pytest
from sequential_reference import segments_clear_by_recasting

import analytic
from distortions import noise
from thickness.rays.facet_frames import facet_frames
from thickness.rays.ray_caster import RayCaster


def _rough_torus_segments(count, seed, lifts=(0.0, 1e-4, 1e-2, 0.3, 1.0)):
    """Segments from random facet centroids of a noisy torus, many nearly in their facet.

    A segment's direction is a random tangent of its facet plus ``lift`` times the inward
    normal, ``lift`` drawn from ``lifts``.
    """
    V, F = analytic.torus(2.0, 0.5, 40, 24)
    V, F = noise.apply(V, F, 0.01, np.random.default_rng(1))
    caster = RayCaster(V, F, threads=1)
    centroids, inward, _, _ = facet_frames(V, F, caster.diagonal)
    rng = np.random.default_rng(seed)
    facets = rng.integers(0, len(F), count)
    tangent = np.cross(inward[facets], rng.normal(size=(count, 3)))
    tangent /= np.linalg.norm(tangent, axis=1, keepdims=True)
    lift = rng.choice(lifts, size=count)[:, None]
    directions = tangent + lift * inward[facets]
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    offsets = directions * rng.uniform(1e-5, 0.3, count)[:, None]
    return caster, caster.local(centroids[facets]), offsets, facets


def test_skipping_recasts_changes_no_segment():
    # Only occlusions that could be the origin's own facet are cast again; every other one
    # must come out as if it had been cast again too. Grazing segments are the hard cases.
    caster, origins, offsets, facets = _rough_torus_segments(40_000, seed=7)
    clear = caster.segments_clear_local(origins, offsets, facets)
    np.testing.assert_array_equal(
        clear, segments_clear_by_recasting(caster, origins, offsets, facets)
    )
    assert 0.2 < clear.mean() < 0.9  # both outcomes are well represented


def test_only_starts_near_their_own_facet_plane_are_cast_again():
    # a lift of 0.5 starts a ray RAY_EPSILON / sqrt(5) from its facet's plane: clear of it
    caster, origins, offsets, facets = _rough_torus_segments(20_000, seed=8, lifts=(0.5,))
    clear = caster.segments_clear_local(origins, offsets, facets)
    assert np.count_nonzero(~clear) > 5000
    assert caster.rays_cast == caster.occlusion_rays == len(origins)
    # a lift of 1e-3 starts it within rounding of the plane: every occlusion is cast again
    caster, origins, offsets, facets = _rough_torus_segments(20_000, seed=8, lifts=(1e-3,))
    clear = caster.segments_clear_local(origins, offsets, facets)
    assert caster.rays_cast - caster.occlusion_rays >= np.count_nonzero(~clear) > 5000


def test_without_an_own_facet_every_occlusion_is_final():
    # no facet is skipped, so no occlusion is worth casting again; long segments leave the tube
    caster, origins, offsets, _ = _rough_torus_segments(5_000, seed=9, lifts=(1.0,))
    clear = caster.segments_clear_local(origins, offsets * 3.0, None)
    assert np.count_nonzero(~clear) > 1000
    assert caster.rays_cast == caster.occlusion_rays == len(origins)
    np.testing.assert_array_equal(
        clear, segments_clear_by_recasting(caster, origins, offsets * 3.0, np.full(len(origins), -1))
    )


def _numpy_facet_records(caster, V, F):
    """The per-facet set-up as numpy computed it before the core took it over."""
    from thickness.rays.tolerances import FLOAT32_ERROR, OWN_PLANE_CLEARANCE, RAY_EPSILON

    corners = caster.local(V)[F]
    normal = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    norm = np.linalg.norm(normal, axis=1, keepdims=True)
    plane_normal = np.divide(normal, norm, out=np.zeros_like(normal), where=norm > 0)
    plane_offset = np.einsum("ij,ij->i", plane_normal, corners[:, 0])
    corners32 = corners.astype(np.float32)
    edges = corners32.astype(np.float64) - np.roll(corners32, 1, axis=1)
    normal32 = np.cross(edges[:, 1], edges[:, 2])
    norm32 = np.linalg.norm(normal32, axis=1, keepdims=True)
    facet_normal32 = np.divide(normal32, norm32, out=np.zeros_like(normal32), where=norm32 > 0)
    clearance = np.maximum(
        OWN_PLANE_CLEARANCE * RAY_EPSILON,
        FLOAT32_ERROR * np.linalg.norm(edges, axis=2).max(axis=1),
    ).astype(np.float32)
    clearance[norm32[:, 0] == 0] = np.inf
    return (plane_normal, plane_offset, facet_normal32.astype(np.float32), corners32[:, 0],
            clearance, corners32.reshape(-1))


def test_the_core_sets_up_the_facets_as_numpy_did():
    # bit for bit, on a noisy torus (no symmetry left) with a degenerate facet added
    V, F = analytic.torus(2.0, 0.5, 40, 24)
    V, F = noise.apply(V, F, 0.01, np.random.default_rng(3))
    F = np.vstack([F, [F[0, 0], F[0, 0], F[0, 1]]])
    caster = RayCaster(V, F, threads=2)
    expected = _numpy_facet_records(caster, V, F)
    plane_normal, plane_offset, normal32, corner32, clearance = caster.core.facet_records()
    for got, want in zip((plane_normal.reshape(-1, 3), plane_offset, normal32.reshape(-1, 3),
                          corner32.reshape(-1, 3), clearance, caster.corners), expected):
        assert got.dtype == want.dtype
        np.testing.assert_array_equal(got, want)
    assert clearance[-1] == np.inf and not plane_normal[-3:].any()


def test_sdf_rays_need_the_inward_normals_at_construction():
    V, F = analytic.sphere()
    caster = RayCaster(V, F, threads=1)
    n = np.array([[0.0, 0.0, 1.0]])
    with pytest.raises(ValueError, match="built without inward normals"):
        caster.sdf_cone_means_local(n * 0.0, n, (np.array([[1.0, 0, 0]]), np.array([[0, 1.0, 0]])),
                               np.zeros((1, 2)), np.zeros((1, 2)), np.array([0]), "deviation")
    with pytest.raises(ValueError, match="one row per triangle"):
        RayCaster(V, F, inward=np.zeros((3, 3)))


def _nearest_queries():
    # a noisy torus (no symmetry, so few ties) and points at depths up to its tube's radius
    V, F = analytic.torus(2.0, 0.5, 40, 24)
    V, F = noise.apply(V, F, 0.01, np.random.default_rng(3))
    caster = RayCaster(V, F, threads=2)
    centroids, inward, _, _ = facet_frames(V, F, caster.diagonal)
    depth = np.random.default_rng(5).uniform(0.0, 0.6, len(F))
    return V, F, caster, centroids + inward * depth[:, None], depth


def test_the_nearest_points_are_libigls_to_the_bit():
    import igl

    V, F, caster, points, depth = _nearest_queries()
    tree = igl.AABB()
    tree.init(V, F.astype(np.int64))
    squared, facets, expected = tree.squared_distance(V, F.astype(np.int64), points)
    distance, facet, nearest = caster.nearest_points(points, depth)  # the centroid is that near
    np.testing.assert_array_equal(distance, np.sqrt(squared))
    # where both picked one facet, one point; elsewhere two facets are equally near (most
    # often through their shared corner, which is then the point of both)
    same = facet == facets
    np.testing.assert_array_equal(nearest[same], expected[same])
    assert np.all(nearest == expected, axis=1).mean() > 0.99
    for q, p, s in zip(nearest, points, squared):  # the point is as near as libigl's
        assert ((q - p) ** 2).sum() == pytest.approx(s, rel=1e-14)


def test_a_bound_too_small_still_gives_the_nearest_point():
    _, _, caster, points, depth = _nearest_queries()
    bounded, _, _ = caster.nearest_points(points, depth)
    unbounded, _, _ = caster.nearest_points(points, np.zeros(len(points)))
    np.testing.assert_array_equal(unbounded, bounded)
    assert np.all(bounded <= depth * (1 + 1e-12))


def test_the_nearest_points_are_those_of_the_casters_own_mesh():
    V, F, caster, points, depth = _nearest_queries()
    with pytest.raises(ValueError, match="the caster's own mesh"):
        caster.core.nearest_points(V, F[:-1], tuple(caster.centre), caster.diagonal, points,
                                   depth)
    with pytest.raises(ValueError, match="bounds must hold"):
        caster.nearest_points(points, depth[:-1])
