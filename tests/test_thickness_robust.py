"""t on analytic shapes, against delta_SDF, and its invariances."""

import importlib
import subprocess
import sys

import numpy as np
import pytest
import trimesh
from generated_shapes import l_bracket

import analytic
import meshes
import thickness

SEEDS = range(4)


def _runs(method, V, F, **kwargs):
    return np.array([method(V, F, seed=seed, **kwargs) for seed in SEEDS])


def _global_instability(runs):
    return float(np.mean(runs.std(axis=0) / runs.mean(axis=0)))


@pytest.fixture(scope="module")
def sphere_runs():
    V, F = analytic.sphere()
    return _runs(thickness.robust, V, F), _runs(thickness.sdf, V, F)


@pytest.fixture(scope="module")
def torus_runs():
    V, F = analytic.torus()
    return _runs(thickness.robust, V, F), _runs(thickness.sdf, V, F)


def test_sphere_values_and_instability(sphere_runs):
    t, sdf = sphere_runs
    assert t.shape == sdf.shape == (4, 1740)
    # the coarse sphere's facet normals miss the centre, so t lands some percent below 1
    assert 0.90 < np.median(t) < 1.0
    # the paper reports 0.65; SPEC's statistics give 0.605 to 0.62 on the exact sphere
    assert 0.58 < np.median(sdf) < 0.66
    assert _global_instability(t) < _global_instability(sdf)


def test_torus_values_and_instability(torus_runs):
    t, sdf = torus_runs
    assert abs(np.median(t) - 0.5) < 0.005
    assert 0.44 < np.median(sdf) < 0.49
    assert _global_instability(t) < _global_instability(sdf)
    assert _global_instability(t) < 0.01


def _slab(gap=0.05, edge=0.04):
    box = trimesh.creation.box(extents=(1.0, 1.0, gap))
    V, F = trimesh.remesh.subdivide_to_size(box.vertices, box.faces, max_edge=edge)
    return V, F


def test_between_parallel_planes_t_is_half_the_gap():
    gap = 0.05
    V, F = _slab(gap)
    centroids = V[F].mean(axis=1)
    middle = np.flatnonzero(
        (np.abs(centroids[:, 2]) > 0.49 * gap) & (np.abs(centroids[:, :2]).max(axis=1) < 0.1)
    )
    assert len(middle) > 10
    # at a scale small against the gap (k = 3) the cloud is the mid-plane itself
    t = thickness.robust(V, F, queries=(centroids[middle], middle), k=3, seed=0)
    np.testing.assert_allclose(t, gap / 2, rtol=0.01)
    sdf = thickness.sdf(V, F, seed=0)[middle]
    assert np.all(sdf > 1.2 * gap / 2)  # averaging oblique rays over-estimates


def test_same_seed_same_values_other_seed_other_values():
    V, F = analytic.torus(2.0, 0.5, 20, 12)
    a = thickness.robust(V, F, seed=1, n_tilde=2e4)
    np.testing.assert_array_equal(a, thickness.robust(V, F, seed=1, n_tilde=2e4))
    assert not np.array_equal(a, thickness.robust(V, F, seed=2, n_tilde=2e4))


@pytest.mark.parametrize("method", [thickness.robust, thickness.sdf])
def test_scale_and_translation_equivariance(method):
    V, F = analytic.torus(2.0, 0.5, 24, 16)
    kwargs = {"n_tilde": 2e4} if method is thickness.robust else {}
    reference = method(V, F, seed=3, **kwargs)
    b = meshes.bounding_box_diagonal(V)
    for alpha in (1e-3, 1e3):
        scaled = method(V * alpha, F, seed=3, **kwargs)
        assert abs(np.mean(scaled / (alpha * reference)) - 1.0) <= 1e-4
    shift = 1e4 * b * np.array([1.0, 0.3, -0.7]) / np.linalg.norm([1.0, 0.3, -0.7])
    moved = method(V + shift, F, seed=3, **kwargs)
    assert abs(np.mean(moved / reference) - 1.0) <= 1e-4


