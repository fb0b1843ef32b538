"""summary.csv compares like with like: every row names its meshes, per family, with floors.

A synthetic table set (small frames written to tmp_path) whose expected rows are known by
hand: analytic meshes, organic meshes standing for the paper's articulated ones, the U part
(the paper's own mechanical mesh), another mechanical mesh and an unclassified one. Every
table also holds rows of a named variant (``t_vertex_normals``) with absurd values, and
``robustness.csv`` floor rows, so that a number of either leaking into the sdf/t rows shows.
Two more registered estimators, libigl_sdf (measured on some analytic cells only, as when
its jobs are skipped elsewhere) and inscribed_sphere (deterministic), enter the ranking
rows only, with values chosen so that each ranking is known by hand.
"""

import numpy as np
import pandas as pd
import pytest
from summary_tables import GRID, row_of, summary_of, write_tables

from metrics.paper_reference import Families
from metrics.summary_table import summary_table


@pytest.fixture
def summary(tmp_path):
    return summary_of(tmp_path)


def test_no_variant_or_floor_value_leaks_into_the_sdf_and_t_rows(summary):
    paper = summary[summary["kind"] == "paper"]
    assert set(paper["method"]) == {"sdf", "t"}  # the paper's rows: its two estimators only
    assert paper["rank"].isna().all()
    assert set(summary["method"]) == {"sdf", "t", "libigl_sdf", "inscribed_sphere"}
    assert paper["ours"].dropna().max() < 50  # variants are 900%, floors of them 700%
    assert summary["ours"].dropna().max() <= 50  # the rankings' largest: s = 1% noise
    assert not summary["note"].fillna("").str.contains("900%|700%").any()


def test_distortion_rows_are_split_per_family_with_the_u_part_on_its_own(summary):
    noise = summary[summary["quantity"].str.startswith("noise s <= 0.1%")]
    assert list(dict.fromkeys(noise["quantity"])) == [
        f"noise s <= 0.1%: mean global error ({g})"
        for g in ("analytic", "organic", "U part", "mechanical", "real")]
    expected = {"analytic": (5.0, 0.5, "sphere, cigar"), "organic": (4.0, 0.4, "fish, armadillo"),
                "U part": (10.0, 2.0, "u"), "mechanical": (20.0, 30.0, "wingnut"),
                "real": (1.0, 2.0, "blob")}
    for group, (sdf, t, meshes) in expected.items():
        quantity = f"noise s <= 0.1%: mean global error ({group})"
        for method, value in (("sdf", sdf), ("t", t)):
            row = row_of(summary, quantity, method)
            assert row["ours"] == pytest.approx(value), (group, method)
            assert row["our_meshes"] == meshes


def test_comparable_only_where_the_families_match_and_the_paper_gives_a_figure(summary):
    q = "noise s <= 0.1%: mean global error ({})"
    analytic = row_of(summary, q.format("analytic"), "t")
    assert not analytic["comparable"]
    assert "not comparable" in analytic["note"] and "no agreement" in analytic["note"]
    assert "articulated" in analytic["paper_meshes"] and "U" in analytic["paper_meshes"]
    organic = row_of(summary, q.format("organic"), "t")
    assert organic["comparable"] and organic["paper"] == "~0.5%"
    assert "Elephant" in organic["paper_meshes"] and "U" not in organic["paper_meshes"]
    assert organic["note"].startswith("comparable")
    assert not row_of(summary, q.format("organic"), "sdf")["comparable"]  # no paper figure
    u = row_of(summary, q.format("U part"), "t")
    assert u["comparable"] and u["paper"] == "~2%" and u["family"] == "mechanical"
    assert not row_of(summary, q.format("real"), "t")["comparable"]
    # analytic shapes are the paper's too
    assert row_of(summary, "sphere: global instability I^q", "t")["comparable"]
    assert row_of(summary, "unit sphere: typical value (median over facets)", "t")["comparable"]
    assert row_of(summary, "ellipsoid grid (2 meshes): mean global accuracy", "t")["comparable"]
    # our reference meshes are not the paper's 392-mesh database
    everything = summary[summary["quantity"].str.startswith("mean global instability over our")]
    assert len(everything) == 2 and not everything["comparable"].any()
    assert not row_of(summary, "scaling alpha in the config: largest relative error of alpha~",
                    "t")["comparable"]
    assert not summary[summary["quantity"].str.startswith("segmentation")]["comparable"].any()


