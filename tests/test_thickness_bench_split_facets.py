"""The N-frequency facet split of the scan benchmark: closed, exact area, midpoints at N = 2."""

import numpy as np
import pytest
import trimesh

import analytic
from thickness.bench.split_facets import split_facets


@pytest.mark.parametrize("frequency", [1, 2, 3, 5])
def test_split_keeps_a_closed_mesh_closed_with_its_area_and_orientation(frequency):
    V, F = analytic.sphere(1.0, 8, 6)
    V2, F2 = split_facets(V, F, frequency)
    before, after = trimesh.Trimesh(V, F, process=False), trimesh.Trimesh(V2, F2, process=False)
    assert len(F2) == len(F) * frequency**2
    # Every point on an edge is shared: Euler's formula holds for a closed genus-0 surface.
    assert len(V2) - len(after.edges_unique) + len(F2) == 2
    assert after.is_watertight and after.is_winding_consistent
    np.testing.assert_allclose(after.area, before.area, rtol=1e-12)
    np.testing.assert_allclose(after.volume, before.volume, rtol=1e-12)
    np.testing.assert_array_equal(V2[: len(V)], V)
    # Sub-facet normals are the normal of the facet they came from.
    parent = np.repeat(np.arange(len(F)), frequency**2)
    np.testing.assert_allclose(after.face_normals, before.face_normals[parent], atol=1e-9)


def test_frequency_two_gives_the_points_of_one_midpoint_subdivision():
    V, F = analytic.torus(2.0, 0.5, 10, 8)
    V2, F2 = split_facets(V, F, 2)
    Vm, Fm = trimesh.remesh.subdivide(V, F)
    assert len(V2) == len(Vm) and len(F2) == len(Fm)
    np.testing.assert_allclose(np.sort(V2, axis=0), np.sort(Vm, axis=0), atol=1e-15)
    # The same sub-facets: the same centroids, each with the same oriented normal.
    ours, theirs = trimesh.Trimesh(V2, F2, process=False), trimesh.Trimesh(Vm, Fm, process=False)
    a = np.hstack([ours.triangles_center, ours.face_normals])
    b = np.hstack([theirs.triangles_center, theirs.face_normals])
    # Sorted on rounded keys: centroids equal up to rounding must not swap places.
    a = a[np.lexsort(np.round(a, 9)[:, ::-1].T)]
    b = b[np.lexsort(np.round(b, 9)[:, ::-1].T)]
    np.testing.assert_allclose(a, b, atol=1e-12)


@pytest.mark.parametrize("frequency", [0, 1.5, -2])
def test_a_frequency_that_is_not_a_positive_integer_is_refused(frequency):
    V, F = analytic.sphere(1.0, 8, 6)
    with pytest.raises(ValueError, match="frequency must be an integer >= 1"):
        split_facets(V, F, frequency)
