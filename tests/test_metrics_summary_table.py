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

from metrics.paper_reference import Families
from metrics.summary_table import COLUMNS, summary_table

VARIANT = "t_vertex_normals"
LEAK = 9.0  # every variant value: 900% anywhere in the summary means it leaked

MESHES = [
    # mesh, kind, family, lambda, mu, source
    ("sphere", "analytic", "analytic", None, None, "analytic"),
    ("torus", "analytic", "analytic", None, None, "analytic"),
    ("cigar", "analytic", "analytic", 0.2, 0.2, "analytic"),
    ("plate", "analytic", "analytic", 1.0, 0.2, "analytic"),
    ("fish", "file", "organic", None, None, "../shared/meshes/fish.obj"),
    ("armadillo", "file", "organic", None, None, "../shared/meshes/armadillo.obj"),
    ("u", "file", "mechanical", None, None, "../shared/meshes/u.off"),
    ("wingnut", "file", "mechanical", None, None, "../shared/meshes/wingnut.obj"),
    ("lion", "pose_set", "organic", None, None, "a.obj, b.obj, c.obj"),
    ("blob", "file", "real", None, None, "blob.obj"),
]
GRID = {"cigar": [0.2, 0.2], "plate": [1.0, 0.2]}

#: (mesh, distortion, level) -> (sdf, t[, local_median sdf, t][, local_max sdf, t])
NOISE = {  # levels 0.0001, 0.001, 0.01
    "sphere": ([0.02, 0.04, 0.5], [0.002, 0.004, 0.5]),
    "cigar": ([0.06, 0.08, 0.5], [0.006, 0.008, 0.5]),
    "fish": ([0.01, 0.03, 0.5], [0.001, 0.003, 0.5]),
    "armadillo": ([0.05, 0.07, 0.5], [0.005, 0.007, 0.5]),
    "u": ([0.1, 0.1, 0.5], [0.02, 0.02, 0.5]),
    "wingnut": ([0.2, 0.2, 0.5], [0.3, 0.3, 0.5]),
    "blob": ([0.01, 0.01, 0.01], [0.02, 0.02, 0.02]),
}
NOISE_LEVELS = [0.0001, 0.001, 0.01]
FLOORS = {"sphere": (0.01, 0.001), "cigar": (0.03, 0.003), "fish": (0.02, 0.002),
          "armadillo": (0.04, 0.004), "u": (0.05, 0.03), "wingnut": (0.1, 0.1),
          "lion": (0.05, 0.02), "blob": (0.001, 0.001)}
POSES = [  # mesh, distortion, level, (sdf, t), (median sdf, t)
    ("cigar", "pose", 30, (0.1, 0.05), (0.08, 0.04)),
    ("cigar", "pose", 60, (0.2, 0.15), (0.12, 0.06)),
    ("lion", "pose_set", 1, (0.16, 0.11), (0.1, 0.07)),
    ("lion", "pose_set", 2, (0.12, 0.13), (0.14, 0.09)),
]
REMESH = {"sphere": ((0.03, 0.002), (0.05, 0.01)), "fish": ((0.02, 0.0023), (0.04, 0.02))}
SMOOTH = {"fish": ([0.01, 0.02], [0.001, 0.0015]), "u": ([0.2, 0.3], [0.12, 0.2])}
SOUP = {"blob": ([0.0005, 0.0008], [0.0009, 0.0007])}  # within the floors (0.1%)

#: The ranking's other estimators. libigl_sdf has no row on cigar at s = 0.01%, where t's R is
#: low: over its own cells t's mean (17%) would beat libigl_sdf's, over the cells all four
#: share (5) libigl_sdf's is the lowest (17.14% against 20.28%).
EXTRA_NOISE = {  # (mesh, level) -> (libigl_sdf or None, inscribed_sphere)
    ("sphere", 0.0001): (0.001, 0.5), ("sphere", 0.001): (0.002, 0.5),
    ("sphere", 0.01): (0.4, 0.5), ("cigar", 0.0001): (None, 0.5),
    ("cigar", 0.001): (0.004, 0.5), ("cigar", 0.01): (0.45, 0.5),
    ("fish", 0.0001): (None, 0.0001), ("fish", 0.001): (None, 0.0001),
    ("fish", 0.01): (None, 0.0001), ("armadillo", 0.0001): (None, 0.0001),
    ("armadillo", 0.001): (None, 0.0001), ("armadillo", 0.01): (None, 0.0001),
}
#: mesh -> accuracy of (libigl_sdf or None, inscribed_sphere); sdf, t are in write_tables.
EXTRA_ACCURACY = {"sphere": (0.01, 0.02), "torus": (0.5, 0.005), "cigar": (0.015, 0.3),
                  "plate": (None, 0.1)}


