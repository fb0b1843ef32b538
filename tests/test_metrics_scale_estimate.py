import numpy as np
import pytest

from metrics import scale_estimate


@pytest.mark.parametrize("alpha", [1e-3, 0.37, 1.0, 12.5, 1e3])
def test_scaled_runs_give_alpha(alpha):
    rng = np.random.default_rng(1)
    ref = rng.uniform(0.2, 3.0, size=(4, 500))
    ratios, estimate = scale_estimate(ref, alpha * ref)
    assert abs(estimate - alpha) / alpha < 1e-12
    np.testing.assert_allclose(ratios, alpha, rtol=1e-12)


def test_direction_is_distorted_over_reference():
    # SPEC section 7: alpha~ = mean mu(f') / mu(f); the paper's text has the inverse
    _, estimate = scale_estimate([1.0, 2.0], [3.0, 6.0])
    assert estimate == 3.0


def test_means_and_runs_agree():
    runs = np.array([[1.0, 2.0], [3.0, 2.0]])  # mu = [2, 2]
    assert scale_estimate(runs, [4.0, 6.0]).global_value == 2.5
    assert scale_estimate([2.0, 2.0], [4.0, 6.0]).global_value == 2.5


def test_mapping_applied():
    _, estimate = scale_estimate([1.0, 2.0], [4.0, 2.0], mapping=[1, 0])
    assert estimate == 2.0


def test_nan_and_zero_left_out():
    result = scale_estimate([1.0, np.nan, 0.0, 2.0], [2.0, 1.0, 1.0, np.nan])
    np.testing.assert_array_equal(np.isnan(result.local), [False, True, True, True])
    assert result.global_value == 2.0
    assert result.left_out == 3 and result.left_out_zero == 1


def test_shape_errors():
    with pytest.raises(ValueError, match="ref_mu"):
        scale_estimate([[[1.0]]], [1.0])
    with pytest.raises(ValueError, match="2 facets and the distorted mesh 3"):
        scale_estimate([1.0, 1.0], [1.0, 1.0, 1.0])
