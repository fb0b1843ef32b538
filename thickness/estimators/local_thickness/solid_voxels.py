"""The voxels inside a triangle mesh, by its winding number at their centres."""

import numpy as np

#: A voxel is inside where the winding number at its centre exceeds this: 1 inside a closed,
#: outward mesh, 0 outside, and a smooth value across a hole of an open one.
INSIDE_WINDING = 0.5


def solid_voxels(V, F, resolution):
    """The voxels of a regular grid whose centres lie inside the mesh.

    The grid covers the mesh's bounding box with ``resolution`` cubic voxels along its
    longest side, plus one voxel of margin on every side, so every solid voxel has a
    background voxel within reach. A voxel is inside when the mesh's generalised winding
    number at its centre (libigl's ``fast_winding_number``, Barill et al. 2018) exceeds
    :data:`INSIDE_WINDING`: exact for a closed mesh, robust to small holes and
    self-intersections where a parity test is not.

    Parameters
    ----------
    V : (nv, 3) float64
    F : (nf, 3) int64
    resolution : int
        Voxels along the bounding box's longest side.

    Returns
    -------
    solid : (nx, ny, nz) bool
    origin : (3,) float64
        The corner of voxel ``(0, 0, 0)``: voxel ``(i, j, k)`` is centred at
        ``origin + (i + 0.5, j + 0.5, k + 0.5) * size``.
    size : float
        The voxels' edge length, a length of the mesh.
    """
    import igl

    low, high = V.min(axis=0), V.max(axis=0)
    size = float((high - low).max()) / resolution
    shape = np.ceil((high - low) / size).astype(np.int64) + 2
    # the box centred in the grid
    origin = 0.5 * (low + high) - 0.5 * shape * size
    axes = [origin[i] + (np.arange(shape[i]) + 0.5) * size for i in range(3)]
    centres = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    winding = igl.fast_winding_number(V, F, centres)
    return (winding > INSIDE_WINDING).reshape(tuple(shape)), origin, size
