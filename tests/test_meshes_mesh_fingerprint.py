"""mesh_fingerprint: equal for the same surface up to rounding, different for any other."""

import numpy as np
import pytest

from analytic import make_shape
from meshes import mesh_fingerprint
from meshes.mesh_fingerprint import FINGERPRINT_STEP


@pytest.fixture(scope="module")
def sphere():
    return make_shape("sphere", radius=1.0, n_lon=16, n_lat=10)


def test_counts_and_a_stable_hash(sphere):
    V, F = sphere
    found = mesh_fingerprint(V, F)
    assert found["facets"] == len(F) and found["vertices"] == len(V)
    assert len(found["sha256"]) == 16
    assert mesh_fingerprint(V.copy(), F.copy()) == found


def test_rounding_below_the_grid_keeps_the_hash_a_real_move_changes_it(sphere):
    V, F = sphere
    found = mesh_fingerprint(V, F)
    diagonal = np.linalg.norm(V.max(0) - V.min(0))
    # a few ulps, as another CPU's rounding would move them
    assert mesh_fingerprint(V * (1 + 4e-16), F) == found
    moved = V.copy()
    moved[3, 0] += 3 * FINGERPRINT_STEP * diagonal
    assert mesh_fingerprint(moved, F)["sha256"] != found["sha256"]


def test_another_triangulation_of_the_same_vertices_changes_the_hash(sphere):
    V, F = sphere
    assert mesh_fingerprint(V, F[:, [1, 2, 0]])["sha256"] != mesh_fingerprint(V, F)["sha256"]
    assert mesh_fingerprint(V, F[::-1])["sha256"] != mesh_fingerprint(V, F)["sha256"]


def test_bad_shapes_are_refused_with_the_shapes():
    with pytest.raises(ValueError, match=r"V \(n, 3\) and F \(m, 3\), got \(4, 2\)"):
        mesh_fingerprint(np.zeros((4, 2)), np.zeros((1, 3), dtype=int))
