"""run_costs: the span, the shares, the fixed cost and the floor of a run, known by hand."""

import base64
import json

import pytest

from thickness.bench.run_costs import main, run_costs


def _job(workdir, output, rule, start, end, job_hash):
    folder = workdir / ".snakemake" / "metadata"
    folder.mkdir(parents=True, exist_ok=True)
    name = base64.urlsafe_b64encode(output.encode()).decode()
    (folder / name).write_text(json.dumps({"rule": rule, "starttime": start, "endtime": end,
                                           "job_hash": job_hash, "incomplete": False}))


def _estimate(workdir, where, method, wall, seconds, rays, occlusion=None, deterministic=False):
    bench = workdir / "results" / "benchmarks" / f"{where}/{method}.tsv"
    bench.parent.mkdir(parents=True, exist_ok=True)
    bench.write_text(f"s\th:m:s\n{wall}\t0:00:0{int(wall)}\n")
    info = {"name": method, "method": method, "seconds": seconds, "rays": rays,
            "deterministic": deterministic}
    if occlusion is not None:
        info["occlusion_rays"] = occlusion
    runs = workdir / "results" / "runs" / f"{where}/{method}.json"
    runs.parent.mkdir(parents=True, exist_ok=True)
    runs.write_text(json.dumps(info))


@pytest.fixture
def workdir(tmp_path):
    _job(tmp_path, "results/meshes/a/reference.ply", "analytic_mesh", 100.0, 101.0, 1)
    _job(tmp_path, "results/runs/a/reference/t.npy", "estimate_reference", 101.0, 111.0, 2)
    _job(tmp_path, "results/runs/a/reference/t.json", "estimate_reference", 101.0, 111.0, 2)
    _job(tmp_path, "results/runs/a/reference/sdf.npy", "estimate_reference", 101.0, 104.0, 3)
    _job(tmp_path, "results/runs/a/reference/cgal_sdf.npy", "estimate_reference", 104.0, 109.0, 4)
    _job(tmp_path, "results/report.html", "report_html", 111.0, 113.0, 5)
    _estimate(tmp_path, "a/reference", "t", 10.0, [4.0, 5.0], [3_000_000, 3_000_000],
              [1_000_000, 1_000_000])
    _estimate(tmp_path, "a/reference", "sdf", 3.0, [1.0, 1.5], [500_000, 500_000])
    # deterministic: one run computed, its seconds and rays repeated in the info
    _estimate(tmp_path, "a/reference", "cgal_sdf", 5.0, [4.0, 4.0], [70, 70], deterministic=True)
    return tmp_path


def test_the_shares_fixed_cost_and_floor_of_a_run(workdir):
    costs = run_costs(workdir, t_rate=1e6, sdf_rate=2e6, walk_ns=100.0, cores=2)
    assert costs["span"] == 13.0  # 100 to 113
    assert costs["job_seconds"] == 1 + 10 + 3 + 5 + 2  # the two t records are one job
    assert costs["rules"]["estimate_reference"] == [3, 18.0]
    assert costs["methods"] == {"t": [1, 10.0], "sdf": [1, 3.0], "cgal_sdf": [1, 5.0]}
    # fixed costs 10 - 9, 3 - 2.5, 5 - 4 (a deterministic estimator's seconds counted once)
    assert costs["fixed_median"] == 1.0 and costs["fixed_sum"] == 2.5
    assert costs["fixed_medians"] == {"t": 1.0, "sdf": 0.5, "cgal_sdf": 1.0}
    parts = costs["floor_parts"]
    assert parts["t's rays"] == 6.0  # 6 M rays at 1 M/s
    assert parts["δ_SDF's rays"] == 0.5
    assert parts["t's walked neighbours"] == pytest.approx(2e6 * 100e-9 / 2)
    assert parts["the other estimators' own seconds"] == 2.0  # CGAL's 4 s on 2 cores
    assert parts["the other jobs"] == 1.5  # the mesh and the report, 3 s on 2 cores
    assert costs["floor"] == pytest.approx(6.0 + 0.5 + 0.1 + 2.0 + 1.5)
    # one core free 100-101 and 109-111 while t ran alone, both but one 111-113 (the report)
    assert costs["idle"] == (1.0 + 2.0, 2.0)
    assert sum(costs["idle"]) == 2 * costs["span"] - costs["job_seconds"]


def test_a_directory_without_a_run_is_one_line(tmp_path, capsys):
    (tmp_path / ".snakemake" / "metadata").mkdir(parents=True)
    with pytest.raises(SystemExit) as stop:
        main([str(tmp_path), "--t-rate", "1e7", "--sdf-rate", "1e7", "--walk-ns", "70"])
    assert stop.value.code == 2
    assert capsys.readouterr().err.strip().endswith("no finished jobs in .snakemake/metadata: "
                                                    "run the workflow there first")
