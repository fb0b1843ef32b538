"""Segmentation from thickness: each step against hand-computed values, the graph cut against
exhaustive search, and whole segmentations whose answer is known."""

import itertools
import math

import numpy as np
import pytest

import analytic
import meshes
import segmentation
from segmentation.smoothness_weights import dihedral_angles

THICK, THIN = 1.0, 0.2  # half-thicknesses (radii) of the two slabs
LAMBDA_SCALE = 100 * 0.26  # CGAL's multiplier times the default lambda


def two_slabs(subdivisions=2):
    """A watertight union of a 2 x 2 x 2 box and a 4 x 1.6 x 0.4 slab on its x = 2 face.

    Returns V, F and the part of each facet: 0 on the box (radius 1), 1 on the slab (0.2).
    """
    import manifold3d
    import trimesh

    box = manifold3d.Manifold.cube([2.0, 2.0, 2.0])
    slab = manifold3d.Manifold.cube([4.0, 1.6, 2 * THIN]).translate([2.0, 0.2, 0.8])
    mesh = (box + slab).to_mesh()
    V = np.asarray(mesh.vert_properties, dtype=np.float64)[:, :3]
    F = np.asarray(mesh.tri_verts, dtype=np.int64)
    for _ in range(subdivisions):
        V, F = trimesh.remesh.subdivide(V, F)
    part = (V[F].mean(axis=1)[:, 0] > 2.0 + 1e-6).astype(np.int64)
    return V, F, part


@pytest.fixture(scope="module")
def slabs():
    return two_slabs()


def _two_facets(bend_degrees, concave):
    """Two unit facets on the edge (0, 0, 0)-(1, 0, 0), their normals ``bend_degrees`` apart."""
    beta = math.radians(bend_degrees)
    lift = math.sin(beta) if concave else -math.sin(beta)
    V = np.array([[0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -math.cos(beta), lift]], dtype=float)
    F = np.array([[0, 1, 2], [1, 0, 3]])
    return V, F


# --- the two slabs: the answer is known ---------------------------------------------------


def test_two_slabs_with_their_exact_radii_give_exactly_the_two_slabs(slabs):
    V, F, part = slabs
    assert meshes.is_closed(F) and len(F) > 400
    values = np.where(part == 1, THIN, THICK)
    segments, clusters = segmentation.segment_by_thickness(V, F, values)
    # segments are numbered thinnest first: the slab is 0, the box 1
    np.testing.assert_array_equal(segments, 1 - part)
    np.testing.assert_array_equal(clusters, 1 - part)  # two distinct values: two clusters


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_two_noisy_slabs_with_five_clusters_still_give_the_two_slabs(slabs, seed):
    # 3% noise lets the mixture split each slab into several clusters; the dihedral term
    # (flat edges cost ~317, the concave junction ~18) must merge them back, once the graph cut
    # runs to convergence (CGAL 5.5's single move, graph_cut="cgal", does not: it only
    # expands the thinnest cluster)
    V, F, part = slabs
    rng = np.random.default_rng(seed)
    values = np.where(part == 1, THIN, THICK) * (1 + 0.03 * rng.standard_normal(len(F)))
    probabilities, _ = segmentation.soft_clustering(
        segmentation.log_normalize(values), 5, seed=seed
    )
    assert len(np.unique(np.argmax(probabilities, axis=1))) > 2  # the mixture alone splits
    segments, _ = segmentation.segment_by_thickness(V, F, values, seed=seed,
                                                    graph_cut="converged")
    np.testing.assert_array_equal(segments, 1 - part)


def test_facets_without_a_value_are_filled_from_their_neighbours(slabs):
    V, F, part = slabs
    values = np.where(part == 1, THIN, THICK)
    values[np.random.default_rng(0).choice(len(F), 40, replace=False)] = np.nan
    # the filled values are new distinct values, clusters of their own until the cut (run to
    # convergence) merges them
    segments, _ = segmentation.segment_by_thickness(V, F, values, graph_cut="converged")
    np.testing.assert_array_equal(segments, 1 - part)


def test_without_smoothing_the_clusters_are_the_mixture_s_own_labels(slabs):
    V, F, part = slabs
    values = np.where(part == 1, THIN, THICK) * (1 + 0.03 * np.random.default_rng(0)
                                                 .standard_normal(len(F)))
    probabilities, _ = segmentation.soft_clustering(segmentation.log_normalize(values), 5,
                                                    seed=0)
    _, clusters = segmentation.segment_by_thickness(V, F, values, smoothing_lambda=0.0)
    np.testing.assert_array_equal(clusters, np.argmax(probabilities, axis=1))


