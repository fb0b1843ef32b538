"""Performance metrics of Section 5.1.2: instability, accuracy, robustness, scale, histograms.

A stage of the data flow
(pipeline -> meshes -> analytic -> distortions -> thickness -> segmentation -> metrics -> reports);
it imports from the packages before it.
Per-facet metrics return a :class:`Metric`, which unpacks as ``(local, global_value)`` and
carries ``.left_out``, the number of facets left out of the mean (NaN input or zero
divisor), so that no facet is dropped silently.
"""

from .accuracy import accuracy
from .histogram import histogram
from .histogram_distance import histogram_distance
from .instability import instability
from .nearest_facets import nearest_facets
from .result import Histogram, Metric
from .robustness import robustness
from .scale_estimate import scale_estimate
from .shared_bins import shared_bins

__all__ = [
    "Histogram",
    "Metric",
    "accuracy",
    "histogram",
    "histogram_distance",
    "instability",
    "nearest_facets",
    "robustness",
    "scale_estimate",
    "shared_bins",
]