@pytest.mark.parametrize("method", [thickness.robust, thickness.sdf])
@pytest.mark.parametrize("alpha", [1e-3, 0.1, 1e3])
def test_scaling_a_symmetric_mesh_scales_every_facet(method, alpha):
    # Facets of this cigar sit at 45 degrees of longitude, where |n_x| = |n_y| to rounding:
    # the random rays' frames must not depend on which of the two a scaling rounds up.
    V, F = analytic.ellipsoid(0.2, 0.2, 1.0, n_lon=20, n_lat=16)
    kwargs = {"n_tilde": 2e4} if method is thickness.robust else {}
    reference = method(V, F, seed=3, **kwargs)
    scaled = method(V * alpha, F, seed=3, **kwargs)
    np.testing.assert_allclose(scaled, alpha * reference, rtol=1e-9)


def _non_convex(name, shared_meshes_folder):
    if name == "l_bracket":  # a CAD part in millimetres: b = 469
        return l_bracket(size=300.0, max_edge=50.0)
    if not shared_meshes_folder.is_dir():
        pytest.skip(f"../shared/meshes not found: no folder {shared_meshes_folder}")
    return meshes.load_mesh(shared_meshes_folder / name)


@pytest.mark.parametrize("alpha", [1e-3, 1e3])
@pytest.mark.parametrize("name", ["l_bracket", "u.off", "wingnut.obj"])
def test_scaling_a_non_convex_mesh_scales_every_facet(name, alpha):
    # On a non-convex mesh hidden half-diameter points end the search at d_max = 0.2 b: a
    # cut-off in the wrong unit (0.2 b^2, or 0.2 at any scale) moves with the scale and
    # changes the facets whose search it ends.
    from conftest import SHARED_MESHES

    V, F = _non_convex(name, SHARED_MESHES)
    reference = thickness.robust(V, F, seed=1, n_tilde=2e4)
    scaled = thickness.robust(V * alpha, F, seed=1, n_tilde=2e4)
    np.testing.assert_allclose(scaled, alpha * reference, rtol=1e-9)


def test_robust_passes_d_max_as_a_length_in_the_mesh_units(monkeypatch):
    V, F = l_bracket(size=300.0, max_edge=100.0)
    b = meshes.bounding_box_diagonal(V)
    seen = {}
    robust_module = importlib.import_module("thickness.estimators.t.robust")
    real = robust_module.robust_distance

    def spy(caster, D, Q, N, facets, k, d_max, reach=None, progress=None):
        seen["d_max"], seen["reach"] = d_max, reach
        return real(caster, D, Q, N, facets, k, d_max, reach, progress)

    monkeypatch.setattr(robust_module, "robust_distance", spy)
    thickness.robust(V, F, n_tilde=2e3, d_max=0.15, seed=0)
    assert seen["d_max"] == pytest.approx(0.15 * b, rel=1e-12)
    # the bounded search reaches at least d_max, and as far as each query's own diameter
    assert np.all(seen["reach"] >= seen["d_max"]) and np.any(seen["reach"] > seen["d_max"])
    thickness.robust(V, F, n_tilde=2e3, d_max=0.15, seed=0, bounded_search=False)
    assert seen["reach"] is None


def test_rotation_changes_values_only_within_the_instability():
    V, F = analytic.torus(2.0, 0.5, 24, 16)
    rotation = trimesh.transformations.rotation_matrix(0.7, [1.0, 2.0, 3.0])[:3, :3]
    reference = thickness.robust(V, F, seed=0, n_tilde=2e4)
    other_seed = thickness.robust(V, F, seed=1, n_tilde=2e4)
    rotated = thickness.robust(V @ rotation.T, F, seed=0, n_tilde=2e4)
    seed_spread = np.mean(np.abs(other_seed - reference) / reference)
    assert np.mean(np.abs(rotated - reference) / reference) < 2.0 * seed_spread


