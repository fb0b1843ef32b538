"""Segmentation of a mesh from per-facet thickness (the paper's Section 5.4).

The method of Shapira et al. (2008) as CGAL's ``Surface_mesh_segmentation`` implements it:
a Gaussian mixture of the log-normalised values, then an alpha-expansion graph cut with a
dihedral-angle smoothness term, then connected components. The Rand index compares two
segmentations of one mesh; ``cgal_segmentation`` runs CGAL's own on the same values (when
CGAL was built: docs/cgal.md).

A stage of the data flow
(pipeline -> meshes -> analytic -> distortions -> thickness -> segmentation -> metrics -> reports);
it imports only from ``pipeline``, ``meshes`` (checking,
reading and writing meshes) and ``thickness``: the estimators in ``python -m segmentation`` and
``python -m segmentation.compare_cgal``, the CGAL tool's runner in ``cgal_segmentation``.
"""

from .alpha_expansion import alpha_expansion
from .cgal_segmentation import cgal_segmentation
from .connected_segments import connected_segments
from .data_costs import data_costs
from .fill_missing_values import fill_missing_values
from .interior_edges import interior_edges
from .labeling_energy import labeling_energy
from .log_normalize import log_normalize
from .rand_index import rand_index
from .segment_by_thickness import segment_by_thickness
from .smoothness_weights import smoothness_weights
from .soft_clustering import soft_clustering
from .write_segment_ply import write_segment_ply

__all__ = [
    "alpha_expansion",
    "cgal_segmentation",
    "connected_segments",
    "data_costs",
    "fill_missing_values",
    "interior_edges",
    "labeling_energy",
    "log_normalize",
    "rand_index",
    "segment_by_thickness",
    "smoothness_weights",
    "soft_clustering",
    "write_segment_ply",
]
