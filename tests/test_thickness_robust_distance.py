"""The batched robust distance equals the sequential Algorithm 3."""

import numpy as np
import pytest
import trimesh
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
    cut_off = d_max * caster.diagonal  # d_max is a fraction of b; the functions take a length
    batched, seen = robust_distance(
        caster, D, centroids[queries], inward[queries], queries, k, cut_off
    )
    expected, expected_seen = robust_distance_sequential(
        caster, D, centroids[queries], inward[queries], queries, k, cut_off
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
        cut_off = d_max * caster.diagonal
        batched, seen = robust_distance(caster, D, centroids, inward, queries, k, cut_off)
        expected, expected_seen = robust_distance_sequential(
            caster, D, centroids, inward, queries, k, cut_off
        )
        np.testing.assert_array_equal(seen, expected_seen)
        np.testing.assert_allclose(batched, expected, rtol=1e-12)


def test_no_visible_point_gives_nan():
    V, F = analytic.sphere(1.0, 8, 6)
    caster = RayCaster(V, F)
    centroids, inward, _, _ = facet_frames(V, F, caster.diagonal)
    outside = centroids[:1] * 3.0  # behind every query: skipped by the front test
    t, seen = robust_distance(
        caster, outside, centroids, inward, np.arange(len(F)), 3, 0.2 * caster.diagonal
    )
    assert np.all(np.isnan(t)) and np.all(seen == 0)


def _blocked_point_scene(size, blocked_at):
    """A query on the floor of a closed box, and three points of D above it.

    ``near`` (0.042 b away) and ``far`` (0.32 b away) are visible; ``hidden``, straight above
    the query at ``blocked_at * b``, lies behind a small closed cube floating in the box.
    """
    box = trimesh.creation.box(extents=(size, size, size))
    box.apply_translation((0.0, 0.0, size / 2))
    b = float(np.linalg.norm(box.extents))
    floor = np.flatnonzero(np.isclose(box.vertices[box.faces][:, :, 2], 0.0).all(axis=1))
    query_facet = floor[:1]
    query = box.vertices[box.faces[query_facet]].mean(axis=1)
    q = query[0]
    cube = trimesh.creation.box(extents=(0.04 * b,) * 3)
    cube.apply_translation(q + np.array([0.0, 0.0, 0.6 * blocked_at]) * b)
    scene = trimesh.util.concatenate([box, cube])
    V, F = scene.vertices, scene.faces
    near = q + np.array([0.03, 0.0, 0.03]) * b
    hidden = q + np.array([0.0, 0.0, blocked_at]) * b
    far = q + np.array([0.2, 0.0, 0.25]) * b
    return V, F, b, query, query_facet, np.array([near, hidden, far])


@pytest.mark.parametrize("size", [1e-2, 1.0, 1e2])
@pytest.mark.parametrize("blocked_at, stops", [(0.15, False), (0.25, True)])
def test_the_cut_off_acts_at_d_max_in_mesh_units(size, blocked_at, stops):
    # With d_max = 0.2 b, a hidden point 0.25 b away ends the search after the near point;
    # one 0.15 b away does not, and the far point is averaged in (k = 2). A cut-off read in
    # another unit (0.2 b^2, or 0.2 b in local coordinates) puts the boundary elsewhere at
    # some of these scales.
    V, F, b, query, facet, D = _blocked_point_scene(size, blocked_at)
    caster = RayCaster(V, F)
    t, seen = robust_distance(caster, D, query, np.array([[0.0, 0.0, 1.0]]), facet, 2, 0.2 * b)
    near, far = np.linalg.norm(D[[0, 2]] - query, axis=1)
    expected = near if stops else np.sqrt((near**2 + far**2) / 2)
    np.testing.assert_allclose(t, [expected], rtol=1e-12)
    assert seen[0] == (1 if stops else 2)
    sequential, _ = robust_distance_sequential(
        caster, D, query, np.array([[0.0, 0.0, 1.0]]), facet, 2, 0.2 * b
    )
    np.testing.assert_allclose(sequential, [expected], rtol=1e-12)
