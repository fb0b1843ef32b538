"""Length of the bounding-box diagonal: the unit of every relative length in the project."""

import numpy as np


def bounding_box_diagonal(V):
    """Length ``b`` of the space diagonal of the axis-aligned bounding box of ``V``.

    Parameters
    ----------
    V : (n, 3) array_like of float

    Returns
    -------
    float
    """
    V = np.asarray(V, dtype=np.float64)
    return float(np.linalg.norm(V.max(axis=0) - V.min(axis=0)))