def test_info_reports_the_counts():
    V, F = analytic.sphere()
    t, info = thickness.robust(V, F, return_info=True)
    b2 = meshes.bounding_box_diagonal(V) ** 2
    area = trimesh.Trimesh(V, F).area
    assert info["n"] == round(1e5 * area / b2)
    assert info["k"] == round(info["n"] * 72 / 1740)
    assert info["points"] == info["n"] + 1740 - info["no_hit_samples"]
    assert info["rays"] > 6 * info["points"] + 1740 * info["k"]
    # every front candidate of the sphere is visible: k occlusion queries per facet
    assert info["occlusion_rays"] == 1740 * info["k"]
    assert info["rays"] - info["occlusion_rays"] >= 6 * (info["n"] + 1740)
    assert info["no_hit_samples"] == 0 and info["no_visible_queries"] == 0
    assert info["seconds"] > 0 and t.shape == (1740,)


def test_k_over_n_holds_the_ratio():
    V, F = analytic.sphere(1.0, 12, 10)
    _, info = thickness.robust(V, F, n_tilde=1e4, k_over_n=0.01, return_info=True)
    assert info["k"] == round(0.01 * info["n"])


def test_vertex_normals_bring_t_on_the_sphere_closer_to_one():
    # The facet normals of the paper's sphere miss its centre by up to 0.1 rad, so their
    # half-diameter points scatter and t lands near 0.93; the interpolated vertex normals
    # point at the centre to within 0.004 rad (angle) or 0.018 (area).
    # Measured, n_tilde 5e3, seeds 0 to 2: facet 0.928, vertex 0.9918, area 0.988.
    V, F = analytic.sphere()
    facet = np.median(thickness.robust(V, F, seed=0, n_tilde=5e3))
    vertex, info = thickness.robust(V, F, seed=0, n_tilde=5e3, normals="vertex",
                                    return_info=True)
    area = thickness.robust(V, F, seed=0, n_tilde=5e3, normals="vertex",
                            vertex_weighting="area")
    assert 0.90 < facet < 0.95
    assert 0.985 < np.median(vertex) < 1.0
    assert 0.98 < np.median(area) < np.median(vertex)
    assert 1.0 - np.median(vertex) < 0.25 * (1.0 - facet)
    assert info["normals"] == "vertex" and info["vertex_weighting"] == "angle"
    assert info["normal_fallbacks"] == 0 and info["queries_in_cloud"] is True


@pytest.mark.parametrize("weighting", ["angle", "area"])
def test_vertex_normals_of_a_soup_are_its_facet_normals(weighting):
    import distortions

    V, F = distortions.apply("soup", *analytic.torus(2.0, 0.5, 20, 12), 0.2)
    facet = thickness.robust(V, F, seed=0, n_tilde=2e4)
    vertex = thickness.robust(V, F, seed=0, n_tilde=2e4, normals="vertex",
                              vertex_weighting=weighting)
    np.testing.assert_array_equal(vertex, facet)


def _spy_on_normals(monkeypatch):
    """Record what robust hands to Algorithm 2 and Algorithm 3."""
    robust_module = importlib.import_module("thickness.estimators.t.robust")
    seen = {}
    real_points, real_distance = robust_module.half_diameter_points, robust_module.robust_distance

    def points(caster, P, N, facets, **kwargs):
        seen.update(P=P.copy(), N=N.copy(), facets=facets.copy())
        return real_points(caster, P, N, facets, **kwargs)

    def distance(caster, D, Q, N, facets, k, d_max, reach=None, progress=None):
        seen.update(D=len(D), Q=Q.copy(), NQ=N.copy(), query_facets=facets.copy())
        return real_distance(caster, D, Q, N, facets, k, d_max, reach, progress)

    monkeypatch.setattr(robust_module, "half_diameter_points", points)
    monkeypatch.setattr(robust_module, "robust_distance", distance)
    return seen


def _barycentric(V, F, P, facets):
    corners = V[F[facets]]
    edges = np.stack([corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]], axis=2)
    # normal equations of the 3 x 2 system edges @ uv = P - corner 0
    uv = np.linalg.solve(np.einsum("nji,njk->nik", edges, edges),
                         np.einsum("nji,nj->ni", edges, P - corners[:, 0])[:, :, None])[:, :, 0]
    return np.column_stack([1.0 - uv.sum(axis=1), uv])


