"""The articulated figure's part labels: the capsule whose surface is nearest."""

import numpy as np
import pytest
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

import analytic
from analytic.articulated_skeleton import CAPSULE_NAMES, SKELETON


def _surface_point(capsule, t, angle):
    """A point of the capsule's cylinder at axis parameter ``t``, turned by ``angle``."""
    a, b = np.array(capsule.a), np.array(capsule.b)
    u = (b - a) / np.linalg.norm(b - a)
    x = np.cross(u, [0.0, 0.0, 1.0]) if abs(u[2]) < 0.9 else np.cross(u, [1.0, 0.0, 0.0])
    x /= np.linalg.norm(x)
    return a + t * (b - a) + capsule.radius * (np.cos(angle) * x + np.sin(angle) * np.cross(u, x))


def _far_points():
    """Points on every capsule, at the free end of its axis, around it."""
    points, labels = [], []
    for k, capsule in enumerate(SKELETON):
        t = 0.5 if capsule.name == "torso" else 0.85
        for angle in np.linspace(0, 2 * np.pi, 6, endpoint=False):
            point = _surface_point(capsule, t, angle)
            others = [c for c in SKELETON if c is not capsule]
            # keep the points that no other capsule comes near (some torso angles face legs)
            if min(_gap(point, c) for c in others) > 0.05:
                points.append(point)
                labels.append(k)
        end = np.array(capsule.b) + capsule.radius * np.subtract(capsule.b, capsule.a) \
            / np.linalg.norm(np.subtract(capsule.b, capsule.a))  # the free cap's pole
        points.append(end)
        labels.append(k)
    return np.array(points), np.array(labels)


def _gap(p, c):
    a, b = np.array(c.a), np.array(c.b)
    t = np.clip(np.dot(p - a, b - a) / np.dot(b - a, b - a), 0, 1)
    return np.linalg.norm(p - a - t * (b - a)) - c.radius


def test_points_on_a_capsule_far_from_the_joints_get_its_label():
    points, labels = _far_points()
    assert set(labels) == set(range(len(SKELETON)))
    parts = analytic.articulated_figure_parts(points)
    assert parts.dtype == np.int64 and parts.shape == (len(points),)
    np.testing.assert_array_equal(parts, labels)
    # a little off the surface, inside or outside, changes nothing
    rng = np.random.default_rng(1)
    np.testing.assert_array_equal(
        analytic.articulated_figure_parts(points + rng.normal(scale=0.005, size=points.shape)),
        labels)


def test_at_a_crease_the_label_is_one_of_the_two_capsules():
    torso = SKELETON[0]
    crease = [0.45, 0.2 + 0.12, -np.sqrt(torso.radius**2 - 0.32**2)]  # leg meets torso
    assert CAPSULE_NAMES[analytic.articulated_figure_parts([crease])[0]] in (
        "torso", "front_left_upper")


def test_each_part_of_the_figure_is_one_patch_of_facets():
    V, F = analytic.articulated_figure(n_torso=36, n_tail=8, iterations=5)
    parts = analytic.articulated_figure_parts(V[F].mean(axis=1))
    assert np.array_equal(np.unique(parts), np.arange(len(SKELETON)))
    # facets sharing an edge and a label, joined: one component per label, no stray island
    edges = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    facet = np.tile(np.arange(len(F)), 3)
    order = np.lexsort(edges.T[::-1])
    edges, facet = edges[order], facet[order]
    twin = np.all(edges[1:] == edges[:-1], axis=1)
    first, second = facet[:-1][twin], facet[1:][twin]
    same = parts[first] == parts[second]
    graph = coo_matrix((np.ones(same.sum()), (first[same], second[same])),
                       shape=(len(F), len(F)))
    _, component = connected_components(graph, directed=False)
    for k in range(len(SKELETON)):
        assert len(np.unique(component[parts == k])) == 1, CAPSULE_NAMES[k]


def test_empty_and_bad_input():
    assert analytic.articulated_figure_parts(np.zeros((0, 3))).shape == (0,)
    for bad in (np.zeros(3), np.zeros((4, 2)), [[0.0, np.inf, 0.0]], [["a", "b", "c"]]):
        with pytest.raises(ValueError, match="P (must|has)"):
            analytic.articulated_figure_parts(bad)
