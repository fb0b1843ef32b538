"""UV sphere and its mathematical thickness."""

import numpy as np


def sphere(radius=1.0, n_lon=30, n_lat=30):
    """Closed, outward-oriented UV sphere centred at the origin.

    Parameters
    ----------
    radius : float
    n_lon : int
        Longitudes (vertices per latitude ring), at least 3.
    n_lat : int
        Latitude bands, at least 2. The mesh has ``2 n_lon (n_lat - 1)`` facets
        (1,740 for the paper's 30 x 30 sphere).

    Returns
    -------
    V : (2 + n_lon (n_lat - 1), 3) float64
    F : (2 n_lon (n_lat - 1), 3) int64
    """
    if radius <= 0:
        raise ValueError(f"radius must be positive, got {radius}")
    if n_lon < 3 or n_lat < 2:
        raise ValueError(f"need n_lon >= 3 and n_lat >= 2, got {n_lon} and {n_lat}")
    polar = np.pi * np.arange(1, n_lat) / n_lat
    azimuth = 2.0 * np.pi * np.arange(n_lon) / n_lon
    ring = np.stack(
        [
            np.outer(np.sin(polar), np.cos(azimuth)),
            np.outer(np.sin(polar), np.sin(azimuth)),
            np.outer(np.cos(polar), np.ones(n_lon)),
        ],
        axis=-1,
    ).reshape(-1, 3)
    V = radius * np.vstack([[0.0, 0.0, 1.0], ring, [0.0, 0.0, -1.0]])

    south = len(V) - 1
    j = np.arange(n_lon)
    j_next = (j + 1) % n_lon
    north_cap = np.stack([np.zeros(n_lon, dtype=np.int64), 1 + j, 1 + j_next], axis=1)
    last = 1 + (n_lat - 2) * n_lon
    south_cap = np.stack([np.full(n_lon, south), last + j_next, last + j], axis=1)
    band = np.arange(n_lat - 2)[:, None] * n_lon
    top, top_next = 1 + band + j, 1 + band + j_next
    bottom, bottom_next = top + n_lon, top_next + n_lon
    quads_a = np.stack([top, bottom, bottom_next], axis=-1).reshape(-1, 3)
    quads_b = np.stack([top, bottom_next, top_next], axis=-1).reshape(-1, 3)
    quads = np.stack([quads_a, quads_b], axis=1).reshape(-1, 3)
    F = np.vstack([north_cap, quads, south_cap]).astype(np.int64)
    return V, F


def sphere_thickness(P, radius=1.0):
    """Mathematical thickness of the sphere at the surface point closest to each of ``P``.

    Parameters
    ----------
    P : (n, 3) array_like of float
    radius : float

    Returns
    -------
    thickness : (n,) float64
        The radius everywhere.
    closest : (n, 3) float64
        Closest points on the sphere (radial projection).
    """
    P = np.asarray(P, dtype=np.float64).reshape(-1, 3)
    norm = np.linalg.norm(P, axis=1, keepdims=True)
    closest = radius * np.divide(P, norm, out=np.tile([0.0, 0.0, 1.0], (len(P), 1)),
                                 where=norm > 0)
    return np.full(len(P), float(radius)), closest
