import pickle

import numpy as np

from metrics import Histogram, Metric


def test_metric_unpacks_as_pair_and_carries_counts():
    metric = Metric([0.5, np.nan], 0.5, left_out=1, left_out_zero=1)
    local, value = metric
    assert len(metric) == 2 and value == 0.5 and isinstance(value, float)
    assert local is metric.local and local.dtype == np.float64
    assert (metric.left_out, metric.left_out_zero, metric.facets) == (1, 1, 1)
    assert "left_out=1" in repr(metric)


def test_metric_pickles():
    metric = Metric([0.5, np.nan], 0.5, 1, 0)
    copy = pickle.loads(pickle.dumps(metric))
    assert isinstance(copy, Metric) and copy.left_out == 1 and copy.global_value == 0.5
    np.testing.assert_array_equal(copy.local, metric.local)


def test_histogram_unpacks_and_pickles():
    hist = Histogram([1.0], [0.0, 1.0], counted=3, left_out=1, outside=2)
    mass, edges = hist
    assert len(hist) == 2 and mass[0] == 1.0 and edges.tolist() == [0.0, 1.0]
    copy = pickle.loads(pickle.dumps(hist))
    assert (copy.counted, copy.left_out, copy.outside) == (3, 1, 2)
