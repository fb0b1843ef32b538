"""The benchmark's numpy path and its bare-Embree replay."""

import numpy as np

import analytic
from thickness import robust, sdf
from thickness.bench.__main__ import bare_seconds, relative_difference
from thickness.bench.numpy_path import robust_numpy_path


def test_the_numpy_path_still_gives_the_cores_values():
    V, F = analytic.torus(n_u=30, n_v=20)
    core = robust(V, F, n_tilde=5e3, seed=3)
    numpy_path = robust_numpy_path(V, F, n_tilde=5e3, seed=3)
    assert relative_difference(core, numpy_path) < 1e-12
    np.testing.assert_allclose(core, numpy_path, rtol=1e-12)


def test_the_replay_casts_every_ray_the_estimator_cast():
    V, F = analytic.torus(n_u=30, n_v=20)
    for estimator, parameters in ((robust, {"n_tilde": 5e3}), (sdf, {})):
        _, info = estimator(V, F, seed=1, return_info=True, **parameters)
        rays, seconds = bare_seconds(V, F, estimator, 2, seed=1, **parameters)
        assert rays == info["rays"] > 0 and seconds > 0
