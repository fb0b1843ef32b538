"""The local-thickness map of a voxel solid, as a radius, in voxels."""

import numpy as np


def voxel_map(solid):
    """Local thickness of every voxel of ``solid``, half of it: the radius of the largest ball
    inside the solid that contains the voxel, in voxel edges.

    ``localthickness.local_thickness`` (Dahl and Dahl, "Fast local thickness", 2023): the
    Euclidean distance field of the solid (each solid voxel's distance to the nearest
    background voxel centre, the radius of the ball centred there), then dilated, radius by
    radius, so that each voxel takes the largest radius of the balls that cover it; the
    dilations are by a weighted 3x3x3 approximation of a unit ball. The package gives that
    radius; the thickness of Hildebrand and Rüegsegger is twice it.

    Parameters
    ----------
    solid : (nx, ny, nz) bool

    Returns
    -------
    (nx, ny, nz) float64
        0 outside the solid.
    """
    import localthickness

    return np.asarray(localthickness.local_thickness(np.asarray(solid, dtype=bool)),
                      dtype=np.float64)
