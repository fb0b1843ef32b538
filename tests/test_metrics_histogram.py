import numpy as np
import pytest

from metrics import Histogram, histogram


def test_hand_computed_mass():
    mass, edges = histogram([0.1, 0.2, 0.6, 1.0], bins=[0.0, 0.5, 1.0])
    np.testing.assert_array_equal(mass, [0.5, 0.5])  # last bin closed: 1.0 counted
    np.testing.assert_array_equal(edges, [0.0, 0.5, 1.0])


def test_mass_sums_to_one_with_count_bins():
    result = histogram(np.random.default_rng(0).uniform(0, 1, 1000), bins=17)
    assert isinstance(result, Histogram)
    assert result.mass.shape == (17,) and result.edges.shape == (18,)
    assert result.mass.sum() == pytest.approx(1.0, abs=1e-12)
    assert result.counted == 1000 and result.left_out == 0 and result.outside == 0


def test_nan_dropped_and_counted():
    result = histogram([0.25, np.nan, 0.75, np.nan], bins=[0.0, 0.5, 1.0])
    np.testing.assert_array_equal(result.mass, [0.5, 0.5])
    assert result.counted == 2 and result.left_out == 2


def test_outside_values_counted():
    result = histogram([-1.0, 0.25, 0.25, 0.75, 2.0], bins=[0.0, 0.5, 1.0])
    np.testing.assert_array_equal(result.mass, [2 / 3, 1 / 3])
    assert result.counted == 3 and result.outside == 2


def test_weights():
    mass, _ = histogram([0.25, 0.75], bins=[0.0, 0.5, 1.0], weights=[3.0, 1.0])
    np.testing.assert_array_equal(mass, [0.75, 0.25])


def test_runs_array_is_flattened():
    result = histogram([[0.25, 0.75], [0.25, 0.25]], bins=[0.0, 0.5, 1.0])
    np.testing.assert_array_equal(result.mass, [0.75, 0.25])


def test_nothing_counted_gives_nan_mass():
    result = histogram([np.nan, 5.0], bins=[0.0, 1.0])
    assert np.all(np.isnan(result.mass))
    assert result.counted == 0 and result.left_out == 1 and result.outside == 1


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"values": [1.0, np.inf]}, "inf"),
        ({"values": [1.0], "bins": [1.0]}, "at least 2"),
        ({"values": [1.0], "bins": [0.0, 2.0, 1.0]}, "strictly increasing"),
        ({"values": [1.0], "bins": 0}, "positive integer"),
        ({"values": [np.nan], "bins": 4}, "no finite value"),
        ({"values": [1.0, 2.0], "weights": [1.0]}, "weights has 1"),
        ({"values": [1.0], "weights": [-1.0]}, "non-negative"),
    ],
)
def test_errors(kwargs, message):
    with pytest.raises(ValueError, match=message):
        histogram(**kwargs)
