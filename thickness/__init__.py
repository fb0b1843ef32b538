"""The thickness estimators: delta_SDF (the baseline), the robust t, and the ones users reach for
(libigl's SDF, the inscribed sphere, CGAL's SDF when CGAL was built: docs/cgal.md).

Every estimator the benchmark runs is registered in :mod:`thickness.estimators`.

A stage of the data flow
(pipeline -> meshes -> analytic -> distortions -> thickness -> segmentation -> metrics -> reports);
it imports only from ``pipeline``, ``meshes`` and
(in ``python -m thickness.bench``) ``analytic``.
"""

from .cgal_sdf import cgal_sdf
from .inscribed_sphere import inscribed_sphere
from .libigl_sdf import libigl_sdf
from .robust import robust
from .sdf import sdf

__all__ = ["cgal_sdf", "inscribed_sphere", "libigl_sdf", "robust", "sdf"]
