"""Where meshes come from: analytic shapes with exact thickness, and mesh files checked on entry.

This is the first stage of the data flow (analytic -> distortions -> thickness -> metrics ->
reports); it imports from no other package of the project.
"""

from .articulated_figure import articulated_figure
from .articulated_figure_parts import articulated_figure_parts
from .articulated_figure_pose import articulated_figure_pose
from .articulated_figure_thickness import articulated_figure_thickness
from .atomic_output import atomic_output
from .bounding_box_diagonal import bounding_box_diagonal
from .check_mesh import MeshError, check_mesh, is_closed, signed_volume
from .collection_files import collection_files
from .ellipsoid import ellipsoid, ellipsoid_closest_point, ellipsoid_thickness
from .expand_collection_names import expand_collection_names
from .facet_truth import facet_truth
from .load_benchmark_mesh import load_benchmark_mesh
from .load_mesh import load_mesh
from .mesh_collections import mesh_collections
from .mesh_file_facts import mesh_file_facts
from .mesh_fingerprint import mesh_fingerprint
from .mesh_source import mesh_source
from .shape import SHAPES, make_shape
from .shape_facets import shape_facets
from .software_environment import software_environment
from .sphere import sphere, sphere_thickness
from .torus import torus, torus_thickness
from .weld_vertices import weld_vertices

__all__ = [
    "SHAPES",
    "MeshError",
    "articulated_figure",
    "articulated_figure_parts",
    "articulated_figure_pose",
    "articulated_figure_thickness",
    "atomic_output",
    "bounding_box_diagonal",
    "check_mesh",
    "collection_files",
    "ellipsoid",
    "ellipsoid_closest_point",
    "ellipsoid_thickness",
    "expand_collection_names",
    "facet_truth",
    "is_closed",
    "load_benchmark_mesh",
    "load_mesh",
    "make_shape",
    "mesh_collections",
    "mesh_file_facts",
    "mesh_fingerprint",
    "mesh_source",
    "shape_facets",
    "signed_volume",
    "software_environment",
    "sphere",
    "sphere_thickness",
    "torus",
    "torus_thickness",
    "weld_vertices",
]
