"""The compiled core against the numpy implementation it replaced and against the definitions.

``tests/data/numpy_path_seed0.npz`` holds the results of the numpy implementation (commit
941a7e7, the last before the core) at seed 0 on four meshes; the core must give the same
arrays: within 1e-14 relative for delta_SDF, whose smoothing weights numpy's own AVX-512
``exp`` computed and the core computes with the C library's (the two differ in the last bit
for some arguments; δ_SDF before smoothing is bitwise numpy's, ``test_thickness_sdf``), and
within 1e-12 relative for t, whose sum of squared distances the numpy path added up block by
block (pairwise) and the core adds up point by point. The
cone rays the core builds from numpy's draws give, bit for bit, the first hits of numpy's own
directions, so the half-diameter cloud is numpy's too.
"""

import importlib.machinery
import importlib.metadata
import importlib.util
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from sequential_reference import robust_distance_sequential

import analytic
from distortions import noise, soup
from meshes.load_mesh import load_mesh
from thickness import _core, robust, sdf
from thickness.estimators.t.robust_distance import robust_distance
from thickness.rays import embree_library
from thickness.rays.ray_caster import RayCaster

FIXTURE = Path(__file__).parent / "data" / "numpy_path_seed0.npz"


def _mesh(name, shared_meshes=None):
    V, F = analytic.torus()
    if name == "torus":
        return V, F
    if name == "noisy_torus":
        return noise.apply(V, F, 0.01, np.random.default_rng(7))
    if name == "soup_torus":
        return soup.apply(V, F, 0.1, np.random.default_rng(7))
    return load_mesh(shared_meshes / "u.off")


@pytest.fixture(scope="module")
def numpy_path():
    return np.load(FIXTURE)


@pytest.mark.parametrize("name", ["torus", "noisy_torus", "soup_torus", "u_part"])
def test_the_core_gives_the_numpy_paths_arrays(name, numpy_path, request):
    shared = request.getfixturevalue("shared_meshes") if name == "u_part" else None
    V, F = _mesh(name, shared)
    expected = {key.split("/")[1]: numpy_path[key] for key in numpy_path if key.startswith(name + "/")}
    got = {
        "t": robust(V, F, n_tilde=2e4, seed=0),
        "t_vertex": robust(V, F, n_tilde=2e4, seed=1, normals="vertex", queries_in_cloud=False),
        "sdf": sdf(V, F, seed=0),
    }
    np.testing.assert_allclose(got["sdf"], expected["sdf"], rtol=1e-14, atol=0)
    for key in ("t", "t_vertex"):
        np.testing.assert_array_equal(np.isnan(got[key]), np.isnan(expected[key]))
        np.testing.assert_allclose(got[key], expected[key], rtol=1e-12, atol=0)


@pytest.mark.parametrize("rays", [5, 16, 23])
@pytest.mark.parametrize("name", ["torus", "noisy_torus"])
def test_cone_rays_built_in_the_core_are_numpys_to_the_bit(name, rays):
    # the core builds each cone ray from the draws; one ulp off in a direction moves the
    # plane distance of its hit, so equal minima mean equal directions. It casts them 16 to a
    # packet across cones (5 rays: a packet holds parts of four cones; 23: a cone spans two),
    # and every ray must give its single ray's first hit, which first_hit_local casts.
    from thickness.rays.cone_directions import cone_draws, directions_from_draws
    from thickness.rays.facet_frames import facet_frames, tangent_frames

    V, F = _mesh(name)
    rng = np.random.default_rng(11)
    with RayCaster(V, F) as caster:
        centroids, inward, _, _ = facet_frames(V, F, caster.diagonal)
        origins = caster.local(centroids)
        frames = tangent_frames(inward)
        facets = np.arange(len(F))
        lam, theta = cone_draws(len(F), rays, 25.0, rng)
        got = caster.cone_minimum_local(origins, inward, frames, lam, theta, facets)
        directions = directions_from_draws(inward, frames, lam, theta)
        lengths, _ = caster.first_hit_local(
            np.repeat(origins, rays, axis=0), directions.reshape(-1, 3), np.repeat(facets, rays)
        )
    expected = lengths.reshape(-1, rays).min(axis=1)
    assert np.isfinite(expected).mean() > 0.99
    np.testing.assert_array_equal(got, expected)


