"""summary.csv compares like with like: every row names its meshes, per family, with floors.

A synthetic table set (small frames written to tmp_path) whose expected rows are known by
hand: analytic meshes, organic meshes standing for the paper's articulated ones, the U part
(the paper's own mechanical mesh), another mechanical mesh and an unclassified one. Every
table also holds rows of a named variant (``t_vertex_normals``) with absurd values, and
``robustness.csv`` floor rows, so that a number of either leaking into the sdf/t rows shows.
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
    accuracy = []
    for mesh, (a, b) in {"sphere": (0.35, 0.05), "torus": (0.04, 0.01), "cigar": (0.02, 0.1),
                         "plate": (0.5, 0.2)}.items():
        for method, value in (("sdf", a), ("t", b), (VARIANT, LEAK)):
            accuracy.append({"mesh": mesh, "distortion": "none", "level": np.nan,
                             "method": method, "value": value, "left_out": 0, "facets": 100,
                             "mirror_of": ""})
    instability = []
    levels = {"analytic": (0.02, 0.002), "organic": (0.03, 0.005), "u": (0.02, 0.021),
              "wingnut": (0.01, 0.01), "blob": (0.01, 0.01)}
    for mesh, kind, family, *_ in MESHES:
        a, b = levels.get(mesh) or levels[family]
        for method, value in (("sdf", a), ("t", b), (VARIANT, LEAK)):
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
    assert set(summary["method"]) == {"sdf", "t"}
    assert summary["ours"].dropna().max() < 50  # variants are 900%, floors of them 700%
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