def _rob(mesh, distortion, level, method, value, median=None, local_max=None,
         seeds="independent"):
    return {"mesh": mesh, "distortion": distortion, "level": level, "method": method,
            "value": value, "left_out": 0, "facets": 100,
            "local_median": value if median is None else median,
            "local_p90": value, "local_max": value if local_max is None else local_max,
            "mapping": "identity", "seeds": seeds}


def write_tables(path, with_families=True):
    """The synthetic table set under ``path``; returns the paths as a dict."""
    path.mkdir(parents=True, exist_ok=True)
    meshes = pd.DataFrame([{"mesh": m, "kind": k, "family": f, "shape": "", "lambda": lam,
                            "mu": mu, "mirror_of": "", "source": s, "facets": 100}
                           for m, k, f, lam, mu, s in MESHES])
    if not with_families:
        meshes = meshes.drop(columns="family")
    rob = []
    for mesh, (sdf, t) in NOISE.items():
        for level, a, b in zip(NOISE_LEVELS, sdf, t):
            rob += [_rob(mesh, "noise", level, "sdf", a), _rob(mesh, "noise", level, "t", b),
                    _rob(mesh, "noise", level, VARIANT, LEAK)]
    for mesh, distortion, level, (a, b), (ma, mb) in POSES:
        rob += [_rob(mesh, distortion, level, "sdf", a, ma), _rob(mesh, distortion, level, "t", b, mb),
                _rob(mesh, distortion, level, VARIANT, LEAK, LEAK)]
    for mesh, ((a, b), (xa, xb)) in REMESH.items():
        rob += [_rob(mesh, "quad_remeshing", 1, "sdf", a, local_max=xa),
                _rob(mesh, "quad_remeshing", 1, "t", b, local_max=xb),
                _rob(mesh, "quad_remeshing", 1, VARIANT, LEAK, local_max=LEAK)]
    for mesh, (sdf, t) in SMOOTH.items():
        for level, a, b in zip([1, 20], sdf, t):
            rob += [_rob(mesh, "smoothing", level, "sdf", a), _rob(mesh, "smoothing", level, "t", b),
                    _rob(mesh, "smoothing", level, VARIANT, LEAK)]
    for mesh, (sdf, t) in SOUP.items():
        for level, a, b in zip([0.1, 0.2], sdf, t):
            rob += [_rob(mesh, "soup", level, "sdf", a), _rob(mesh, "soup", level, "t", b)]
    for mesh, (a, b) in FLOORS.items():
        rob += [_rob(mesh, "floor", np.nan, "sdf", a), _rob(mesh, "floor", np.nan, "t", b),
                _rob(mesh, "floor", np.nan, VARIANT, 7.0)]
    for (mesh, level), (libigl, inscribed) in EXTRA_NOISE.items():
        rob.append(_rob(mesh, "noise", level, "inscribed_sphere", inscribed))
        if libigl is not None:
            rob.append(_rob(mesh, "noise", level, "libigl_sdf", libigl))
    rob += [_rob("sphere", "floor", np.nan, "libigl_sdf", 0.004),
            _rob("cigar", "floor", np.nan, "libigl_sdf", 0.006),
            _rob("sphere", "floor", np.nan, "inscribed_sphere", 0.0),
            _rob("cigar", "floor", np.nan, "inscribed_sphere", 0.0)]
    accuracy = []
    for mesh, (a, b) in {"sphere": (0.35, 0.05), "torus": (0.04, 0.01), "cigar": (0.02, 0.1),
                         "plate": (0.5, 0.2)}.items():
        libigl, inscribed = EXTRA_ACCURACY[mesh]
        for method, value in (("sdf", a), ("t", b), (VARIANT, LEAK), ("libigl_sdf", libigl),
                              ("inscribed_sphere", inscribed)):
            if value is not None:
                accuracy.append({"mesh": mesh, "distortion": "none", "level": np.nan,
                                 "method": method, "value": value, "left_out": 0,
                                 "facets": 100, "mirror_of": ""})
    instability = []
    levels = {"analytic": (0.02, 0.002), "organic": (0.03, 0.005), "u": (0.02, 0.021),
              "wingnut": (0.01, 0.01), "blob": (0.01, 0.01)}
    for mesh, kind, family, *_ in MESHES:
        a, b = levels.get(mesh) or levels[family]
        # the deterministic estimator's runs are one run repeated: a measured 0
        extra = [("inscribed_sphere", 0.0)] + ([("libigl_sdf", 0.001)] if family == "analytic"
                                                else [])
        for method, value in (("sdf", a), ("t", b), (VARIANT, LEAK), *extra):
            instability.append({"mesh": mesh, "distortion": "none", "level": np.nan,
                                "method": method, "value": value, "left_out": 0,
                                "facets": 100, "q": 4, "mirror_of": ""})
        instability.append({"mesh": mesh, "distortion": "noise", "level": 0.01, "method": "t",
                            "value": 5.0, "left_out": 0, "facets": 100, "q": 4,
                            "mirror_of": ""})
    scaling = [{"mesh": m, "distortion": "scaling", "level": 10, "method": method, "alpha": 10,
                "alpha_estimate": 10, "relative_error": e, "left_out": 0}
               for m, errors in {"sphere": (3e-5, 1e-5), "fish": (4e-5, 2e-5)}.items()
               for method, e in zip(("sdf", "t", VARIANT), (*errors, 0.5))]
    runs = {}
    for method, values in (("sdf", [[0.6, 0.62, 0.64, 0.61, 0.63]] * 2),
                           ("t", [[0.9, 0.95, 1.0, 0.92, 0.97]] * 2)):
        runs[method] = path / f"sphere_{method}.npy"
        np.save(runs[method], np.array(values))
    paths = {}
    for name, frame in (("meshes", meshes), ("robustness", pd.DataFrame(rob)),
                        ("accuracy", pd.DataFrame(accuracy)),
                        ("instability", pd.DataFrame(instability)),
                        ("scaling", pd.DataFrame(scaling))):
        paths[name] = path / f"{name}.csv"
        frame.to_csv(paths[name], index=False)
    paths["typical"] = {"names": {"sphere": "sphere", "torus": "torus"}, "sphere": runs}
    return paths


