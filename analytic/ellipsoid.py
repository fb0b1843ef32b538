"""Ellipsoid ``(x/a)^2 + (y/b)^2 + (z/c)^2 = 1`` and its mathematical thickness."""

import numpy as np

from .sphere import sphere

_BISECTION_STEPS = 200  # halves a float64 bracket to its last bit


def ellipsoid(a, b, c, n_lon=100, n_lat=100):
    """Closed, outward-oriented UV ellipsoid with semi-axes ``a, b, c`` along x, y, z.

    Parameters
    ----------
    a, b, c : float
        Positive semi-axes.
    n_lon, n_lat : int
        As in :func:`analytic.sphere`; 100 x 100 gives 19,800 facets.

    Returns
    -------
    V : (2 + n_lon (n_lat - 1), 3) float64
    F : (2 n_lon (n_lat - 1), 3) int64
    """
    axes = _axes(a, b, c)
    V, F = sphere(1.0, n_lon, n_lat)
    return V * axes, F


def ellipsoid_closest_point(P, a, b, c):
    """Closest point on the ellipsoid to each of ``P``.

    Solves ``sum_i (e_i y_i / (t + e_i^2))^2 = 1`` for the Lagrange multiplier ``t`` by
    bisection (Eberly's formulation), with the degenerate case of points on the plane of the
    two largest axes handled in closed form.

    Parameters
    ----------
    P : (n, 3) array_like of float
    a, b, c : float

    Returns
    -------
    (n, 3) float64
    """
    e = _axes(a, b, c)
    P = np.asarray(P, dtype=np.float64).reshape(-1, 3)
    y = np.abs(P)
    e_min = e.min()
    is_min = np.isclose(e, e_min, rtol=1e-12, atol=0.0)
    y_min = np.sqrt(np.sum(y[:, is_min] ** 2, axis=1))
    low = -e_min**2 + e_min * y_min
    high = -e_min**2 + np.sqrt(np.sum((e * y) ** 2, axis=1))

    def excess(t):
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(y > 0, e * y / (t[:, None] + e**2), 0.0)
        return np.sum(ratio**2, axis=1) - 1.0

    # on the plane of the two largest axes the root may lie below the bracket: closed form
    degenerate = (y_min == 0.0) & (excess(low) <= 0.0)
    for _ in range(_BISECTION_STEPS):
        middle = 0.5 * (low + high)
        above = excess(middle) > 0.0
        low = np.where(above, middle, low)
        high = np.where(above, high, middle)
    t = 0.5 * (low + high)
    with np.errstate(divide="ignore", invalid="ignore"):
        x = np.where(y > 0, e**2 * y / (t[:, None] + e**2), 0.0)

    if np.any(degenerate):
        rows = np.flatnonzero(degenerate)
        others = ~is_min
        x_deg = np.zeros((len(rows), 3))
        x_deg[:, others] = e[others] ** 2 * y[rows][:, others] / (e[others] ** 2 - e_min**2)
        rest = 1.0 - np.sum((x_deg[:, others] / e[others]) ** 2, axis=1)
        x_deg[:, np.flatnonzero(is_min)[0]] = e_min * np.sqrt(np.clip(rest, 0.0, None))
        x[rows] = x_deg
    return np.where(P < 0, -x, x)


def ellipsoid_thickness(P, a, b, c):
    """Mathematical thickness of the ellipsoid at the surface point closest to each of ``P``.

    The maximal inscribed ball at a surface point ``p`` is centred where the normal line at
    ``p`` meets the plane of the two largest axes, at distance
    ``s^2 ||(x/a^2, y/b^2, z/c^2)||`` with ``s = min(a, b, c)`` (SPEC section 6).

    Parameters
    ----------
    P : (n, 3) array_like of float
    a, b, c : float

    Returns
    -------
    thickness : (n,) float64
    closest : (n, 3) float64
    """
    e = _axes(a, b, c)
    closest = ellipsoid_closest_point(P, a, b, c)
    return e.min() ** 2 * np.linalg.norm(closest / e**2, axis=1), closest


def _axes(a, b, c):
    e = np.array([a, b, c], dtype=np.float64)
    if not np.all(np.isfinite(e)) or np.any(e <= 0):
        raise ValueError(f"semi-axes must be positive and finite, got {a}, {b}, {c}")
    return e
