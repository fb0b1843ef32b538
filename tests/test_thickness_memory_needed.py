"""The memory estimate behind ``thickness --max-memory``."""

import pytest

from thickness.memory_needed import (
    BYTES_PER_FACET,
    FIXED_BYTES,
    format_size,
    memory_needed,
    parse_size,
)


def test_sizes_read_as_powers_of_1024():
    assert parse_size("8G") == 8 * 2**30
    assert parse_size("500m") == 500 * 2**20
    assert parse_size("1.5GB") == int(1.5 * 2**30)
    assert parse_size("4096") == 4096


@pytest.mark.parametrize("text", ["lots", "", "-1G", "0"])
def test_a_bad_size_is_one_clear_error(text):
    with pytest.raises(ValueError, match="--max-memory must be"):
        parse_size(text)


def test_the_estimate_grows_with_the_mesh_and_the_method():
    nf, nv = 1_866_880, 933_442
    needed = memory_needed("sdf", nf, nv)
    assert needed == FIXED_BYTES + 24 * (nf + nv) + BYTES_PER_FACET["sdf"] * nf
    assert memory_needed("t", nf, nv) > needed  # t holds more per facet than δ_SDF
    assert memory_needed("an unmeasured estimator", nf, nv) > memory_needed("cgal_sdf", nf, nv)
    assert format_size(needed) == "1.3 GB" and format_size(300 * 2**20) == "300 MB"
