"""Voxel local thickness: the winding-number voxels, the map against the exact definition,
the values on the sphere and the torus, their convergence, the memory bound."""

import edt
import numpy as np
import pytest

import analytic
from thickness import local_thickness
from thickness.estimators.local_thickness import voxel_local_thickness
from thickness.estimators.local_thickness.solid_voxels import solid_voxels
from thickness.estimators.local_thickness.voxel_map import voxel_map


def _exact_map(solid):
    """Hildebrand and Rüegsegger's definition, voxel by voxel: the largest radius of the balls
    centred in the solid (radius: the distance to the nearest background voxel) that hold it."""
    radius = edt.edt(solid)
    centres = np.argwhere(solid)
    radii = radius[solid]
    out = np.zeros(solid.shape)
    for voxel in centres:
        out[tuple(voxel)] = radii[np.linalg.norm(centres - voxel, axis=1) <= radii].max()
    return out


def test_the_voxels_are_those_inside_the_mesh():
    V, F = analytic.sphere(1.0, 60, 60)
    solid, origin, size = solid_voxels(V, F, 32)
    assert size == pytest.approx(2.0 / 32, rel=1e-3) and solid.shape == (34, 34, 34)
    # a margin of background all around, and the volume of the ball
    assert not solid[0].any() and not solid[-1].any() and not solid[:, :, 0].any()
    assert solid.sum() * size**3 == pytest.approx(4 / 3 * np.pi, rel=0.02)
    centre = np.floor((np.zeros(3) - origin) / size).astype(int)
    assert solid[tuple(centre)]


def test_the_map_is_the_exact_definition_to_within_a_voxel():
    # the package dilates with a weighted 3x3x3 ball: on a sphere of 10 voxels its map lies
    # within -0.3 and +1.3 voxels of the exact one, 0.055 voxels apart on average
    V, F = analytic.sphere()
    solid, _, _ = solid_voxels(V, F, 20)
    difference = (voxel_map(solid) - _exact_map(solid))[solid]
    assert difference.min() > -0.3 and difference.max() < 1.3
    assert np.abs(difference).mean() < 0.06


def test_on_the_sphere_and_the_torus_it_is_near_the_exact_radius_and_converges():
    V, F = analytic.sphere()
    errors = [abs(np.nanmedian(local_thickness(V, F, resolution=r)) - 1.0) for r in (16, 32, 64)]
    assert errors[2] < 0.035 and errors[0] > errors[1] > errors[2]
    V, F = analytic.torus()
    assert np.nanmedian(local_thickness(V, F)) == pytest.approx(0.5, abs=0.015)


def test_a_wall_thinner_than_a_voxel_reads_as_a_voxel_or_nothing_and_too_large_is_refused(
        monkeypatch):
    # a plate of half-thickness 0.01 at 32 voxels along its 2-long side: a voxel (1/16) is
    # thicker than the plate, which is one layer of voxel centres or none, so a facet reads
    # at least one voxel, six times its radius, or no value at all
    V, F = analytic.ellipsoid(1.0, 1.0, 0.01, 40, 40)
    values, info = local_thickness(V, F, resolution=32, return_info=True)
    assert info["voxel_size"] == pytest.approx(1 / 16)
    assert np.all(np.isnan(values) | (values >= info["voxel_size"]))
    assert info["unread"] == int(np.isnan(values).sum())
    monkeypatch.setattr(voxel_local_thickness, "available_memory", lambda: 2**20)
    with pytest.raises(ValueError, match="resolution 128 needs a grid of .* lower the resolution"):
        local_thickness(V, F, resolution=128)


def test_a_mesh_that_bounds_no_solid_is_refused_with_its_reason():
    from distortions import apply
    from thickness.estimators import MeshRefused

    # the soup of an elongated ellipsoid's facets shrunk by 40%: gaps everywhere, the winding
    # number stays below 1/2 inside (0.36 at the centre)
    V, F = apply("soup", *analytic.ellipsoid(0.2, 0.2, 1.0, 40, 40), 0.4)
    with pytest.raises(MeshRefused, match="no voxel of the 64-voxel grid lies inside"):
        local_thickness(V, F)
