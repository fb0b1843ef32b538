"""Build an analytic shape by name, as the workflow's config names them."""

from .articulated_figure import articulated_figure
from .ellipsoid import ellipsoid
from .sphere import sphere
from .torus import torus

SHAPES = {"sphere": sphere, "torus": torus, "ellipsoid": ellipsoid,
          "articulated_figure": articulated_figure}


def make_shape(shape, **parameters):
    """Mesh of the analytic ``shape`` built with ``parameters``.

    Parameters
    ----------
    shape : {"sphere", "torus", "ellipsoid", "articulated_figure"}
    **parameters
        Keyword arguments of :func:`sphere`, :func:`torus`, :func:`ellipsoid` or
        :func:`articulated_figure` (which has no shape parameters, only its resolution).

    Returns
    -------
    V : (nv, 3) float64
    F : (nf, 3) int64
    """
    if shape not in SHAPES:
        raise ValueError(f"unknown analytic shape {shape!r}: choose one of {sorted(SHAPES)}")
    return SHAPES[shape](**parameters)