def test_every_row_names_the_meshes_behind_both_numbers(summary):
    measured = summary[summary["ours"].notna()]
    assert measured["our_meshes"].notna().all() and measured["paper_meshes"].notna().all()
    assert (summary["paper_meshes"].fillna("") != "").all()


def test_distortion_notes_quote_each_methods_own_floor_over_the_same_meshes(summary):
    q = "noise s <= 0.1%: mean global error ({})"
    analytic_t = row_of(summary, q.format("analytic"), "t")["note"]
    assert "own floor 0.2%" in analytic_t and "2.5x the floor" in analytic_t
    assert "own floor 2%" in row_of(summary, q.format("analytic"), "sdf")["note"]
    assert "own floor 0.3%" in row_of(summary, q.format("organic"), "t")["note"]
    assert "own floor 3%" in row_of(summary, q.format("U part"), "t")["note"]
    assert "0.667x the floor" in row_of(summary, q.format("U part"), "t")["note"]
    assert "seeds: independent" in analytic_t


def test_pose_rows_per_family_with_the_median_beside_the_papers_mean(summary):
    big = "pose: largest global error R^q over the poses ({})"
    assert row_of(summary, big.format("analytic"), "sdf")["ours"] == pytest.approx(20)
    assert row_of(summary, big.format("analytic"), "t")["ours"] == pytest.approx(15)
    assert not row_of(summary, big.format("analytic"), "t")["comparable"]
    lion = row_of(summary, big.format("organic"), "t")
    assert lion["ours"] == pytest.approx(13) and lion["comparable"]
    assert lion["paper"] == "11% (upper bound)" and "Elephant" in lion["paper_meshes"]
    assert lion["our_meshes"] == "lion"
    median = "pose: median local error over facets, mean over the poses ({})"
    assert row_of(summary, median.format("organic"), "sdf")["ours"] == pytest.approx(12)
    assert row_of(summary, median.format("organic"), "t")["ours"] == pytest.approx(8)
    assert row_of(summary, median.format("analytic"), "t")["ours"] == pytest.approx(5)
    assert "~10%" in row_of(summary, median.format("organic"), "t")["paper"]
    assert "12%" in row_of(summary, median.format("organic"), "t")["note"]  # mean global error


def test_remeshing_smoothing_soup_and_the_database_rows(summary):
    organic = row_of(summary, "remeshing (quad_remeshing): mean global error (organic)", "t")
    assert organic["ours"] == pytest.approx(0.23) and organic["comparable"]
    assert "face" in organic["paper_meshes"]
    assert not row_of(summary, "remeshing (quad_remeshing): mean global error (analytic)",
                    "t")["comparable"]
    local = row_of(summary, "remeshing (quad_remeshing): largest local error (organic)", "t")
    assert local["ours"] == pytest.approx(2.0)
    smooth_u = row_of(summary, "Taubin smoothing, 20 iterations: mean global error (U part)", "t")
    assert smooth_u["ours"] == pytest.approx(20) and smooth_u["paper"] == ">10% after 1 iteration"
    assert "after 1: u 12%" in smooth_u["note"]
    soup = row_of(summary, "triangle soup r <= 30%: largest global error (real)", "t")
    assert soup["ours"] == pytest.approx(0.09) and not soup["comparable"]
    everything = row_of(summary, "mean global instability over our 10 reference meshes "
                               "(paper: 392-mesh database)", "t")
    assert everything["ours"] == pytest.approx(0.64)  # the distorted row (500%) is not in it
    organic = row_of(summary, "reference meshes: mean global instability I^q (organic)", "sdf")
    assert organic["ours"] == pytest.approx(3.0) and organic["comparable"]
    assert organic["paper"] == "~3%"
    scaling = row_of(summary, "scaling alpha in the config: largest relative error of alpha~", "t")
    assert scaling["ours"] == pytest.approx(0.002) and scaling["our_meshes"] == "sphere, fish"


def test_grid_rows_and_typical_values_read_only_sdf_and_t(summary):
    grid = "ellipsoid grid (2 meshes): mean global accuracy"
    assert row_of(summary, grid, "t")["ours"] == pytest.approx(15)
    assert row_of(summary, grid, "sdf")["ours"] == pytest.approx(26)
    assert row_of(summary, grid, "t")["note"].endswith("more accurate on 1 of 2 meshes")  # plate
    assert row_of(summary, "ellipsoid grid, cigar diagonal lambda = mu: mean global accuracy",
                "sdf")["ours"] == pytest.approx(2)
    typical = row_of(summary, "unit sphere: typical value (median over facets)", "t")
    assert typical["ours"] == pytest.approx(0.95) and typical["our_meshes"] == "sphere"