def test_the_same_seed_gives_the_same_labels():
    # a weak smoothing term leaves several segments, which the k-means++ draws move around
    V, F = analytic.ellipsoid(0.4, 0.7, 1.0, 40, 30)
    values = analytic.facet_truth("ellipsoid", V, F, a=0.4, b=0.7, c=1.0)
    values = values * (1 + 0.05 * np.random.default_rng(0).standard_normal(len(F)))
    runs = [segmentation.segment_by_thickness(V, F, values, smoothing_lambda=0.05, seed=seed)
            for seed in (1, 1, 2)]
    for a, b in zip(runs[0], runs[1]):
        np.testing.assert_array_equal(a, b)
    assert runs[0][0].max() >= 2  # a real segmentation, not one segment
    assert not np.array_equal(runs[0][0], runs[2][0])  # the seed is what makes them equal


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"values": np.ones(5)}, "one value per facet"),
        ({"values": "inf"}, "finite or NaN"),
        ({"values": "negative"}, ">= 0"),
        ({"values": "nan"}, "every value is NaN"),
        ({"clusters": 0}, "clusters must be an integer >= 1"),
        ({"clusters": 2.5}, "clusters must be an integer >= 1"),
        ({"smoothing_lambda": -0.1}, "smoothing_lambda must be a finite number >= 0"),
        ({"graph_cut": "boost"}, "graph_cut must be 'cgal' or 'converged'"),
        ({"seed": 0.5}, "seed must be an integer"),
    ],
)
def test_bad_arguments_are_refused_with_a_clear_error(kwargs, message):
    V, F = analytic.sphere(1.0, 8, 6)
    values = np.ones(len(F))
    special = kwargs.pop("values", None)
    if isinstance(special, np.ndarray):
        values = special
    elif special == "inf":
        values[3] = np.inf
    elif special == "negative":
        values[3] = -1.0
    elif special == "nan":
        values[:] = np.nan
    with pytest.raises(ValueError, match=message):
        segmentation.segment_by_thickness(V, F, values, **kwargs)


def test_the_articulated_figure_s_exact_thickness_recovers_its_parts():
    # measured at the default resolution (22,490 facets, 18.5% of them NaN near the joints),
    # with CGAL's own k-means++ draws: 26 segments, Rand index 0.9837 against the 12 capsules
    # (CGAL's segmentation_from_sdf_values on the same filled values gives the very same
    # segments, tests/test_segmentation_cgal.py); run to convergence, the cut gives 8 segments,
    # 0.9849. Either way adjacent capsules of one radius share a segment (8 distinct majority
    # segments for 12 parts). One segment has a Rand index of 0.31; NaN facets given the
    # minimum (CGAL's one-pass fill alone) 0.72 (measured with the earlier seeding).
    from analytic.articulated_figure import articulated_figure
    from analytic.articulated_figure_parts import articulated_figure_parts
    from analytic.articulated_figure_thickness import articulated_figure_thickness

    V, F = articulated_figure()
    centroids = V[F].mean(axis=1)
    parts = articulated_figure_parts(centroids)
    exact, _ = articulated_figure_thickness(centroids)
    assert 0.1 < np.mean(np.isnan(exact)) < 0.5  # the fill is exercised
    for graph_cut, count in (("cgal", 26), ("converged", 8)):
        segments, _ = segmentation.segment_by_thickness(V, F, exact, graph_cut=graph_cut)
        assert segments.max() + 1 == count
        assert segmentation.rand_index(segments, parts) > 0.98


# --- the steps, against hand-computed numbers ---------------------------------------------


def test_log_normalisation_is_cgal_s_with_alpha_5():
    got = segmentation.log_normalize([3.0, 1.0, 2.0, 5.0])
    # linear: (0.5, 0, 0.25, 1); then log(5 x + 1) / log 6
    expected = [math.log(3.5) / math.log(6), 0.0, math.log(2.25) / math.log(6), 1.0]
    np.testing.assert_allclose(got, expected, rtol=1e-15, atol=0)
    np.testing.assert_array_equal(segmentation.log_normalize([2.0, 2.0]), [0.0, 0.0])


