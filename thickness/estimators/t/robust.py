"""t: the robust, scale-dependent thickness of the paper (SPEC section 5)."""

import contextlib
import time
import types

import numpy as np

from thickness.check_input import check_count, check_input, check_range
from thickness.estimators.t.half_diameter_points import half_diameter_points
from thickness.estimators.t.point_normals import WEIGHTINGS, point_normals
from thickness.estimators.t.robust_distance import robust_distance
from thickness.rays.facet_frames import facet_frames
from thickness.rays.ray_caster import RayCaster


def _progress_bar(progress, **settings):
    """tqdm's bar with ``settings`` when ``progress``; else one whose ``update`` does nothing.

    tqdm is imported only for a bar: with the standard modules it loads, its import took
    0.05 s of CPU (0.17 s for numpy and tqdm, 0.12 s for numpy alone), in workflow jobs that
    never show one.
    """
    if not progress:
        return contextlib.nullcontext(types.SimpleNamespace(update=lambda n=1: None))
    from tqdm import tqdm

    return tqdm(**settings)


def robust(V, F, *, queries=None, n_tilde=1e5, m=72, k=None, k_over_n=None, rays=5,
           cone_angle=25.0, step=2.0, tau=0.8, iterations=10, d_max=0.2, normals="facet",
           vertex_weighting="angle", queries_in_cloud=True, bounded_search=True, seed=0,
           return_info=False, progress=False, coherent=True):
    """Robust thickness ``t`` at every query point, as a radius.

    ``n = round(n_tilde A / b^2)`` points are sampled uniformly on the surface and the query
    points are added to them (unless ``queries_in_cloud`` is False); each is cast an adaptive
    cone (Algorithm 2) and projected inwards by half its diameter into the cloud ``D``;
    ``t(q)`` is the root mean square distance from ``q`` to its ``k`` nearest visible points
    of ``D`` (Algorithm 3).

    Parameters
    ----------
    V : (nv, 3) float
    F : (nf, 3) int
    queries : tuple of ((nq, 3) float, (nq,) int), optional
        Query points and the facet each lies on. Default: every facet centroid.
    n_tilde : float
        Normalised sampling size (Eq. 10).
    m : float
        Patch size in facets that sets ``k = round(n m / nf)`` (Eq. 12).
    k : int, optional
        Neighbours to average; overrides Eq. 12.
    k_over_n : float, optional
        Hold ``k / n`` at this ratio instead (the distortion benchmarks).
    rays : int
        Random rays per round, besides the normal ray.
    cone_angle, step : float
        First half-opening and its decrease per round, in degrees.
    tau : float
        Relative variation of the minimum length that stops the cone from closing.
    iterations : int
        Rounds after the first, at most.
    d_max : float
        Search bound as a fraction of the bounding-box diagonal.
    normals : {"facet", "vertex"}
        The inward normal at every sample and query: its facet's (the default), or the
        barycentric interpolation of the facet's three vertex normals, renormalised (see
        :func:`thickness.estimators.t.point_normals.point_normals`). It is the cone axis, the direction
        of the half-diameter projection and, at a query, the normal of the front test.
    vertex_weighting : {"angle", "area"}
        How the facet normals around a vertex are weighted into its normal, with
        ``normals="vertex"``.
    queries_in_cloud : bool
        Add the query points to the samples (Section 4.1.1), so ``|D| = n + nq`` less the
        samples that hit nothing. False leaves them out: only the ``n`` samples are cast and
        projected, and a query may then see no point of ``D``.
    bounded_search : bool
        The paper's Algorithm 3 never stops before the first visible point, which its
        construction guarantees: the query's own half-diameter point, at ``l_B / 2`` along its
        normal. Where that fails (no own point because every ray missed, as on a facet folded
        back onto its neighbour, or an own point hidden behind a self-intersection) the
        literal loop walks all of ``D``. True (default): while no visible point is counted,
        the search ends, ``t`` NaN, at the first point farther than ``max(d_max b, l_B)``
        (``d_max b`` without an own point); every query whose own point is visible keeps the
        literal value. False: the literal loop (on an open mesh a query whose rays all
        escape may still see other samples' points). Needs ``queries_in_cloud``; ignored
        without it.
    seed : int or numpy.random.Generator
    return_info : bool
        Also return a dict of counts and timings.
    progress : bool
        Show progress bars over the rounds of cones and over the queries.
    coherent : bool
        Cast the cones and run the searches in Morton order of their points (the default),
        which keeps consecutive rays close in space on meshes whose facet order is not; False
        keeps the samples' and queries' order. The values are the same.

    Returns
    -------
    t : (nq,) float64
        NaN on degenerate facets (default queries) and where no point is visible.
    info : dict, only if ``return_info``
        ``n``, ``k``, ``points`` (``|D|``), ``queries``, ``rays`` (total cast, visibility
        included), ``occlusion_rays`` (the visibility queries among them), ``seconds``,
        ``seconds_cones`` (Algorithm 2), ``seconds_search`` (Algorithm 3), ``degenerate``,
        ``no_hit_samples`` (among the points cast),
        ``no_visible_queries``, ``normals``, ``vertex_weighting``, ``queries_in_cloud``, ``bounded_search``,
        ``normal_fallbacks`` (samples and queries given their facet normal because the
        interpolated one vanished or did not point into the facet's inner side; 0 with facet
        normals).
    """
    began = time.perf_counter()
    V, F = check_input(V, F)
    _check_settings(n_tilde=n_tilde, m=m, k=k, k_over_n=k_over_n, rays=rays,
                    cone_angle=cone_angle, step=step, tau=tau, iterations=iterations,
                    d_max=d_max, normals=normals, vertex_weighting=vertex_weighting,
                    queries_in_cloud=queries_in_cloud, bounded_search=bounded_search)
    rng = np.random.default_rng(seed)

    with RayCaster(V, F, coherent=coherent) as caster:
        b = caster.diagonal
        centroids, inward, areas, degenerate = facet_frames(V, F, b)
        query_points, query_facets, default_queries = _queries(queries, centroids, degenerate, len(F))

        n = round(float(n_tilde * areas[~degenerate].sum() / b**2))
        sample_facets, weights, samples = _surface_samples(rng, V, F, areas, n)
        sample_normals, query_normals, fallbacks = _normals(
            V, F, inward, normals, vertex_weighting, sample_facets, weights, query_points,
            query_facets, default_queries)
        cloud = ((np.vstack([samples, query_points]), np.vstack([sample_normals, query_normals]),
                  np.concatenate([sample_facets, query_facets])) if queries_in_cloud
                 else (samples, sample_normals, sample_facets))
        cones_began = time.perf_counter()
        with _progress_bar(progress, total=iterations + 1, desc="t: cone rounds",
                           unit="round") as rounds:
            D, diameter = half_diameter_points(
                caster, *cloud, rays=rays, cone_angle=cone_angle, step=step, tau=tau,
                iterations=iterations, rng=rng, progress=rounds.update)
        seconds_cones = time.perf_counter() - cones_began
        has_point = ~np.isnan(D[:, 0])
        D = D[has_point]

        if k is None:
            k = round(k_over_n * n) if k_over_n is not None else round(n * m / len(F))
        k = min(max(int(k), 1), max(len(D), 1))

        # A query's own half-diameter point lies l_B / 2 along its normal, so a search that
        # has seen nothing by l_B has met the paper's guarantee failing (no own point, or an
        # invisible one): it ends there, NaN, instead of walking all of D.
        own = diameter[len(samples):]
        reach = (np.where(np.isfinite(own), np.maximum(d_max * b, own), d_max * b)
                 if queries_in_cloud and bounded_search else None)
        search_began = time.perf_counter()
        with _progress_bar(progress, total=len(query_points), desc="t: queries",
                           unit="q") as bar:
            values, visible = robust_distance(
                caster, D, query_points, query_normals, query_facets, k, d_max * b,
                reach=reach, progress=bar.update)
        seconds_search = time.perf_counter() - search_began
        rays_cast, occlusion_rays = caster.rays_cast, caster.occlusion_rays

    if default_queries:
        t = np.full(len(F), np.nan)
        t[~degenerate] = values
    else:
        t = values
    if not return_info:
        return t
    return t, {
        "n": n, "k": k, "points": len(D), "queries": len(query_points),
        "rays": int(rays_cast), "occlusion_rays": int(occlusion_rays),
        "seconds": time.perf_counter() - began, "seconds_cones": seconds_cones,
        "seconds_search": seconds_search, "degenerate": int(np.count_nonzero(degenerate)),
        "no_hit_samples": int(np.count_nonzero(~has_point)),
        "no_visible_queries": int(np.count_nonzero(visible == 0)),
        "normals": normals,
        "vertex_weighting": vertex_weighting if normals == "vertex" else None,
        "queries_in_cloud": bool(queries_in_cloud),
        "bounded_search": bool(bounded_search and queries_in_cloud),
        "normal_fallbacks": fallbacks,
    }

