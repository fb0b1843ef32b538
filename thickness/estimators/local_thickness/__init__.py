"""Voxel local thickness: the definition of Hildebrand and Rüegsegger (1997), BoneJ's.

At a point of a solid, the local thickness is the diameter of the largest ball inside the
solid that contains the point. It is computed on a voxelization of the mesh
(:mod:`.solid_voxels`: the voxels whose centres the mesh's winding number puts inside), by the
``localthickness`` package (Dahl and Dahl's distance field and dilations, :mod:`.voxel_map`),
and read at each facet (:mod:`.voxel_local_thickness`). It is another family than every ray
estimator of the benchmark: its voxel size is its accuracy knob, and the voxels are its cost.
"""

from .voxel_local_thickness import local_thickness as estimate

#: Its name in legends and tables. Nothing is drawn: deterministic.
LABEL = r"voxel local thickness"
DETERMINISTIC = True
ORDER = 7

__all__ = ["estimate"]
