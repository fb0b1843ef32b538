"""The articulated figure's mesh: one closed, outward, well-shaped and reproducible surface."""

from pathlib import Path

import manifold3d
import numpy as np
import pymeshlab
import pytest

import analytic
import meshes
from analytic.articulated_skeleton import SKELETON
from analytic.mesh_catalog import mesh_catalog
from pipeline.workflow_config import config_error

REPO = Path(__file__).resolve().parents[1]
COARSE = {"n_torso": 36, "n_tail": 8, "iterations": 5}  # as config/smoke.yaml's figure


@pytest.fixture(scope="module")
def figure():
    return analytic.articulated_figure()


def _edges(F):
    return np.unique(np.sort(F[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1), axis=0)


def _quality(V, F):
    """Longest edge^2 / area of every facet: 4 / sqrt(3) = 2.31 for an equilateral one."""
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    longest = np.max([np.sum((b - a) ** 2, 1), np.sum((c - b) ** 2, 1),
                      np.sum((a - c) ** 2, 1)], axis=0)
    return longest / (0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1))


def _single_fan_everywhere(F):
    """Whether the facets around every vertex form one cycle (no pinched vertex).

    The corners of vertex ``v`` give its link's directed edges (``a b c`` gives ``b -> c``
    at ``a``); following them from one of them must come back after exactly as many steps
    as ``v`` has facets.
    """
    nv = F.max() + 1
    corner = F.T.reshape(-1)
    start, end = F[:, [1, 2, 0]].T.reshape(-1), F[:, [2, 0, 1]].T.reshape(-1)
    keys = corner * nv + start
    order = np.argsort(keys)
    keys, successors = keys[order], end[order]
    if np.any(keys[1:] == keys[:-1]):
        return False
    degree = np.bincount(corner, minlength=nv)
    vertices = np.arange(nv)
    first = np.searchsorted(keys, vertices * nv)
    origin = keys[first] - vertices * nv
    node, back = origin.copy(), np.zeros(nv, dtype=np.int64)
    for step in range(1, degree.max() + 1):
        where = np.searchsorted(keys, vertices * nv + node)
        if np.any(keys[np.minimum(where, len(keys) - 1)] != vertices * nv + node):
            return False  # a link that does not close: an open edge
        node = successors[where]
        back[(node == origin) & (back == 0)] = step
    return bool(np.all(back == degree))


def test_the_figure_is_one_closed_manifold_outward_surface(figure):
    V, F = figure
    assert V.dtype == np.float64 and F.dtype == np.int64 and V.shape[1] == F.shape[1] == 3
    assert meshes.is_closed(F)
    assert len(np.unique(F)) == len(V)  # no unused vertex
    assert len(V) - len(_edges(F)) + len(F) == 2  # Euler characteristic of a sphere
    assert _single_fan_everywhere(F)
    assert meshes.signed_volume(V, F) > 0
    # every facet faces away from the axis of the capsule it belongs to
    centroids = V[F].mean(axis=1)
    part = analytic.articulated_figure_parts(centroids)
    a = np.array([c.a for c in SKELETON])[part]
    axis = np.array([c.b for c in SKELETON])[part] - a
    t = np.clip(np.einsum("ij,ij->i", centroids - a, axis) / np.einsum("ij,ij->i", axis, axis),
                0, 1)
    outward = centroids - (a + t[:, None] * axis)
    normal = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    assert np.all(np.einsum("ij,ij->i", normal, outward) > 0)


def test_the_figure_is_the_union_of_the_capsules(figure):
    V, F = figure
    capsules = []
    for c in SKELETON:
        sphere = manifold3d.Manifold.sphere(c.radius, 128)
        capsules.append(manifold3d.Manifold.batch_hull([sphere.translate(c.a),
                                                        sphere.translate(c.b)]))
    union = manifold3d.Manifold.batch_boolean(capsules, manifold3d.OpType.Add)
    # an inscribed polyhedron of edges h ~ 0.03 on radii >= 0.04 loses about 0.2% of volume
    assert meshes.signed_volume(V, F) == pytest.approx(union.volume(), rel=5e-3)
    # every vertex lies on the exact union's surface: on one capsule, inside none
    a, b = np.array([c.a for c in SKELETON]), np.array([c.b for c in SKELETON])
    radius = np.array([c.radius for c in SKELETON])
    t = np.clip(np.einsum("nkj,kj->nk", V[:, None] - a, b - a) / np.sum((b - a) ** 2, 1), 0, 1)
    signed = np.linalg.norm(V[:, None] - (a + t[..., None] * (b - a)), axis=2) - radius
    assert np.abs(signed.min(axis=1)).max() < 1e-12


