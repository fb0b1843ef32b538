"""Plain, one-item-at-a-time versions of the estimators' batched steps, for the tests."""

import warnings

import numpy as np

from thickness.rays.tolerances import RAY_EPSILON


def robust_distance_sequential(caster, D, Q, N, facets, k, d_max, reach=None):
    """Algorithm 3 of the paper, literally: one query, one candidate, one ray at a time.

    ``D``, ``Q`` and ``d_max`` are in the mesh's units; the walk runs in local coordinates.
    With one addition to the paper's loop (see :func:`thickness.estimators.t.robust_distance.robust_distance`):
    while ``j = 0``, a point at distance ``>= reach[i]`` (mesh units) ends the search of
    query ``i``; without ``reach``, the paper's loop.
    """
    D_local, Q_local = caster.local(D), caster.local(Q)
    d_max = d_max / caster.diagonal
    t, visible = [], []
    reach = np.full(len(Q), np.inf) if reach is None else np.asarray(reach) / caster.diagonal
    for q, n, facet, bound in zip(Q_local, N, facets, reach):
        offsets = D_local - q
        distance = np.sqrt(np.sum(offsets**2, axis=1))
        j, total = 0, 0.0
        for i in np.lexsort((np.arange(len(D_local)), distance)):
            if j == 0 and distance[i] >= bound:
                break
            if offsets[i] @ n < 0:
                continue
            if caster.segments_clear_local(q[None], offsets[i][None], np.array([facet]))[0]:
                j += 1
                total += offsets[i] @ offsets[i]
                if j == k:
                    break
            elif distance[i] >= d_max and j != 0:
                break
        t.append(np.sqrt(total / j) * caster.diagonal if j else np.nan)
        visible.append(j)
    return np.array(t), np.array(visible)


def half_diameter_points_sequential(caster, P, N, facets, *, rays, cone_angle, step, tau,
                                    iterations, rng):
    """Algorithm 2 as SPEC section 5 writes it: every round's rays built in numpy and cast
    one first hit each, in the samples' order; returns ``(points, diameter)`` as
    :func:`thickness.estimators.t.half_diameter_points.half_diameter_points` does."""
    from thickness.rays.cone_directions import cone_draws, directions_from_draws
    from thickness.rays.facet_frames import tangent_frames

    P_local = caster.local(P)
    frames = tangent_frames(N)
    normal_length = caster.first_hit_local(P_local, N, facets)[0]

    def minimum_length(active, angle):
        lam, theta = cone_draws(len(active), rays, angle, rng)
        directions = directions_from_draws(N[active], (frames[0][active], frames[1][active]),
                                           lam, theta)
        lengths = caster.first_hit_local(np.repeat(P_local[active], rays, axis=0),
                                         directions.reshape(-1, 3),
                                         np.repeat(facets[active], rays))[0]
        shortest = np.min(lengths.reshape(-1, rays), axis=1)
        return np.minimum(shortest, normal_length[active]) * caster.diagonal

    # round 0 opens the cone at cone_angle; round r closes it by r steps
    angles = [cone_angle]
    for _ in range(iterations):
        angles.append(angles[-1] - step)
    diameter = np.empty(len(P))
    active = list(range(len(P)))
    for number, angle in enumerate(angles):
        if not active:
            break
        length = minimum_length(np.array(active, dtype=np.int64), angle)
        if number == 0:
            diameter[active] = length
            continue
        kept = []
        for sample, closed in zip(active, length):
            with np.errstate(invalid="ignore"):
                varies = abs(diameter[sample] - closed) / diameter[sample] > tau
            if not varies:
                diameter[sample] = closed
                kept.append(sample)
        active = kept
    points = np.full_like(P, np.nan)
    hit = np.isfinite(diameter)
    points[hit] = P[hit] + 0.5 * diameter[hit, None] * N[hit]
    return points, diameter


def outlier_robust_mean_sequential(lengths):
    """Mean of the valid lengths within one population standard deviation of their median."""
    result = []
    for row in lengths:
        valid = row[~np.isnan(row)]
        if len(valid) == 0:
            result.append(np.nan)
            continue
        median, spread = np.median(valid), np.std(valid)
        result.append(np.mean([x for x in valid if abs(x - median) <= spread]))
    return np.array(result)


def outlier_robust_mean_numpy(lengths):
    """The numpy rows δ_SDF's core replaced (commit 2daa3bb), for a bitwise comparison."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        median = np.nanmedian(lengths, axis=1, keepdims=True)
        spread = np.nanstd(lengths, axis=1, keepdims=True)
        kept = np.where(np.abs(lengths - median) <= spread, lengths, np.nan)
        return np.nanmean(kept, axis=1)


def mad_robust_mean_numpy(lengths, factor=1.5):
    """CGAL's rule as the numpy rows δ_SDF's core replaced computed it (commit 2daa3bb)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        median = np.nanmedian(lengths, axis=1, keepdims=True)
        deviation = np.abs(lengths - median)
        mad = np.nanmedian(deviation, axis=1, keepdims=True)
        kept = np.where(deviation <= factor * mad, lengths, np.nan)
        total = np.nansum(kept, axis=1)
        mean = total / np.count_nonzero(~np.isnan(kept), axis=1)
        return np.where(total == 0.0, median[:, 0], mean)


