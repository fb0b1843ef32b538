"""libigl's Shape Diameter Function (``igl.embree.shape_diameter_function``) per facet."""

import ctypes
import numbers
import time

import numpy as np

from meshes import bounding_box_diagonal
from thickness.check_input import check_count, check_input
from thickness.rays.facet_frames import facet_frames

#: Its name in legends and tables.
LABEL = r"libigl SDF"
DETERMINISTIC = False
ORDER = 2


def libigl_sdf(V, F, *, rays=30, seed=0, return_info=False):
    """libigl's Shape Diameter Function at every facet centroid, as a radius.

    ``igl.embree.shape_diameter_function`` from each facet centroid, against the facet's
    outward normal (libigl casts away from the normal it is given). What libigl does, and
    how it differs from the paper's delta_SDF (:func:`thickness.sdf`):

    - one set of ``rays`` directions for every facet: ``floor(sqrt(rays))**2`` stratified
      over the sphere plus the rest uniform (``igl::random_dir_stratified``), each flipped
      into the facet's inner hemisphere, so the cone is the whole hemisphere (180 degrees)
      where delta_SDF's is 2 x 60 degrees;
    - the plain mean of the lengths of the rays that hit: no check that the hit facet faces
      the ray, no outlier removal (delta_SDF keeps lengths within one deviation of the
      median), no normal ray, no filling of facets without a hit, no smoothing;
    - the directions come from the C library's ``rand()``, which this function seeds with
      ``srand(seed + 1)`` right before the call (glibc treats seeds 0 and 1 alike), so a run
      is reproducible and two seeds draw two direction sets.

    The mesh is moved to the origin and scaled to a unit bounding-box diagonal before the
    call (libigl's ray offsets are absolute), and the lengths scaled back, so the values scale
    with the mesh. Half the mean length is returned.

    Parameters
    ----------
    V : (nv, 3) float
    F : (nf, 3) int
    rays : int
        Directions per facet, at least 1.
    seed : int
        At least 0.
    return_info : bool
        Also return a dict of counts and timings.

    Returns
    -------
    values : (nf,) float64
        Half the mean hit length; NaN on degenerate facets and where no ray hit.
    info : dict, only if ``return_info``
        ``n`` and ``k`` (None), ``rays`` (cast), ``seconds``, ``degenerate``, ``no_hit``.
    """
    import igl.embree

    began = time.perf_counter()
    V, F = check_input(V, F)
    rays = check_count("rays", rays, 1)
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral) or seed < 0:
        raise ValueError(f"seed must be an integer >= 0, got {seed!r}")
    centre = 0.5 * (V.min(axis=0) + V.max(axis=0))
    diagonal = bounding_box_diagonal(V)
    unit = (V - centre) / diagonal
    centroids, inward, _, degenerate = facet_frames(unit, F, 1.0)
    cast_from = np.flatnonzero(~degenerate)
    ctypes.CDLL(None).srand(ctypes.c_uint(int(seed) % (2**32 - 1) + 1))
    lengths = igl.embree.shape_diameter_function(
        unit, F.astype(np.int64), np.ascontiguousarray(centroids[cast_from]),
        np.ascontiguousarray(-inward[cast_from]), rays)
    values = np.full(len(F), np.nan)
    values[cast_from] = 0.5 * diagonal * np.where(np.isfinite(lengths), lengths, np.nan)
    if not return_info:
        return values
    return values, {
        "n": None, "k": None, "rays": len(cast_from) * rays,
        "seconds": time.perf_counter() - began,
        "degenerate": int(degenerate.sum()),
        "no_hit": int(np.isnan(values[cast_from]).sum()),
    }


#: The registry's entry point (thickness.estimators).
estimate = libigl_sdf
