"""Welding the vertex copies of a file, and refusing a triangle soup as a reference mesh."""

import numpy as np
import pytest
import trimesh

from analytic import make_shape
from meshes import MeshError, load_benchmark_mesh, weld_vertices


def _unwelded(V, F, jitter=0.0, seed=0):
    """Each facet with its own three corners (as STL stores them), moved by ``jitter``."""
    corners = V[F].reshape(-1, 3)
    corners = corners + np.random.default_rng(seed).uniform(-jitter, jitter, corners.shape)
    return corners, np.arange(len(corners)).reshape(-1, 3)


def test_welding_a_per_facet_copy_gives_back_the_mesh_facet_for_facet():
    V, F = make_shape("sphere", radius=1.0, n_lon=12, n_lat=10)
    W, G, merged = weld_vertices(*_unwelded(V, F, jitter=1e-13))
    assert len(W) == len(V) and merged == 3 * len(F) - len(V)
    # facet i keeps its corners, in order; vertices in order of first appearance
    assert np.allclose(W[G], V[F], atol=1e-12)
    first_use = np.unique(G.ravel(), return_index=True)[1]
    assert np.all(np.diff(first_use) > 0)


def test_vertices_farther_than_the_tolerance_stay_apart():
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1e-9, 0, 0]], float)
    F = np.array([[0, 1, 2], [3, 1, 2]])
    W, G, merged = weld_vertices(V, F)  # 1e-9 of a diagonal of sqrt(2): above 1e-10
    assert merged == 0 and np.array_equal(G, F) and np.array_equal(W, V)
    W, G, merged = weld_vertices(V, F, tolerance=1e-8)
    assert merged == 1 and np.array_equal(G, [[0, 1, 2], [0, 1, 2]])


def test_an_stl_file_is_welded_into_a_closed_surface(tmp_path):
    V, F = make_shape("torus", R=2.0, r=0.5, n_u=12, n_v=8)
    trimesh.Trimesh(V, F, process=False).export(tmp_path / "t.stl")
    W, G, merged = load_benchmark_mesh(tmp_path / "t.stl")
    assert len(G) == len(F) and len(W) == len(V) and merged == 3 * len(F) - len(V)
    assert np.allclose(W[G], V[F], atol=1e-6)  # STL stores float32
    edges = np.sort(G[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    assert np.all(np.unique(edges, axis=0, return_counts=True)[1] == 2)  # closed again


def test_a_triangle_soup_is_refused_with_its_reason(tmp_path):
    V, F = make_shape("sphere", radius=1.0, n_lon=8, n_lat=6)
    corners = V[F]
    centroids = corners.mean(axis=1, keepdims=True)
    soup = (centroids + 0.8 * (corners - centroids)).reshape(-1, 3)
    trimesh.Trimesh(soup, np.arange(len(soup)).reshape(-1, 3), process=False).export(tmp_path / "s.obj")
    with pytest.raises(MeshError, match=r"s\.obj: a triangle soup \(no two of its \d+ facets share an edge"):
        load_benchmark_mesh(tmp_path / "s.obj")
