"""Interpolated vertex normals at points of the surface (the "vertex" normals of t)."""

import numpy as np

from thickness.rays.row_norms import row_norms
from thickness.rays.tolerances import FALLBACK_COMPONENT, FLAT_TOLERANCE

#: How the facet normals around a vertex are weighted into its normal: libigl's weightings.
WEIGHTINGS = ("angle", "area")


def point_normals(V, F, facet_normals, facets, barycentric, weighting="angle"):
    """Unit inward normals at surface points, interpolated from the vertex normals.

    The vertex normals are libigl's weighted sums of the facet normals around each vertex
    (``weighting`` by incident angle or by facet area), normalised; the normal at a point is
    the barycentric combination of its facet's three vertex normals, normalised again.
    Degenerate facets (zero normal) add nothing to any vertex normal.

    Parameters
    ----------
    V : (nv, 3) float
    F : (nf, 3) int
    facet_normals : (nf, 3) float
        Unit inward facet normals, zero rows for degenerate facets (as ``facet_frames``
        gives); they set the orientation of the result.
    facets : (n,) int
        The facet of each point; none may be degenerate.
    barycentric : (n, 3) float
        Weights of the facet's corners ``F[facets]``, in that order, summing to 1.
    weighting : {"angle", "area"}

    Returns
    -------
    normals : (n, 3) float64
        Unit inward normals; the facet normal where the interpolation falls back (see
        ``fallback``) or where the facet is flat (its vertex normals equal its normal to
        ``FLAT_TOLERANCE``).
    fallback : (n,) bool
        Points whose interpolated normal has a component of at most ``FALLBACK_COMPONENT``
        along the facet normal (opposite vertex normals cancel), given the facet normal.
    """
    if not isinstance(weighting, str) or weighting not in WEIGHTINGS:
        raise ValueError(f"vertex_weighting must be 'angle' or 'area', got {weighting!r}")
    V = np.ascontiguousarray(V, dtype=np.float64)
    F = np.ascontiguousarray(F, dtype=np.int64)
    facet_normals = np.asarray(facet_normals, dtype=np.float64)
    facets = np.asarray(facets, dtype=np.int64)
    barycentric = np.asarray(barycentric, dtype=np.float64)

    # a degenerate facet has NaN angles, and NaN times its zero normal would still poison
    # its vertices: leave such facets out altogether
    kept = np.any(facet_normals != 0.0, axis=1)
    import igl  # here: importing the estimator stays light

    weightings = {"angle": igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_ANGLE,
                  "area": igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_AREA}
    vertex = igl.per_vertex_normals(
        V, np.ascontiguousarray(F[kept]), weightings[weighting],
        np.ascontiguousarray(facet_normals[kept]),
    )
    # libigl normalises a zero sum (no facet left, or normals that cancel) into NaN
    vertex[~np.all(np.isfinite(vertex), axis=1)] = 0.0

    corners = vertex[F[facets]]
    own = facet_normals[facets]
    mixed = np.einsum("ij,ijk->ik", barycentric, corners)
    fallback = np.einsum("ij,ij->i", mixed, own) <= FALLBACK_COMPONENT
    flat = np.all(np.abs(corners - own[:, None, :]) <= FLAT_TOLERANCE, axis=(1, 2))
    use_own = fallback | flat
    normals = own.copy()
    blended = mixed[~use_own]
    normals[~use_own] = blended / row_norms(blended, keepdims=True)
    return normals, fallback
