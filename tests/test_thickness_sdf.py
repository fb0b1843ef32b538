"""delta_SDF: its statistics against plain versions, and its values on analytic shapes."""

import numpy as np
import pytest
from sequential_reference import bilateral_pass_sequential, outlier_robust_mean_sequential

import analytic
import thickness
from thickness.facet_neighbours import facet_neighbours
from thickness.sdf import _bilateral_pass, _fill_from_neighbours, _outlier_robust_mean


def test_outlier_robust_mean_equals_the_plain_loop():
    rng = np.random.default_rng(1)
    lengths = rng.gamma(2.0, 1.0, size=(200, 31))
    lengths[rng.random(lengths.shape) < 0.2] = np.nan
    lengths[5] = np.nan
    np.testing.assert_allclose(
        _outlier_robust_mean(lengths), outlier_robust_mean_sequential(lengths), rtol=1e-14
    )


def test_bilateral_pass_equals_the_plain_loop():
    V, F = analytic.sphere(1.0, 9, 7)
    values = np.random.default_rng(2).uniform(0.5, 1.5, len(F))
    values[[0, 10]] = values[[1, 11]]  # some equal neighbours, one flat window
    rows, cols = facet_neighbours(F, len(V))
    np.testing.assert_allclose(
        _bilateral_pass(values, rows, cols), bilateral_pass_sequential(values, F), rtol=1e-14
    )


def test_a_regular_mesh_has_twelve_neighbours_per_facet():
    V, F = analytic.torus(2.0, 0.5, 20, 20)
    rows, _ = facet_neighbours(F, len(V))
    assert np.all(np.bincount(rows) == 12)  # patch size m = 6 i w (i w + 1) = 72 for i = 3


def test_missing_values_are_filled_from_neighbours_ring_by_ring():
    V, F = analytic.sphere(1.0, 8, 6)
    rows, cols = facet_neighbours(F, len(V))
    values = np.full(len(F), np.nan)
    values[0] = 2.0
    filled = _fill_from_neighbours(values, rows, cols)
    np.testing.assert_array_equal(filled, 2.0)


def test_the_robust_mean_of_sphere_chords_matches_its_closed_form():
    # chords 2 cos(theta) of Eq. 3 at 60 degrees; the lengths kept lie within one standard
    # deviation of the median, i.e. lambda^2 in [x0, 3] with cos = 1/sqrt(1 + lambda^2):
    # half their mean is (2 / sqrt(1 + x) integrated) / (3 - x0) = 0.605 for many rays
    # (with 30 rays per facet the sample median and spread move it to about 0.617)
    rng = np.random.default_rng(0)
    lam2 = rng.uniform(0.0, 3.0, size=(100, 20000))
    chords = 2.0 / np.sqrt(1.0 + lam2)
    half_mean = 0.5 * _outlier_robust_mean(chords)
    mean_cos, mean_cos2 = 2.0 / 3.0, np.log(4.0) / 3.0
    median_cos = 1.0 / np.sqrt(2.5)
    x0 = 1.0 / (median_cos + np.sqrt(mean_cos2 - mean_cos**2)) ** 2 - 1.0
    closed_form = 2.0 * (2.0 - np.sqrt(1.0 + x0)) / (3.0 - x0)
    assert abs(np.mean(half_mean) - closed_form) < 0.003
    assert 0.60 < closed_form < 0.61


def test_same_seed_same_values_other_seed_other_values():
    V, F = analytic.torus(2.0, 0.5, 20, 12)
    a = thickness.sdf(V, F, seed=4)
    np.testing.assert_array_equal(a, thickness.sdf(V, F, seed=4))
    assert not np.array_equal(a, thickness.sdf(V, F, seed=5))


def test_info_counts_rays_and_facets():
    V, F = analytic.sphere()
    values, info = thickness.sdf(V, F, return_info=True)
    assert values.shape == (1740,) and values.dtype == np.float64
    assert info["n"] == 1740 and info["rays"] >= 1740 * 31
    assert info["filled_from_neighbours"] == 0 and info["degenerate"] == 0


@pytest.mark.parametrize("kwargs", [{"rays": 0}, {"cone_angle": 90}, {"smoothing_iterations": -1}])
def test_bad_parameters_are_refused(kwargs):
    V, F = analytic.sphere(1.0, 8, 6)
    with pytest.raises(ValueError, match=next(iter(kwargs))):
        thickness.sdf(V, F, **kwargs)
