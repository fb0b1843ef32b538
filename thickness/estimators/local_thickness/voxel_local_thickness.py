"""Voxel local thickness per facet: the map on a voxelization, read just inside each facet."""

import time

import numpy as np

from thickness.check_input import check_count, check_input
from thickness.estimators import MeshRefused
from thickness.memory_needed import available_memory, format_size
from thickness.rays.facet_frames import facet_frames

from .solid_voxels import solid_voxels
from .voxel_map import voxel_map

#: Peak bytes per voxel (the centres' coordinates, their winding numbers, the distance field
#: and the dilations' copies): 48 and 34 measured on the unit sphere at 96 and 128 voxels
#: (``thickness.bench.peak_memory``: 45.1 and 75.2 MB for 98³ and 130³ voxels), rounded up.
BYTES_PER_VOXEL = 64
#: How far in from a facet's centroid its value is read, in voxel edges: the first of these
#: depths that falls in a solid voxel (a facet of a wall thinner than a voxel has none: NaN).
READ_DEPTHS = (0.5, 1.0, 1.5)


def local_thickness(V, F, *, resolution=64, seed=0, return_info=False):
    """The local thickness of the solid a mesh bounds, as a radius per facet.

    The mesh is voxelized with ``resolution`` voxels along its bounding box's longest side
    (:func:`.solid_voxels.solid_voxels`), its local-thickness map computed
    (:func:`.voxel_map.voxel_map`), and each facet given the map's value at the voxel half a
    voxel inside its centroid (along its inward normal; a voxel deeper when that one is
    background, see :data:`READ_DEPTHS`), times the voxel size: the radius of the largest
    inscribed ball covering that voxel, half the local thickness of Hildebrand and
    Rüegsegger. The voxel size is the accuracy: a wall thinner than a few voxels is
    resolved badly, one thinner than a voxel not at all (its facets read one voxel, or no
    value where no voxel centre falls inside: NaN), and on the unit sphere the
    radius is 0.942, 0.968 and 0.981 at 32, 64 and 128 voxels (the distance field measures to
    background voxel centres, about half a voxel inside the surface). Memory and time grow
    with the cube of ``resolution``: a grid needing more than the memory available is refused
    before any work, in one line.

    The mesh ``V, F`` (closed: an open one is filled where its winding number exceeds 1/2),
    ``seed`` (unused: nothing is drawn), ``return_info`` and the result are every
    estimator's (:mod:`thickness.estimators`); the info's ``rays`` is 0, and it adds
    ``voxels`` (the grid's), ``solid_voxels``, ``voxel_size``, ``seconds_voxels`` and
    ``seconds_map``, ``unread`` (facets without a solid voxel within reach) and
    ``degenerate``.

    Parameters
    ----------
    resolution : int
        Voxels along the longest side of the bounding box, at least 8.

    Raises
    ------
    thickness.estimators.MeshRefused
        No voxel lies inside the mesh (an open surface, a soup with gaps between its facets).
    ValueError
        A resolution below 8, or a grid larger than the memory available.
    """
    began = time.perf_counter()
    V, F = check_input(V, F)
    resolution = check_count("resolution", resolution, 8)
    extent = np.ptp(V, axis=0)  # not zero: check_input refuses a mesh at one point
    voxels = int(np.prod(np.ceil(extent / (extent.max() / resolution)) + 2))
    available = available_memory()
    if available is not None and voxels * BYTES_PER_VOXEL > available:
        raise ValueError(f"resolution {resolution} needs a grid of {voxels:,} voxels, about "
                         f"{format_size(voxels * BYTES_PER_VOXEL)}, more than the "
                         f"{format_size(available)} available: lower the resolution")
    solid, origin, size = solid_voxels(V, F, resolution)
    if not solid.any():
        raise MeshRefused(f"no voxel of the {resolution}-voxel grid lies inside the mesh (its "
                          "winding number stays below 1/2: an open surface, or a soup whose "
                          "facets leave gaps): the voxel local thickness needs a solid")
    voxelized = time.perf_counter()
    radius = voxel_map(solid)
    mapped = time.perf_counter()
    centroids, inward, _, degenerate = facet_frames(V, F, float(np.linalg.norm(extent)))
    values = np.full(len(F), np.nan)
    pending = ~degenerate
    for depth in READ_DEPTHS:
        index = np.floor((centroids + depth * size * inward - origin) / size).astype(np.int64)
        index = np.clip(index, 0, np.array(solid.shape) - 1)
        inside = solid[index[:, 0], index[:, 1], index[:, 2]] & pending
        values[inside] = size * radius[index[inside, 0], index[inside, 1], index[inside, 2]]
        pending &= ~inside
    if not return_info:
        return values
    return values, {
        "n": None, "k": None, "rays": 0, "seconds": time.perf_counter() - began,
        "voxels": int(solid.size), "solid_voxels": int(solid.sum()), "voxel_size": size,
        "seconds_voxels": voxelized - began, "seconds_map": mapped - voxelized,
        "unread": int(pending.sum()), "degenerate": int(degenerate.sum()),
    }
