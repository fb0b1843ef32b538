"""The best rate of Algorithm 3's neighbour walk, the floor's third term: ns per neighbour."""

import time
from unittest import mock

import numpy as np

from thickness import _core
from thickness.estimators.t import robust as robust_module


def walk_nanoseconds(V, F, seed=0, repeats=3, **settings):
    """CPU nanoseconds per neighbour of the walk alone, on t's own cloud and queries.

    t runs once (Table 3 settings, or ``settings`` of :func:`thickness.robust`) with its
    search's inputs recorded; then, on one thread,
    each query walks its first ``k`` neighbours of the cloud's k-d tree (the first shell as
    the search asks for it, ``k + k / 4 + 16``), with no visibility ray; the best of
    ``repeats`` passes, under ``time.process_time``.

    Parameters
    ----------
    V : (nv, 3) float
    F : (nf, 3) int
    seed : int
    repeats : int
    **settings
        Passed to :func:`thickness.robust`.

    Returns
    -------
    nanoseconds : float
    k : int
    points : int
        The cloud's size.
    """
    recorded = {}
    search = robust_module.robust_distance

    def recording(caster, D, Q, N, facets, k, *arguments, **keywords):
        recorded.update(D=np.ascontiguousarray(caster.local(D)),
                        Q=np.ascontiguousarray(caster.local(Q)), k=int(k))
        return search(caster, D, Q, N, facets, k, *arguments, **keywords)

    with mock.patch.object(robust_module, "robust_distance", recording):
        robust_module.robust(V, F, seed=seed, **settings)
    D, Q, k = recorded["D"], recorded["Q"], recorded["k"]
    tree = _core.PointTree(D)
    best = np.inf
    for _ in range(repeats):
        began, walked = time.process_time(), 0
        for query in Q:
            walked += len(tree.walk(query, k, k + k // 4 + 16)[0])
        best = min(best, (time.process_time() - began) / walked)
    return best * 1e9, k, len(D)
