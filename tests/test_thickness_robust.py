"""t on analytic shapes, against delta_SDF, and its invariances."""

import importlib

import numpy as np
import pytest
import trimesh

import analytic
import thickness
from generated_shapes import l_bracket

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
    b = analytic.bounding_box_diagonal(V)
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
    return analytic.load_mesh(shared_meshes_folder / name)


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
    b = analytic.bounding_box_diagonal(V)
    seen = {}
    robust_module = importlib.import_module("thickness.robust")  # the package exports the function
    real = robust_module.robust_distance

    def spy(caster, D, Q, N, facets, k, d_max, progress=None):
        seen["d_max"] = d_max
        return real(caster, D, Q, N, facets, k, d_max, progress)

    monkeypatch.setattr(robust_module, "robust_distance", spy)
    thickness.robust(V, F, n_tilde=2e3, d_max=0.15, seed=0)
    assert seen["d_max"] == pytest.approx(0.15 * b, rel=1e-12)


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
    b2 = analytic.bounding_box_diagonal(V) ** 2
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