@pytest.mark.parametrize("weighting", ["angle", "area"])
def test_the_vertex_normal_of_each_point_is_its_cone_axis_and_its_front_test(monkeypatch,
                                                                             weighting):
    from thickness.estimators.t.point_normals import point_normals
    from thickness.rays.facet_frames import facet_frames

    V, F = analytic.ellipsoid(0.5, 0.8, 1.0, n_lon=12, n_lat=10)
    seen = _spy_on_normals(monkeypatch)
    _, info = thickness.robust(V, F, seed=0, n_tilde=2e3, normals="vertex",
                               vertex_weighting=weighting, return_info=True)
    inward = facet_frames(V, F, meshes.bounding_box_diagonal(V))[1]
    n = info["n"]
    assert len(seen["P"]) == n + len(F)  # samples then the queries (the centroids)
    expected, _ = point_normals(V, F, inward, seen["facets"],
                                _barycentric(V, F, seen["P"], seen["facets"]), weighting)
    np.testing.assert_allclose(seen["N"], expected, atol=1e-12)
    np.testing.assert_array_equal(seen["NQ"], seen["N"][n:])
    np.testing.assert_array_equal(seen["Q"], seen["P"][n:])
    # really not the facet normals: the coarse ellipsoid's differ by up to some degrees
    assert np.abs(seen["N"] - inward[seen["facets"]]).max() > 0.05
    thickness.robust(V, F, seed=0, n_tilde=2e3)
    np.testing.assert_array_equal(seen["N"], inward[seen["facets"]])


def test_given_queries_take_the_vertex_normal_at_their_point(monkeypatch):
    from thickness.estimators.t.point_normals import point_normals
    from thickness.rays.facet_frames import facet_frames

    V, F = analytic.torus(2.0, 0.5, 12, 8)
    rng = np.random.default_rng(5)
    facets = rng.integers(0, len(F), 40)
    weights = rng.dirichlet(np.ones(3), size=40)
    points = np.einsum("ij,ijk->ik", weights, V[F[facets]])
    seen = _spy_on_normals(monkeypatch)
    thickness.robust(V, F, queries=(points, facets), seed=0, n_tilde=2e3, normals="vertex")
    inward = facet_frames(V, F, meshes.bounding_box_diagonal(V))[1]
    expected, _ = point_normals(V, F, inward, facets, weights, "angle")
    np.testing.assert_allclose(seen["NQ"], expected, atol=1e-12)


def test_cancelling_vertex_normals_fall_back_to_the_facet_normal(monkeypatch):
    # a flap of two back-to-back facets inside a sphere: its vertex normals sum to zero
    V, F = analytic.sphere(1.0, 12, 10)
    m = len(V)
    V = np.vstack([V, [[0.1, 0.0, 0.0], [0.4, 0.0, 0.0], [0.1, 0.3, 0.0]]])
    F = np.vstack([F, [[m, m + 1, m + 2], [m, m + 2, m + 1]]])
    seen = _spy_on_normals(monkeypatch)
    _, info = thickness.robust(V, F, seed=0, n_tilde=1e4, normals="vertex", return_info=True)
    on_flap = seen["facets"] >= len(F) - 2
    assert info["normal_fallbacks"] == np.count_nonzero(on_flap) > 2
    from thickness.rays.facet_frames import facet_frames

    inward = facet_frames(V, F, meshes.bounding_box_diagonal(V))[1]
    np.testing.assert_array_equal(seen["N"][on_flap], inward[seen["facets"][on_flap]])


