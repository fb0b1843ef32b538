"""The two thickness estimators: delta_SDF (the baseline) and the robust t.

Third stage of the data flow (analytic -> distortions -> thickness -> metrics -> reports).
"""

from .robust import robust
from .sdf import sdf

__all__ = ["robust", "sdf"]
