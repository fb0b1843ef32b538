"""Non-convex closed meshes generated in the tests, so they run without ../shared."""

import numpy as np
import trimesh

#: The six face directions of a unit cell, each with the four corners of that face listed
#: counter-clockwise seen from outside (offsets from the cell's lower corner).
_CELL_FACES = {
    (1, 0, 0): [(1, 0, 0), (1, 1, 0), (1, 1, 1), (1, 0, 1)],
    (-1, 0, 0): [(0, 0, 0), (0, 0, 1), (0, 1, 1), (0, 1, 0)],
    (0, 1, 0): [(0, 1, 0), (0, 1, 1), (1, 1, 1), (1, 1, 0)],
    (0, -1, 0): [(0, 0, 0), (1, 0, 0), (1, 0, 1), (0, 0, 1)],
    (0, 0, 1): [(0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)],
    (0, 0, -1): [(0, 0, 0), (0, 1, 0), (1, 1, 0), (1, 0, 0)],
}


def voxel_solid(occupied, cell=1.0, max_edge=None):
    """Closed, outward-oriented triangle mesh of the boundary of a union of grid cells.

    Parameters
    ----------
    occupied : (nx, ny, nz) bool
        Filled cells; cells that touch only along an edge or a corner make a non-manifold
        mesh, so avoid them.
    cell : float
        Edge length of a cell.
    max_edge : float, optional
        Subdivide until no edge is longer (midpoint subdivision keeps the mesh closed).

    Returns
    -------
    V : (nv, 3) float64
    F : (nf, 3) int64
    """
    occupied = np.asarray(occupied, dtype=bool)
    padded = np.pad(occupied, 1)
    quads = []
    for direction, corners in _CELL_FACES.items():
        neighbour = np.roll(padded, shift=[-d for d in direction], axis=(0, 1, 2))
        cells = np.argwhere(padded & ~neighbour) - 1
        quads.append(cells[:, None, :] + np.array(corners)[None])
    quads = np.concatenate(quads).astype(np.float64) * cell
    triangles = np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
    mesh = trimesh.Trimesh(**trimesh.triangles.to_kwargs(triangles), process=True)
    V, F = mesh.vertices, mesh.faces
    if max_edge is not None:
        V, F = trimesh.remesh.subdivide_to_size(V, F, max_edge=max_edge)
    return np.asarray(V, dtype=np.float64), np.asarray(F, dtype=np.int64)


def l_bracket(size=3.0, max_edge=0.5):
    """An L bracket: two slabs of thickness ``size / 3`` meeting at a right angle.

    Parameters
    ----------
    size : float
        Length of each leg.
    max_edge : float
        Longest edge after subdivision, in the same units.

    Returns
    -------
    V : (nv, 3) float64
    F : (nf, 3) int64
    """
    occupied = np.zeros((3, 2, 3), dtype=bool)
    occupied[:, :, 0] = True  # the foot
    occupied[0, :, :] = True  # the upright
    return voxel_solid(occupied, cell=size / 3.0, max_edge=max_edge)