def _summary(tmp_path, with_families=True, meshes=True):
    p = write_tables(tmp_path / "tables", with_families)
    out = tmp_path / "summary.csv"
    frame = summary_table(p["accuracy"], p["instability"], p["robustness"], p["scaling"],
                          p["typical"], GRID, "quad_remeshing", out,
                          meshes=p["meshes"] if meshes else None)
    written = pd.read_csv(out)
    assert list(written.columns) == COLUMNS
    assert len(written) == len(frame)
    return written


def _row(summary, quantity, method):
    rows = summary[(summary["quantity"] == quantity) & (summary["method"] == method)]
    assert len(rows) == 1, (quantity, method, list(summary["quantity"].unique()))
    return rows.iloc[0]


@pytest.fixture
def summary(tmp_path):
    return _summary(tmp_path)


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
            row = _row(summary, quantity, method)
            assert row["ours"] == pytest.approx(value), (group, method)
            assert row["our_meshes"] == meshes


def test_comparable_only_where_the_families_match_and_the_paper_gives_a_figure(summary):
    q = "noise s <= 0.1%: mean global error ({})"
    analytic = _row(summary, q.format("analytic"), "t")
    assert not analytic["comparable"]
    assert "not comparable" in analytic["note"] and "no agreement" in analytic["note"]
    assert "articulated" in analytic["paper_meshes"] and "U" in analytic["paper_meshes"]
    organic = _row(summary, q.format("organic"), "t")
    assert organic["comparable"] and organic["paper"] == "~0.5%"
    assert "Elephant" in organic["paper_meshes"] and "U" not in organic["paper_meshes"]
    assert organic["note"].startswith("comparable")
    assert not _row(summary, q.format("organic"), "sdf")["comparable"]  # no paper figure
    u = _row(summary, q.format("U part"), "t")
    assert u["comparable"] and u["paper"] == "~2%" and u["family"] == "mechanical"
    assert not _row(summary, q.format("real"), "t")["comparable"]
    # analytic shapes are the paper's too
    assert _row(summary, "sphere: global instability I^q", "t")["comparable"]
    assert _row(summary, "unit sphere: typical value (median over facets)", "t")["comparable"]
    assert _row(summary, "ellipsoid grid (2 meshes): mean global accuracy", "t")["comparable"]
    # our reference meshes are not the paper's 392-mesh database
    everything = summary[summary["quantity"].str.startswith("mean global instability over our")]
    assert len(everything) == 2 and not everything["comparable"].any()
    assert not _row(summary, "scaling alpha in the config: largest relative error of alpha~",
                    "t")["comparable"]
    assert not summary[summary["quantity"].str.startswith("segmentation")]["comparable"].any()


