"""The A/B bench (thickness/bench/compare.py): a side per revision, rounds interleaved."""

import sys

import pytest

from thickness.bench import compare


def test_an_unknown_revision_is_one_clear_error(tmp_path):
    with pytest.raises(ValueError, match="'no-such-revision' is not a commit"):
        compare.prepare("no-such-revision", tmp_path)


def test_the_same_checkout_on_both_sides_times_each_side_alone(tmp_path):
    side = compare.prepare("WORKTREE", tmp_path)
    assert side.python == compare.Path(sys.executable)
    import analytic

    rows = compare.compare(side, side, {"sphere": analytic.sphere(10, 10)}, tmp_path, rounds=2,
                           threads=1, methods=("sdf",))
    (row,) = rows
    assert row["a_min"] <= row["a_median"] and row["b_min"] <= row["b_median"]
    assert row["ratio"] == pytest.approx(row["b_median"] / row["a_median"])
    assert compare.format_row(row).split()[:2] == ["sphere", "sdf"]


def test_a_round_runs_any_estimator_of_the_public_api(tmp_path):
    import analytic

    side = compare.prepare("WORKTREE", tmp_path)
    (row,) = compare.compare(side, side, {"sphere": analytic.sphere(1.0, 10, 8)}, tmp_path,
                             rounds=1, threads=1, methods=("inscribed_sphere",))
    assert compare.format_row(row).split()[:2] == ["sphere", "inscribed_sphere"]
    assert row["a_min"] > 0


def test_a_jobs_fixed_cost_is_its_benchmark_wall_less_the_estimators_seconds(tmp_path):
    import dataclasses
    import json

    from thickness.bench import job_cost

    a = compare.prepare("WORKTREE", tmp_path)
    # the same checkout under a second label, so that each side keeps its own workflow folder
    # and its own last round's files (in one folder, B's round overwrites A's benchmark)
    b = dataclasses.replace(a, commit=f"{a.commit}-b")
    (row,) = job_cost.job_costs(a, b, tmp_path, rounds=1, methods=("sdf",))
    for side, key in ((a, "a_min"), (b, "b_min")):
        results = tmp_path / f"jobs-{side.commit}" / "results"
        bench = (results / "benchmarks/sphere/reference/sdf.tsv").read_text().splitlines()
        wall = float(bench[1].split("\t")[0])
        seconds = json.loads((results / "runs/sphere/reference/sdf.json").read_text())["seconds"]
        assert row[key] == pytest.approx(wall - sum(seconds))
        assert 0 < row[key] < wall