def test_missing_values_are_filled_inward_then_with_the_minimum():
    # a chain 0-1-2-3-4 with its middle missing, and facet 5 with no neighbour at all
    pairs = np.array([[0, 1], [1, 2], [2, 3], [3, 4]])
    values = np.array([1.0, np.nan, np.nan, np.nan, 5.0, np.nan])
    filled = segmentation.fill_missing_values(values, pairs)
    np.testing.assert_array_equal(filled, [1.0, 1.0, 3.0, 5.0, 5.0, 1.0])


def test_interior_edges_of_two_facets_give_cgal_s_corner_order():
    V, F = _two_facets(60, concave=True)
    pairs, corners = segmentation.interior_edges(V, F)
    np.testing.assert_array_equal(pairs, [[0, 1]])
    np.testing.assert_array_equal(corners, [[0, 1, 2, 3]])  # a -> b as facet 0 runs, c, d
    # the same facets with every vertex repeated per facet, as an STL file has them
    pairs, corners = segmentation.interior_edges(V[F].reshape(-1, 3), np.arange(6).reshape(2, 3))
    np.testing.assert_array_equal(pairs, [[0, 1]])
    np.testing.assert_array_equal(corners, [[0, 1, 2, 5]])


def test_dihedral_angles_match_cgal_s_own_test_table():
    # CGAL's test of approximate_dihedral_angle: a, b = (0,0,0), (0,-1,0), c = (1,0,0)
    table = {(1, 0, 0): 0, (1, 0, 1): 45, (0, 0, 1): 90, (-1, 0, 1): 135, (-1, 0, 0): 180,
             (-1, 0, -1): -135, (0, 0, -1): -90, (1, 0, -1): -45}
    V = np.array([[0, 0, 0], [0, -1, 0], [1, 0, 0]] + [list(p) for p in table], dtype=float)
    corners = np.array([[0, 1, 2, 3 + i] for i in range(len(table))])
    np.testing.assert_allclose(dihedral_angles(V, corners), list(table.values()), atol=1e-12)


@pytest.mark.parametrize(
    "bend, concave, angle",
    [
        (60, True, 60 / 180),  # concave: the angle between the normals over pi
        (90, True, 90 / 180),
        (60, False, 0.08 * 60 / 180),  # convex: scaled by CGAL's 0.08
        (90, False, 0.08 * 90 / 180),
        (0, True, 5e-6),  # flat: floored
    ],
)
def test_smoothness_weight_of_a_two_facet_edge(bend, concave, angle):
    V, F = _two_facets(bend, concave)
    _, corners = segmentation.interior_edges(V, F)
    weights = segmentation.smoothness_weights(V, corners, 0.26)
    np.testing.assert_allclose(weights, [LAMBDA_SCALE * -math.log(angle)], rtol=1e-9)
    doubled = segmentation.smoothness_weights(V, corners, 0.52)
    np.testing.assert_allclose(doubled, 2 * weights, rtol=1e-15)


def test_data_costs_are_negative_logs_with_cgal_s_floors():
    probabilities = np.array([[1.0, 0.0], [0.5, 0.5], [1e-7, 1 - 1e-7]])
    costs = segmentation.data_costs(probabilities)
    floor = -math.log(5e-6)
    expected = [[np.finfo(float).eps, floor], [math.log(2), math.log(2)],
                [floor, -math.log(1 - 1e-7)]]
    np.testing.assert_allclose(costs, expected, rtol=1e-12, atol=0)


def test_energy_of_a_two_facet_mesh():
    V, F = _two_facets(60, concave=True)
    pairs, corners = segmentation.interior_edges(V, F)
    weights = segmentation.smoothness_weights(V, corners)
    costs = segmentation.data_costs(np.array([[0.9, 0.1], [0.2, 0.8]]))
    apart = segmentation.labeling_energy([0, 1], costs, pairs, weights)
    together = segmentation.labeling_energy([0, 0], costs, pairs, weights)
    assert apart == pytest.approx(-math.log(0.9) - math.log(0.8) + LAMBDA_SCALE * math.log(3))
    assert together == pytest.approx(-math.log(0.9) - math.log(0.2))
    # the crease costs 28.6, more than the 1.39 that facet 1 saves apart: the cut joins them
    labels = segmentation.alpha_expansion(costs, pairs, weights, [0, 1])
    np.testing.assert_array_equal(labels, [0, 0])


