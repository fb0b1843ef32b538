"""The batched robust distance equals the sequential Algorithm 3."""

import numpy as np
import pytest
from sequential_reference import robust_distance_sequential

import analytic
from thickness.facet_frames import facet_frames
from thickness.half_diameter_points import half_diameter_points
from thickness.ray_caster import RayCaster
from thickness.robust_distance import robust_distance


def _cloud(V, F, samples, seed):
    rng = np.random.default_rng(seed)
    caster = RayCaster(V, F)
    centroids, inward, areas, _ = facet_frames(V, F, caster.diagonal)
    facets = rng.choice(len(F), size=samples, p=areas / areas.sum())
    points = np.vstack([centroids[facets], centroids])
    all_facets = np.concatenate([facets, np.arange(len(F))])
    D, _ = half_diameter_points(
        caster, points, inward[all_facets], all_facets,
        rays=5, cone_angle=25.0, step=2.0, tau=0.8, iterations=10, rng=rng,
    )
    return caster, D[~np.isnan(D[:, 0])], centroids, inward


@pytest.mark.parametrize("k, d_max", [(1, 0.2), (7, 0.2), (40, 0.05), (400, 0.01), (5000, 0.2)])
def test_batched_equals_sequential_on_a_torus(k, d_max):
    # the torus's inner side hides half-diameter points: visibility and d_max both matter
    V, F = analytic.torus(2.0, 0.5, 14, 10)
    caster, D, centroids, inward = _cloud(V, F, 600, seed=3)
    queries = np.arange(0, len(F), 3)
    batched, seen = robust_distance(
        caster, D, centroids[queries], inward[queries], queries, k, d_max
    )
    expected, expected_seen = robust_distance_sequential(
        caster, D, centroids[queries], inward[queries], queries, k, d_max * 1.0
    )
    np.testing.assert_array_equal(seen, expected_seen)
    np.testing.assert_allclose(batched, expected, rtol=1e-12)
    assert np.all(seen >= 1)
    if k == 5000:  # more than there are points: every visible point is used
        assert np.all(seen < len(D))


def test_batched_equals_sequential_on_the_u_part(shared_meshes):
    V, F = analytic.load_mesh(shared_meshes / "u.off")
    caster, D, centroids, inward = _cloud(V, F, 800, seed=5)
    queries = np.arange(len(F))
    for k, d_max in [(15, 0.2), (60, 0.02)]:
        batched, seen = robust_distance(caster, D, centroids, inward, queries, k, d_max)
        expected, expected_seen = robust_distance_sequential(
            caster, D, centroids, inward, queries, k, d_max
        )
        np.testing.assert_array_equal(seen, expected_seen)
        np.testing.assert_allclose(batched, expected, rtol=1e-12)


def test_no_visible_point_gives_nan():
    V, F = analytic.sphere(1.0, 8, 6)
    caster = RayCaster(V, F)
    centroids, inward, _, _ = facet_frames(V, F, caster.diagonal)
    outside = centroids[:1] * 3.0  # behind every query: skipped by the front test
    t, seen = robust_distance(caster, outside, centroids, inward, np.arange(len(F)), 3, 0.2)
    assert np.all(np.isnan(t)) and np.all(seen == 0)