@pytest.mark.parametrize("coherent", [True, False])
def test_cones_cast_in_the_callers_order_give_the_same_minima(coherent):
    # in_order: the samples laid out in cast_order and a subset of rows passed increasing,
    # as the rounds of Algorithm 2 pass them; the minima are those of the core's own order
    from thickness.rays.cone_directions import cone_draws
    from thickness.rays.facet_frames import facet_frames, tangent_frames

    V, F = _mesh("noisy_torus")
    with RayCaster(V, F, coherent=coherent) as caster:
        centroids, inward, _, _ = facet_frames(V, F, caster.diagonal)
        origins = caster.local(centroids)
        order = caster.cast_order(origins)
        assert np.array_equal(np.sort(order), np.arange(len(F)))
        assert np.array_equal(order, np.arange(len(F))) != coherent
        rows = np.sort(np.random.default_rng(2).choice(len(F), size=len(F) // 3, replace=False))
        lam, theta = cone_draws(len(rows), 5, 25.0, np.random.default_rng(4))
        laid_out = [a[order] for a in (origins, inward, *tangent_frames(inward))]
        expected = caster.cone_minimum_local(laid_out[0], laid_out[1], laid_out[2:], lam, theta,
                                             order, rows)
        got = caster.cone_minimum_local(laid_out[0], laid_out[1], laid_out[2:], lam, theta,
                                        order, rows, in_order=True)
    assert np.isfinite(got).mean() > 0.99
    np.testing.assert_array_equal(got, expected)


def test_the_walk_gives_points_by_distance_then_index():
    # a lattice: many exactly equal distances, so the tie order is what is tested
    grid = np.stack(np.meshgrid(*[np.arange(-3.0, 4.0)] * 3, indexing="ij"), -1).reshape(-1, 3)
    rng = np.random.default_rng(3)
    points = grid[rng.permutation(len(grid))] * 0.125
    # duplicates, and a query on them: whole shells at one distance, some at distance 0
    points = np.vstack([points, points[:40], points[:5]])
    tree = _core.PointTree(np.ascontiguousarray(points))
    queries = ([0.0, 0.0, 0.0], [0.0625, 0.0, 0.0], [0.3, -0.2, 0.05], [5.0, 5.0, 5.0],
               points[0])
    for query in queries:
        offsets = points - query
        squared = (offsets[:, 0] ** 2 + offsets[:, 2] ** 2) + offsets[:, 1] ** 2
        expected = np.lexsort((np.arange(len(points)), squared))
        for first_batch in (1, 7, 50, len(points)):  # many shells, or one
            indices, distances = tree.walk(query, len(points) + 5, first_batch)
            np.testing.assert_array_equal(indices, expected)
            np.testing.assert_array_equal(distances, squared[expected])


@pytest.mark.parametrize("k", [1, 7, 60, 400])
@pytest.mark.parametrize("d_max", [0.02, 0.2, 10.0])
def test_packets_and_the_walk_match_the_sequential_loop(k, d_max):
    # the noisy torus: concave, self-shadowing, so many candidates are hidden
    V, F = noise.apply(*analytic.torus(n_u=24, n_v=16), 0.02, np.random.default_rng(1))
    rng = np.random.default_rng(2)
    with RayCaster(V, F) as caster:
        b = caster.diagonal
        facets = rng.choice(len(F), 40, replace=False)
        corners = V[F[facets]]
        queries = corners.mean(axis=1)
        normal = -np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
        normal /= np.linalg.norm(normal, axis=1, keepdims=True)
        # a cloud inside and outside the surface, fewer points than the largest k
        D = V[rng.choice(len(V), 300, replace=False)] + rng.normal(0, 0.05 * b, (300, 3))
        reach = np.where(np.arange(40) % 3 == 0, 0.05 * b, np.inf)
        got_t, got_j = robust_distance(caster, D, queries, normal, facets, k, d_max * b, reach)
        want_t, want_j = robust_distance_sequential(
            caster, D, queries, normal, facets, k, d_max * b, reach
        )
    np.testing.assert_array_equal(got_j, want_j)
    np.testing.assert_allclose(got_t, want_t, rtol=1e-12)
    assert (got_j == 0).any() and (k == 1 or got_j.max() > 1)


def test_the_installed_core_is_an_optimised_build():
    # setuptools-rust builds editable installs in debug unless pyproject.toml says otherwise
    assert _core.OPTIMIZED, "reinstall with pip install -e .: the core was built in debug mode"


def test_a_missing_embreex_is_named(monkeypatch):
    def not_installed(name):
        raise importlib.metadata.PackageNotFoundError(name)

    monkeypatch.setattr(importlib.util, "find_spec", lambda name: None)
    monkeypatch.setattr(importlib.metadata, "files", not_installed)
    with pytest.raises(RuntimeError, match="needs embreex"):
        embree_library.embree_library()


def test_an_embreex_without_embree_4_is_named(monkeypatch, tmp_path):
    (tmp_path / "embreex").mkdir()  # a package folder with no library in or beside it
    spec = importlib.machinery.ModuleSpec("embreex", None, is_package=True)
    spec.submodule_search_locations.append(str(tmp_path / "embreex"))
    monkeypatch.setattr(importlib.util, "find_spec", lambda name: spec)
    monkeypatch.setattr(importlib.metadata, "files", lambda name: [])
    with pytest.raises(RuntimeError, match=r"ships no Embree 4 library.*embreex >= 4.4"):
        embree_library.embree_library()


def test_the_library_found_is_embree_4_and_loads():
    path = embree_library.embree_library()
    assert "embree4" in Path(path).name and Path(path).is_file()
    _core.load_embree(path)


def test_the_library_found_beside_the_package_is_the_one_its_wheel_lists():
    listed = embree_library._listed_library()
    assert Path(embree_library.embree_library()).resolve() == Path(listed).resolve()


def test_a_library_that_cannot_be_opened_fails_with_its_path(tmp_path):
    # the core keeps the first library it loads, so a bad path is tried in a fresh process
    fake = tmp_path / "libembree4.so.4"
    fake.write_text("not a library")
    result = subprocess.run(
        [sys.executable, "-c", f"from thickness import _core; _core.load_embree({str(fake)!r})"],
        check=False, capture_output=True, text=True, cwd=Path(__file__).parents[1],
    )
    assert result.returncode != 0
    assert f"RuntimeError: cannot load Embree from {fake}" in result.stderr
