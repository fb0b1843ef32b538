"""The articulated figure's skeleton: a kinematic tree of overlapping capsules."""

import dataclasses

import numpy as np
import pytest

from analytic.articulated_skeleton import CAPSULE_NAMES, SKELETON

BY_NAME = {c.name: c for c in SKELETON}


def _distance_to_axis(points, capsule):
    a, b, p = np.array(capsule.a), np.array(capsule.b), np.asarray(points, dtype=np.float64)
    t = np.clip((p - a) @ (b - a) / np.dot(b - a, b - a), 0.0, 1.0)
    return np.linalg.norm(p - (a + t[..., None] * (b - a)), axis=-1)


def _segment_gap(first, second, steps=4001):
    """Smallest distance between the two capsules' surfaces (negative: they overlap)."""
    t = np.linspace(0.0, 1.0, steps)[:, None]
    a, b = np.array(first.a), np.array(first.b)
    return _distance_to_axis(a + t * (b - a), second).min() - first.radius - second.radius


def test_the_tree_has_the_torso_as_root_and_parents_before_children():
    assert len(set(CAPSULE_NAMES)) == len(SKELETON) == 12
    assert [c.name for c in SKELETON if c.parent is None] == ["torso"]
    for index, capsule in enumerate(SKELETON):
        if capsule.parent is not None:
            assert CAPSULE_NAMES.index(capsule.parent) < index
    assert {n for n in CAPSULE_NAMES if n.endswith("_lower")} == {
        f"{end}_{side}_lower" for end in ("front", "hind") for side in ("left", "right")}
    for name in CAPSULE_NAMES:
        if name.endswith("_lower"):
            assert BY_NAME[name].parent == name.replace("_lower", "_upper")
    assert BY_NAME["head"].parent == "neck" and BY_NAME["tail"].parent == "torso"


def test_every_child_starts_inside_its_parent_and_hangs_from_a_joint_on_its_axis():
    for capsule in SKELETON[1:]:
        parent = BY_NAME[capsule.parent]
        assert _distance_to_axis(capsule.a, parent) < parent.radius - 0.05  # overlap: one solid
        assert _distance_to_axis(capsule.joint, capsule) < 1e-12
        at_parent_end = np.allclose(capsule.joint, parent.b, rtol=0, atol=0)
        on_parent_surface = abs(_distance_to_axis(capsule.joint, parent) - parent.radius) < 1e-12
        assert at_parent_end or on_parent_surface, capsule.name
    assert BY_NAME["front_left_upper"].joint == pytest.approx((0.45, 0.2, -np.sqrt(0.12)))


def test_radii_span_a_decade_and_the_figure_is_an_animal_about_3_long():
    radii = {c.name: c.radius for c in SKELETON}
    assert max(radii.values()) / min(radii.values()) == pytest.approx(10.0)
    assert radii["torso"] > radii["head"] > radii["neck"] > radii["front_left_upper"] \
        > radii["front_left_lower"] > radii["tail"]
    ends = np.array([e for c in SKELETON for e in (c.a, c.b)])
    r = np.repeat([c.radius for c in SKELETON], 2)[:, None]
    low, high = (ends - r).min(axis=0), (ends + r).max(axis=0)
    np.testing.assert_allclose(low, [-1.54, -0.4, -1.28], atol=1e-12)
    np.testing.assert_allclose(high, [1.52, 0.4, 1.02], atol=1e-12)
    for capsule in SKELETON:
        if "_" in capsule.name:  # limbs hang down, below the torso
            assert capsule.b[2] < capsule.a[2] and capsule.b[2] < -0.4
    assert BY_NAME["tail"].b[0] < BY_NAME["torso"].a[0] - 0.4 < BY_NAME["head"].a[0] - 1.0


def test_parts_that_are_not_joined_keep_apart():
    gaps = {}
    for i, first in enumerate(SKELETON):
        for second in SKELETON[i + 1:]:
            if second.parent != first.name and first.parent != second.name:
                gaps[first.name, second.name] = _segment_gap(first, second)
    assert min(gaps.values()) > 0.1
    assert gaps["torso", "head"] == pytest.approx(0.2532, abs=1e-3)
    assert gaps["front_left_upper", "front_right_upper"] == pytest.approx(0.16, abs=1e-9)


def test_the_skeleton_is_frozen():
    with pytest.raises(dataclasses.FrozenInstanceError):
        SKELETON[0].radius = 1.0
