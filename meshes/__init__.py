"""Triangle meshes as the benchmark takes them in: files, checks, welding, collections, downloads.

Reading any format trimesh reads and checking it on entry (:func:`load_mesh`,
:func:`check_mesh`, :class:`MeshError`), welding vertex copies and refusing triangle soups
for a benchmark reference (:func:`load_benchmark_mesh`, :func:`weld_vertices`), writing and
reading back the workflow's PLY files (``write_ply``, ``read_ply``), the bounding-box
diagonal that every relative length is a fraction of, a mesh's fingerprint, mesh collections
(a folder or glob of files, named from their paths) and remote files (a URL with its sha256,
downloaded once by the workflow's ``download_mesh`` step).

Data flows pipeline -> meshes -> analytic -> distortions -> thickness -> segmentation ->
metrics -> reports; this package imports from ``pipeline`` only.
"""

from .bounding_box_diagonal import bounding_box_diagonal
from .check_mesh import MeshError, check_mesh, is_closed, signed_volume
from .collection_files import collection_files
from .expand_collection_names import expand_collection_names
from .load_benchmark_mesh import load_benchmark_mesh
from .load_mesh import load_mesh
from .mesh_collections import mesh_collections
from .mesh_file_facts import mesh_file_facts
from .mesh_fingerprint import mesh_fingerprint
from .mesh_source import mesh_source
from .weld_vertices import weld_vertices

__all__ = [
    "MeshError",
    "bounding_box_diagonal",
    "check_mesh",
    "collection_files",
    "expand_collection_names",
    "is_closed",
    "load_benchmark_mesh",
    "load_mesh",
    "mesh_collections",
    "mesh_file_facts",
    "mesh_fingerprint",
    "mesh_source",
    "signed_volume",
    "weld_vertices",
]
