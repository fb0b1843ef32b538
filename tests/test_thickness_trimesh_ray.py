"""trimesh's ray thickness: trimesh's own value per facet, halved, NaN where it is infinite."""

import numpy as np
import pytest
import trimesh

import analytic
from thickness import trimesh_ray


def test_it_is_trimeshs_ray_thickness_at_the_centroids_halved():
    V, F = analytic.torus(2.0, 0.5, 24, 16)
    mesh = trimesh.Trimesh(V, F, process=False)
    direct = trimesh.proximity.thickness(mesh, mesh.triangles_center, method="ray")
    np.testing.assert_array_equal(trimesh_ray(V, F), direct / 2)


def test_on_the_sphere_and_the_torus_it_is_the_radius_along_the_normal():
    # the inward normal at a facet's centroid runs through (nearly) the sphere's centre, and
    # through the torus's tube axis: its chord is the diameter
    V, F = analytic.sphere()
    assert np.median(trimesh_ray(V, F)) == pytest.approx(1.0, abs=5e-3)
    V, F = analytic.torus()
    assert np.median(trimesh_ray(V, F)) == pytest.approx(0.5, abs=5e-3)


def test_a_ray_that_hits_nothing_is_nan_and_the_values_scale_with_the_mesh():
    # a hemisphere without its cap: the rays from near its rim leave through the opening
    V, F = analytic.sphere(1.0, 24, 16)
    keep = V[F].mean(axis=1)[:, 2] < 0.3
    values, info = trimesh_ray(V, F[keep], return_info=True)
    assert np.isnan(values).any() and np.isfinite(values).any()
    assert info["no_hit"] == int(np.isnan(values).sum()) and info["rays"] == int(keep.sum())
    V, F = analytic.ellipsoid(0.5, 0.8, 1.0, 16, 12)
    np.testing.assert_allclose(trimesh_ray(100.0 * V, F), 100.0 * trimesh_ray(V, F), rtol=1e-6)
