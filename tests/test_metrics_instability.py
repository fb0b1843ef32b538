import numpy as np
import pytest

from metrics import Metric, instability


def test_hand_computed():
    # mu = [2, 2], sigma (ddof 0) = [1, 0]
    result = instability([[1.0, 2.0], [3.0, 2.0]])
    local, value = result
    np.testing.assert_array_equal(local, [0.5, 0.0])
    assert value == 0.25
    assert isinstance(result, Metric) and result.left_out == 0 and result.facets == 2


def test_population_std_not_sample_std():
    # four runs 1, 2, 3, 4: mu = 2.5, population variance = 1.25
    local, _ = instability(np.array([[1.0], [2.0], [3.0], [4.0]]))
    assert local[0] == pytest.approx(np.sqrt(1.25) / 2.5, abs=0, rel=1e-15)


def test_single_run_is_perfectly_stable():
    local, value = instability([[1.0, 3.0, 7.0]])
    np.testing.assert_array_equal(local, 0.0)
    assert value == 0.0


def test_nan_facet_left_out_and_counted():
    runs = [[1.0, 2.0, 5.0], [3.0, np.nan, 5.0]]
    result = instability(runs)
    local, value = result
    assert np.isnan(local[1])
    np.testing.assert_array_equal(local[[0, 2]], [0.5, 0.0])
    assert value == 0.25
    assert result.left_out == 1 and result.left_out_zero == 0 and result.facets == 2


def test_zero_mean_left_out_and_counted():
    result = instability([[0.0, 1.0], [0.0, 3.0]])
    assert np.isnan(result.local[0]) and result.local[1] == 0.5
    assert result.global_value == 0.5
    assert result.left_out == 1 and result.left_out_zero == 1


def test_all_left_out_is_explicit(recwarn):
    result = instability([[np.nan, 0.0], [1.0, 0.0]])
    assert np.isnan(result.global_value)
    assert result.left_out == 2 and result.facets == 0
    assert len(recwarn) == 0


@pytest.mark.parametrize("runs", [[1.0, 2.0], [[[1.0]]], np.zeros((0, 3)), np.zeros((2, 0))])
def test_shape_errors(runs):
    with pytest.raises(ValueError, match=r"runs must be a \(q, nf\) array"):
        instability(runs)


@pytest.mark.parametrize("bad", [np.inf, -1.0])
def test_inf_and_negative_rejected(bad):
    with pytest.raises(ValueError, match="infinite|negative"):
        instability([[1.0, bad]])


def test_non_numeric_rejected():
    with pytest.raises(ValueError, match="runs must be"):
        instability([["a", "b"]])
