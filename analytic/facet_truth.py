"""Per-facet ground truth g(f) of an analytic shape."""

import numpy as np

from .articulated_figure_thickness import articulated_figure_thickness
from .ellipsoid import ellipsoid_thickness
from .sphere import sphere_thickness
from .torus import torus_thickness


def _articulated_figure_truth(P):
    """:func:`articulated_figure_thickness` at its default margin.

    The figure has no shape parameters; its margin is a choice of the ground truth, not of
    the shape, so it is not one of the parameters that the workflow reads off this
    function's signature (``analytic.mesh_catalog``) and passes to the builder too.
    """
    return articulated_figure_thickness(P)


THICKNESS = {
    "sphere": sphere_thickness,
    "torus": torus_thickness,
    "ellipsoid": ellipsoid_thickness,
    "articulated_figure": _articulated_figure_truth,
}


def facet_truth(shape, V, F, **parameters):
    """Mathematical thickness at the analytic point closest to every facet centroid.

    Parameters
    ----------
    shape : {"sphere", "torus", "ellipsoid", "articulated_figure"}
    V : (nv, 3) float
    F : (nf, 3) int
    **parameters
        The shape's own parameters: ``radius`` for a sphere, ``R, r`` for a torus,
        ``a, b, c`` for an ellipsoid, none for the articulated figure.

    Returns
    -------
    (nf,) float64
        NaN where the shape has no exact value: the articulated figure's joints (see
        :func:`articulated_figure_thickness`).
    """
    if shape not in THICKNESS:
        raise ValueError(f"unknown analytic shape {shape!r}: choose one of {sorted(THICKNESS)}")
    V = np.asarray(V, dtype=np.float64)
    centroids = V[np.asarray(F)].mean(axis=1)
    thickness, _ = THICKNESS[shape](centroids, **parameters)
    return thickness
