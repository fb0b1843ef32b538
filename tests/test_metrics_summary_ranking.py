"""summary.csv ranks the estimators: per family over the cells all share, per mesh, and
deterministic ones at 0 by construction (the table set of :mod:`summary_tables`)."""

import numpy as np
import pandas as pd
import pytest
from summary_tables import GRID, summary_of, write_tables

from metrics.summary_table import summary_table


@pytest.fixture
def summary(tmp_path):
    return summary_of(tmp_path)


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


