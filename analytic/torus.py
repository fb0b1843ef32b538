"""Torus of revolution about z and its mathematical thickness."""

import numpy as np


def torus(R=2.0, r=0.5, n_u=40, n_v=40):
    """Closed, outward-oriented torus ``((R + r cos v) cos u, (R + r cos v) sin u, r sin v)``.

    Parameters
    ----------
    R, r : float
        Major and minor radii, ``R > r > 0``.
    n_u, n_v : int
        Grid steps around the axis and around the tube; ``2 n_u n_v`` facets (3,200 for 40 x 40).

    Returns
    -------
    V : (n_u n_v, 3) float64
    F : (2 n_u n_v, 3) int64
    """
    if not R > r > 0:
        raise ValueError(f"need R > r > 0, got R={R}, r={r}")
    if n_u < 3 or n_v < 3:
        raise ValueError(f"need n_u >= 3 and n_v >= 3, got {n_u} and {n_v}")
    u = 2.0 * np.pi * np.arange(n_u) / n_u
    v = 2.0 * np.pi * np.arange(n_v) / n_v
    uu, vv = np.meshgrid(u, v, indexing="ij")
    V = np.stack(
        [(R + r * np.cos(vv)) * np.cos(uu), (R + r * np.cos(vv)) * np.sin(uu), r * np.sin(vv)],
        axis=-1,
    ).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(n_u), np.arange(n_v), indexing="ij")
    a = i * n_v + j
    b = ((i + 1) % n_u) * n_v + j
    c = ((i + 1) % n_u) * n_v + (j + 1) % n_v
    d = i * n_v + (j + 1) % n_v
    F = np.stack([np.stack([a, b, c], -1), np.stack([a, c, d], -1)], axis=2).reshape(-1, 3)
    return V, F.astype(np.int64)


def torus_thickness(P, R=2.0, r=0.5):
    """Mathematical thickness of the torus at the surface point closest to each of ``P``.

    Parameters
    ----------
    P : (n, 3) array_like of float
    R, r : float

    Returns
    -------
    thickness : (n,) float64
        The minor radius everywhere.
    closest : (n, 3) float64
        Closest points on the torus: towards the nearest point of the core circle.
    """
    P = np.asarray(P, dtype=np.float64).reshape(-1, 3)
    rho = np.hypot(P[:, 0], P[:, 1])
    safe = np.where(rho > 0, rho, 1.0)
    core = np.stack([R * P[:, 0] / safe, R * P[:, 1] / safe, np.zeros(len(P))], axis=1)
    core[rho == 0] = [R, 0.0, 0.0]
    offset = P - core
    length = np.linalg.norm(offset, axis=1, keepdims=True)
    direction = np.divide(offset, length, out=np.tile([0.0, 0.0, 1.0], (len(P), 1)),
                          where=length > 0)
    return np.full(len(P), float(r)), core + r * direction
