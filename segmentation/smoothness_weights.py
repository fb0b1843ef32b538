"""The pairwise term of the segmentation: the cost of a segment boundary along each edge."""

import numbers

import numpy as np

#: CGAL_SMOOTHING_LAMBDA_MULTIPLIER: brings lambda in [0, 1] to the scale of the data term.
LAMBDA_MULTIPLIER = 100.0
#: CGAL_CONVEX_FACTOR: convex edges make poor boundaries (the manual says 0.1, the code 0.08).
CONVEX_FACTOR = 0.08
#: The floor on the normalised angle before its logarithm, as CGAL's.
ANGLE_FLOOR = 5e-6


def smoothness_weights(V, corners, smoothing_lambda=0.26):
    """Potts weight of each interior edge: what separating its two facets costs.

    As CGAL's ``calculate_and_log_normalize_dihedral_angles``: with ``theta`` the signed
    dihedral angle of the edge in degrees (CGAL's ``approximate_dihedral_angle(a, b, c, d)``:
    the angle of the tetrahedron ``abcd`` at ``ab``, 180 on a flat surface, negative when
    ``(a, b, c, d)`` is negatively oriented, that is on a convex edge of an outward-oriented
    mesh), ``n = theta / 180``, the normalised angle is ``1 - n`` on a concave edge
    (``n > 0``) and ``0.08 (1 + n)`` on a convex one. Both are the angle between the two
    facets' normals over pi, the convex one scaled down. The weight is
    ``100 lambda (-log(max(angle, 5e-6)))``: a flat edge costs the most (about 12.2 per unit
    of ``100 lambda``), a sharp concave crease almost nothing. Like CGAL's, the weight does not
    depend on the edge's length.

    Parameters
    ----------
    V : (nv, 3) float
    corners : (ne, 4) int
        ``(a, b, c, d)`` per edge, from :func:`interior_edges`.
    smoothing_lambda : float
        Non-negative; CGAL clamps a negative value to 0, this refuses it.

    Returns
    -------
    weights : (ne,) float64
        Non-negative, so the Potts term is a metric and alpha expansion applies.
    """
    V = np.asanyarray(V, dtype=np.float64)
    corners = np.asanyarray(corners)
    if corners.ndim != 2 or corners.shape[1] != 4:
        raise ValueError(f"corners must be an (ne, 4) array of (a, b, c, d), got {corners.shape}")
    if (
        isinstance(smoothing_lambda, bool)
        or not isinstance(smoothing_lambda, numbers.Real)
        or not np.isfinite(smoothing_lambda)
        or smoothing_lambda < 0
    ):
        raise ValueError(
            f"smoothing_lambda must be a finite number >= 0 (CGAL suggests [0, 1]), "
            f"got {smoothing_lambda!r}"
        )
    n = dihedral_angles(V, corners) / 180.0
    concave = n > 0
    angle = np.where(concave, 1.0 - n, CONVEX_FACTOR * (1.0 + n))
    return LAMBDA_MULTIPLIER * float(smoothing_lambda) * -np.log(np.maximum(angle, ANGLE_FLOOR))


def dihedral_angles(V, corners):
    """CGAL's ``approximate_dihedral_angle(a, b, c, d)`` per row, in degrees in [-180, 180].

    The interior angle of the tetrahedron ``abcd`` at edge ``ab``, with the sign of the
    orientation of ``(a, b, c, d)``, as CGAL documents it (and as its acos-based code, under
    which the segmentation was written, computed it).
    """
    a, b, c, d = (V[corners[:, i]] for i in range(4))
    ab, ac, ad = b - a, c - a, d - a
    normal_c = np.cross(ab, ac)
    normal_d = np.cross(ab, ad)
    cosine = np.einsum("ij,ij->i", normal_c, normal_d)
    sine = np.linalg.norm(ab, axis=1) * np.einsum("ij,ij->i", normal_c, ad)
    return np.degrees(np.arctan2(sine, cosine))
