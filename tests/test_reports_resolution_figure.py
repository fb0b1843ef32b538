"""The resolution study's figure draws every variant and refuses rows it does not know."""

import matplotlib.image
import pytest

from reports.resolution_figure import resolution_figure


def _rows(variants):
    return [{"level": level, "facets": 29_170 * 4**level, "variant": variant,
             "k": "" if variant == "sdf" else 175 // 4**level, "q": 4, "noise": 1e-3,
             "r_shared": 0.01 / (level + 1), "r_independent": 0.02, "r_floor": 0.015,
             "seconds_per_run": 2.0 * 4**level}
            for variant in variants for level in range(3)]


def test_the_figure_is_written(tmp_path):
    png, pdf = tmp_path / "r.png", tmp_path / "r.pdf"
    resolution_figure(_rows(["sdf", "t", "t, k held"]), png, pdf)
    height, width, _ = matplotlib.image.imread(png).shape
    assert width > 800 and height > 300 and pdf.stat().st_size > 0


def test_an_unknown_variant_is_refused(tmp_path):
    with pytest.raises(ValueError, match="median"):
        resolution_figure(_rows(["t", "median"]), tmp_path / "r.png")
