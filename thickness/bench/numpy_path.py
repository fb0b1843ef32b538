"""The numpy implementation of t that the compiled core replaced (commit 941a7e7), frozen.

Only ``python -m thickness.bench`` uses it, to time the core against it in one run; the
product runs the core alone. ``tests/test_thickness_bench.py`` checks that it still gives
the core's values. Its rays go through embreex's single-ray loop (``EmbreeScene.run``), its
k-nearest candidates come from scipy's ``cKDTree`` in blocks that double in size, and its
per-candidate work is numpy.
"""

import importlib
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from unittest import mock

import numpy as np
from embreex import rtcore_scene
from embreex.mesh_construction import TriangleMesh
from scipy.spatial import cKDTree

from ..cone_directions import cone_draws, directions_from_draws
from ..facet_frames import tangent_frames
from ..ray_caster import thread_count
from ..tolerances import GRAZING_COSINE, MAX_RECASTS, OWN_PLANE_CLEARANCE, RAY_EPSILON

#: Below this many rays a batch is not worth splitting between threads.
_MIN_RAYS_PER_THREAD = 8192
#: Embree's "no limit" ray length, in the caster's unit-diagonal coordinates.
_UNLIMITED = 1e30
#: A generous bound on Embree's float32 error in a signed distance to a facet's plane, per
#: unit of the facet's longest edge: 32 units of float32 rounding (2**-24).
_FLOAT32_ERROR = 32 * 2.0**-24


