import numpy as np
import pytest

from metrics import accuracy


def test_hand_computed():
    # mu = [2, 2]; |2 - 2| / 2 = 0, |2 - 4| / 4 = 0.5
    local, value = accuracy([[1.0, 2.0], [3.0, 2.0]], [2.0, 4.0])
    np.testing.assert_array_equal(local, [0.0, 0.5])
    assert value == 0.25


def test_over_and_under_estimates_count_alike():
    local, value = accuracy([[1.5, 0.5]], [1.0, 1.0])
    np.testing.assert_array_equal(local, [0.5, 0.5])
    assert value == 0.5


def test_nan_in_runs_or_truth_left_out():
    runs = [[1.0, 2.0, 3.0, 4.0], [1.0, np.nan, 3.0, 4.0]]
    truth = [2.0, 2.0, np.nan, 4.0]
    result = accuracy(runs, truth)
    np.testing.assert_array_equal(np.isnan(result.local), [False, True, True, False])
    assert result.global_value == 0.25  # mean of 0.5 and 0
    assert result.left_out == 2 and result.facets == 2


def test_zero_truth_left_out_and_counted():
    result = accuracy([[1.0, 1.0]], [0.0, 2.0])
    assert np.isnan(result.local[0]) and result.global_value == 0.5
    assert result.left_out == 1 and result.left_out_zero == 1


def test_truth_shape_must_match():
    with pytest.raises(ValueError, match="truth has 3 facets, the runs have 2"):
        accuracy([[1.0, 2.0]], [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=r"truth must be an \(nf,\) array"):
        accuracy([[1.0, 2.0]], [[1.0, 2.0]])


def test_runs_shape_error():
    with pytest.raises(ValueError, match=r"runs must be a \(q, nf\) array"):
        accuracy([1.0, 2.0], [1.0, 2.0])


def test_on_analytic_sphere():
    import analytic

    V, F = analytic.sphere()
    truth = analytic.facet_truth("sphere", V, F, radius=1.0)
    runs = np.vstack([0.9 * truth, 1.1 * truth])  # mu == truth
    local, value = accuracy(runs, truth)
    assert np.max(local) < 1e-15 and value < 1e-15
