"""Shared seeds hide an estimator's own noise from R; independent seeds show it."""

import analytic
from metrics.seed_protocol import seed_protocol


def test_independent_seeds_put_r_at_the_floor_for_a_tiny_distortion():
    V, F = analytic.sphere(1.0, 12, 10)
    r = seed_protocol(V, F, "sdf", level=1e-5, q=3)
    # a 1e-5 noise barely moves delta_SDF: with shared seeds R is a fraction of its floor,
    # with independent seeds R is the floor (to within the noise)
    assert r["shared"] < 0.2 * r["floor"]
    assert abs(r["independent"] - r["floor"]) < 0.2 * r["floor"]
