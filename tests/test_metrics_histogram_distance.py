import numpy as np
import pytest

from metrics import histogram, histogram_distance, shared_bins


def test_hand_computed():
    edges = [0.0, 1.0, 2.0, 3.0]
    h1 = histogram([0.5, 0.5, 1.5, 2.5], edges)  # [0.5, 0.25, 0.25]
    h2 = histogram([0.5, 1.5, 1.5, 1.5], edges)  # [0.25, 0.75, 0]
    assert histogram_distance(h1, h2) == 0.5  # (0.25 + 0.5 + 0.25) / 2


def test_identical_is_zero_disjoint_is_one():
    edges = [0.0, 1.0, 2.0]
    a, b = histogram([0.5, 0.2], edges), histogram([1.5], edges)
    assert histogram_distance(a, a) == 0.0
    assert histogram_distance(a, b) == 1.0


def test_symmetric_and_accepts_plain_pairs():
    rng = np.random.default_rng(0)
    x, y = rng.normal(1, 0.1, 100), rng.normal(1.1, 0.1, 100)
    edges = shared_bins(x, y, bins=10)
    hx, hy = histogram(x, edges), histogram(y, edges)
    d = histogram_distance(hx, hy)
    assert 0.0 < d < 1.0
    assert histogram_distance(hy, hx) == d
    assert histogram_distance(tuple(hx), (list(hy.mass), list(hy.edges))) == d


def test_different_edges_rejected():
    with pytest.raises(ValueError, match="different bin edges"):
        histogram_distance(histogram([0.5], [0.0, 1.0]), histogram([0.5], [0.0, 2.0]))


def test_empty_histogram_rejected():
    with pytest.raises(ValueError, match="no mass"):
        histogram_distance(histogram([np.nan], [0.0, 1.0]), histogram([0.5], [0.0, 1.0]))


def test_malformed_rejected():
    with pytest.raises(ValueError, match="Histogram or a"):
        histogram_distance([1.0], ([1.0], [0.0, 1.0]))
    with pytest.raises(ValueError, match=r"\(nbins \+ 1,\)"):
        histogram_distance(([1.0], [0.0, 1.0, 2.0]), ([1.0], [0.0, 1.0]))
