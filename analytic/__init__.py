"""Analytic shapes with exact thickness, and the benchmark's catalog of reference meshes.

The sphere, the torus, the ellipsoids and the articulated figure of capsules, each with its
mathematical thickness per facet (:func:`facet_truth`) and, for the figure, its ground-truth
parts and skinned poses. The workflow's first stage also lives here: the catalog of every
reference mesh, analytic or read from a file (``mesh_catalog``), and the steps that write
them (``reference_mesh``, ``reference_parts``, ``mesh_table``).

Data flows pipeline -> meshes -> analytic -> distortions -> thickness -> segmentation ->
metrics -> reports; this package imports from ``pipeline`` and ``meshes`` only.
"""

from .articulated_figure import articulated_figure
from .articulated_figure_parts import articulated_figure_parts
from .articulated_figure_pose import articulated_figure_pose
from .articulated_figure_thickness import articulated_figure_thickness
from .ellipsoid import ellipsoid, ellipsoid_closest_point, ellipsoid_thickness
from .facet_truth import facet_truth
from .shape import SHAPES, make_shape
from .shape_facets import shape_facets
from .sphere import sphere, sphere_thickness
from .torus import torus, torus_thickness

__all__ = [
    "SHAPES",
    "articulated_figure",
    "articulated_figure_parts",
    "articulated_figure_pose",
    "articulated_figure_thickness",
    "ellipsoid",
    "ellipsoid_closest_point",
    "ellipsoid_thickness",
    "facet_truth",
    "make_shape",
    "shape_facets",
    "sphere",
    "sphere_thickness",
    "torus",
    "torus_thickness",
]
