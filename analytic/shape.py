"""Build an analytic shape by name, as the workflow's config names them."""

from .ellipsoid import ellipsoid
from .sphere import sphere
from .torus import torus

SHAPES = {"sphere": sphere, "torus": torus, "ellipsoid": ellipsoid}


def make_shape(shape, **parameters):
    """Mesh of the analytic ``shape`` built with ``parameters``.

    Parameters
    ----------
    shape : {"sphere", "torus", "ellipsoid"}
    **parameters
        Keyword arguments of :func:`sphere`, :func:`torus` or :func:`ellipsoid`.

    Returns
    -------
    V : (nv, 3) float64
    F : (nf, 3) int64
    """
    if shape not in SHAPES:
        raise ValueError(f"unknown analytic shape {shape!r}: choose one of {sorted(SHAPES)}")
    return SHAPES[shape](**parameters)