def mad_robust_mean_sequential(lengths, factor=1.5):
    """CGAL's rule: mean of the valid lengths within ``factor`` MADs of their median.

    Both medians the middle value, or the mean of the two middle ones, of the sorted values;
    the median when the lengths kept sum to 0.
    """
    def median(values):
        values, half = sorted(values), len(values) // 2
        return values[half] if len(values) % 2 else (values[half - 1] + values[half]) / 2.0

    result = []
    for row in lengths:
        valid = [x for x in row if not np.isnan(x)]
        if not valid:
            result.append(np.nan)
            continue
        middle = median(valid)
        mad = median([abs(x - middle) for x in valid])
        kept = [x for x in valid if abs(x - middle) <= factor * mad]
        result.append(sum(kept) / len(kept) if sum(kept) != 0.0 else middle)
    return np.array(result)


def bilateral_pass_sequential(values, F):
    """One bilateral pass over the vertex-sharing facet neighbourhood, facet by facet."""
    neighbours = [set() for _ in range(len(F))]
    by_vertex = {}
    for f, face in enumerate(F):
        for v in face:
            by_vertex.setdefault(int(v), []).append(f)
    for facets in by_vertex.values():
        for f in facets:
            neighbours[f].update(g for g in facets if g != f)
    smoothed = np.empty(len(values))
    for f in range(len(F)):
        window = [g for g in sorted(neighbours[f]) if not np.isnan(values[g])]
        differences = np.array([values[g] - values[f] for g in window])
        sigma_r2 = np.sum(differences**2) / (len(window) + 1)
        numerator, denominator = values[f], 1.0
        for g, d in zip(window, differences):
            range_weight = np.exp(-(d**2) / (2 * sigma_r2)) if sigma_r2 > 0 else 1.0
            weight = np.exp(-1.0 / (2 * 0.5**2)) * range_weight
            numerator += weight * values[g]
            denominator += weight
        smoothed[f] = numerator / denominator
    return smoothed


def segments_clear_by_recasting(caster, origins, offsets, ignore):
    """Visibility of segments with every occlusion checked by a first-hit ray.

    The occlusion query is the one :meth:`RayCaster.segments_clear_local` casts; each
    occluded segment is cast again with :meth:`RayCaster.first_hit_local`, which skips the
    origin's own facet, and is clear when that finds nothing.
    """
    offsets32 = np.asarray(offsets, dtype=np.float32)
    length = np.sqrt(np.einsum("ij,ij->i", offsets32, offsets32))
    directions = offsets32 / length[:, None]
    # without an own facet to skip, the caster's answer is the bare occlusion query
    occluded = ~caster.segments_clear_local(origins, offsets)
    clear = np.ones(len(origins), dtype=bool)
    suspects = np.flatnonzero(occluded)
    _, facet = caster.first_hit_local(
        np.asarray(origins, dtype=np.float64)[suspects],
        directions[suspects].astype(np.float64),
        np.asarray(ignore)[suspects],
        length[suspects] - RAY_EPSILON,
    )
    clear[suspects] = facet < 0
    return clear


def inscribed_sphere_by_libigl(V, F):
    """The inscribed sphere's shrinking rounds with libigl's AABB tree as the nearest-point
    query (what ``thickness.inscribed_sphere`` used before Embree's point query), one
    sphere at a time: the radius per facet, NaN where the inward ray escapes."""
    import igl

    from thickness.rays.facet_frames import facet_frames
    from thickness.rays.ray_caster import RayCaster
    from thickness.rays.tolerances import SPHERE_CONVERGENCE, SPHERE_MAX_ROUNDS, SPHERE_TOUCH

    F64 = np.asarray(F, dtype=np.int64)
    tree = igl.AABB()
    tree.init(V, F64)
    with RayCaster(V, F) as caster:
        b = caster.diagonal
        centroids, inward, _, degenerate = facet_frames(V, F, b)
        facets = np.flatnonzero(~degenerate)
        length, _ = caster.first_hit(centroids[facets], inward[facets], facets)
    values = np.full(len(F), np.nan)
    for f, first in zip(facets, length):
        p, n, radius = centroids[f], inward[f], 0.5 * first
        for _ in range(SPHERE_MAX_ROUNDS if np.isfinite(radius) else 0):
            squared, _, q = tree.squared_distance(V, F64, (p + n * radius)[None])
            if abs(np.sqrt(squared[0]) - radius) < SPHERE_TOUCH * b:
                break
            towards = q - p  # one row, summed as the batched rows are
            with np.errstate(divide="ignore", invalid="ignore"):
                shrunk = (np.einsum("ij,ij->i", towards, towards)
                          / (2.0 * np.einsum("ij,ij->i", towards, n[None])))[0]
            moved, radius = radius - shrunk, shrunk
            if moved < SPHERE_CONVERGENCE * b:
                break
        values[f] = radius if np.isfinite(radius) and radius > 0 else np.nan
    return values
