"""The mathematical thickness formulas: maximal inscribed balls, and exact projections."""

import numpy as np
import pytest
from scipy.spatial import cKDTree

import analytic

ELLIPSOIDS = {
    "sphere": (1.0, 1.0, 1.0),
    "plate": (1.0, 0.2, 1.0),
    "cigar": (0.2, 0.2, 1.0),
    "general": (0.5, 0.8, 1.0),
    "general, unsorted axes": (0.9, 0.3, 0.6),
}


def _ellipsoid_surface(axes, n=700):
    polar, azimuth = np.meshgrid(
        np.linspace(0, np.pi, n), np.linspace(0, 2 * np.pi, 2 * n, endpoint=False)
    )
    unit = np.stack(
        [np.sin(polar) * np.cos(azimuth), np.sin(polar) * np.sin(azimuth), np.cos(polar)], -1
    ).reshape(-1, 3)
    return unit * np.asarray(axes)


def _random_ellipsoid_points(axes, count, seed):
    rng = np.random.default_rng(seed)
    unit = rng.normal(size=(count, 3))
    unit /= np.linalg.norm(unit, axis=1, keepdims=True)
    return unit * np.asarray(axes)


def _closest_distances(centres, surface):
    return cKDTree(surface).query(centres)[0]


@pytest.mark.parametrize("name", ELLIPSOIDS)
def test_ellipsoid_ball_is_inside_touches_and_is_maximal(name):
    axes = np.array(ELLIPSOIDS[name])
    surface = _ellipsoid_surface(axes)
    points = _random_ellipsoid_points(axes, 40, seed=1)
    thickness, closest = analytic.ellipsoid_thickness(points, *axes)
    np.testing.assert_allclose(closest, points, atol=1e-9)  # a surface point projects to itself
    normal = points / axes**2
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    centres = points - thickness[:, None] * normal
    # inside: no surface point is closer to the centre than the radius
    assert np.all(_closest_distances(centres, surface) >= thickness * (1 - 1e-4))
    # maximal: the ball 2% larger, tangent at the same point, leaves the ellipsoid
    bigger = points - 1.02 * thickness[:, None] * normal
    assert np.all(_closest_distances(bigger, surface) < 1.02 * thickness)


def test_ellipsoid_special_values():
    assert analytic.ellipsoid_thickness([[0, 0.2, 0]], 1.0, 0.2, 1.0)[0][0] == pytest.approx(0.2)
    rim = analytic.ellipsoid_thickness([[1.0, 0, 0]], 1.0, 0.2, 1.0)[0][0]
    assert rim == pytest.approx(0.2**2 / 1.0)  # radius of curvature s^2 / a
    assert analytic.ellipsoid_thickness([[0, 0, 3.0]], 2.0, 2.0, 2.0)[0][0] == pytest.approx(2.0)


@pytest.mark.parametrize("name", ELLIPSOIDS)
def test_ellipsoid_projection_is_on_the_surface_and_closest(name):
    axes = np.array(ELLIPSOIDS[name])
    rng = np.random.default_rng(2)
    near = _random_ellipsoid_points(axes, 30, seed=3) * rng.uniform(0.7, 1.3, (30, 1))
    deep = rng.uniform(-0.3, 0.3, (10, 3)) * axes  # inside, where the focal case arises
    on_plane = near.copy()
    on_plane[:10, np.argmin(axes)] = 0.0  # exactly on the plane of the two largest axes
    queries = np.vstack([near, deep, on_plane])
    closest = analytic.ellipsoid_closest_point(queries, *axes)
    np.testing.assert_allclose(np.sum((closest / axes) ** 2, axis=1), 1.0, atol=1e-12)
    distance = np.linalg.norm(closest - queries, axis=1)
    assert np.all(distance <= _closest_distances(queries, _ellipsoid_surface(axes)) + 1e-9)


def test_torus_ball_is_inside_touches_and_is_maximal():
    R, r = 2.0, 0.5
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 800), np.linspace(0, 2 * np.pi, 400))
    surface = np.stack(
        [(R + r * np.cos(v)) * np.cos(u), (R + r * np.cos(v)) * np.sin(u), r * np.sin(v)], -1
    ).reshape(-1, 3)
    rng = np.random.default_rng(4)
    uu, vv = rng.uniform(0, 2 * np.pi, (2, 30))
    points = np.stack(
        [(R + r * np.cos(vv)) * np.cos(uu), (R + r * np.cos(vv)) * np.sin(uu), r * np.sin(vv)], -1
    )
    thickness, closest = analytic.torus_thickness(points * rng.uniform(0.9, 1.1, (30, 1)), R, r)
    core = np.stack([R * np.cos(uu), R * np.sin(uu), np.zeros(30)], -1)
    outward = (points - core) / r
    assert np.all(thickness == r)
    centres = points - r * outward
    assert np.all(_closest_distances(centres, surface) >= r * (1 - 1e-4))
    bigger = points - 1.02 * r * outward
    assert np.all(_closest_distances(bigger, surface) < 1.02 * r)
    rho = np.hypot(closest[:, 0], closest[:, 1])
    np.testing.assert_allclose((rho - R) ** 2 + closest[:, 2] ** 2, r**2, rtol=1e-12)


def test_sphere_projection_and_thickness():
    P = np.array([[3.0, 0, 0], [0.1, 0.2, -0.3]])
    thickness, closest = analytic.sphere_thickness(P, radius=2.0)
    np.testing.assert_array_equal(thickness, 2.0)
    np.testing.assert_allclose(np.linalg.norm(closest, axis=1), 2.0)
    np.testing.assert_allclose(closest[0], [2.0, 0, 0])
