"""The batched robust distance equals the sequential Algorithm 3, and the half-diameter
points the sequential rounds of Algorithm 2."""

import numpy as np
import pytest
import trimesh
from sequential_reference import half_diameter_points_sequential, robust_distance_sequential

import analytic
import meshes
from thickness.estimators.t.half_diameter_points import half_diameter_points
from thickness.estimators.t.robust_distance import robust_distance
from thickness.rays.facet_frames import facet_frames
from thickness.rays.ray_caster import RayCaster


def _cloud(V, F, samples, seed):
    rng = np.random.default_rng(seed)
    caster = RayCaster(V, F)
    centroids, inward, areas, _ = facet_frames(V, F, caster.diagonal)
    facets = rng.choice(len(F), size=samples, p=areas / areas.sum())
    points = np.vstack([centroids[facets], centroids])
    all_facets = np.concatenate([facets, np.arange(len(F))])
    D, diameter = half_diameter_points(
        caster, points, inward[all_facets], all_facets,
        rays=5, cone_angle=25.0, step=2.0, tau=0.8, iterations=10, rng=rng,
    )
    caster.own_diameter = diameter[samples:]  # l_B of each centroid's own sample
    return caster, D[~np.isnan(D[:, 0])], centroids, inward


def _reach(caster, queries, cut_off):
    """The reach thickness.robust passes: max(d_max, l_B), d_max where l_B is infinite."""
    own = caster.own_diameter[queries]
    return np.where(np.isfinite(own), np.maximum(cut_off, own), cut_off)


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
    # with the reach of thickness.robust (every query has its own point): the same values
    reach = _reach(caster, queries, cut_off)
    for function in (robust_distance, robust_distance_sequential):
        bounded, bounded_seen = function(caster, D, centroids[queries], inward[queries],
                                         queries, k, cut_off, reach)
        np.testing.assert_array_equal(bounded_seen, expected_seen)
        np.testing.assert_allclose(bounded, expected, rtol=1e-12)
    assert np.all(seen >= 1)
    if k == 5000:  # more than there are points: every visible point is used
        assert np.all(seen < len(D))


def test_batched_equals_sequential_on_the_u_part(shared_meshes):
    V, F = meshes.load_mesh(shared_meshes / "u.off")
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


def _top_facet(mesh, height, x_sign):
    """The facet on the plane z = ``height`` of ``mesh`` whose centroid has x of ``x_sign``."""
    corners = mesh.vertices[mesh.faces]
    on_top = np.isclose(corners[:, :, 2], height).all(axis=1)
    centroids = corners.mean(axis=1)
    facet = np.flatnonzero(on_top & (np.sign(centroids[:, 0]) == x_sign))[:1]
    return facet, centroids[facet]


def _hidden_cloud_scene(size, covered):
    """A query on the top of a floor slab, 400 points of D all hidden from it by a wall slab.

    ``covered``: the wall lies over the query, so its normal ray (+z) hits the wall at
    0.05 size, less than d_max. Otherwise the wall is off to the +x side and the normal ray
    hits nothing (like a facet folded back, its inward side outside the solid). Either way
    its own point would lie within d_max, or it has none: its reach is d_max. The points lie 0.15 to 1.0 size away, in a cone that the wall
    covers: some within d_max (about 0.28 size), most beyond.
    """
    floor = trimesh.creation.box(extents=(size, size, 0.02 * size))
    floor.apply_translation((0.0, 0.0, -0.01 * size))
    facet, query = _top_facet(floor, 0.0, -1.0)
    q = query[0]
    wall = trimesh.creation.box(extents=(0.6 * size, 0.6 * size, 0.02 * size))
    wall.apply_translation(q + np.array([0.0 if covered else 0.32, 0.0, 0.06]) * size)
    scene = trimesh.util.concatenate([floor, wall])
    rng = np.random.default_rng(7)
    low, high = (0.0, 30.0) if covered else (45.0, 60.0)
    theta = np.radians(rng.uniform(low, high, 400))
    phi = rng.uniform(-0.05, 0.05, 400)
    r = rng.uniform(0.15, 1.0, 400) * size
    directions = np.column_stack(
        [np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)]
    )
    return scene.vertices, scene.faces, query, facet, q + r[:, None] * directions


@pytest.mark.parametrize("size", [1e-2, 1.0, 1e2])
@pytest.mark.parametrize("covered", [True, False])
def test_a_query_that_sees_nothing_stops_at_its_bound(size, covered):
    # The paper's loop (no cut-off while j = 0) casts one occlusion ray per point of D here;
    # the reach ends the search at the first point farther than d_max, after exactly the
    # front points closer than it, and the query gets NaN.
    V, F, query, facet, D = _hidden_cloud_scene(size, covered)
    caster = RayCaster(V, F)
    normal = np.array([[0.0, 0.0, 1.0]])
    offsets = caster.local(D) - caster.local(query)
    assert not caster.segments_clear_local(np.repeat(caster.local(query), len(D), 0), offsets).any()
    normal_hit, _ = caster.first_hit(query, normal, facet)
    assert np.isfinite(normal_hit[0]) == covered
    d_max = 0.2 * caster.diagonal
    within = int(np.count_nonzero(np.linalg.norm(D - query, axis=1) < d_max))
    assert 20 <= within <= len(D) // 4
    for k in (1, 3, 1000):
        before = caster.occlusion_rays
        for function in (robust_distance, robust_distance_sequential):
            before = caster.occlusion_rays
            t, seen = function(caster, D, query, normal, facet, k, d_max, [d_max])
            assert np.isnan(t[0]) and seen[0] == 0
            assert caster.occlusion_rays - before == within
    # without a reach, the paper's loop: one occlusion ray per point
    before = caster.occlusion_rays
    t, _ = robust_distance(caster, D, query, normal, facet, 3, d_max)
    assert np.isnan(t[0]) and caster.occlusion_rays - before == len(D)