def test_the_facets_are_many_and_well_shaped(figure):
    V, F = figure
    assert 10_000 <= len(F) <= 30_000
    quality = _quality(V, F)
    # 2.31 is equilateral. Below 10 no angle is under 11.3 degrees (longest edge c, height
    # h <= c tan(smallest angle), so c^2 / area = 2 c / h >= 2 / tan); the boolean union
    # the remesher starts from reaches 492,328, pymeshlab's defaults leave ~870. Measured:
    # 5.56 at most.
    assert quality.max() < 10.0 and np.median(quality) < 3.0


def test_the_tail_has_at_least_12_edges_around(figure):
    V, F = figure
    tail = SKELETON[-1]
    a, b = np.array(tail.a), np.array(tail.b)
    axis = (b - a) / np.linalg.norm(b - a)
    E = _edges(F)
    part = analytic.articulated_figure_parts((V[E[:, 0]] + V[E[:, 1]]) / 2)
    tail_edges = E[part == len(SKELETON) - 1]
    mean_edge = np.linalg.norm(V[tail_edges[:, 0]] - V[tail_edges[:, 1]], axis=1).mean()
    assert 2 * np.pi * tail.radius / mean_edge >= 12
    for fraction in (0.5, 0.65, 0.8):  # planes across the tail, away from the torso
        s = (V - (a + fraction * (b - a))) @ axis
        radial = np.linalg.norm(V - a - np.outer((V - a) @ axis, axis), axis=1)
        crossing = (np.sign(s[E[:, 0]]) != np.sign(s[E[:, 1]])) & (radial[E[:, 0]] < 0.08)
        # a ring of n edges around a tube is crossed by 2 n edges (n rungs, n diagonals)
        assert np.count_nonzero(crossing) >= 24


def test_the_figure_is_reproducible_bit_for_bit(figure):
    V, F = figure
    # pymeshlab keeps some filter parameters from one call to the next in a process: a call
    # with other settings in between must change nothing
    mesh_set = pymeshlab.MeshSet()
    mesh_set.add_mesh(pymeshlab.Mesh(vertex_matrix=V, face_matrix=F))
    mesh_set.meshing_isotropic_explicit_remeshing(iterations=1, checksurfdist=True,
                                                featuredeg=30.0, adaptive=True)
    V2, F2 = analytic.articulated_figure()
    assert np.array_equal(V, V2) and np.array_equal(F, F2)


def test_building_the_figure_leaves_pymeshlab_s_defaults_alone():
    # pymeshlab takes the values of a call as the next call's defaults; the figure's last
    # pass has splitflag=False, which would stop a later default remeshing from splitting
    V, F = analytic.ellipsoid(1.0, 0.2, 1.0, 24, 24)

    def remeshed():
        mesh_set = pymeshlab.MeshSet()
        mesh_set.add_mesh(pymeshlab.Mesh(vertex_matrix=V, face_matrix=F))
        mesh_set.meshing_isotropic_explicit_remeshing(targetlen=pymeshlab.PureValue(0.05))
        return mesh_set.current_mesh().vertex_matrix()

    before = remeshed()
    analytic.articulated_figure(**COARSE)
    assert np.array_equal(remeshed(), before)


def test_bad_resolutions_are_refused():
    for bad in ({"n_torso": 8}, {"n_tail": 2}, {"iterations": 0}, {"n_torso": 84.0},
                {"n_tail": True}):
        with pytest.raises(ValueError, match="must be an integer"):
            analytic.articulated_figure(**bad)


def test_a_config_entry_goes_through_the_schema_and_the_catalog():
    config = {"analytic": {"figure": {"shape": "articulated_figure", "params": {},
                                      "resolution": dict(COARSE)}}}
    assert config_error(config, REPO / "config" / "schema.yaml") is None
    entry = mesh_catalog(config, REPO)["figure"]
    V, F = analytic.make_shape("articulated_figure", **entry["params"], **entry["resolution"])
    assert entry["params"] == {} and entry["resolution"] == COARSE and entry["facets"] == len(F)
    assert meshes.is_closed(F) and meshes.signed_volume(V, F) > 0
    truth = analytic.facet_truth("articulated_figure", V, F, **entry["params"])
    radii = {c.radius for c in SKELETON}
    assert truth.shape == (len(F),) and set(np.unique(truth[np.isfinite(truth)])) == radii
    wrong = {"analytic": {"figure": {"shape": "articulated_figure", "params": {"scale": 2.0}}}}
    with pytest.raises(ValueError, match="analytic.figure.params"):
        mesh_catalog(wrong, REPO)
    wrong = {"analytic": {"figure": {"shape": "articulated_figure", "params": {},
                                     "resolution": {"n_lon": 30}}}}
    with pytest.raises(ValueError, match="analytic.figure.resolution.*n_torso, n_tail"):
        mesh_catalog(wrong, REPO)
