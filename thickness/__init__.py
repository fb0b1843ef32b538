"""The two thickness estimators: delta_SDF (the baseline) and the robust t; CGAL's SDF as a
reference (``cgal_sdf``, when CGAL was built: docs/cgal.md).

A stage of the data flow
(pipeline -> meshes -> analytic -> distortions -> thickness -> segmentation -> metrics -> reports);
it imports only from ``pipeline``, ``meshes`` and
(in ``python -m thickness.bench``) ``analytic``.
"""

from .cgal_sdf import cgal_sdf
from .robust import robust
from .sdf import sdf

__all__ = ["cgal_sdf", "robust", "sdf"]