def _own_point_beyond_d_max_scene():
    """A query on the floor of a closed unit box, whose first visible point is beyond d_max.

    Its normal ray hits the ceiling at L = 1: its own point would lie at L / 2, and its reach
    is L. Before its visible points come 50
    points hidden behind a wall, 0.36 to 0.45 away, beyond d_max = 0.2 sqrt(3) = 0.346 (an
    invisible point beyond d_max ends the paper's search only once j != 0); then, visible, a
    point on the normal at L / 2 (where the query's own half-diameter point would be), two at
    0.59 and 0.68, and one at 1.04, beyond B.
    """
    box = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
    box.apply_translation((0.0, 0.0, 0.5))
    facet, query = _top_facet(box, 0.0, -1.0)
    q = query[0]
    wall = trimesh.creation.box(extents=(0.38, 0.2, 0.02))
    wall.apply_translation(q + np.array([0.21, 0.0, 0.06]))
    scene = trimesh.util.concatenate([box, wall])
    rng = np.random.default_rng(11)
    theta = np.radians(rng.uniform(45.0, 60.0, 50))
    r = rng.uniform(0.36, 0.45, 50)
    hidden = q + r[:, None] * np.column_stack([np.sin(theta), np.zeros(50), np.cos(theta)])
    away = -np.sign(q[1])  # towards the far side of the box in y
    visible = q + np.array(
        [[0, 0, 0.5], [-0.2, -0.1, 0.55], [-0.25, -0.2, 0.6], [-0.3, 0.6 * away, 0.8]]
    )
    return scene.vertices, scene.faces, query, facet, hidden, visible


def test_a_first_visible_point_within_the_bound_keeps_its_exact_value():
    # d_max is dropped until the first visible point, as in the paper, as far as the reach L:
    # the query keeps the value of the unbounded loop, the point beyond L included (k = 4). A
    # bound of d_max alone (or a cut at an invisible point beyond d_max while j = 0) gives
    # NaN; a bound applied after j != 0 drops the farthest point.
    V, F, query, facet, hidden, visible = _own_point_beyond_d_max_scene()
    caster = RayCaster(V, F)
    normal = np.array([[0.0, 0.0, 1.0]])
    q = caster.local(query)
    clear = caster.segments_clear_local(
        np.repeat(q, 54, 0), caster.local(np.vstack([hidden, visible])) - q, np.repeat(facet, 54)
    )
    assert not clear[:50].any() and clear[50:].all()
    d_max = 0.2 * caster.diagonal
    distances = np.linalg.norm(np.vstack([hidden, visible]) - query, axis=1)
    assert d_max < distances[:50].min() and distances[:50].max() < distances[50:].min()
    assert distances[-1] > 1.0
    D = np.vstack([visible[::-1], hidden])  # the order of D does not matter
    expected = np.sqrt(np.mean(distances[50:] ** 2))
    for function in (robust_distance, robust_distance_sequential):
        t, seen = function(caster, D, query, normal, facet, 4, d_max, [1.0])
        np.testing.assert_allclose(t, [expected], rtol=1e-12)
        assert seen[0] == 4
        t, _ = function(caster, D, query, normal, facet, 4, d_max, [d_max])  # too short a reach
        assert np.isnan(t[0])


@pytest.mark.parametrize("coherent", [True, False])
@pytest.mark.parametrize("name", ["torus", "noisy_torus"])
def test_half_diameter_points_equal_the_sequential_rounds_to_the_bit(name, coherent):
    # the cones are cast from samples laid out in Morton order while the draws go to the
    # active samples in index order: any mix-up of rows moves some sample's diameter
    from distortions import noise

    V, F = analytic.torus(2.0, 0.5, 40, 20)
    if name == "noisy_torus":
        V, F = noise.apply(V, F, 0.02, np.random.default_rng(3))
    rng = np.random.default_rng(5)
    with RayCaster(V, F, coherent=coherent) as caster:
        centroids, inward, _, _ = facet_frames(V, F, caster.diagonal)
        facets = rng.permutation(np.repeat(np.arange(len(F)), 3))
        points = centroids[facets]
        settings = {"rays": 5, "cone_angle": 25.0, "step": 2.0, "tau": 0.02, "iterations": 10}
        cast = []
        cone_minimum = caster.cone_minimum_local

        def counting(*arguments, **keywords):
            cast.append(len(arguments[6]))
            return cone_minimum(*arguments, **keywords)

        caster.cone_minimum_local = counting
        got = half_diameter_points(caster, points, inward[facets], facets,
                                   rng=np.random.default_rng(9), **settings)
        expected = half_diameter_points_sequential(caster, points, inward[facets], facets,
                                                   rng=np.random.default_rng(9), **settings)
    # tau = 0.02 stops some cones early, so the later rounds cast a subset of the samples
    assert cast[0] == cast[1] == len(points) and 0 < cast[-1] < cast[2] < len(points)
    np.testing.assert_array_equal(got[1], expected[1])
    np.testing.assert_array_equal(got[0], expected[0])
