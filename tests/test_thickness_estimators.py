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
    # a module of an estimator, a private name, a path: none is an estimator
    for name in ("sdf.shape_diameter", "_private", "../t", "", None):
        with pytest.raises(ValueError, match="unknown estimator"):
            estimators.estimator(name)


def test_a_job_imports_its_own_estimator_and_no_other():
    import subprocess
    import sys

    probe = ("import sys; from thickness import estimators; e = estimators.estimator('sdf'); "
             "estimators.deterministic('sdf'); estimators.unavailable('sdf'); "
             "print(sorted({m.split('.')[2] for m in sys.modules "
             "if m.startswith('thickness.estimators.')}))")
    seen = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert seen.stdout.strip() == "['sdf']"


def test_the_public_names_are_the_estimators_functions_imported_on_first_use():
    import ast
    import importlib
    import subprocess
    import sys
    from pathlib import Path

    import thickness

    assert sorted(thickness.__all__) == sorted(thickness._PUBLIC)
    for name, module in thickness._PUBLIC.items():
        assert getattr(thickness, name) is getattr(importlib.import_module(module), name)
        assert callable(getattr(thickness, name))
    # the names for type checkers (and the workflow's code fingerprints) are the same ones
    tree = ast.parse(Path(thickness.__file__).read_text())
    checked = next(node for node in tree.body if isinstance(node, ast.If))
    assert {(s.module, s.names[0].name) for s in checked.body} == {
        (m, n) for n, m in thickness._PUBLIC.items()}
    # `import thickness` alone imports none of them
    code = ("import sys, thickness; "
            "print(sorted(m for m in sys.modules if m.startswith('thickness')))")
    done = subprocess.run([sys.executable, "-c", code],
                          capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "['thickness']"