def _check_settings(*, n_tilde, m, k, k_over_n, rays, cone_angle, step, tau, iterations, d_max,
                    normals, vertex_weighting, queries_in_cloud, bounded_search):
    """Refuse a setting of :func:`robust` out of its range, with one line naming it."""
    check_count("rays", rays, 1)
    check_count("iterations", iterations, 0)
    check_range("n_tilde", n_tilde, 0.0, np.inf, low_open=True)
    check_range("m", m, 0.0, np.inf, low_open=True)
    check_range("cone_angle", cone_angle, 0.0, 90.0, low_open=True, high_open=True)
    check_range("step", step, 0.0, cone_angle / max(iterations, 1))
    check_range("tau", tau, 0.0, np.inf)
    check_range("d_max", d_max, 0.0, np.inf, low_open=True)
    if k is not None and k_over_n is not None:
        raise ValueError("give k or k_over_n, not both")
    if k is not None:
        check_count("k", k, 1)
    if k_over_n is not None:
        check_range("k_over_n", k_over_n, 0.0, np.inf, low_open=True)
    if not isinstance(normals, str) or normals not in ("facet", "vertex"):
        raise ValueError(f"normals must be 'facet' or 'vertex', got {normals!r}")
    if not isinstance(vertex_weighting, str) or vertex_weighting not in WEIGHTINGS:
        raise ValueError(f"vertex_weighting must be 'angle' or 'area', got {vertex_weighting!r}")
    # ValueError, as for every bad parameter: the entry points turn it into one line
    for name, flag in (("queries_in_cloud", queries_in_cloud), ("bounded_search", bounded_search)):
        if not isinstance(flag, (bool, np.bool_)):
            raise ValueError(f"{name} must be True or False, got {flag!r}")  # noqa: TRY004


