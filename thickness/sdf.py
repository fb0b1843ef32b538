"""delta_SDF: the original Shape Diameter Function, as the paper's baseline (SPEC section 4)."""

import time
import warnings

import numpy as np

from .check_input import check_count, check_input, check_range
from .cone_directions import cone_directions, vogel_directions
from .facet_frames import facet_frames
from .facet_neighbours import facet_neighbours
from .ray_caster import RayCaster

SAMPLINGS = {"cone": cone_directions, "vogel": vogel_directions}
OUTLIER_RULES = ("deviation", "mad")
# CGAL's outlier rule keeps the lengths within this many median absolute deviations of the
# median (CGAL_NUMBER_OF_MAD in Surface_mesh_segmentation/internal/SDF_calculation.h)
NUMBER_OF_MAD = 1.5


def sdf(V, F, *, rays=30, cone_angle=60.0, smoothing_iterations=3, sampling="cone",
        outliers="deviation", seed=0, return_info=False):
    """Shape Diameter Function per facet, as a half-diameter (radius).

    From every facet centroid, ``rays`` random rays in the inward cone of half-opening
    ``cone_angle`` plus the inward normal ray are cast. Rays that miss, and rays whose hit
    facet faces away from them, are dropped; the lengths within one (population) standard
    deviation of their median are averaged; half that mean is the facet's value. Facets with
    no valid ray take the mean of their valid neighbours; then ``smoothing_iterations``
    bilateral smoothing passes over the 1-ring (vertex-sharing) facet neighbourhood.

    Parameters
    ----------
    V : (nv, 3) float
    F : (nf, 3) int
    rays : int
        Random rays per facet, besides the normal ray.
    cone_angle : float
        Half-opening of the cone in degrees, in (0, 90).
    smoothing_iterations : int
        Bilateral smoothing passes (0 to skip).
    sampling : {"cone", "vogel"}
        The rays: uniform random ones in the cone (Eq. 3, SPEC), or CGAL's Vogel disk
        pattern, turned by a random angle per facet (:func:`thickness.cone_directions.
        vogel_directions`; an ablation).
    outliers : {"deviation", "mad"}
        The lengths averaged: those within one standard deviation of the median (SPEC), or
        CGAL's rule, those within 1.5 median absolute deviations of it, unweighted as in
        CGAL's default (an ablation).
    seed : int or numpy.random.Generator
    return_info : bool
        Also return a dict of counts and timings.

    Returns
    -------
    values : (nf,) float64
        delta_SDF per facet; NaN on degenerate facets and on facets that no valid value
        could reach.
    info : dict, only if ``return_info``
        ``n`` (facets cast from), ``k`` (None), ``rays`` (total cast), ``seconds``,
        ``seconds_rays`` (the ray stage), ``degenerate``, ``filled_from_neighbours``, ``unfilled``.
    """
    began = time.perf_counter()
    V, F = check_input(V, F)
    check_count("rays", rays, 1)
    check_count("smoothing_iterations", smoothing_iterations, 0)
    check_range("cone_angle", cone_angle, 0.0, 90.0, low_open=True, high_open=True)
    if sampling not in SAMPLINGS:
        raise ValueError(f"sampling must be one of {sorted(SAMPLINGS)}, not {sampling!r}")
    if outliers not in OUTLIER_RULES:
        raise ValueError(f"outliers must be one of {list(OUTLIER_RULES)}, not {outliers!r}")
    rng = np.random.default_rng(seed)
    with RayCaster(V, F) as caster:
        centroids, inward, _, degenerate = facet_frames(V, F, caster.diagonal)
        cast_from = np.flatnonzero(~degenerate)
        directions = SAMPLINGS[sampling](inward[cast_from], rays, cone_angle, rng)
        rays_began = time.perf_counter()
        per_facet = directions.shape[1]
        length, hit = caster.first_hit(
            np.repeat(centroids[cast_from], per_facet, axis=0),
            directions.reshape(-1, 3),
            np.repeat(cast_from, per_facet),
        )
        seconds_rays = time.perf_counter() - rays_began
        rays_cast = caster.rays_cast

    # the hit facet must face the ray: its outward normal (minus its inward one) along the ray
    facing = -np.einsum("ij,ij->i", inward[np.maximum(hit, 0)], directions.reshape(-1, 3))
    valid = (hit >= 0) & (facing > 0)
    lengths = np.where(valid, length, np.nan).reshape(-1, per_facet)
    raw = np.full(len(F), np.nan)
    robust_mean = _outlier_robust_mean if outliers == "deviation" else _mad_robust_mean
    raw[cast_from] = 0.5 * robust_mean(lengths)

    rows, cols = facet_neighbours(F, len(V), keep=~degenerate)
    missing_before = int(np.count_nonzero(np.isnan(raw[cast_from])))
    values = _fill_from_neighbours(raw, rows, cols)
    unfilled = int(np.count_nonzero(np.isnan(values[cast_from])))
    for _ in range(smoothing_iterations):
        values = _bilateral_pass(values, rows, cols)

    if not return_info:
        return values
    return values, {
        "n": len(cast_from),
        "k": None,
        "rays": int(rays_cast),
        "seconds": time.perf_counter() - began,
        "seconds_rays": seconds_rays,
        "degenerate": int(np.count_nonzero(degenerate)),
        "filled_from_neighbours": missing_before - unfilled,
        "unfilled": unfilled,
    }


