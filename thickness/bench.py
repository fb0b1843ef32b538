"""``python -m thickness.bench``: how fast both estimators are, against bare Embree.

For the paper's 1,740-facet sphere and a 19,800-facet ellipsoid, at Table 3 settings, it
prints per method: n, k, rays cast, thread-seconds inside Embree, total seconds, the share
of the wall time spent inside Embree, and Mrays/s; then the wall time bare Embree needs on the same threads for the same number of
first-hit and occlusion rays of the same kind (pre-built float32 arrays, no Python work
between calls), and the ratio of the two.
"""

import argparse
import time

import numpy as np

import analytic

from .cone_directions import cone_directions
from .facet_frames import facet_frames
from .ray_caster import RayCaster, thread_count
from .robust import robust
from .sdf import sdf

_BATCH = 1 << 20


def bare_embree_seconds(V, F, intersect_rays, occlusion_rays, seed=0):
    """Wall time of bare Embree calls for that many rays of the estimators' kinds.

    First-hit rays leave facet centroids inwards within 25 degrees of the normal; occlusion
    rays join centroids to points half-way along their normal chord, as visibility queries
    do. Rays are built beforehand and cast in batches of ``2**20`` shared by the threads.
    """
    rng = np.random.default_rng(seed)
    caster = RayCaster(V, F)
    centroids, inward, _, _ = facet_frames(V, F, caster.diagonal)
    local = caster.local(centroids)
    facets = rng.integers(0, len(F), _BATCH)
    directions = cone_directions(inward[facets], 1, 25.0, rng)[:, 1]
    chord, _ = caster.first_hit_local(local[facets], inward[facets], facets)
    chord = np.where(np.isfinite(chord), chord, 0.1)
    batches = {
        "INTERSECT": (local[facets] + 1e-6 * directions, directions, np.full(_BATCH, 1e30)),
        "OCCLUDED": (local[facets] + 1e-6 * inward[facets], inward[facets], 0.5 * chord),
    }
    batches = {
        query: tuple(np.ascontiguousarray(a, dtype=np.float32) for a in arrays)
        for query, arrays in batches.items()
    }
    scene, threads = caster._scene, caster.threads
    bounds = np.linspace(0, _BATCH, threads + 1).astype(int)

    def cast(query, count):
        origins, directions, limit = batches[query]
        pieces = [slice(bounds[i], min(bounds[i + 1], bounds[i] + count // threads + 1))
                  for i in range(threads)]
        caster.map(
            lambda piece: scene.run(origins[piece], directions[piece], dists=limit[piece],
                                    query=query),
            pieces,
        )

    began = time.perf_counter()
    for query, total in (("INTERSECT", intersect_rays), ("OCCLUDED", occlusion_rays)):
        for start in range(0, total, _BATCH):
            cast(query, min(_BATCH, total - start))
    seconds = time.perf_counter() - began
    caster.close()
    return seconds


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m thickness.bench", description=__doc__)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    meshes = {
        "sphere (1,740 facets)": analytic.sphere(),
        "ellipsoid 0.5 x 0.8 x 1 (19,800 facets)": analytic.ellipsoid(0.5, 0.8, 1.0),
    }
    print(f"threads: {thread_count()}")
    header = (f"{'mesh':42} {'method':6} {'n':>7} {'k':>5} {'rays':>10} {'embree s':>9} "
              f"{'total s':>8} {'in embree':>9} {'Mrays/s':>8} {'bare s':>7} {'ratio':>6}")
    print(header)
    for name, (V, F) in meshes.items():
        for method, estimator in (("t", robust), ("sdf", sdf)):
            _, info = estimator(V, F, seed=args.seed, return_info=True)
            occluded = info.get("occlusion_rays", 0)
            bare = bare_embree_seconds(V, F, info["rays"] - occluded, occluded, args.seed)
            inside = info["seconds_casting"] / thread_count() / info["seconds"]
            print(
                f"{name:42} {method:6} {info['n']:>7} {info['k'] or '-'!s:>5} "
                f"{info['rays']:>10} {info['seconds_casting']:>9.2f} {info['seconds']:>8.2f} "
                f"{inside:>9.0%} {info['rays'] / info['seconds'] / 1e6:>8.2f} {bare:>7.2f} "
                f"{info['seconds'] / bare:>6.2f}"
            )


if __name__ == "__main__":
    main()
