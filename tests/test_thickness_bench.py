"""The benchmark's bare-Embree replay."""

import analytic
from thickness import robust, sdf
from thickness.bench.__main__ import bare_seconds


def test_the_replay_casts_every_ray_the_estimator_cast():
    V, F = analytic.torus(n_u=30, n_v=20)
    for estimator, parameters in ((robust, {"n_tilde": 5e3}), (sdf, {})):
        _, info = estimator(V, F, seed=1, return_info=True, **parameters)
        rays, seconds = bare_seconds(V, F, estimator, 2, seed=1, **parameters)
        assert rays == info["rays"] > 0 and seconds > 0
