"""Adaptive cone casting and the cloud of half-diameter points (Algorithm 2)."""

import numpy as np

from thickness.rays.cone_directions import cone_draws
from thickness.rays.facet_frames import tangent_frames


def half_diameter_points(caster, P, N, facets, *, rays, cone_angle, step, tau, iterations, rng,
                         progress=None):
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
    progress : callable, optional
        Called with 1 after each round of cones.

    Returns
    -------
    points : (s, 3) float64
        ``p + (l_B / 2) n``; rows of samples that never hit anything are NaN.
    diameter : (s,) float64
        ``l_B`` per sample, ``inf`` where nothing was hit.
    """

    N = np.ascontiguousarray(N, dtype=np.float64)
    facets = np.ascontiguousarray(facets, dtype=np.int64)
    # The samples' rows are laid out in the order their cones are cast (Morton order), so the
    # core reads them in sequence; a round's draws still go to its active samples in index
    # order (row j of the draws to active[j]), as the sequential definition has them.
    local = caster.local(P)
    cast = caster.cast_order(local)
    row_of = np.empty(len(P), dtype=np.int64)
    row_of[cast] = np.arange(len(P))
    P_cast = np.ascontiguousarray(local[cast])
    del local
    N_cast = np.ascontiguousarray(N[cast])
    facets_cast = np.ascontiguousarray(facets[cast])
    frames_cast = tangent_frames(N_cast)
    # the normal ray is the same in every round: cast it once, compare it every round
    normal_length, _ = caster.first_hit_local(P_cast, N_cast, facets_cast)

    def minimum_length(active, angle):
        lam, theta = cone_draws(len(active), rays, angle, rng)
        rows = row_of[active]
        visit = _increasing(rows, len(P))
        # np.take, not fancy indexing: six times faster on 116k rows of five draws; each
        # rebinding frees the draws in their drawn order
        lam = np.take(lam, visit, axis=0)
        theta = np.take(theta, visit, axis=0)
        shortest = np.empty(len(active))
        shortest[visit] = caster.cone_minimum_local(P_cast, N_cast, frames_cast, lam, theta,
                                                    facets_cast, rows[visit], in_order=True)
        return np.minimum(shortest, normal_length[rows]) * caster.diagonal

    active = np.arange(len(P))
    diameter = minimum_length(active, cone_angle)
    if progress is not None:
        progress(1)
    angle = cone_angle
    for _ in range(iterations):
        if len(active) == 0:
            break
        angle -= step
        length = minimum_length(active, angle)
        if progress is not None:
            progress(1)
        with np.errstate(invalid="ignore"):
            variation = np.abs(diameter[active] - length) / diameter[active]
        going_on = ~(variation > tau)
        diameter[active[going_on]] = length[going_on]
        active = active[going_on]
    points = np.full_like(P, np.nan)
    hit = np.isfinite(diameter)
    points[hit] = P[hit] + 0.5 * diameter[hit, None] * N[hit]
    return points, diameter


def _increasing(rows, count):
    """The positions of ``rows`` (distinct, in ``[0, count)``) ordered by their value: a
    counting sort, in one pass over ``count`` slots."""
    slot = np.full(count, -1, dtype=np.int64)
    slot[rows] = np.arange(len(rows))
    return slot[slot >= 0]
