"""Per-facet ground truth g(f) of an analytic shape."""

import numpy as np

from .ellipsoid import ellipsoid_thickness
from .sphere import sphere_thickness
from .torus import torus_thickness

THICKNESS = {
    "sphere": sphere_thickness,
    "torus": torus_thickness,
    "ellipsoid": ellipsoid_thickness,
}


def facet_truth(shape, V, F, **parameters):
    """Mathematical thickness at the analytic point closest to every facet centroid.

    Parameters
    ----------
    shape : {"sphere", "torus", "ellipsoid"}
    V : (nv, 3) float
    F : (nf, 3) int
    **parameters
        The shape's own parameters: ``radius`` for a sphere, ``R, r`` for a torus,
        ``a, b, c`` for an ellipsoid.

    Returns
    -------
    (nf,) float64
    """
    if shape not in THICKNESS:
        raise ValueError(f"unknown analytic shape {shape!r}: choose one of {sorted(THICKNESS)}")
    V = np.asarray(V, dtype=np.float64)
    centroids = V[np.asarray(F)].mean(axis=1)
    thickness, _ = THICKNESS[shape](centroids, **parameters)
    return thickness
