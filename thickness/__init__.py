"""The two thickness estimators: delta_SDF (the baseline) and the robust t.

A stage of the data flow
(pipeline -> meshes -> analytic -> distortions -> thickness -> segmentation -> metrics -> reports);
it imports only from ``pipeline``, ``meshes`` and
(in ``python -m thickness.bench``) ``analytic``.
"""

from .robust import robust
from .sdf import sdf

__all__ = ["robust", "sdf"]
