import numpy as np
import pytest

from metrics import robustness


def test_hand_computed_identity():
    # mu = [2, 4], mu' = [3, 2]: |3 - 2| / 2 = 0.5, |2 - 4| / 4 = 0.5
    local, value = robustness([[1.0, 4.0], [3.0, 4.0]], [[3.0, 1.0], [3.0, 3.0]])
    np.testing.assert_array_equal(local, [0.5, 0.5])
    assert value == 0.5


def test_not_symmetric():
    a, b = [[1.0, 1.0]], [[2.0, 2.0]]
    assert robustness(a, b).global_value == 1.0
    assert robustness(b, a).global_value == 0.5


def test_runs_of_different_counts():
    local, _ = robustness([[2.0]], [[1.0], [2.0], [3.0], [2.0]])
    assert local[0] == 0.0


def test_permuted_runs_with_their_permutation_give_zero():
    rng = np.random.default_rng(0)
    ref = rng.uniform(0.5, 2.0, size=(4, 50))
    perm = rng.permutation(50)
    dist = np.empty_like(ref)
    dist[:, perm] = ref  # reference facet f becomes distorted facet perm[f]
    result = robustness(ref, dist, mapping=perm)
    np.testing.assert_array_equal(result.local, 0.0)
    assert result.global_value == 0.0 and result.left_out == 0
    assert robustness(ref, dist, mapping=np.arange(50)).global_value > 0.1
    assert robustness(ref, dist).global_value > 0.1


def test_mapping_to_a_coarser_mesh():
    # three reference facets, two distorted ones: facets 0 and 1 map to distorted facet 0
    local, value = robustness([[1.0, 2.0, 4.0]], [[1.5, 4.0]], mapping=[0, 0, 1])
    np.testing.assert_array_equal(local, [0.5, 0.25, 0.0])
    assert value == 0.25


def test_nan_in_mapped_distorted_facet_left_out():
    ref = [[1.0, 2.0, 4.0]]
    dist = [[1.0, np.nan], [1.0, 4.0]]
    result = robustness(ref, dist, mapping=[0, 0, 1])
    np.testing.assert_array_equal(np.isnan(result.local), [False, False, True])
    assert result.global_value == 0.25 and result.left_out == 1


def test_unmapped_nan_facet_is_harmless():
    result = robustness([[1.0]], [[1.0, np.nan]], mapping=[0])
    assert result.global_value == 0.0 and result.left_out == 0


def test_zero_reference_mean_left_out():
    result = robustness([[0.0, 2.0]], [[1.0, 3.0]])
    assert np.isnan(result.local[0]) and result.global_value == 0.5
    assert result.left_out == 1 and result.left_out_zero == 1


def test_identity_needs_same_facet_count():
    with pytest.raises(ValueError, match="3 facets and the distorted mesh 2"):
        robustness([[1.0, 1.0, 1.0]], [[1.0, 1.0]])


@pytest.mark.parametrize(
    "mapping, message",
    [
        ([0, 1], r"mapping must be an \(3,\) array"),
        ([[0, 1, 1]], r"mapping must be an \(3,\) array"),
        ([0.0, 1.0, 1.0], "integer facet indices"),
        ([0, 1, 2], r"in \[0, 1\]"),
        ([-1, 0, 1], r"in \[0, 1\]"),
    ],
)
def test_bad_mapping(mapping, message):
    with pytest.raises(ValueError, match=message):
        robustness([[1.0, 1.0, 1.0]], [[1.0, 1.0]], mapping=mapping)


def test_shape_errors_name_the_argument():
    with pytest.raises(ValueError, match=r"ref_runs must be a \(q, nf\)"):
        robustness([1.0], [[1.0]])
    with pytest.raises(ValueError, match=r"dist_runs must be a \(q, nf\)"):
        robustness([[1.0]], [1.0])
