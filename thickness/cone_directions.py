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
    normals = np.asarray(normals, dtype=np.float64)
    x, y = tangent_frames(normals) if frames is None else frames
    lam = np.sqrt(rng.uniform(0.0, np.tan(np.radians(half_angle)) ** 2, size=(len(normals), rays)))
    theta = rng.uniform(0.0, 2.0 * np.pi, size=(len(normals), rays))
    offsets = lam[..., None] * (
        np.cos(theta)[..., None] * x[:, None] + np.sin(theta)[..., None] * y[:, None]
    )
    random = normals[:, None] + offsets
    random /= np.linalg.norm(random, axis=-1, keepdims=True)
    return np.concatenate([normals[:, None], random], axis=1)
