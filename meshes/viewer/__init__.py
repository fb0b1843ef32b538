"""An interactive page of a mesh coloured by per-facet fields: three.js, offline, one file.

:func:`write_viewer_page` writes ``results/viewer/MESH.html`` for the workflow (the reports
stage gathers the runs) and ``thickness MESH --view out.html`` for a user's mesh: panels side
by side with linked cameras, any field in each, segments, a histogram that picks facets, and
a facet's values on a click. three.js is vendored (``vendor/``) and inlined; the data are
float32 and integer arrays, base64 in the page.
"""

from .display_mesh import display_mesh
from .write_viewer_page import Layer, write_viewer_page

__all__ = ["Layer", "display_mesh", "write_viewer_page"]
