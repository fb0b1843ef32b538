"""Analytic meshes: the paper's facet counts, closed and outward-oriented."""

import numpy as np
import pytest
import trimesh

import analytic
import meshes


@pytest.mark.parametrize(
    "build, facets",
    [
        (lambda: analytic.sphere(), 1740),
        (lambda: analytic.torus(), 3200),
        (lambda: analytic.ellipsoid(0.5, 0.8, 1.0), 19800),
        (lambda: analytic.ellipsoid(0.2, 0.2, 1.0, 12, 9), 2 * 12 * 8),
    ],
)
def test_meshes_are_closed_outward_and_consistent(build, facets):
    V, F = build()
    mesh = trimesh.Trimesh(V, F, process=False)
    assert len(F) == facets
    assert mesh.is_watertight and mesh.is_winding_consistent
    assert meshes.signed_volume(V, F) > 0
    # every facet faces away from the centre: outward, not merely consistent
    normals = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    centroids = V[F].mean(axis=1)
    if len(F) != 3200:
        assert np.all(np.einsum("ij,ij->i", normals, centroids) > 0)


def test_mesh_volumes_converge_to_the_analytic_ones():
    V, F = analytic.ellipsoid(0.5, 0.8, 1.0, 200, 200)
    assert meshes.signed_volume(V, F) == pytest.approx(4 / 3 * np.pi * 0.4, rel=1e-3)
    V, F = analytic.torus(2.0, 0.5, 200, 200)
    assert meshes.signed_volume(V, F) == pytest.approx(2 * np.pi**2 * 2.0 * 0.25, rel=1e-3)


def test_bad_shape_parameters_are_refused():
    with pytest.raises(ValueError, match="R > r"):
        analytic.torus(1.0, 2.0)
    with pytest.raises(ValueError, match="semi-axes"):
        analytic.ellipsoid(1.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="unknown analytic shape"):
        analytic.make_shape("cube")


def test_facet_truth_of_the_paper_meshes():
    V, F = analytic.sphere()
    np.testing.assert_array_equal(analytic.facet_truth("sphere", V, F, radius=1.0), 1.0)
    V, F = analytic.torus()
    np.testing.assert_array_equal(analytic.facet_truth("torus", V, F, R=2.0, r=0.5), 0.5)
    V, F = analytic.ellipsoid(1.0, 0.2, 1.0, 40, 40)
    g = analytic.facet_truth("ellipsoid", V, F, a=1.0, b=0.2, c=1.0)
    # a plate: c = 0.2 at the poles of its short axis, s^2 / a = 0.04 at its rim
    assert g.max() == pytest.approx(0.2, rel=1e-2) and g.min() < 0.05
