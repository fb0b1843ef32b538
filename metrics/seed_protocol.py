"""R under the two seed protocols beside the floor: ``python -m metrics.seed_protocol``."""

import numpy as np

import analytic
import distortions
import thickness
from metrics.robustness import robustness


def seed_protocol(V, F, method, *, level=1e-4, q=4, **parameters):
    """Global R of noise at ``level`` with shared and with independent seeds, and the floor.

    Parameters
    ----------
    V : (nv, 3) float
    F : (nf, 3) int
    method : {"sdf", "t"}
    level : float
        Noise amplitude, a fraction of the bounding-box diagonal (distortion seed 0).
    q : int
        Runs per seed set.
    **parameters
        Settings of the estimator.

    Returns
    -------
    dict
        ``shared`` (distorted runs with the reference's seeds 0..q-1), ``independent``
        (seeds q..2q-1) and ``floor`` (the undistorted mesh with seeds q..2q-1), as fractions;
        ``k`` (t's neighbours on the reference, None for δ_SDF) and ``seconds`` (the mean wall
        time of a reference run).
    """
    estimator = {"sdf": thickness.sdf, "t": thickness.robust}[method]
    V2, F2 = distortions.apply("noise", V, F, level, seed=0)

    def runs(V, F, first):
        done = [estimator(V, F, seed=s, return_info=True, **parameters)
                for s in range(first, first + q)]
        return np.array([values for values, _ in done]), [info for _, info in done]

    reference, infos = runs(V, F, 0)
    return {"shared": robustness(reference, runs(V2, F2, 0)[0]).global_value,
            "independent": robustness(reference, runs(V2, F2, q)[0]).global_value,
            "floor": robustness(reference, runs(V, F, q)[0]).global_value,
            "k": infos[0]["k"], "seconds": float(np.mean([i["seconds"] for i in infos]))}


def main():
    meshes = {"sphere 16 x 16": analytic.sphere(1.0, 16, 16),
              "cigar 40 x 40": analytic.ellipsoid(0.2, 0.2, 1.0, n_lon=40, n_lat=40)}
    print("noise s = 1e-4, q = 4, t at n_tilde = 1e4")
    for name, (V, F) in meshes.items():
        for method, parameters in (("sdf", {}), ("t", {"n_tilde": 1e4})):
            r = seed_protocol(V, F, method, **parameters)
            print(f"{name:16s} {method:4s} R shared {100 * r['shared']:.3f}%  independent "
                  f"{100 * r['independent']:.3f}%  floor {100 * r['floor']:.3f}%", flush=True)


if __name__ == "__main__":
    main()