def _surface_samples(rng, V, F, areas, n):
    """``n`` points uniform over the surface: their facets (in facet order, so that
    consecutive rays start close together and share BVH nodes), their corner weights
    ``(n, 3)`` and the points ``(n, 3)``."""
    sample_facets = np.sort(rng.choice(len(F), size=n, p=areas / areas.sum()))
    u, v = rng.random((2, n))
    outside = u + v > 1.0
    u[outside], v[outside] = 1.0 - u[outside], 1.0 - v[outside]
    corners = V[F[sample_facets]]
    samples = corners[:, 0] + u[:, None] * (corners[:, 1] - corners[:, 0]) + v[
        :, None
    ] * (corners[:, 2] - corners[:, 0])
    return sample_facets, np.column_stack([1.0 - u - v, u, v]), samples


def _normals(V, F, inward, normals, vertex_weighting, sample_facets, weights, query_points,
             query_facets, default_queries):
    """The inward normals at the samples and the queries, and how many fell back to their
    facet's (``normals="vertex"`` only). Nothing is drawn here, so the rays draw what they draw
    with facet normals."""
    if normals == "facet":
        return inward[sample_facets], inward[query_facets], 0
    if default_queries:  # the centroids, exactly
        query_weights = np.full((len(query_facets), 3), 1.0 / 3.0)
    else:
        query_weights = _barycentric(V, F, query_points, query_facets)
    # one call, so the vertex normals are computed once for samples and queries
    point_normal, fallback = point_normals(
        V, F, inward, np.concatenate([sample_facets, query_facets]),
        np.vstack([weights, query_weights]), vertex_weighting,
    )
    n = len(sample_facets)
    return point_normal[:n], point_normal[n:], int(np.count_nonzero(fallback))


def _queries(queries, centroids, degenerate, nf):
    """Query points and their facets: the given ones, or the non-degenerate centroids."""
    if queries is None:
        facets = np.flatnonzero(~degenerate)
        return centroids[facets], facets, True
    try:
        points, facets = queries
    except (TypeError, ValueError):
        raise ValueError("queries must be a pair (points (nq, 3), facets (nq,))") from None
    points = np.asarray(points, dtype=np.float64)
    facets = np.asarray(facets)
    if points.ndim != 2 or points.shape[1] != 3 or not np.all(np.isfinite(points)):
        raise ValueError(f"query points must be a finite (nq, 3) array, got shape {points.shape}")
    if facets.shape != (len(points),) or not np.issubdtype(facets.dtype, np.integer):
        raise ValueError("query facets must be an integer array with one facet per point")
    if len(facets) and (facets.min() < 0 or facets.max() >= nf):
        raise ValueError(f"query facets must lie in [0, {nf - 1}]")
    if np.any(degenerate[facets]):
        raise ValueError("some query points lie on degenerate (zero-area) facets")
    return points, facets.astype(np.int64), False


def _barycentric(V, F, points, facets):
    """Barycentric weights of each point's projection on its facet, clipped into the facet.

    Clipping keeps the interpolated normal a convex combination of the facet's vertex
    normals for a query a rounding error (or more) off its facet.
    """
    corners = V[F[facets]]
    e1, e2 = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
    r = points - corners[:, 0]
    a, c, e = (np.einsum("ij,ij->i", x, y) for x, y in ((e1, e1), (e1, e2), (e2, e2)))
    f, g = np.einsum("ij,ij->i", r, e1), np.einsum("ij,ij->i", r, e2)
    determinant = a * e - c * c  # > 0: degenerate facets are refused as query facets
    u = (e * f - c * g) / determinant
    v = (a * g - c * f) / determinant
    weights = np.clip(np.column_stack([1.0 - u - v, u, v]), 0.0, None)
    return weights / weights.sum(axis=1, keepdims=True)
