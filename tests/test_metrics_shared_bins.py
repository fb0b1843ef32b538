import numpy as np
import pytest

from metrics import histogram, shared_bins


def test_spans_both_inputs():
    edges = shared_bins([1.0, 2.0, np.nan], [[0.5, 3.0]], bins=5)
    np.testing.assert_allclose(edges, np.linspace(0.5, 3.0, 6), rtol=0, atol=1e-15)


def test_nothing_outside_either_histogram():
    rng = np.random.default_rng(0)
    a, b = rng.normal(1.0, 0.1, 300), rng.normal(1.2, 0.3, 200)
    edges = shared_bins(a, b, bins=20)
    assert histogram(a, edges).outside == 0 and histogram(b, edges).outside == 0


def test_rule_name():
    edges = shared_bins(np.arange(100.0), np.arange(50.0), bins="auto")
    assert edges[0] == 0.0 and edges[-1] == 99.0


def test_constant_values_widened():
    np.testing.assert_array_equal(shared_bins([1.0], [1.0], bins=2), [0.5, 1.0, 1.5])


@pytest.mark.parametrize(
    "a, b, bins, message",
    [
        ([np.nan], [np.nan], 4, "no finite value"),
        ([np.inf], [1.0], 4, "inf"),
        ([1.0], [2.0], 0, "positive integer"),
        ([1.0], [2.0], 2.5, "positive integer"),
    ],
)
def test_errors(a, b, bins, message):
    with pytest.raises(ValueError, match=message):
        shared_bins(a, b, bins=bins)
