"""The shared private helper: the rules every metric inherits."""

import doctest
import importlib
import warnings

import numpy as np
import pytest

from metrics import _stats


def test_mean_std_propagates_nan_per_facet():
    mu, sigma = _stats.mean_std(np.array([[1.0, np.nan], [3.0, 1.0]]))
    assert mu[0] == 2.0 and sigma[0] == 1.0
    assert np.isnan(mu[1]) and np.isnan(sigma[1])


def test_ratio_metric_counts_nan_and_zero_separately():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        metric = _stats.ratio_metric(
            np.array([1.0, np.nan, 1.0, 0.0, 3.0]), np.array([2.0, 1.0, 0.0, np.nan, 1.0])
        )
    np.testing.assert_array_equal(np.isnan(metric.local), [False, True, True, True, False])
    assert metric.global_value == 1.75
    assert metric.left_out == 3 and metric.left_out_zero == 1 and metric.facets == 2


def test_identity_mapping():
    np.testing.assert_array_equal(_stats.as_mapping(None, 3, 3), [0, 1, 2])


def test_runs_coerced_to_float64():
    runs = _stats.as_runs([[1, 2]])
    assert runs.dtype == np.float64 and runs.shape == (1, 2)


def test_nan_allowed_inf_and_negative_not():
    _stats.check_values(np.array([np.nan, 0.0]), "x")
    with pytest.raises(ValueError, match="x contains 1 infinite"):
        _stats.check_values(np.array([-np.inf, 1.0]), "x")
    with pytest.raises(ValueError, match="x contains 2 negative"):
        _stats.check_values(np.array([-1.0, -2.0, 1.0]), "x")


@pytest.mark.parametrize("name", ["instability", "accuracy", "robustness", "scale_estimate"])
def test_docstring_examples(name):
    module = importlib.import_module(f"metrics.{name}")
    assert doctest.testmod(module).failed == 0