class NumpyRayCaster:
    """First hits and occlusion of rays against one triangle mesh, in batches over threads.

    Embree works in float32, so rays are cast in *local* coordinates: centred on the
    bounding box and divided by its diagonal ``b``. The relative precision is then the same
    at every scale and position, which keeps the estimators scale- and
    translation-equivariant. Methods named ``*_local`` take and return local coordinates
    and lengths (in units of ``b``).

    Parameters
    ----------
    V : (nv, 3) float
    F : (nf, 3) int
    threads : int, optional
        Worker threads (embreex releases the GIL while Embree runs). Default:
        :func:`thread_count`.

    Attributes
    ----------
    diagonal : float
        ``b``, the bounding-box diagonal.
    rays_cast : int
        Rays sent to Embree so far, re-casts included.
    rays_occluded : int
        How many of them were occlusion (any-hit) queries.
    seconds_casting : float
        Thread-seconds spent inside Embree calls so far.
    """

    def __init__(self, V, F, threads=None):
        V = np.asarray(V, dtype=np.float64)
        lower, upper = V.min(axis=0), V.max(axis=0)
        self.centre = 0.5 * (lower + upper)
        self.diagonal = float(np.linalg.norm(upper - lower))
        if not self.diagonal > 0:
            raise ValueError("the mesh has a zero bounding box: all vertices coincide")
        self._scene = rtcore_scene.EmbreeScene()
        corners = self.local(V)[np.asarray(F)]
        TriangleMesh(self._scene, np.ascontiguousarray(corners, dtype=np.float32))
        # facet planes in float64: hit distances come from them, not from Embree's float32
        normal = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
        norm = np.linalg.norm(normal, axis=1, keepdims=True)
        self._plane_normal = np.divide(normal, norm, out=np.zeros_like(normal), where=norm > 0)
        self._plane_offset = np.einsum("ij,ij->i", self._plane_normal, corners[:, 0])
        # The planes of the float32 triangles Embree holds, with a corner of each, in float32:
        # enough to tell a ray start's height above its own facet to a few 1e-9 of b.
        corners32 = corners.astype(np.float32)
        edges = corners32.astype(np.float64) - np.roll(corners32, 1, axis=1)
        normal32 = np.cross(edges[:, 1], edges[:, 2])
        norm32 = np.linalg.norm(normal32, axis=1, keepdims=True)
        self._facet_normal32 = np.divide(
            normal32, norm32, out=np.zeros_like(normal32), where=norm32 > 0
        ).astype(np.float32)
        self._facet_corner32 = np.ascontiguousarray(corners32[:, 0])
        self._own_plane_clearance = np.maximum(
            OWN_PLANE_CLEARANCE * RAY_EPSILON, _FLOAT32_ERROR * np.linalg.norm(edges, axis=2).max(axis=1)
        ).astype(np.float32)
        self._own_plane_clearance[norm32[:, 0] == 0] = np.inf
        self.threads = threads or thread_count()
        self._pool = ThreadPoolExecutor(self.threads) if self.threads > 1 else None
        self.rays_cast = 0
        self.rays_occluded = 0
        self.seconds_casting = 0.0
        self._lock = threading.Lock()

    def close(self):
        """Release the worker threads."""
        if self._pool is not None:
            self._pool.shutdown()
            self._pool = None

    def __enter__(self):
        return self

    def __exit__(self, *exc_info):
        self.close()

    def local(self, points):
        """Points in local coordinates, ``(P - centre) / b``."""
        return (np.asarray(points, dtype=np.float64) - self.centre) / self.diagonal

    def map(self, function, items):
        """``[function(item) for item in items]``, over the worker threads."""
        if self._pool is None or len(items) < 2:
            return [function(item) for item in items]
        return list(self._pool.map(function, items))

    def first_hit(self, origins, directions, ignore=None, max_length=None):
        """Length and facet of the first hit of every ray, in the mesh's own units.

        Hits closer than ``RAY_EPSILON * b`` to the origin, and hits of the facet
        ``ignore[i]`` (the facet the origin lies on), are skipped.

        Parameters
        ----------
        origins : (n, 3) float
        directions : (n, 3) float
            Unit directions.
        ignore : (n,) int, optional
            Facet to skip for each ray (-1 for none).
        max_length : (n,) float, optional
            Hits beyond this length do not count.

        Returns
        -------
        length : (n,) float64
            Distance to the first hit, ``inf`` where the ray hits nothing.
        facet : (n,) int64
            Index of the facet hit, -1 where nothing is hit.
        """
        limit = None if max_length is None else np.asarray(max_length) / self.diagonal
        length, facet = self.first_hit_local(self.local(origins), directions, ignore, limit)
        return length * self.diagonal, facet

    def first_hit_local(self, origins, directions, ignore=None, limit=None, split=True):
        """:meth:`first_hit` in local coordinates; ``split=False`` keeps to this thread."""
        count = len(origins)
        origins = np.asarray(origins, dtype=np.float64)
        directions = np.asarray(directions, dtype=np.float64)
        ignore = np.full(count, -1) if ignore is None else np.asarray(ignore)
        limit = np.full(count, _UNLIMITED) if limit is None else np.asarray(limit, np.float64)
        if split:
            parts = self.map(
                lambda piece: self.first_hit_local(
                    origins[piece], directions[piece], ignore[piece], limit[piece], False
                ),
                self.split(count),
            )
            return tuple(np.concatenate(arrays) for arrays in zip(*parts))
        # first pass: every ray from RAY_EPSILON along it, without gathering copies
        hit_at, facet = self._intersect(
            origins + RAY_EPSILON * directions, directions, limit - RAY_EPSILON
        )
        length = np.where(facet >= 0, RAY_EPSILON + hit_at, np.inf)
        facet[(facet < 0) | (limit <= RAY_EPSILON)] = -1
        length[facet < 0] = np.inf
        # a hit of the ray's own facet is a float32 rounding artefact: cast again past it
        pending = np.flatnonzero((facet >= 0) & (facet == ignore))
        start = length[pending] + RAY_EPSILON
        length[pending], facet[pending] = np.inf, -1
        for _ in range(MAX_RECASTS):
            keep = start < limit[pending]
            pending, start = pending[keep], start[keep]
            if len(pending) == 0:
                break
            hit_at, hit_facet = self._intersect(
                origins[pending] + start[:, None] * directions[pending],
                directions[pending],
                limit[pending] - start,
            )
            hit = hit_facet >= 0
            own = hit & (hit_facet == ignore[pending])
            accept = hit & ~own
            length[pending[accept]] = start[accept] + hit_at[accept]
            facet[pending[accept]] = hit_facet[accept]
            start = start[own] + hit_at[own] + RAY_EPSILON
            pending = pending[own]
        return length, facet

    def segments_clear_local(self, origins, offsets, ignore=None, split=True):
        """Whether each open segment ``(o, o + offset)`` meets the surface nowhere.

        Hits of the facet ``ignore[i]`` and hits within ``RAY_EPSILON * b`` of either end
        do not count. A cheap occlusion query settles most segments. An occluded one is
        cast again as a first-hit ray, to skip the origin's own facet, only when its float32
        start lies within ``OWN_PLANE_CLEARANCE`` of that facet's plane or heads towards it;
        anywhere else Embree cannot have hit the own facet.

        Parameters
        ----------
        origins, offsets : (n, 3) float
            In local coordinates.
        ignore : (n,) int, optional
        split : bool
            Share the batch between the worker threads (False inside a worker).

        Returns
        -------
        (n,) bool
        """
        count = len(origins)
        ignore = np.full(count, -1) if ignore is None else np.asarray(ignore)
        if split:
            parts = self.map(
                lambda piece: self.segments_clear_local(
                    origins[piece], offsets[piece], ignore[piece], False
                ),
                self.split(count),
            )
            return np.concatenate(parts)
        # float32 is what Embree computes in: build the occlusion rays in it directly
        offsets32 = np.asarray(offsets, dtype=np.float32)
        length = np.sqrt(np.einsum("ij,ij->i", offsets32, offsets32))
        clear = np.ones(count, dtype=bool)
        long_enough = length > 2.0 * RAY_EPSILON
        # the usual case, every segment long enough, needs no copies
        rows = slice(None) if long_enough.all() else np.flatnonzero(long_enough)
        if not long_enough.any():
            return clear
        directions = offsets32[rows] / length[rows, None]
        start = np.asarray(origins, dtype=np.float32)[rows] + np.float32(RAY_EPSILON) * directions
        occluded = self._occluded(start, directions, length[rows] - np.float32(2.0 * RAY_EPSILON))
        rows = np.arange(count)[rows]
        suspects = rows[occluded]
        start, directions = start[occluded], directions[occluded]
        # Only a start within rounding of its own facet's plane, or heading towards it, can
        # be occluded by that facet; every other occlusion (and any without an own facet)
        # is another facet's, and final.
        own = ignore[suspects]
        normal = self._facet_normal32[own]
        height = np.einsum("ij,ij->i", start - self._facet_corner32[own], normal)
        rising = np.einsum("ij,ij->i", directions, normal) * np.sign(height)
        clear_of_own = (np.abs(height) > self._own_plane_clearance[own]) & (rising > GRAZING_COSINE)
        clear[suspects] = False
        recast = (own >= 0) & ~clear_of_own
        if recast.any():
            _, facet = self.first_hit_local(
                np.asarray(origins, dtype=np.float64)[suspects[recast]],
                directions[recast].astype(np.float64),
                own[recast],
                length[suspects[recast]] - RAY_EPSILON,
                False,
            )
            clear[suspects[recast]] = facet < 0
        return clear

    def split(self, rays, rays_per_item=1):
        """Contiguous slices of the items of a batch of ``rays``, one per worker thread.

        Parameters
        ----------
        rays : int
            Rays in the batch.
        rays_per_item : int
            Rays each item casts; the slices index items.

        Returns
        -------
        list of slice
        """
        items = rays // rays_per_item
        pieces = min(self.threads, max(1, rays // _MIN_RAYS_PER_THREAD))
        bounds = np.linspace(0, items, pieces + 1).astype(int)
        return [slice(bounds[i], bounds[i + 1]) for i in range(pieces)]

    def _intersect(self, origins, directions, limit):
        """Facet hit by each ray (Embree) and its distance, from that facet's float64 plane.

        Asking Embree for the facet alone is much cheaper than for its full hit record; the
        distance along the ray to the plane of the facet hit is the hit distance. Grazing
        hits, where that is ill-conditioned, ask Embree for its distance instead.
        """
        facet = self._run(origins, directions, limit, {"query": "INTERSECT"}).astype(np.int64)
        hit = np.flatnonzero(facet >= 0)
        length = np.full(len(facet), np.inf)
        normal = self._plane_normal[facet[hit]]
        along = np.einsum("ij,ij->i", directions[hit], normal)
        towards = self._plane_offset[facet[hit]] - np.einsum("ij,ij->i", origins[hit], normal)
        grazing = np.abs(along) < GRAZING_COSINE
        with np.errstate(divide="ignore", invalid="ignore"):
            length[hit] = np.clip(towards / along, 0.0, limit[hit])
        if grazing.any():
            rows = hit[grazing]
            length[rows] = self._run(
                origins[rows], directions[rows], limit[rows], {"query": "DISTANCE"}
            )
        return length, facet

    def _occluded(self, origins, directions, limit):
        return self._run(origins, directions, limit, {"query": "OCCLUDED"}) >= 0

    def _run(self, origins, directions, limit, options):
        began = time.perf_counter()
        result = self._scene.run(
            np.ascontiguousarray(origins, dtype=np.float32),
            np.ascontiguousarray(directions, dtype=np.float32),
            dists=np.ascontiguousarray(np.minimum(limit, _UNLIMITED), dtype=np.float32),
            **options,
        )
        with self._lock:
            self.rays_cast += len(origins)
            self.rays_occluded += len(origins) if options.get("query") == "OCCLUDED" else 0
            self.seconds_casting += time.perf_counter() - began
        return result


#: Query-candidate pairs held at once by one worker.
_PAIRS_PER_CHUNK = 1_000_000


def numpy_robust_distance(caster, D, Q, N, facets, k, d_max, reach=None, progress=None):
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


def numpy_half_diameter_points(caster, P, N, facets, *, rays, cone_angle, step, tau, iterations, rng):
    """Project every sample inwards by half its adaptive-cone diameter.

    A first round of ``rays`` random rays plus the normal ray in a cone of half-opening
    ``cone_angle`` gives ``l_B``, its minimum hit length. Then up to ``iterations`` times the
    cone closes by ``step`` degrees and a new round gives ``l``; the sample stops when
    ``|l_B - l| / l_B > tau``, else ``l_B <- l``. Only samples still active are cast. The
    comparison follows IEEE arithmetic literally, so a sample whose every ray missed keeps
    ``l_B = inf`` until a round hits (``inf / inf`` is NaN, which never exceeds ``tau``).

    Parameters
    ----------
    caster : RayCaster
    P : (s, 3) float
        Sample points on the surface.
    N : (s, 3) float
        Their unit inward normals.
    facets : (s,) int
        The facet each sample lies on (skipped by its rays).
    rays, cone_angle, step, tau, iterations
        As in :func:`thickness.robust`.
    rng : numpy.random.Generator

    Returns
    -------
    points : (s, 3) float64
        ``p + (l_B / 2) n``; rows of samples that never hit anything are NaN.
    diameter : (s,) float64
        ``l_B`` per sample, ``inf`` where nothing was hit.
    """

    frames = tangent_frames(N)
    P_local = caster.local(P)
    # the normal ray is the same in every round: cast it once, compare it every round
    normal_length, _ = caster.first_hit_local(P_local, N, facets)

    def round_minimum(active, lam, theta):
        directions = directions_from_draws(
            N[active], (frames[0][active], frames[1][active]), lam, theta
        )
        length, _ = caster.first_hit_local(
            np.repeat(P_local[active], rays, axis=0),
            directions.reshape(-1, 3),
            np.repeat(facets[active], rays),
            split=False,
        )
        return np.minimum(length.reshape(-1, rays).min(axis=1), normal_length[active])

    def minimum_length(active, angle):
        # draws in one stream, work in chunks: the result does not depend on the threads
        lam, theta = cone_draws(len(active), rays, angle, rng)
        pieces = caster.split(len(active) * rays, rays)
        parts = caster.map(
            lambda piece: round_minimum(active[piece], lam[piece], theta[piece]), pieces
        )
        return np.concatenate(parts) * caster.diagonal

    active = np.arange(len(P))
    diameter = minimum_length(active, cone_angle)
    angle = cone_angle
    for _ in range(iterations):
        if len(active) == 0:
            break
        angle -= step
        length = minimum_length(active, angle)
        with np.errstate(invalid="ignore"):
            variation = np.abs(diameter[active] - length) / diameter[active]
        going_on = ~(variation > tau)
        diameter[active[going_on]] = length[going_on]
        active = active[going_on]
    points = np.full_like(P, np.nan)
    hit = np.isfinite(diameter)
    points[hit] = P[hit] + 0.5 * diameter[hit, None] * N[hit]
    return points, diameter


def robust_numpy_path(V, F, **parameters):
    """:func:`thickness.robust` with the numpy implementation in place of the core."""
    # the module, not the function of the same name that the package exports
    robust_module = importlib.import_module("thickness.robust")
    with (
        mock.patch.object(robust_module, "RayCaster", NumpyRayCaster),
        mock.patch.object(robust_module, "half_diameter_points", numpy_half_diameter_points),
        mock.patch.object(robust_module, "robust_distance", numpy_robust_distance),
    ):
        return robust_module.robust(V, F, **parameters)