def test_every_row_names_the_meshes_behind_both_numbers(summary):
    measured = summary[summary["ours"].notna()]
    assert measured["our_meshes"].notna().all() and measured["paper_meshes"].notna().all()
    assert (summary["paper_meshes"].fillna("") != "").all()


def test_distortion_notes_quote_each_methods_own_floor_over_the_same_meshes(summary):
    q = "noise s <= 0.1%: mean global error ({})"
    analytic_t = _row(summary, q.format("analytic"), "t")["note"]
    assert "own floor 0.2%" in analytic_t and "2.5x the floor" in analytic_t
    assert "own floor 2%" in _row(summary, q.format("analytic"), "sdf")["note"]
    assert "own floor 0.3%" in _row(summary, q.format("organic"), "t")["note"]
    assert "own floor 3%" in _row(summary, q.format("U part"), "t")["note"]
    assert "0.667x the floor" in _row(summary, q.format("U part"), "t")["note"]
    assert "seeds: independent" in analytic_t


def test_pose_rows_per_family_with_the_median_beside_the_papers_mean(summary):
    big = "pose: largest global error R^q over the poses ({})"
    assert _row(summary, big.format("analytic"), "sdf")["ours"] == pytest.approx(20)
    assert _row(summary, big.format("analytic"), "t")["ours"] == pytest.approx(15)
    assert not _row(summary, big.format("analytic"), "t")["comparable"]
    lion = _row(summary, big.format("organic"), "t")
    assert lion["ours"] == pytest.approx(13) and lion["comparable"]
    assert lion["paper"] == "11% (upper bound)" and "Elephant" in lion["paper_meshes"]
    assert lion["our_meshes"] == "lion"
    median = "pose: median local error over facets, mean over the poses ({})"
    assert _row(summary, median.format("organic"), "sdf")["ours"] == pytest.approx(12)
    assert _row(summary, median.format("organic"), "t")["ours"] == pytest.approx(8)
    assert _row(summary, median.format("analytic"), "t")["ours"] == pytest.approx(5)
    assert "~10%" in _row(summary, median.format("organic"), "t")["paper"]
    assert "12%" in _row(summary, median.format("organic"), "t")["note"]  # mean global error


def test_remeshing_smoothing_soup_and_the_database_rows(summary):
    organic = _row(summary, "remeshing (quad_remeshing): mean global error (organic)", "t")
    assert organic["ours"] == pytest.approx(0.23) and organic["comparable"]
    assert "face" in organic["paper_meshes"]
    assert not _row(summary, "remeshing (quad_remeshing): mean global error (analytic)",
                    "t")["comparable"]
    local = _row(summary, "remeshing (quad_remeshing): largest local error (organic)", "t")
    assert local["ours"] == pytest.approx(2.0)
    smooth_u = _row(summary, "Taubin smoothing, 20 iterations: mean global error (U part)", "t")
    assert smooth_u["ours"] == pytest.approx(20) and smooth_u["paper"] == ">10% after 1 iteration"
    assert "after 1: u 12%" in smooth_u["note"]
    soup = _row(summary, "triangle soup r <= 30%: largest global error (real)", "t")
    assert soup["ours"] == pytest.approx(0.09) and not soup["comparable"]
    everything = _row(summary, "mean global instability over our 10 reference meshes "
                               "(paper: 392-mesh database)", "t")
    assert everything["ours"] == pytest.approx(0.64)  # the distorted row (500%) is not in it
    organic = _row(summary, "reference meshes: mean global instability I^q (organic)", "sdf")
    assert organic["ours"] == pytest.approx(3.0) and organic["comparable"]
    assert organic["paper"] == "~3%"
    scaling = _row(summary, "scaling alpha in the config: largest relative error of alpha~", "t")
    assert scaling["ours"] == pytest.approx(0.002) and scaling["our_meshes"] == "sphere, fish"