def _outlier_robust_mean(lengths):
    """Mean of each row's lengths within one standard deviation of the row's median."""
    with warnings.catch_warnings():
        # rows with no valid length are expected: they are filled from neighbours later
        warnings.simplefilter("ignore", RuntimeWarning)
        median = np.nanmedian(lengths, axis=1, keepdims=True)
        spread = np.nanstd(lengths, axis=1, keepdims=True)
        kept = np.where(np.abs(lengths - median) <= spread, lengths, np.nan)
        return np.nanmean(kept, axis=1)


def _mad_robust_mean(lengths):
    """CGAL's rule: the mean of each row's lengths within 1.5 MAD of the row's median.

    The median absolute deviation is the median of ``|length - median|`` over the row's valid
    lengths (both medians the mean of the two middle values of an even count, as CGAL's); a
    row whose kept lengths sum to 0 gets its median, as in CGAL.
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        median = np.nanmedian(lengths, axis=1, keepdims=True)
        deviation = np.abs(lengths - median)
        mad = np.nanmedian(deviation, axis=1, keepdims=True)
        kept = np.where(deviation <= NUMBER_OF_MAD * mad, lengths, np.nan)
        total = np.nansum(kept, axis=1)
        mean = total / np.count_nonzero(~np.isnan(kept), axis=1)
        return np.where(total == 0.0, median[:, 0], mean)


def _fill_from_neighbours(values, rows, cols):
    """Give every NaN facet the mean of its valid neighbours, ring after ring."""
    values = values.copy()
    while True:
        missing = np.isnan(values)
        known = ~missing[cols]
        sums = np.bincount(rows[known], weights=values[cols[known]], minlength=len(values))
        counts = np.bincount(rows[known], minlength=len(values))
        reachable = missing & (counts > 0)
        if not np.any(reachable):
            return values
        values[reachable] = sums[reachable] / counts[reachable]


def _bilateral_pass(values, rows, cols):
    """One bilateral smoothing pass over the 1-ring (SPEC section 4, step 5).

    Spatial weight ``exp(-ring^2 / (2 sigma_s^2))`` with ``sigma_s = 1/2`` (ring 0 for the
    facet itself, 1 for its neighbours); range weight ``exp(-d^2 / (2 sigma_r^2))`` with
    ``sigma_r`` the root-mean-square of the differences ``d`` over the window (the facet
    included, with d = 0). A window of equal values has sigma_r = 0 and range weights 1.
    """
    nf = len(values)
    usable = ~np.isnan(values[rows]) & ~np.isnan(values[cols])
    rows, cols = rows[usable], cols[usable]
    difference = values[cols] - values[rows]
    window = np.bincount(rows, minlength=nf) + 1
    sigma_r2 = np.bincount(rows, weights=difference**2, minlength=nf) / window
    spatial = np.exp(-1.0 / (2.0 * 0.5**2))
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(sigma_r2[rows] > 0, difference**2 / (2.0 * sigma_r2[rows]), 0.0)
    weight = spatial * np.exp(-ratio)
    numerator = values + np.bincount(rows, weights=weight * values[cols], minlength=nf)
    denominator = 1.0 + np.bincount(rows, weights=weight, minlength=nf)
    return numerator / denominator
