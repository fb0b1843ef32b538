"""The k-nearest robust distance with visibility (Eq. 1, 2 and Algorithm 3), batched."""

import numpy as np
from scipy.spatial import cKDTree

#: Query-candidate pairs held at once by one worker.
_PAIRS_PER_CHUNK = 1_000_000


def robust_distance(caster, D, Q, N, facets, k, d_max, reach=None, progress=None):
    """``t(q) = sqrt(sum |q d_i|^2 / j)`` over the ``j <= k`` nearest visible points of ``D``.

    Algorithm 3, for all queries at once: the points of ``D`` are visited in increasing
    distance from ``q`` (ties by index), in blocks that double in size; a point behind the
    query (``(d - q) . n_q < 0``) is skipped; a point is visible when the open segment
    ``(q, d)`` meets the surface nowhere but on ``q``'s own facet; an invisible point at
    distance ``>= d_max`` ends the search once a visible point has been counted. The
    visibility of the front points of a block is tested in batched calls, then each query's
    scan stops where the sequential loop would. Chunks of queries run on the caster's worker
    threads.

    One bound may be added to the paper's loop, for queries that see nothing: while no
    visible point has been counted, the first point of ``D`` at distance ``>= reach[q]`` ends
    the search (``t(q)`` NaN). The paper drops ``d_max`` before the first visible point so
    that ``t`` stays defined, which its construction guarantees through ``q``'s own
    half-diameter point, visible, at ``l_B / 2`` along its normal. ``thickness.robust``
    passes ``reach = max(d_max, l_B)`` (``d_max`` where ``q`` has no own point, every ray
    having missed): a query whose own point is in ``D`` and visible, or that sees any point
    closer than ``reach``, gets exactly the value of the unbounded loop; only a query whose
    guarantee failed ends early, after at most its front points closer than ``reach``.

    Parameters
    ----------
    caster : RayCaster
    D : (nd, 3) float
        Half-diameter points.
    Q : (nq, 3) float
        Query points on the surface.
    N : (nq, 3) float
        Unit inward normals at the queries (the normals their own samples were cast along).
    facets : (nq,) int
        The facet each query lies on.
    k : int
        Visible points to average, ``1 <= k``.
    d_max : float
        Search bound, a length in the mesh's units like ``D`` and ``Q`` (``thickness.robust``
        passes ``0.2 b``); the scan compares it in the caster's local coordinates.
    reach : (nq,) float, optional
        In the mesh's units: where the search of a query that has seen nothing ends. Default:
        nowhere (the paper's loop, which then walks all of ``D``).
    progress : callable, optional
        Called with the number of queries finished, as chunks finish.

    Returns
    -------
    t : (nq,) float64
        In the mesh's units; NaN where no point of ``D`` (closer than ``reach``) is visible.
    visible : (nq,) int64
        ``j``, the number of points averaged.
    """
    nq, nd = len(Q), len(D)
    t = np.full(nq, np.nan)
    visible = np.zeros(nq, dtype=np.int64)
    if nd == 0 or nq == 0:
        return t, visible
    D, Q = caster.local(D), caster.local(Q)
    d_max_local = float(d_max) / caster.diagonal
    N = np.asarray(N, dtype=np.float64)
    facets = np.asarray(facets)
    bound = np.full(nq, np.inf) if reach is None else np.asarray(reach, np.float64)
    bound = bound / caster.diagonal
    if bound.shape != (nq,):
        raise ValueError(f"reach must hold one length per query, got shape {bound.shape}")
    tree = cKDTree(D)
    rows = max(1, min(_PAIRS_PER_CHUNK // max(1, min(k, nd)), -(-nq // caster.threads)))
    chunks = [np.arange(first, min(nq, first + rows)) for first in range(0, nq, rows)]

    def scan(chunk):
        result = _scan(
            caster, tree, D, Q[chunk], N[chunk], facets[chunk], k, d_max_local, bound[chunk]
        )
        if progress is not None:
            progress(len(chunk))
        return result

    for chunk, (sums, counts) in zip(chunks, caster.map(scan, chunks)):
        visible[chunk] = counts
        found = counts > 0
        t[chunk[found]] = np.sqrt(sums[found] / counts[found]) * caster.diagonal
    return t, visible


def _scan(caster, tree, D, Q, N, facets, k, d_max, bound):
    """Algorithm 3 for one chunk of queries, in the caster's local coordinates (``d_max`` and
    ``bound``, the local reach, too)."""
    nq, nd = len(Q), len(D)
    sums = np.zeros(nq)
    counts = np.zeros(nq, dtype=np.int64)
    active = np.arange(nq)
    start, size = 0, min(k, nd)
    while len(active) and start < nd:
        end = min(nd, start + size)
        distance, index = tree.query(Q[active], k=end)
        distance = distance.reshape(len(active), end)
        index = index.reshape(len(active), end)
        _order_ties_by_index(distance, index)
        index = index[:, start:end]

        offset = D[index] - Q[active, None]
        squared = np.einsum("ijk,ijk->ij", offset, offset)
        front = np.einsum("ijk,ik->ij", offset, N[active]) >= 0.0

        # A query that has seen nothing yet stops at its bound unless a point before the
        # bound turns out visible: test the points beyond it only for those that find one.
        empty = counts[active] == 0
        beyond = empty[:, None] & (squared >= bound[active, None] ** 2)
        seen = np.zeros(front.shape, dtype=bool)
        tested = front & ~beyond
        seen[tested] = _clear(caster, Q[active], offset, facets[active], tested)
        rest = front & beyond & (empty & seen.any(axis=1))[:, None]
        if rest.any():
            seen[rest] = _clear(caster, Q[active], offset, facets[active], rest)

        before = counts[active, None] + np.cumsum(seen, axis=1) - seen
        reach_k = seen & (before + 1 == k)
        cut_off = front & ~seen & (squared >= d_max**2) & (before > 0)
        unseen = (before == 0) & (squared >= bound[active, None] ** 2)
        width = end - start
        stop = np.minimum.reduce(
            [
                np.where(reach_k.any(axis=1), reach_k.argmax(axis=1) + 1, width + 1),
                np.where(cut_off.any(axis=1), cut_off.argmax(axis=1), width + 1),
                np.where(unseen.any(axis=1), unseen.argmax(axis=1), width + 1),
            ]
        )
        taken = seen & (np.arange(width)[None, :] < stop[:, None])
        sums[active] += np.sum(np.where(taken, squared, 0.0), axis=1)
        counts[active] += taken.sum(axis=1)
        active = active[stop > width]
        start, size = end, 2 * size
    return sums, counts


def _clear(caster, Q, offset, facets, tested):
    """Whether each segment ``(q_i, q_i + offset[i, j])`` with ``tested[i, j]`` is clear."""
    per_query = tested.sum(axis=1)
    return caster.segments_clear_local(
        np.repeat(Q, per_query, axis=0),
        offset.reshape(-1, 3) if per_query.sum() == tested.size else offset[tested],
        np.repeat(facets, per_query),
        split=False,
    )


def _order_ties_by_index(distance, index):
    """Sort, in place, the rows where equal distances make the k-d tree's order ambiguous."""
    tied = np.flatnonzero(np.any(distance[:, 1:] == distance[:, :-1], axis=1))
    if len(tied):
        order = np.lexsort((index[tied], distance[tied]), axis=1)
        distance[tied] = np.take_along_axis(distance[tied], order, axis=1)
        index[tied] = np.take_along_axis(index[tied], order, axis=1)
