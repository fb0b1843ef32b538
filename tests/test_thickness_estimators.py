"""The estimator registry: every registered estimator is called alike and says what it is."""

import numpy as np
import pytest

import analytic
from thickness import estimators


def test_the_registry_names_the_benchmarks_estimators_in_order():
    assert estimators.names()[:4] == ("sdf", "t", "libigl_sdf", "inscribed_sphere")


@pytest.mark.parametrize("name", estimators.names())
def test_every_estimator_gives_one_radius_per_facet_and_its_info(name):
    V, F = analytic.sphere(1.0, 10, 8)
    settings = {"n_tilde": 2000} if name == "t" else {}
    values, info = estimators.estimator(name).estimate(V, F, seed=3, return_info=True, **settings)
    assert values.shape == (len(F),) and values.dtype == np.float64
    assert np.isfinite(values).all()
    assert 0.2 < np.median(values) < 1.05  # a radius of the unit sphere, not a diameter
    assert {"seconds", "rays", "n", "k"} <= set(info)
    assert isinstance(estimators.label(name), str) and estimators.label(name)


@pytest.mark.parametrize("name", estimators.names())
def test_a_deterministic_estimator_ignores_its_seed_and_a_random_one_does_not(name):
    V, F = analytic.sphere(1.0, 10, 8)
    settings = {"n_tilde": 2000} if name == "t" else {}
    module = estimators.estimator(name)
    first = module.estimate(V, F, seed=0, **settings)
    again = module.estimate(V, F, seed=0, **settings)
    other = module.estimate(V, F, seed=1, **settings)
    np.testing.assert_array_equal(first, again)
    assert np.array_equal(first, other) == estimators.deterministic(name)


def test_t_holds_k_over_n_of_the_reference_and_the_others_hold_nothing():
    assert estimators.held_settings("t", {"k": 50, "n": 1000}) == {"k_over_n": 0.05}
    assert estimators.holds_reference_settings("t")
    for name in ("sdf", "libigl_sdf", "inscribed_sphere"):
        assert not estimators.holds_reference_settings(name)
        assert estimators.held_settings(name, {"k": 1, "n": 2}) == {}


def test_an_unknown_estimator_is_refused_with_the_registered_names():
    with pytest.raises(ValueError, match="unknown estimator 'sfd': choose one of sdf, t"):
        estimators.estimator("sfd")