def test_queries_left_out_of_the_cloud(monkeypatch):
    V, F = analytic.sphere(1.0, 12, 10)
    seen = _spy_on_normals(monkeypatch)
    inside, info_in = thickness.robust(V, F, seed=0, n_tilde=1e4, return_info=True)
    assert len(seen["P"]) == info_in["n"] + len(F)
    outside, info = thickness.robust(V, F, seed=0, n_tilde=1e4, queries_in_cloud=False,
                                     return_info=True)
    assert len(seen["P"]) == info["n"] and seen["D"] == info["points"]
    assert info["points"] == info["n"] - info["no_hit_samples"]
    assert info["queries_in_cloud"] is False and info["queries"] == len(F)
    assert info["n"] == info_in["n"] and info["k"] == info_in["k"]
    assert info["rays"] < info_in["rays"]
    assert not np.allclose(outside, inside, rtol=1e-6)
    # both clouds are the sphere's centre region: t stays in the same few percent
    assert abs(np.median(outside) / np.median(inside) - 1.0) < 0.02


@pytest.fixture(scope="module")
def torus_with_vertex_normals():
    V, F = analytic.torus(2.0, 0.5, 24, 16)
    return V, F, thickness.robust(V, F, seed=3, n_tilde=2e4, normals="vertex")


@pytest.mark.parametrize("alpha", [1e-3, 1e3])
def test_scaling_with_vertex_normals_scales_every_facet(torus_with_vertex_normals, alpha):
    V, F, reference = torus_with_vertex_normals
    scaled = thickness.robust(V * alpha, F, seed=3, n_tilde=2e4, normals="vertex")
    np.testing.assert_allclose(scaled, alpha * reference, rtol=1e-9)


def test_the_defaults_are_facet_normals_with_the_queries_in_the_cloud():
    V, F = analytic.torus(2.0, 0.5, 12, 8)
    default, info = thickness.robust(V, F, seed=0, n_tilde=2e3, return_info=True)
    # the weighting only matters with vertex normals
    explicit = thickness.robust(V, F, seed=0, n_tilde=2e3, normals="facet",
                                vertex_weighting="area", queries_in_cloud=True)
    np.testing.assert_array_equal(explicit, default)
    assert info["normals"] == "facet" and info["vertex_weighting"] is None
    assert info["queries_in_cloud"] is True and info["normal_fallbacks"] == 0


@pytest.mark.parametrize(
    "option, message",
    [
        ({"normals": "x"}, "normals must be 'facet' or 'vertex', got 'x'"),
        ({"normals": None}, "normals must be 'facet' or 'vertex', got None"),
        ({"vertex_weighting": "uniform"}, "vertex_weighting must be 'angle' or 'area', got"),
        ({"vertex_weighting": ["angle"]}, "vertex_weighting must be 'angle' or 'area', got"),
        ({"queries_in_cloud": 1}, "queries_in_cloud must be True or False, got 1"),
        ({"queries_in_cloud": "no"}, "queries_in_cloud must be True or False, got 'no'"),
    ],
)
def test_bad_normal_and_cloud_options_raise(option, message):
    V, F = analytic.sphere(1.0, 6, 4)
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace("[", r"\[")):
        thickness.robust(V, F, n_tilde=1e3, **option)


def test_a_segment_grazing_its_own_facet_is_not_declared_clear(shared_meshes):
    # Lion pose 2, seed 0: facet 1874 (a sliver folded onto its neighbour) has no point of
    # its own. The literal Algorithm 3 found one "visible" point 0.33 b away through a
    # segment 0.06 degrees above the facet that crosses facet 293: after 4 own-facet re-casts
    # the ray caster gave up and called it clear (t = 0.658). With enough re-casts it is
    # occluded and the facet sees nothing.
    V, F = meshes.load_mesh(shared_meshes / "lion_pose2.obj")
    t, info = thickness.robust(V, F, seed=0, bounded_search=False, return_info=True)
    assert np.isnan(t[1874]) and info["no_visible_queries"] == 1


def test_a_workflow_job_computing_t_never_imports_the_progress_bars_library():
    # tqdm is imported to show a bar only: 0.05 s of CPU in each job, which shows none
    code = ("import sys, analytic, thickness.steps.estimate_runs; "
            "from thickness import estimators; "
            "t = estimators.estimator('t').estimate(*analytic.sphere(1.0, 6, 4), n_tilde=1e3); "
            "print(int(t.size > 0), int('tqdm' in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True)
    assert done.stdout.split() == ["1", "0"]
