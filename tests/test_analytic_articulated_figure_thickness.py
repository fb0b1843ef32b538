"""The articulated figure's exact thickness: its capsule's radius, NaN at the joints."""

import numpy as np
import pytest

import analytic
from analytic.articulated_skeleton import CAPSULE_NAMES, SKELETON

BY_NAME = {c.name: c for c in SKELETON}


def _on_surface(name, t, angle):
    """A point of capsule ``name``'s surface: axis parameter ``t`` in [0, 1], turned by
    ``angle`` about the axis; ``t < 0`` or ``t > 1`` go onto the caps."""
    c = BY_NAME[name]
    a, b = np.array(c.a), np.array(c.b)
    u = (b - a) / np.linalg.norm(b - a)
    x = np.cross(u, [0.0, 0.0, 1.0]) if abs(u[2]) < 0.9 else np.cross(u, [1.0, 0.0, 0.0])
    x /= np.linalg.norm(x)
    y = np.cross(u, x)
    radial = np.cos(angle) * x + np.sin(angle) * y
    if 0 <= t <= 1:
        return a + t * (b - a) + c.radius * radial
    end, sign = (a, -1.0) if t < 0 else (b, 1.0)
    polar = min(abs(t if t < 0 else t - 1) * np.pi, np.pi / 2)  # from the rim to the pole
    return end + c.radius * (np.cos(polar) * radial + np.sin(polar) * sign * u)


# points far from every joint (capsule, axis parameter, angle), covering cylinders and caps
FAR = [("torso", 0.5, 0.0), ("torso", 0.5, np.pi / 2), ("torso", 0.2, 4.0), ("torso", 1.5, 0.3),
       ("head", 0.7, 1.0), ("head", 1.5, 0.0), ("neck", 0.55, np.pi / 2),
       ("front_left_upper", 0.75, 0.5), ("hind_right_upper", 0.7, 3.0),
       ("front_left_lower", 0.5, 0.0), ("hind_right_lower", 1.5, 2.0),
       ("front_right_lower", 0.6, 4.0), ("tail", 0.6, 1.0), ("tail", 1.5, 0.0)]


def test_far_from_the_joints_the_thickness_is_the_radius_exactly():
    points = np.array([_on_surface(*p) for p in FAR])
    thickness, closest = analytic.articulated_figure_thickness(points)
    np.testing.assert_array_equal(thickness, [BY_NAME[p[0]].radius for p in FAR])
    np.testing.assert_allclose(closest, points, atol=1e-15)
    # off the surface along the normal, in and out: the same value, projected back
    for offset in (-0.3, 0.3):
        c = [BY_NAME[p[0]] for p in FAR]
        normal = np.array([_on_surface(*p) - _axis_point(_on_surface(*p), k)
                           for p, k in zip(FAR, c)])
        normal /= np.linalg.norm(normal, axis=1, keepdims=True)
        moved = points + offset * np.array([k.radius for k in c])[:, None] * normal
        thickness2, closest2 = analytic.articulated_figure_thickness(moved)
        np.testing.assert_array_equal(thickness2, thickness)
        np.testing.assert_allclose(closest2, points, atol=1e-14)


def _axis_point(p, c):
    a, b = np.array(c.a), np.array(c.b)
    t = np.clip(np.dot(p - a, b - a) / np.dot(b - a, b - a), 0, 1)
    return a + t * (b - a)


def _union_distance(P):
    """Signed distance to the union of the capsules (< 0 inside)."""
    gaps = []
    for c in SKELETON:
        a, b = np.array(c.a), np.array(c.b)
        t = np.clip((P - a) @ (b - a) / np.dot(b - a, b - a), 0, 1)
        gaps.append(np.linalg.norm(P - a - t[:, None] * (b - a), axis=1) - c.radius)
    return np.min(gaps, axis=0)