def test_grid_rows_and_typical_values_read_only_sdf_and_t(summary):
    grid = "ellipsoid grid (2 meshes): mean global accuracy"
    assert _row(summary, grid, "t")["ours"] == pytest.approx(15)
    assert _row(summary, grid, "sdf")["ours"] == pytest.approx(26)
    assert _row(summary, grid, "t")["note"].endswith("more accurate on 1 of 2 meshes")  # plate
    assert _row(summary, "ellipsoid grid, cigar diagonal lambda = mu: mean global accuracy",
                "sdf")["ours"] == pytest.approx(2)
    typical = _row(summary, "unit sphere: typical value (median over facets)", "t")
    assert typical["ours"] == pytest.approx(0.95) and typical["our_meshes"] == "sphere"


def test_without_a_family_column_real_meshes_are_real_and_not_comparable(tmp_path):
    for kwargs in ({"with_families": False}, {"meshes": False}):
        summary = _summary(tmp_path / str(len(kwargs)) / next(iter(kwargs)), **kwargs)
        noise = summary[summary["quantity"].str.startswith("noise s <= 0.1%")]
        assert list(dict.fromkeys(noise["quantity"])) == [
            "noise s <= 0.1%: mean global error (analytic)",
            "noise s <= 0.1%: mean global error (real)"]
        assert not noise["comparable"].any()
        real = _row(summary, "noise s <= 0.1%: mean global error (real)", "t")
        assert real["ours"] == pytest.approx(100 * np.mean([0.001, 0.003, 0.005, 0.007, 0.02,
                                                            0.02, 0.3, 0.3, 0.02, 0.02]))


def test_a_run_without_distortions_still_writes_every_quantity(tmp_path):
    p = write_tables(tmp_path)
    rob = pd.read_csv(p["robustness"])
    rob.iloc[0:0].to_csv(p["robustness"], index=False)
    summary = summary_table(p["accuracy"], p["instability"], p["robustness"], p["scaling"],
                            p["typical"], GRID, "quad_remeshing", tmp_path / "s.csv",
                            meshes=p["meshes"])
    noise = _row(summary, "noise s <= 0.1%: mean global error", "t")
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


def _ranking(summary, quantity):
    """Method -> (ours, rank, note) of a ranking quantity."""
    rows = summary[(summary["quantity"] == quantity) & (summary["kind"] == "ranking")]
    assert len(rows), (quantity, list(summary.loc[summary["kind"] == "ranking", "quantity"]))
    return {r["method"]: (r["ours"], r["rank"], r["note"]) for r in rows.to_dict("records")}


def test_the_most_robust_estimator_per_family_is_ranked_over_the_cells_all_share(summary):
    analytic = _ranking(summary, "most robust, noise: mean global error R^q over its levels "
                                 "(analytic)")
    assert list(analytic) == ["sdf", "t", "libigl_sdf", "inscribed_sphere"]  # registry order
    expected = {"libigl_sdf": (0.857 / 5, 1), "t": (1.014 / 5, 2), "sdf": (1.14 / 5, 3),
                "inscribed_sphere": (0.5, 4)}
    for method, (mean, rank) in expected.items():
        ours, place, note = analytic[method]
        assert (ours, place) == (pytest.approx(100 * mean), rank), method
        assert "over the 5 (mesh, level) cells all of them have" in note
    assert analytic["libigl_sdf"][2].startswith("the lowest mean R of 4 estimators")
    assert "the lowest R on 5 of 5" in analytic["libigl_sdf"][2]
    assert "the lowest R on 0 of 5" in analytic["t"][2]
    assert "own floor 0.5% (same meshes" in analytic["libigl_sdf"][2]
    assert "own floor 0 by construction (deterministic)" in analytic["inscribed_sphere"][2]
    # organic: libigl_sdf has no row there (skipped), the deterministic estimator wins
    organic = _ranking(summary, "most robust, noise: mean global error R^q over its levels "
                                "(organic)")
    assert organic["libigl_sdf"][2] == "not measured" and np.isnan(organic["libigl_sdf"][1])
    assert [organic[m][1] for m in ("inscribed_sphere", "t", "sdf")] == [1, 2, 3]
    assert "of 3 estimators" in organic["inscribed_sphere"][2]
    # a distortion with sdf and t only ranks those two
    u = _ranking(summary, "most robust, smoothing: mean global error R^q over its levels "
                          "(U part)")
    assert (u["t"][1], u["sdf"][1]) == (1, 2)
    assert np.isnan(u["inscribed_sphere"][1]) and u["inscribed_sphere"][2] == "not measured"
    assert not summary.loc[summary["kind"] == "ranking", "comparable"].any()
    assert not summary["quantity"].str.contains("most robust, floor").any()


