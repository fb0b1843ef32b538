"""CGAL's Shape Diameter Function (``CGAL::sdf_values``), as a radius per facet.

CGAL runs in a child process (:func:`thickness.cgal.run.run_cgal`, where the choice of an
executable over an extension is explained), so a mesh CGAL refuses or fails on is a
:class:`thickness.cgal.run.CGALError` with CGAL's reason, never a crash of the caller.
"""

import functools
import time

import numpy as np

from thickness.cgal.run import CGAL_MISSING, CGAL_TOOL, CGALError, run_cgal
from thickness.check_input import check_count, check_input, check_range
from thickness.estimators import MeshRefused
from thickness.rays.thread_count import thread_count

#: Its name in legends and tables. CGAL casts one fixed pattern of rays, so it is
#: deterministic: its instability is 0 by construction (the paper's delta_SDF, 2.5% on the
#: sphere, was random).
LABEL = r"CGAL SDF"
DETERMINISTIC = True
ORDER = 4


def cgal_sdf(V, F, *, rays=25, cone_angle=120.0, postprocess=True, return_info=False):
    """CGAL's SDF per facet, as a half-diameter (radius), in facet (file) order.

    ``CGAL::sdf_values(mesh, sdf, cone_angle, rays, postprocess)`` on a ``Surface_mesh`` built
    from ``(V, F)`` (face ``i`` is row ``i`` of ``F``, checked), with CGAL's defaults: 25 rays
    in a cone of full opening 120 degrees (CGAL's ``2/3 pi``) around the inward normal of each
    facet, the fast bounding-box mode, outliers dropped around the median. The rays run on
    :func:`thickness.rays.thread_count.thread_count` threads (``THICKNESS_THREADS``), each over a
    contiguous range of facets of one CGAL ``SDF_calculation``: the values are those of
    CGAL's one-thread call, bit for bit (``tests/test_thickness_cgal_sdf.py``). With
    ``postprocess`` (CGAL's default) CGAL fills facets without a value from their edge
    neighbours (one pass; those with none get the minimum), smooths bilaterally and normalises
    to [0, 1]; the radius is half the de-normalised value, ``(min + v (max - min)) / 2`` with
    CGAL's returned ``(min, max)`` pair, so it is in the mesh's units like
    :func:`thickness.sdf`.

    Parameters
    ----------
    V : (nv, 3) float
    F : (nf, 3) int
        A closed, outward-oriented 2-manifold as CGAL's ``Surface_mesh`` holds one (a closed
        inside-out mesh is reoriented with a warning, as :func:`meshes.check_mesh` does).
    rays : int
        Rays per facet, at least 1 (CGAL's ``number_of_rays``).
    cone_angle : float
        Full opening of the cone in degrees, in (0, 180) (CGAL's ``cone_angle`` in radians;
        note :func:`thickness.sdf` takes the half-opening).
    postprocess : bool
        CGAL's post-processing (fill, bilateral filter, normalisation); without it the raw
        diameters, halved.
    return_info : bool
        Also return a dict of counts, timings and CGAL's own normalised values.

    Returns
    -------
    values : (nf,) float64
        Radius per facet; NaN where no ray of the facet gave CGAL a value (CGAL's ``-1``) and,
        with ``postprocess``, CGAL's neighbour fill found none either (CGAL gives those the
        minimum; they are counted in ``info["unfilled"]``).
    info : dict, only if ``return_info``
        The keys :func:`thickness.sdf` gives: ``n`` and ``k`` (None: no point cloud),
        ``rays`` (cast: ``nf * rays``), ``seconds`` (the whole call, the child process
        included), ``seconds_rays`` (CGAL's ray casting alone), ``degenerate`` (zero-area
        facets), ``filled_from_neighbours`` (facets without a ray value that CGAL filled from
        neighbours), ``unfilled``; and ``seconds_cgal`` (``sdf_values`` with its
        post-processing, as CGAL times it), ``no_value`` (facets whose rays gave no value),
        ``cgal_values`` ((nf,) float64: what ``sdf_values`` leaves in its property map, in
        [0, 1] with ``postprocess``, the values :func:`segmentation.cgal_segmentation` takes;
        the raw diameters, -1 for no value, without), ``cgal_range`` ((min, max), the pair
        ``sdf_values`` returns: the extremes of the diameters before normalisation).

    Raises
    ------
    thickness.cgal.run.CGALError
        CGAL refused the mesh (not a 2-manifold it can hold: non-manifold edges or vertices,
        duplicate facets, inconsistent orientation), failed on it, or gave no facet a value
        (an open or flat mesh).
    RuntimeError
        CGAL was not built (no CGAL headers at install time).
    """
    began = time.perf_counter()
    V, F = check_input(V, F)
    rays = check_count("rays", rays, 1)
    cone_angle = check_range("cone_angle", cone_angle, 0.0, 180.0, low_open=True,
                             high_open=True)
    if postprocess not in (True, False):
        raise ValueError(f"postprocess must be True or False, got {postprocess!r}")
    nf = len(F)
    out = run_cgal("sdf", V, F, (rays, float(np.radians(cone_angle)), int(bool(postprocess)),
                                thread_count()))
    expected = 8 * nf * 2 + nf + 8 * 4
    if len(out) != expected:
        raise RuntimeError(f"the CGAL tool wrote {len(out)} bytes, expected {expected}: "
                           "rebuild it (uv sync --reinstall-package thickness-bench)")
    raw = np.frombuffer(out, "<f8", nf, 0).copy()
    final = np.frombuffer(out, "<f8", nf, 8 * nf).copy()
    unfilled = np.frombuffer(out, np.uint8, nf, 16 * nf).astype(bool)
    low, high, seconds_rays, seconds_cgal = np.frombuffer(out, "<f8", 4, 17 * nf)

    no_value = raw == -1.0
    if postprocess:
        values = 0.5 * (low + final * (high - low))
        values[unfilled] = np.nan
    else:
        values = np.where(no_value, np.nan, 0.5 * raw)
    if not return_info:
        return values
    area2 = np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)
    return values, {
        "n": None,
        "k": None,
        "rays": nf * rays,
        "seconds": time.perf_counter() - began,
        "seconds_rays": float(seconds_rays),
        "degenerate": int(np.count_nonzero(area2 == 0)),
        "filled_from_neighbours": int(np.count_nonzero(no_value & ~unfilled)) if postprocess else 0,
        "unfilled": int(np.count_nonzero(unfilled)) if postprocess else int(no_value.sum()),
        "seconds_cgal": float(seconds_cgal),
        "no_value": int(np.count_nonzero(no_value)),
        "cgal_values": final,
        "cgal_range": (float(low), float(high)),
    }


@functools.wraps(cgal_sdf, assigned=())  # its settings, and their defaults, are cgal_sdf's
def estimate(V, F, *, seed=0, return_info=False, **settings):
    """:func:`thickness.cgal_sdf` with ``settings``; ``seed`` is ignored (CGAL draws no ray).

    Returns
    -------
    values : (nf,) float64
    info : dict, only if ``return_info``
        :func:`thickness.cgal_sdf`'s, without its per-facet ``cgal_values``.

    Raises
    ------
    MeshRefused
        CGAL refused or failed on the mesh, with CGAL's reason.
    """
    try:
        result = cgal_sdf(V, F, return_info=return_info, **settings)
    except CGALError as error:
        raise MeshRefused(str(error)) from error
    if not return_info:
        return result
    values, info = result
    info.pop("cgal_values")
    return values, info


def unavailable():
    """CGAL's install line when the CGAL tool was not built, else None."""
    return None if CGAL_TOOL.exists() else CGAL_MISSING
