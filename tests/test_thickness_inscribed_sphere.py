"""The inscribed sphere: trimesh's shrinking sphere, exact on a cube, its limits on a sphere."""

import numpy as np
import pytest
import trimesh
from sequential_reference import inscribed_sphere_by_libigl

import analytic
from meshes.load_mesh import load_mesh
from thickness import inscribed_sphere
from thickness.rays.facet_frames import facet_frames
from thickness.rays.tolerances import SPHERE_TOUCH


def _cube():
    box = trimesh.creation.box(extents=(2.0, 2.0, 2.0))
    return np.asarray(box.vertices, dtype=np.float64), np.asarray(box.faces)


def test_on_a_cube_every_ball_is_held_by_the_nearest_side_face():
    # each square face is two triangles, whose centroids lie 2/3 from the nearest side face
    # the ball shrinks from above and stops within SPHERE_TOUCH of the diagonal of touching
    V, F = _cube()
    excess = inscribed_sphere(V, F) - 2.0 / 3.0
    assert np.all(excess >= 0) and np.all(excess <= SPHERE_TOUCH * np.sqrt(12.0))


@pytest.mark.parametrize("mesh", ["sphere", "torus", "cube"])
def test_it_is_trimeshs_max_sphere(mesh):
    V, F = {"sphere": lambda: analytic.sphere(1.0, 20, 16),
            "torus": lambda: analytic.torus(2.0, 0.5, 24, 16), "cube": _cube}[mesh]()
    V = V / np.linalg.norm(np.ptp(V, axis=0))  # trimesh's tolerances are lengths
    centroids, inward, _, _ = facet_frames(V, F, 1.0)
    _, expected = trimesh.proximity.max_tangent_sphere(
        trimesh.Trimesh(V, F, process=False), centroids, inwards=False, normals=inward)
    np.testing.assert_allclose(inscribed_sphere(V, F), expected, atol=1e-5)


@pytest.mark.parametrize("mesh", ["sphere", "noisy torus", "angle_block.stl"])
def test_it_is_the_sequential_loop_with_libigls_nearest_points(mesh, request):
    # Embree's point query gives libigl's distances bit for bit, and its points too but where
    # two facets are equally near along their shared edge (a flat CAD part has many): there
    # the two libraries may take either facet's point, a few 1e-17 of b apart
    if mesh == "angle_block.stl":
        V, F = load_mesh(request.getfixturevalue("shared_meshes") / mesh)
    elif mesh == "noisy torus":
        V, F = analytic.torus(2.0, 0.5, 24, 16)
        V = V + np.random.default_rng(2).normal(scale=0.005, size=V.shape)
    else:
        V, F = analytic.sphere(1.0, 20, 16)
    got, expected = inscribed_sphere(V, F), inscribed_sphere_by_libigl(V, F)
    np.testing.assert_array_equal(np.isnan(got), np.isnan(expected))
    equal = (got == expected) | np.isnan(got)
    if mesh == "angle_block.stl":
        assert equal.mean() > 0.98
        np.testing.assert_allclose(got, expected, rtol=1e-12)
    else:
        assert equal.all()


def test_on_a_tessellated_sphere_the_facets_planes_hold_the_ball_at_two_thirds():
    # the polyhedron's neighbouring facets cut a ball tangent at a facet centroid at about
    # h cot(alpha / 2), a fixed fraction of the radius whatever the resolution
    for n in (20, 40):
        V, F = analytic.sphere(1.0, n, n)
        assert 0.6 < np.median(inscribed_sphere(V, F)) < 0.7


def test_against_the_vertices_only_it_comes_near_the_smooth_thickness():
    V, F = analytic.torus(2.0, 0.5, 40, 40)
    truth = analytic.facet_truth("torus", V, F, R=2.0, r=0.5)
    values = inscribed_sphere(V, F, surface="vertices")
    assert np.median(np.abs(values - truth) / truth) < 0.02
    assert np.median(inscribed_sphere(V, F) / truth) == pytest.approx(0.66, abs=0.02)


def test_an_open_mesh_gives_nan_where_the_inward_ray_leaves():
    V, F = _cube()
    normals = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    keep = normals[:, 0] >= 0  # the square face at x = -1 removed: rays towards it leave
    assert keep.sum() == len(F) - 2
    values = inscribed_sphere(V, F[keep])
    assert np.isnan(values).sum() == 2 and np.isfinite(values).sum() == len(values) - 2


def test_a_bad_surface_is_refused_in_one_line():
    V, F = _cube()
    with pytest.raises(ValueError, match="surface must be one of mesh, vertices, got 'mesh2'"):
        inscribed_sphere(V, F, surface="mesh2")
