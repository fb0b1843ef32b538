"""MeshLab's SDF: the filter's own facet values, halved; what it does with its cone."""

import numpy as np
import pymeshlab
import pytest

import analytic
from thickness import meshlab_sdf


def _filter(V, F, **settings):
    meshes = pymeshlab.MeshSet()
    meshes.add_mesh(pymeshlab.Mesh(V, F))
    meshes.compute_scalar_by_shape_diameter_function_per_vertex(**settings)
    mesh = meshes.current_mesh()
    return mesh.face_scalar_array(), mesh.vertex_scalar_array()


def test_it_is_the_filters_facet_values_halved():
    V, F = analytic.torus(2.0, 0.5, 24, 16)
    facets, _ = _filter(V, F, rays=32, cone_amplitude=90.0)
    np.testing.assert_array_equal(meshlab_sdf(V, F, rays=32), 0.5 * facets)


def test_its_cone_amplitude_changes_nothing():
    # MeshLab 2025.07's CPU filter compares each direction with the barycentre's position
    # vector, not with the normal: 30, 90 and 120 degrees give the same bits
    V, F = analytic.sphere()
    narrow, wide = meshlab_sdf(V, F, cone_amplitude=30.0), meshlab_sdf(V, F, cone_amplitude=120.0)
    np.testing.assert_array_equal(narrow, wide)
    np.testing.assert_array_equal(narrow, meshlab_sdf(V, F))
    # ... and so a translation of the mesh moves the values
    assert not np.allclose(meshlab_sdf(V + [5.0, 0.0, 0.0], F), narrow, rtol=1e-3)


def test_on_the_unit_sphere_it_is_the_mean_chord_halved():
    # chords over directions spread on the inner hemisphere average about the radius, as
    # libigl's do: the filter's median is 0.901 per facet and 0.903 per vertex
    V, F = analytic.sphere()
    facets, vertices = _filter(V, F)
    assert np.median(facets) == pytest.approx(0.9013, abs=1e-4)
    assert np.median(vertices) == pytest.approx(0.9033, abs=1e-4)
    assert np.median(meshlab_sdf(V, F)) == pytest.approx(0.4506, abs=1e-4)


def test_rays_change_the_values_and_a_bad_setting_is_refused():
    V, F = analytic.sphere()
    assert not np.array_equal(meshlab_sdf(V, F, rays=16), meshlab_sdf(V, F))
    with pytest.raises(ValueError, match="rays must be an integer >= 1"):
        meshlab_sdf(V, F, rays=0)
    with pytest.raises(ValueError, match="cone_amplitude must lie in"):
        meshlab_sdf(V, F, cone_amplitude=200.0)