def test_the_most_accurate_estimator_per_mesh_and_over_the_meshes_all_share(summary):
    ranks = {mesh: {m: v[1] for m, v in _ranking(
        summary, f"most accurate: global accuracy on {mesh}").items()}
        for mesh in ("sphere", "torus", "cigar", "plate")}
    assert ranks["sphere"] == {"sdf": 4, "t": 3, "libigl_sdf": 1, "inscribed_sphere": 2}
    assert ranks["torus"] == {"sdf": 3, "t": 2, "libigl_sdf": 4, "inscribed_sphere": 1}
    assert ranks["cigar"] == {"sdf": 2, "t": 3, "libigl_sdf": 1, "inscribed_sphere": 4}
    assert ranks["plate"]["inscribed_sphere"] == 1 and np.isnan(ranks["plate"]["libigl_sdf"])
    overall = _ranking(summary, "most accurate: mean global accuracy over 4 analytic meshes "
                                "(analytic)")  # plate lacks libigl_sdf: 3 meshes shared
    assert {m: v[1] for m, v in overall.items()} == {"t": 1, "inscribed_sphere": 2, "sdf": 3,
                                                     "libigl_sdf": 4}
    assert overall["t"][0] == pytest.approx(100 * 0.16 / 3)
    assert "over the 3 meshes all of them have" in overall["t"][2]


def test_a_deterministic_estimators_instability_is_zero_by_construction_not_ranked(summary):
    analytic = _ranking(summary, "most stable: mean global instability I^q of the reference "
                                 "meshes (analytic)")
    ours, rank, note = analytic["inscribed_sphere"]
    assert ours == 0 and np.isnan(rank)
    assert note == "0 by construction: deterministic, the seed changes nothing"
    assert {m: analytic[m][1] for m in ("libigl_sdf", "t", "sdf")} == {
        "libigl_sdf": 1, "t": 2, "sdf": 3}
    assert "of 3 estimators" in analytic["libigl_sdf"][2]  # the deterministic one not counted
    organic = _ranking(summary, "most stable: mean global instability I^q of the reference "
                                "meshes (organic)")
    assert (organic["t"][1], organic["sdf"][1]) == (1, 2)


def test_a_run_of_one_estimator_ranks_it_alone(tmp_path):
    p = write_tables(tmp_path)
    for name in ("accuracy", "instability", "robustness"):
        frame = pd.read_csv(p[name])
        frame[frame["method"] == "t"].to_csv(p[name], index=False)
    summary = summary_table(p["accuracy"], p["instability"], p["robustness"], p["scaling"],
                            p["typical"], GRID, "quad_remeshing", tmp_path / "s.csv",
                            meshes=p["meshes"])
    ranking = summary[summary["kind"] == "ranking"]
    assert set(ranking["method"]) == {"t"} and (ranking["rank"] == 1).all()
    assert ranking["note"].str.startswith("the lowest mean").all()
    assert "of 1 estimators" in ranking["note"].iloc[0]
    noise = summary[(summary["kind"] == "paper") & summary["quantity"].str.startswith("noise")]
    assert set(noise["method"]) == {"sdf", "t"}  # the paper's rows stay, sdf not measured
    assert noise.loc[noise["method"] == "sdf", "ours"].isna().all()
    assert noise.loc[noise["method"] == "t", "ours"].notna().all()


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
    sdf, t = _row(summary, quantity, "sdf"), _row(summary, quantity, "t")
    assert (sdf["ours"], sdf["paper"], t["ours"], t["paper"]) == (31, "44 segments", 6,
                                                                  "8 segments")
    assert "CGAL's own segmentation of the same values: 6 segments" in t["note"]
    assert t["comparable"] and t["family"] == "organic"
