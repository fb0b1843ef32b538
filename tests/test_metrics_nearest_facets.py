import numpy as np
import pytest
import trimesh

import analytic
import meshes
from metrics import nearest_facets, robustness


@pytest.fixture(scope="module")
def sphere():
    return analytic.sphere()


def test_identity(sphere):
    V, F = sphere
    mapping = nearest_facets(V, F, V, F)
    assert mapping.dtype == np.int64 and mapping.shape == (len(F),)
    np.testing.assert_array_equal(mapping, np.arange(len(F)))


def test_recovers_a_permutation_of_facets(sphere):
    V, F = sphere
    perm = np.random.default_rng(2).permutation(len(F))
    F2 = np.empty_like(F)
    F2[perm] = F  # reference facet f is facet perm[f] of the copy
    np.testing.assert_array_equal(nearest_facets(V, F, V, F2), perm)


def test_recovers_permutation_of_vertices_and_facets(sphere):
    V, F = sphere
    rng = np.random.default_rng(3)
    vperm = rng.permutation(len(V))
    V2 = np.empty_like(V)
    V2[vperm] = V
    perm = rng.permutation(len(F))
    F2 = np.empty_like(F)
    F2[perm] = vperm[F]
    np.testing.assert_array_equal(nearest_facets(V, F, V2, F2), perm)


def test_perturbed_and_translated_copy(sphere):
    V, F = sphere
    perm = np.random.default_rng(4).permutation(len(F))
    F2 = np.empty_like(F)
    F2[perm] = F
    # small against the facet size (about 0.1 on the 30 x 30 unit sphere)
    V2 = V + np.random.default_rng(5).uniform(-1e-3, 1e-3, V.shape) + [2e-3, -1e-3, 1e-3]
    np.testing.assert_array_equal(nearest_facets(V, F, V2, F2), perm)


def test_coarser_mesh_maps_into_range_and_onto_close_facets(sphere):
    V, F = sphere
    V2, F2 = analytic.sphere(n_lon=10, n_lat=10)
    mapping = nearest_facets(V, F, V2, F2)
    assert mapping.min() >= 0 and mapping.max() < len(F2)
    # every image is a true nearest facet, checked by brute force with trimesh's independent
    # closest-point-on-triangle over all (centroid, coarse facet) pairs
    centroids = V[F].mean(axis=1)
    triangles = V2[F2]
    pairs_t = np.repeat(triangles, len(centroids), axis=0)
    pairs_p = np.tile(centroids, (len(F2), 1))
    closest = trimesh.triangles.closest_point(pairs_t, pairs_p)
    distance = np.linalg.norm(closest - pairs_p, axis=1).reshape(len(F2), len(F))
    np.testing.assert_allclose(
        distance[mapping, np.arange(len(F))], distance.min(axis=0), rtol=0, atol=1e-12
    )
    # and the mapping feeds robustness directly
    result = robustness(np.ones((1, len(F))), np.ones((1, len(F2))), mapping=mapping)
    assert result.global_value == 0.0


def test_point_to_triangle_not_centroid_distance():
    # a large triangle and a small one whose centroid is closer to the query centroid;
    # the query centroid lies on the large triangle, so the large one is nearest
    V = np.array([[0.0, 0.0, 0.0], [0.3, 0.0, 0.0], [0.0, 0.3, 0.0]]) + [9.0, 0.0, 0.0]
    F = np.array([[0, 1, 2]])
    V2 = np.array(
        [
            [0.0, -10.0, 0.0],
            [20.0, 0.0, 0.0],
            [0.0, 10.0, 0.0],
            [9.0, 0.0, 0.5],
            [9.3, 0.0, 0.5],
            [9.0, 0.3, 0.5],
        ]
    )
    F2 = np.array([[0, 1, 2], [3, 4, 5]])
    np.testing.assert_array_equal(nearest_facets(V, F, V2, F2), [0])


def test_bad_mesh_raises_mesh_error(sphere):
    V, F = sphere
    with pytest.raises(meshes.MeshError):
        nearest_facets(V, F, V, F[:, :2])
    with pytest.raises(ValueError):
        nearest_facets(V, F, V, np.zeros((0, 3), dtype=int))
