"""Bad input gets a clear error; unusual but valid input gets finite values."""

import numpy as np
import pytest

import analytic
import thickness

ESTIMATORS = [thickness.robust, thickness.sdf]
FAST = {thickness.robust: {"n_tilde": 5e3}, thickness.sdf: {}}


@pytest.mark.parametrize("method", ESTIMATORS)
@pytest.mark.parametrize(
    "V, F, message",
    [
        (np.zeros((3, 3)), np.zeros((0, 3), dtype=int), "no faces"),
        (np.eye(4, 3), np.array([[0, 1, 2, 3]]), "triangles"),
        (np.eye(3), np.array([[0, 1, 5]]), "indices must lie in"),
        (np.array([[0, 0, 0], [1, 0, 0], [0, np.nan, 1.0]]), np.array([[0, 1, 2]]), "non-finite"),
        (np.zeros((0, 3)), np.array([[0, 1, 2]]), "vertices"),
    ],
)
def test_bad_meshes_are_refused_with_a_clear_error(method, V, F, message):
    with pytest.raises(ValueError, match=message):
        method(V, F)


@pytest.mark.parametrize("method", ESTIMATORS)
def test_an_inside_out_mesh_is_reoriented_with_a_warning(method):
    V, F = analytic.sphere(1.0, 16, 12)
    with pytest.warns(UserWarning, match="inside-out"):
        flipped = method(V, F[:, ::-1], seed=0, **FAST[method])
    assert np.all(np.isfinite(flipped))
    np.testing.assert_allclose(np.median(flipped), np.median(method(V, F, **FAST[method])),
                               rtol=0.05)


@pytest.mark.parametrize("method", ESTIMATORS)
def test_degenerate_facets_get_nan_and_are_counted(method):
    V, F = analytic.sphere(1.0, 16, 12)
    F = np.vstack([F, [[0, 0, 1]], [[3, 3, 3]]])
    values, info = method(V, F, return_info=True, **FAST[method])
    assert info["degenerate"] == 2
    assert np.all(np.isnan(values[-2:])) and np.all(np.isfinite(values[:-2]))


@pytest.mark.parametrize("method", ESTIMATORS)
def test_an_open_hemisphere_gives_finite_values(method):
    V, F = analytic.sphere(1.0, 24, 16)
    F = F[V[F].mean(axis=1)[:, 2] > 0]
    # rays from near the pole all leave through the opening: only the literal Algorithm 3
    # gives those queries a value (their search is not bounded by an own point)
    unbounded = {"bounded_search": False} if method is thickness.robust else {}
    values = method(V, F, **FAST[method], **unbounded)
    assert np.all(np.isfinite(values)) and np.all(values > 0)


def test_on_an_open_hemisphere_the_bounded_search_leaves_queries_without_own_point_nan():
    V, F = analytic.sphere(1.0, 24, 16)
    F = F[V[F].mean(axis=1)[:, 2] > 0]
    bounded, info = thickness.robust(V, F, n_tilde=5e3, return_info=True)
    literal = thickness.robust(V, F, n_tilde=5e3, bounded_search=False)
    nan = np.isnan(bounded)
    assert nan.sum() == info["no_visible_queries"] > 0
    # the facets around the pole, whose cones all escape through the opening
    assert V[F[nan]].mean(axis=1)[:, 2].min() > 0.4
    np.testing.assert_array_equal(bounded[~nan], literal[~nan])


def test_bad_robust_parameters_are_refused():
    V, F = analytic.sphere(1.0, 8, 6)
    for kwargs, name in [
        ({"k": 0}, "k"), ({"k": 3, "k_over_n": 0.1}, "k or k_over_n"), ({"tau": -1}, "tau"),
        ({"step": 5.0}, "step"), ({"d_max": 0}, "d_max"), ({"n_tilde": 0}, "n_tilde"),
        ({"queries": (np.zeros((2, 3)), np.array([0]))}, "one facet per point"),
    ]:
        with pytest.raises(ValueError, match=name):
            thickness.robust(V, F, **kwargs)
