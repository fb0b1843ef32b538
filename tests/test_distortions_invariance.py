"""Distortions the estimators are invariant to, measured with the metrics end to end."""

import numpy as np
import pytest

import analytic
import distortions
import metrics
import thickness

FAST = {"n_tilde": 2e4}


@pytest.fixture(scope="module")
def torus_reference():
    V, F = analytic.torus(2.0, 0.5, 24, 16)
    runs = np.array([thickness.robust(V, F, seed=seed, **FAST) for seed in range(2)])
    return V, F, runs


@pytest.mark.parametrize("angle", [30.0, 90.0])
def test_rigid_motion_leaves_t_unchanged_within_the_instability(torus_reference, angle):
    V, F, reference = torus_reference
    V2, F2 = distortions.apply("rigid", V, F, angle)
    moved = np.array([thickness.robust(V2, F2, seed=seed, **FAST) for seed in range(2)])
    error = metrics.robustness(reference, moved)
    instability = metrics.instability(reference)
    assert error.left_out == 0
    assert error.global_value < 2.0 * instability.global_value + 1e-3


@pytest.mark.parametrize("alpha", [1e-3, 1e3])
def test_scaling_is_recovered_by_the_scale_estimate(torus_reference, alpha):
    V, F, reference = torus_reference
    V2, F2 = distortions.apply("scaling", V, F, alpha)
    scaled = np.array([thickness.robust(V2, F2, seed=seed, **FAST) for seed in range(2)])
    estimate = metrics.scale_estimate(reference, scaled)
    assert abs(estimate.global_value - alpha) / alpha < 1e-4
