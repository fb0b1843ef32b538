"""Uniform random ray directions in a cone (Eq. 3 of the paper)."""

import numpy as np

from .facet_frames import tangent_frames


def cone_directions(normals, rays, half_angle, rng, frames=None):
    """The normal ray plus ``rays`` random rays in the cone of half-opening ``half_angle``.

    ``r = n + lambda (cos(theta) x + sin(theta) y)`` with ``lambda = sqrt(U[0, tan^2 phi])``
    and ``theta = U[0, 2 pi)``, normalised (SPEC section 2).

    Parameters
    ----------
    normals : (n, 3) float
        Unit cone axes.
    rays : int
        Random rays per cone.
    half_angle : float
        Half-opening ``phi`` in degrees, in [0, 90).
    rng : numpy.random.Generator
    frames : tuple of two (n, 3) float, optional
        Tangents ``(x, y)`` of the normals, when the caller reuses them across rounds.

    Returns
    -------
    (n, rays + 1, 3) float64
        Unit directions; index 0 of each cone is the normal itself.
    """
    lam, theta = cone_draws(len(normals), rays, half_angle, rng)
    frames = tangent_frames(normals) if frames is None else frames
    return np.concatenate([normals[:, None], directions_from_draws(normals, frames, lam, theta)],
                          axis=1)


def cone_draws(count, rays, half_angle, rng):
    """The random numbers of ``count`` cones: ``lambda`` and ``theta``, each ``(count, rays)``."""
    lam = np.sqrt(rng.uniform(0.0, np.tan(np.radians(half_angle)) ** 2, size=(count, rays)))
    theta = rng.uniform(0.0, 2.0 * np.pi, size=(count, rays))
    return lam, theta


def directions_from_draws(normals, frames, lam, theta):
    """The unit directions ``(count, rays, 3)`` that the draws of :func:`cone_draws` give."""
    x, y = frames
    directions = normals[:, None] + lam[..., None] * (
        np.cos(theta)[..., None] * x[:, None] + np.sin(theta)[..., None] * y[:, None]
    )
    directions /= np.linalg.norm(directions, axis=-1, keepdims=True)
    return directions
