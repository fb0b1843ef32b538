"""The workflow's step helpers: lossless meshes, canonical levels, pruning, failing jobs."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from analytic import make_shape
from analytic.mesh_catalog import mesh_catalog
from distortions import apply
from distortions.plan import level_string, plan
from meshes.read_ply import read_ply
from meshes.write_ply import write_ply
from pipeline.software_environment import LOG_PREFIX

REPO = Path(__file__).resolve().parents[1]


def test_a_workflow_mesh_survives_a_round_trip_bit_for_bit(tmp_path):
    V, F = make_shape("torus", R=2.0, r=0.5)
    V, F = apply("noise", V, F, 0.01, seed=3)
    write_ply(tmp_path / "m.ply", V, F)
    V2, F2 = read_ply(tmp_path / "m.ply")
    assert np.array_equal(V, V2) and np.array_equal(F, F2)
    import trimesh  # any PLY reader gets the same mesh

    loaded = trimesh.load(tmp_path / "m.ply", process=False)
    assert np.array_equal(loaded.vertices, V) and np.array_equal(loaded.faces, F)


@pytest.mark.parametrize("level, text", [(0.0001, "0.0001"), (1e-3, "0.001"), (1e3, "1000"),
                                         (20, "20"), (0.5, "0.5"), (0, "0"), (-30, "-30")])
def test_levels_have_one_canonical_path_form(level, text):
    assert level_string(level) == text
    assert float(level_string(level)) == float(level)


def test_simplification_levels_under_100_facets_are_pruned_with_the_reason():
    config = {"analytic": {"s": {"shape": "sphere", "params": {"radius": 1.0}}},
              "benchmark_meshes": ["s"],
              "distortions": {"simplification": {"levels": [0.5, 0.05, 0.01]}}}
    catalog = mesh_catalog(config, REPO)
    jobs, skipped = plan(config, catalog)
    assert jobs == [("s", "simplification", "0.5")]
    assert [s["level"] for s in skipped] == ["0.05", "0.01"]
    assert "fewer than 100" in skipped[0]["reason"]


def test_a_grid_ellipsoid_equal_to_a_named_one_is_made_once():
    config = {"analytic": {"cigar": {"shape": "ellipsoid", "params": {"a": 0.2, "b": 0.2, "c": 1}}},
              "ellipsoid_grid": {"lambda": [0.2, 0.3], "mu": [0.2]}}
    catalog = mesh_catalog(config, REPO)
    assert list(catalog) == ["cigar", "ellipsoid_0.3_0.2"]
    assert catalog["cigar"]["grid"] == (0.2, 0.2)


def test_an_unreadable_mesh_fails_its_own_job_with_one_line(tmp_path, warm_workflow_caches):
    warm_workflow_caches(tmp_path)
    (tmp_path / "broken.obj").write_text("this is not a mesh\n")
    config = tmp_path / "c.yaml"
    config.write_text(f"meshes: {{broken: {tmp_path / 'broken.obj'}}}\n")
    done = subprocess.run(
        [sys.executable, "-m", "snakemake", "-s", str(REPO / "Snakefile"), "--directory",
         str(tmp_path), "--cores", "1", "--keep-going", "results/meshes/broken/reference.ply",
         "results/meshes/sphere/reference.ply", "--configfile", str(config)],
        capture_output=True, text=True, check=False)
    assert done.returncode != 0
    log = (tmp_path / "results/logs/meshes/broken.log").read_text().strip().splitlines()
    # the environment line, then the one error line
    assert len(log) == 2 and log[0].startswith(LOG_PREFIX)
    assert log[1].startswith("error: ") and "broken.obj" in log[1]
    assert "Traceback" not in "".join(log)
    assert not (tmp_path / "results/meshes/broken/reference.ply").exists()
    # --keep-going finished the independent job
    assert (tmp_path / "results/meshes/sphere/reference.ply").exists()