def test_soft_clustering_recovers_separated_components():
    rng = np.random.default_rng(0)
    centres = np.array([0.1, 0.45, 0.8])
    x = np.concatenate([c + 0.02 * rng.standard_normal(300) for c in centres])
    probabilities, means = segmentation.soft_clustering(x, 3, seed=0)
    np.testing.assert_allclose(means, centres, atol=0.005)
    np.testing.assert_allclose(probabilities.sum(axis=1), 1.0, rtol=1e-12)
    np.testing.assert_array_equal(np.argmax(probabilities, axis=1), np.repeat([0, 1, 2], 300))
    # fewer distinct values than clusters: one component per value
    probabilities, means = segmentation.soft_clustering(np.array([0.0, 1.0, 1.0, 0.0]), 5)
    np.testing.assert_array_equal(means, [0.0, 1.0])
    np.testing.assert_allclose(probabilities, [[1, 0], [0, 1], [0, 1], [1, 0]], atol=1e-12)


def test_connected_segments_split_a_cluster_and_order_by_thickness():
    pairs = np.array([[0, 1], [1, 2], [2, 3], [3, 4]])
    clusters = np.array([0, 0, 1, 0, 0])  # cluster 0 in two pieces
    values = np.array([5.0, 5.0, 1.0, 3.0, 3.0])
    segments = segmentation.connected_segments(clusters, pairs, values)
    np.testing.assert_array_equal(segments, [2, 2, 0, 1, 1])


# --- alpha expansion against exhaustive search --------------------------------------------


def _bipyramid():
    """A pentagonal bipyramid: 10 facets, 15 interior edges."""
    ring = [[math.cos(2 * math.pi * i / 5), math.sin(2 * math.pi * i / 5), 0] for i in range(5)]
    V = np.array(ring + [[0, 0, 1], [0, 0, -1]], dtype=float)
    F = [[i, (i + 1) % 5, 5] for i in range(5)] + [[(i + 1) % 5, i, 6] for i in range(5)]
    return V, np.array(F)


def _exhaustive_minimum(costs, pairs, weights):
    nf, k = costs.shape
    labelings = np.array(list(itertools.product(range(k), repeat=nf)))
    data = costs[np.arange(nf), labelings].sum(axis=1)
    cut = labelings[:, pairs[:, 0]] != labelings[:, pairs[:, 1]]
    return float(np.min(data + cut @ weights))


@pytest.mark.parametrize("k", [2, 3])
def test_alpha_expansion_against_every_labelling(k):
    V, F = _bipyramid()
    pairs, _ = segmentation.interior_edges(V, F)
    assert pairs.shape == (15, 2)
    rng = np.random.default_rng(k)
    smoothing_matters = exact = 0
    trials = 20
    for _ in range(trials):
        costs = rng.uniform(0, 1, (len(F), k))
        weights = rng.uniform(0, 0.6, len(pairs))
        start = np.argmin(costs, axis=1)
        labels = segmentation.alpha_expansion(costs, pairs, weights, start)
        energy = segmentation.labeling_energy(labels, costs, pairs, weights)
        best = _exhaustive_minimum(costs, pairs, weights)
        smoothing_matters += segmentation.labeling_energy(start, costs, pairs, weights) > best
        assert best - 1e-12 <= energy <= 2 * best  # the Potts bound of Boykov et al.
        exact += math.isclose(energy, best, rel_tol=1e-12)
        if k == 2:
            assert energy == pytest.approx(best, rel=1e-12)  # binary: exact when converged
    assert smoothing_matters >= trials // 2  # the instances are not solved by the data alone
    if k == 3:
        assert exact >= trials - 2  # on these instances it is (almost) always the minimum


def test_the_k_means_plus_plus_draws_are_cgal_s_rand48():
    # boost::rand48 seeded as CGAL::Random(1340818006) seeds it: the first 31-bit outputs
    # after the constructor's draw, from the recurrence x <- (0x5DEECE66D x + 11) mod 2^48
    from segmentation.soft_clustering import CGAL_SEED, _CgalRandom

    rng = _CgalRandom(CGAL_SEED)
    x = ((CGAL_SEED << 16) | 0x330E)
    expected = []
    for _ in range(4):
        x = (0x5DEECE66D * x + 11) % 2**48
        expected.append(x >> 17)
    assert expected[0] // 2**16 < 2**15  # the constructor's get_int(0, 1 << 15)
    assert rng.index(1000) == expected[1] // (2**31 // 1000)
    assert rng.real(2.0) == expected[2] / 2**31 * 2.0
