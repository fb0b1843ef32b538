"""The Rand index: against scikit-learn, hand-computed weighted cases, and renamed labels."""

import numpy as np
import pytest
from sklearn.metrics import rand_score

from segmentation import rand_index


@pytest.mark.parametrize("seed", range(5))
def test_unweighted_rand_index_equals_scikit_learn_s(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 3000))
    labels = rng.integers(0, rng.integers(1, 12), n)
    reference = np.where(rng.random(n) < 0.7, labels, rng.integers(0, 7, n))  # correlated
    assert rand_index(labels, reference) == pytest.approx(rand_score(reference, labels),
                                                          rel=1e-12)
    other = rng.integers(0, 5, n)  # independent
    assert rand_index(labels, other) == pytest.approx(rand_score(other, labels), rel=1e-12)


def test_identical_partitions_score_one_whatever_the_names():
    labels = np.array([0, 0, 1, 1, 2, 2, 2])
    renamed = np.array([7, 7, -3, -3, 40, 40, 40])
    assert rand_index(labels, renamed) == 1.0
    assert rand_index(labels, renamed, weights=np.arange(1.0, 8.0)) == 1.0
    assert rand_index(labels, np.arange(7)) < 1.0


def test_weighted_pairs_count_the_product_of_their_weights():
    # pairs (0,1) w=2: together / apart -> disagree; (0,2) w=3: apart / apart -> agree;
    # (1,2) w=6: apart / together -> disagree
    labels, reference, weights = [0, 0, 1], [0, 1, 1], [1.0, 2.0, 3.0]
    assert rand_index(labels, reference, weights) == pytest.approx(3 / 11, rel=1e-15)
    assert rand_index(labels, reference) == pytest.approx(1 / 3, rel=1e-15)
    # four facets: labels {0,1}{2,3}, reference {0}{1,2,3}, weights 1, 1, 2, 4
    # pairs: 01 w1 dis, 02 w2 agr, 03 w4 agr, 12 w2 dis, 13 w4 dis, 23 w8 agr -> 14 / 21
    assert rand_index([0, 0, 1, 1], [5, 6, 6, 6], [1, 1, 2, 4]) == pytest.approx(14 / 21)


def test_unit_weights_and_zero_weight_facets():
    rng = np.random.default_rng(0)
    labels, reference = rng.integers(0, 4, 200), rng.integers(0, 3, 200)
    assert rand_index(labels, reference, np.ones(200)) == pytest.approx(
        rand_index(labels, reference), rel=1e-14)
    # a facet of zero area takes part in no pair
    weights = rng.uniform(0.5, 2.0, 200)
    weights[:50] = 0.0
    assert rand_index(labels, reference, weights) == pytest.approx(
        rand_index(labels[50:], reference[50:], weights[50:]), rel=1e-12)
    assert rand_index([3], [4]) == 1.0  # no pair at all


@pytest.mark.parametrize(
    "args, message",
    [
        (([0, 1], [0, 1, 2]), "one length"),
        (([0, 1], [0, 1], [1.0]), "one weight per facet"),
        (([0, 1], [0, 1], [1.0, -1.0]), "finite and >= 0"),
        (([0, 1], [0, 1], [1.0, np.nan]), "finite and >= 0"),
    ],
)
def test_bad_arguments_are_refused(args, message):
    with pytest.raises(ValueError, match=message):
        rand_index(*args)