def test_without_a_family_column_real_meshes_are_real_and_not_comparable(tmp_path):
    for kwargs in ({"with_families": False}, {"meshes": False}):
        summary = summary_of(tmp_path / str(len(kwargs)) / next(iter(kwargs)), **kwargs)
        noise = summary[summary["quantity"].str.startswith("noise s <= 0.1%")]
        assert list(dict.fromkeys(noise["quantity"])) == [
            "noise s <= 0.1%: mean global error (analytic)",
            "noise s <= 0.1%: mean global error (real)"]
        assert not noise["comparable"].any()
        real = row_of(summary, "noise s <= 0.1%: mean global error (real)", "t")
        assert real["ours"] == pytest.approx(100 * np.mean([0.001, 0.003, 0.005, 0.007, 0.02,
                                                            0.02, 0.3, 0.3, 0.02, 0.02]))


def test_a_run_without_distortions_still_writes_every_quantity(tmp_path):
    p = write_tables(tmp_path)
    rob = pd.read_csv(p["robustness"])
    rob.iloc[0:0].to_csv(p["robustness"], index=False)
    summary = summary_table(p["accuracy"], p["instability"], p["robustness"], p["scaling"],
                            p["typical"], GRID, "quad_remeshing", tmp_path / "s.csv",
                            meshes=p["meshes"])
    noise = row_of(summary, "noise s <= 0.1%: mean global error", "t")
    assert np.isnan(noise["ours"]) and not noise["comparable"]
    assert noise["note"].startswith("not measured")


def test_families_group_the_u_part_by_name_or_source(tmp_path):
    frame = pd.DataFrame([{"mesh": "bracket", "kind": "file", "family": "mechanical",
                           "source": "../shared/meshes/u.off"},
                          {"mesh": "u", "kind": "file", "family": "organic", "source": ""},
                          {"mesh": "gear", "kind": "file", "family": "mechanical", "source": "g"}])
    families = Families(frame, analytic=["sphere"])
    assert families.group("bracket") == "U part" and families.family("bracket") == "mechanical"
    assert families.group("u") == "organic"  # the U's name alone does not make a family
    assert families.group("gear") == "mechanical"
    assert families.family("sphere") == "analytic" and families.family("unknown") == "real"


def test_a_config_without_the_ellipsoid_grid_writes_empty_grid_rows(tmp_path):
    # the real-mesh subset has no grid: its rows must be empty, not a crash
    p = write_tables(tmp_path)
    summary = summary_table(p["accuracy"], p["instability"], p["robustness"], p["scaling"],
                            p["typical"], {}, "quad_remeshing", tmp_path / "s.csv",
                            meshes=p["meshes"])
    grid = summary[summary["quantity"].str.startswith("ellipsoid grid")]
    assert len(grid) and grid["ours"].isna().all()


# The ranking rows: every registered estimator of the tables, on the cells all of them share.


def test_the_segmentation_rows_read_the_noisy_mesh_of_figure_17(tmp_path):
    p = write_tables(tmp_path / "tables", True)
    rows = [{"mesh": "fish", "distortion": "noise", "level": 0.03, "method": method,
             "segments": segments, "cgal_segments": cgal}
            for method, segments, cgal in (("sdf", 31, 31), ("t", 6, 6))]
    rows.append({"mesh": "fish", "distortion": "none", "level": np.nan, "method": "t",
                 "segments": 4, "cgal_segments": 4})
    pd.DataFrame(rows).to_csv(tmp_path / "segmentation.csv", index=False)
    summary = summary_table(p["accuracy"], p["instability"], p["robustness"], p["scaling"],
                            p["typical"], GRID, "quad_remeshing", tmp_path / "summary.csv",
                            meshes=p["meshes"], segmentation=tmp_path / "segmentation.csv",
                            noisy_segmentation={"mesh": "fish", "noise": 0.03})
    quantity = "segmentation of fish with 3% noise: segments"
    sdf, t = row_of(summary, quantity, "sdf"), row_of(summary, quantity, "t")
    assert (sdf["ours"], sdf["paper"], t["ours"], t["paper"]) == (31, "44 segments", 6,
                                                                  "8 segments")
    assert "CGAL's own segmentation of the same values: 6 segments" in t["note"]
    assert t["comparable"] and t["family"] == "organic"