def test_the_radius_is_the_maximal_inscribed_ball():
    rng = np.random.default_rng(0)
    points = np.array([_on_surface(*p) for p in FAR])
    thickness, _ = analytic.articulated_figure_thickness(points)
    for p, (name, _, _), r in zip(points, FAR, thickness):
        centre = _axis_point(p, BY_NAME[name])
        inward = (centre - p) / np.linalg.norm(centre - p)
        sphere = rng.normal(size=(400, 3))
        sphere /= np.linalg.norm(sphere, axis=1, keepdims=True)
        assert np.all(_union_distance(centre + r * sphere) < 1e-12)  # inside the figure
        bigger = p + 1.02 * r * inward  # 2% larger, tangent at the same point: leaves it
        assert np.max(_union_distance(bigger + 1.02 * r * sphere)) > 0


def test_near_a_joint_there_is_no_exact_value():
    near = [("tail", 0.25, 0.0), ("front_left_upper", 0.38, 0.0), ("neck", 0.2, np.pi),
            ("front_left_lower", -0.05, 0.0), ("head", -0.2, 1.0)]
    points = np.array([_on_surface(*p) for p in near])
    # and on the torso, just beside where a leg leaves it and beside the tail's root
    torso = BY_NAME["torso"]
    points = np.vstack([points, [0.45 + 0.15, 0.2, -np.sqrt(torso.radius**2 - 0.04)],
                        [torso.a[0] - 0.39, 0.0, 0.09]])
    thickness, _ = analytic.articulated_figure_thickness(points)
    assert np.all(np.isnan(thickness))
    # margin 0 keeps only what lies inside another capsule: the upper limb's point, 0.05
    # below the torso's surface, has its exact value again
    upper = _on_surface("front_left_upper", 0.45, 0.0)
    assert np.isnan(analytic.articulated_figure_thickness([upper])[0][0])
    assert analytic.articulated_figure_thickness([upper], margin=0)[0][0] == 0.12
    inside_leg = [[0.45, 0.2, -np.sqrt(torso.radius**2 - 0.04)]]  # torso surface, in the leg
    assert np.isnan(analytic.articulated_figure_thickness(inside_leg, margin=0)[0][0])


def test_the_figure_truth_is_exact_on_most_facets_and_spans_a_decade():
    V, F = analytic.articulated_figure()
    truth = analytic.facet_truth("articulated_figure", V, F)
    thickness, _ = analytic.articulated_figure_thickness(V[F].mean(axis=1))
    np.testing.assert_array_equal(truth, thickness)
    share = np.mean(np.isnan(truth))
    assert 0.10 < share < 0.25  # 18.5% at the default mesh: the joints' blend zones
    part = analytic.articulated_figure_parts(V[F].mean(axis=1))
    for k, capsule in enumerate(SKELETON):
        exact = truth[part == k]
        # every part keeps at least half its facets exact (the neck, between torso and
        # head, is the least: 50%), all at its radius
        assert np.mean(np.isfinite(exact)) >= 0.45, CAPSULE_NAMES[k]
        np.testing.assert_array_equal(exact[np.isfinite(exact)], capsule.radius)
    assert np.nanmax(truth) / np.nanmin(truth) == pytest.approx(10.0)


def test_a_point_on_an_axis_still_gets_a_surface_point():
    tail = BY_NAME["tail"]
    middle = 0.4 * np.array(tail.a) + 0.6 * np.array(tail.b)
    thickness, closest = analytic.articulated_figure_thickness([middle])
    assert thickness[0] == 0.04
    assert np.linalg.norm(closest[0] - middle) == pytest.approx(0.04, rel=1e-12)
    assert np.dot(closest[0] - middle, np.subtract(tail.b, tail.a)) == pytest.approx(0, abs=1e-15)


def test_bad_input_is_refused():
    for bad in (np.zeros(3), np.zeros((2, 2)), [[0.0, np.nan, 0.0]]):
        with pytest.raises(ValueError, match="P "):
            analytic.articulated_figure_thickness(bad)
    for margin in (-0.1, np.inf, np.nan, "0.5", True):
        with pytest.raises(ValueError, match="margin"):
            analytic.articulated_figure_thickness([[0.0, 0.0, 0.4]], margin=margin)
