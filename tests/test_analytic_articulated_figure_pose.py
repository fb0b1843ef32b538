"""New poses of the articulated figure: rigid parts turning about their joints, blended."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import analytic
import meshes
from analytic.articulated_skeleton import CAPSULE_NAMES, SKELETON

BY_NAME = {c.name: c for c in SKELETON}
INDEX = {c.name: k for k, c in enumerate(SKELETON)}


@pytest.fixture(scope="module")
def figure():
    return analytic.articulated_figure(n_torso=36, n_tail=8, iterations=5)


def _gap(V, capsule):
    """Distance from each vertex to the capsule's surface (< 0 inside)."""
    a, b = np.array(capsule.a), np.array(capsule.b)
    t = np.clip((V - a) @ (b - a) / np.dot(b - a, b - a), 0, 1)
    return np.linalg.norm(V - a - t[:, None] * (b - a), axis=1) - capsule.radius


def _edges(F):
    return np.unique(np.sort(F[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1), axis=0)


def _rigid(V, name):
    """Vertices of part ``name`` beyond its blend zone (two radii from its parent)."""
    capsule = BY_NAME[name]
    parent = BY_NAME[capsule.parent]
    part = analytic.articulated_figure_parts(V) == INDEX[name]
    return part & (_gap(V, parent) >= 2.0 * min(capsule.radius, parent.radius))


def test_no_angle_gives_the_vertices_back(figure):
    V, _ = figure
    posed = analytic.articulated_figure_pose(V, {})
    assert posed is not V and posed.dtype == np.float64 and np.array_equal(posed, V)


def test_a_lower_limb_turned_90_degrees_swings_about_its_knee(figure):
    V, F = figure
    name = "front_left_lower"
    posed = analytic.articulated_figure_pose(V, {name: 90.0})
    knee = np.array(BY_NAME[name].joint)
    rigid = _rigid(V, name)
    assert rigid.sum() > 20
    # rigid with the limb: exactly the quarter turn about +y through the knee
    turn = Rotation.from_rotvec([0.0, np.pi / 2, 0.0]).as_matrix()
    np.testing.assert_allclose(posed[rigid], knee + (V[rigid] - knee) @ turn.T, atol=1e-12)
    # the foot's lowest vertex, near the sole's pole 0.58 below the knee, ends as far
    # behind it, at the knee's height: moved by sqrt(2) times its distance to the hinge
    tip = np.flatnonzero(rigid)[np.argmin(V[rigid, 2])]
    dx, dy, dz = V[tip] - knee
    assert 0.55 < -dz <= 0.58 and np.hypot(dx, dy) < 0.08
    np.testing.assert_allclose(posed[tip] - knee, [dz, dy, -dx], atol=1e-12)
    assert np.linalg.norm(posed[tip] - V[tip]) == pytest.approx(np.sqrt(2) * np.hypot(dx, dz),
                                                                rel=1e-12)
    # every other part stays bit for bit, the torso first
    parts = analytic.articulated_figure_parts(V)
    still = parts != INDEX[name]
    assert np.array_equal(posed[still], V[still])
    assert np.count_nonzero(parts == INDEX["torso"]) > 1000
    # the limb's rigid edges keep their lengths
    E = _edges(F)
    both = rigid[E[:, 0]] & rigid[E[:, 1]]
    before = np.linalg.norm(V[E[both, 0]] - V[E[both, 1]], axis=1)
    after = np.linalg.norm(posed[E[both, 0]] - posed[E[both, 1]], axis=1)
    np.testing.assert_allclose(after, before, rtol=0, atol=1e-12)
    # the blend zone bends continuously: at 30 degrees no edge of any part doubles or halves
    # (at 90 degrees linear blend skinning squeezes the inside of the bend to 0.28 here)
    rest = np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)
    for joint in ("front_left_lower", "front_left_upper", "tail", "neck", "head"):
        bent = analytic.articulated_figure_pose(V, {joint: 30.0})
        ratio = np.linalg.norm(bent[E[:, 0]] - bent[E[:, 1]], axis=1) / rest
        assert 0.5 < ratio.min() and ratio.max() < 2.0, joint


def test_rotations_compose_down_the_tree(figure):
    V, _ = figure
    hip, knee = np.array(BY_NAME["hind_right_upper"].joint), np.array(BY_NAME["hind_right_lower"].joint)
    posed = analytic.articulated_figure_pose(V, {"hind_right_upper": 30.0,
                                                 "hind_right_lower": [0.0, 0.0, 45.0]})
    R_upper = Rotation.from_rotvec(np.radians([0.0, 30.0, 0.0])).as_matrix()
    R_lower = Rotation.from_rotvec(np.radians([0.0, 0.0, 45.0])).as_matrix()
    rigid = _rigid(V, "hind_right_lower")
    local = knee + (V[rigid] - knee) @ R_lower.T  # the child's turn, in the rest frame
    np.testing.assert_allclose(posed[rigid], hip + (local - hip) @ R_upper.T, atol=1e-12)
    upper = _rigid(V, "hind_right_upper") & (_gap(V, BY_NAME["hind_right_lower"]) > 0.2)
    np.testing.assert_allclose(posed[upper], hip + (V[upper] - hip) @ R_upper.T, atol=1e-12)


def test_a_number_is_degrees_about_y_and_the_torso_turns_everything(figure):
    V, F = figure
    assert np.array_equal(analytic.articulated_figure_pose(V, {"tail": 30}),
                          analytic.articulated_figure_pose(V, {"tail": [0, 30.0, 0]}))
    turn = Rotation.from_rotvec(np.radians([0.0, 0.0, 20.0])).as_matrix()
    posed = analytic.articulated_figure_pose(V, {"torso": [0.0, 0.0, 20.0]})
    np.testing.assert_allclose(posed, V @ turn.T, atol=1e-12)  # about its centre, the origin
    assert meshes.signed_volume(posed, F) == pytest.approx(meshes.signed_volume(V, F),
                                                             rel=1e-12)


def test_the_pose_is_deterministic_and_keeps_the_facets_outward(figure):
    V, F = figure
    angles = {"neck": -20.0, "head": 15.0, "tail": 40.0, "front_right_upper": -25.0}
    posed = analytic.articulated_figure_pose(V, angles)
    assert np.array_equal(posed, analytic.articulated_figure_pose(V, dict(angles)))
    assert meshes.is_closed(F) and meshes.signed_volume(posed, F) > 0
    assert meshes.signed_volume(posed, F) == pytest.approx(meshes.signed_volume(V, F),
                                                             rel=0.01)


def test_bad_input_is_refused(figure):
    V, _ = figure
    with pytest.raises(ValueError, match="unknown joint.*'knee'.*front_left_lower"):
        analytic.articulated_figure_pose(V, {"knee": 10.0})
    for angle in (np.nan, [1.0, 2.0], "ten", [0.0, np.inf, 0.0], True):
        with pytest.raises(ValueError, match="angles\\['tail'\\]"):
            analytic.articulated_figure_pose(V, {"tail": angle})
    with pytest.raises(ValueError, match="mapping"):
        analytic.articulated_figure_pose(V, [("tail", 10.0)])
    for blend in (0.0, -1.0, np.nan, "2"):
        with pytest.raises(ValueError, match="blend"):
            analytic.articulated_figure_pose(V, {"tail": 10.0}, blend=blend)
    with pytest.raises(ValueError, match="V must be"):
        analytic.articulated_figure_pose(V[:, :2], {"tail": 10.0})
    assert set(CAPSULE_NAMES) >= {"torso", "tail"}
