"""A folder of meshes as a collection: every good file in the instability experiment and
Figure 9(a), every bad one a line of skipped.csv, the run unharmed."""

import hashlib
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import trimesh

from analytic import make_shape
from meshes import mesh_file_facts

REPO = Path(__file__).resolve().parents[1]


def _collection(folder):
    """A good OBJ, a good STL (with a space in its name), an empty file, a text file with a
    mesh extension, a text file, and a triangle soup."""
    (folder / "cad").mkdir(parents=True)
    V, F = make_shape("sphere", radius=1.0, n_lon=12, n_lat=10)
    trimesh.Trimesh(V, F, process=False).export(folder / "ball.obj")
    V, F = make_shape("torus", R=2.0, r=0.5, n_u=16, n_v=10)
    trimesh.Trimesh(V, F, process=False).export(folder / "cad" / "ring part.stl")
    (folder / "empty.obj").write_bytes(b"")
    (folder / "garbage.obj").write_text("this is not a mesh\n")
    (folder / "notes.txt").write_text("not a mesh either\n")
    corners = V[F]
    centroids = corners.mean(axis=1, keepdims=True)
    soup = (centroids + 0.7 * (corners - centroids)).reshape(-1, 3)
    trimesh.Trimesh(soup, np.arange(len(soup)).reshape(-1, 3), process=False).export(folder / "soup.obj")


def _snakemake(tmp_path, *arguments):
    config = tmp_path / "c.yaml"
    # two estimators, no ablation and one distorted mesh: skipped.csv waits for every estimate
    # job of the DAG, and with all eight this test ran the whole smoke profile (80 jobs here
    # against 519)
    config.write_text(f"collections: {{mine: {tmp_path / 'data'}}}\nmethods: [sdf, t]\n"
                      "ablation: {variants: [], distortions: {}}\nbenchmark_meshes: [sphere]\n")
    return subprocess.run(
        [sys.executable, "-m", "snakemake", "-s", str(REPO / "Snakefile"), "--directory",
         str(tmp_path / "run"), "--cores", "2", "--configfile", str(REPO / "config/smoke.yaml"),
         str(config), *arguments],
        capture_output=True, text=True, check=False)


def test_a_collection_runs_its_good_meshes_and_lists_the_others(tmp_path, warm_workflow_caches):
    warm_workflow_caches(tmp_path / "run")
    _collection(tmp_path / "data")
    stl = "mine-cad-ring_part.stl-" + hashlib.sha1(b"cad/ring part.stl").hexdigest()[:8]
    good = ["mine-ball.obj", stl]
    runs = [f"results/runs/{m}/reference/{method}.npy" for m in good for method in ("sdf", "t")]
    done = _snakemake(tmp_path, "--", "results/tables/skipped.csv", "results/tables/meshes.csv", *runs)
    assert done.returncode == 0, done.stderr[-3000:]
    results = tmp_path / "run" / "results"
    skipped = pd.read_csv(results / "tables/skipped.csv", keep_default_na=False)
    whole = skipped[skipped["distortion"] == ""].set_index("mesh")["reason"]
    assert sorted(whole.index) == ["mine-empty.obj", "mine-garbage.obj", "mine-notes.txt", "mine-soup.obj"]
    assert "the file is empty" in whole["mine-empty.obj"]
    assert "holds no triangles" in whole["mine-garbage.obj"]
    assert "cannot read it as a mesh" in whole["mine-notes.txt"]
    assert "a triangle soup" in whole["mine-soup.obj"]
    assert "skipping mesh mine-soup.obj" in done.stderr
    meshes = pd.read_csv(results / "tables/meshes.csv", keep_default_na=False).set_index("mesh")
    assert meshes.loc[good, "collection"].tolist() == ["mine", "mine"]
    # the STL was welded: its facets share edges again (160 vertices, not 3 per facet)
    assert meshes.loc[stl, "vertices"] == 160 and meshes.loc[stl, "facets"] == 320
    for mesh in good:
        runs = np.load(results / f"runs/{mesh}/reference/t.npy")
        assert runs.shape == (2, meshes.loc[mesh, "facets"]) and np.isfinite(runs).mean() > 0.99
    # ... and both are in the instability experiment and Figure 9(a); the bad files nowhere
    plan = _snakemake(tmp_path, "-n", "--printshellcmds", "--", "results/tables/instability.csv",
                      "results/figures/fig09_instability.png")
    assert plan.returncode == 0, plan.stderr[-3000:]
    for mesh in good:
        assert f"results/runs/{mesh}/reference/sdf.npy" in plan.stdout
    assert "mine-soup.obj/" not in plan.stdout and "mine-notes.txt/" not in plan.stdout


def test_the_facts_of_a_file_are_read_once_and_again_when_it_changes(tmp_path, monkeypatch):
    _collection(tmp_path)
    cache = tmp_path / "cache.json"
    paths = [str(tmp_path / "ball.obj"), str(tmp_path / "empty.obj")]
    first = mesh_file_facts(paths, cache)
    assert first[paths[0]]["facets"] == 216 and first[paths[1]]["error"].endswith("the file is empty")
    module = sys.modules["meshes.mesh_file_facts"]  # the package exports the function

    def refuse(path):
        raise AssertionError(f"{path} was read again")

    monkeypatch.setattr(module, "load_benchmark_mesh", refuse)
    assert mesh_file_facts(paths, cache) == first
    (tmp_path / "empty.obj").write_text("still not a mesh\n")
    monkeypatch.undo()
    again = mesh_file_facts(paths, cache)
    assert "holds no triangles" in again[paths[1]]["error"]
    assert len(json.loads(cache.read_text())) == 3  # the old fact stays under its old key
