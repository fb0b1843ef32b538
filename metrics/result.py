"""Result types of the metrics: tuples that unpack as the paper's pair and carry the counts.

A plain ``(local, global)`` pair cannot say how many facets were left out of the mean, and a
dict breaks ``local, value = metric(...)``. These tuple subclasses do both: they unpack as
exactly two items and keep the counts as attributes, so a left-out facet is never silent.
"""

import numpy as np


class Metric(tuple):
    """``(local, global_value)`` of a per-facet metric, with the count of left-out facets.

    Unpacks as a 2-tuple: ``local, value = instability(runs)``.

    Attributes
    ----------
    local : (nf,) float64
        The per-facet value; NaN exactly at the left-out facets.
    global_value : float
        Mean of ``local`` over the facets that were counted; NaN only when every facet was
        left out (then ``left_out == nf``).
    left_out : int
        Facets left out of the mean (NaN input, or a zero divisor).
    left_out_zero : int
        How many of ``left_out`` were left out because the divisor (mu or g) was zero.
    facets : int
        Facets counted in the mean, ``nf - left_out``.
    """

    def __new__(cls, local, global_value, left_out, left_out_zero=0):
        local = np.asarray(local, dtype=np.float64)
        self = super().__new__(cls, (local, float(global_value)))
        self.left_out = int(left_out)
        self.left_out_zero = int(left_out_zero)
        return self

    # tuple's own __getnewargs__ would call __new__ with the pair only.
    def __getnewargs__(self):
        return (self[0], self[1], self.left_out, self.left_out_zero)

    @property
    def local(self):
        return self[0]

    @property
    def global_value(self):
        return self[1]

    @property
    def facets(self):
        return int(self[0].size - self.left_out)

    def __repr__(self):
        return (
            f"Metric(global_value={self[1]!r}, facets={self.facets}, "
            f"left_out={self.left_out}, left_out_zero={self.left_out_zero})"
        )


class Histogram(tuple):
    """``(mass, edges)`` of a normalised histogram, with the counts of values not binned.

    Unpacks as a 2-tuple: ``mass, edges = histogram(values, bins)``.

    Attributes
    ----------
    mass : (nbins,) float64
        Probability mass per bin (fraction of the counted values, or of their total weight,
        that falls in the bin); sums to 1. All NaN when nothing was counted.
    edges : (nbins + 1,) float64
        Increasing bin edges; the last bin is closed, as in ``numpy.histogram``.
    counted : int
        Values that fell inside the bins.
    left_out : int
        NaN values (or values with NaN weight), dropped.
    outside : int
        Finite values outside ``[edges[0], edges[-1]]``, dropped. Build the edges with
        :func:`metrics.shared_bins` to make this zero.
    """

    def __new__(cls, mass, edges, counted, left_out, outside):
        mass = np.asarray(mass, dtype=np.float64)
        edges = np.asarray(edges, dtype=np.float64)
        self = super().__new__(cls, (mass, edges))
        self.counted = int(counted)
        self.left_out = int(left_out)
        self.outside = int(outside)
        return self

    def __getnewargs__(self):
        return (self[0], self[1], self.counted, self.left_out, self.outside)

    @property
    def mass(self):
        return self[0]

    @property
    def edges(self):
        return self[1]

    def __repr__(self):
        return (
            f"Histogram(bins={self[0].size}, counted={self.counted}, "
            f"left_out={self.left_out}, outside={self.outside})"
        )
