"""Every hostile mesh (pipeline/faults/hostile_meshes.py) is one line through the command line,
the Python API and the workflow, with no warning; the odd but valid ones get values."""

import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

from meshes import MeshError
from pipeline.faults.hostile_meshes import hostile_arrays, write_hostile_meshes
from thickness import cli, estimators
from thickness.estimators import MeshRefused

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    folder = tmp_path_factory.mktemp("hostile")
    return folder, write_hostile_meshes(folder)


def test_the_corpus_is_the_same_bytes_from_its_seed(tmp_path, corpus):
    folder, cases = corpus
    again = write_hostile_meshes(tmp_path)
    assert [c.name for c in again] == [c.name for c in cases] and len(cases) >= 25
    for case in cases:
        if (folder / case.name).is_file():
            assert (folder / case.name).read_bytes() == (tmp_path / case.name).read_bytes()


def test_every_hostile_file_through_the_command_line(corpus, capsys):
    folder, cases = corpus
    for case in cases:
        with warnings.catch_warnings():
            warnings.simplefilter("error")  # a warning would be a traceback here
            method = "all" if case.expected == "error" else "sdf,libigl_sdf,trimesh_ray"
            status = cli.main([str(folder / case.name), "--method", method])
        out, err = capsys.readouterr()
        if case.expected == "error":
            assert status == 2, case
            assert len(err.strip().splitlines()) == 1, (case, err)
            assert err.startswith("thickness: error: "), (case, err)
            assert case.name.split(".")[0] in err, (case, err)
        else:
            assert status == 0, (case, err)
            assert "error" not in err, (case, err)
            lines = out.splitlines()
            assert [line.split(":")[0] for line in lines[:3]] == ["sdf", "libigl_sdf", "trimesh_ray"]


@pytest.mark.parametrize("name,V,F,expected", hostile_arrays(), ids=[c[0] for c in hostile_arrays()])
def test_every_hostile_array_through_every_estimator(name, V, F, expected):
    for method in estimators.names():
        if estimators.unavailable(method):
            continue
        estimate = estimators.estimator(method).estimate
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            if expected == "error":
                with pytest.raises(MeshError) as refused:
                    estimate(V, F, seed=0)
                assert len(str(refused.value).splitlines()) == 1, (method, refused.value)
                continue
            try:
                values = estimate(V, F, seed=0)
            except MeshRefused as refusal:  # CGAL's manifold rule, no voxel inside one triangle
                assert len(str(refusal).splitlines()) == 1, (method, refusal)
                continue
        assert np.shape(values) == (len(F),), (method, name)


def test_the_known_answers_of_the_odd_meshes():
    cases = {c[0]: c for c in hostile_arrays()}
    _, V, F, _ = cases["one triangle"]  # every ray leaves it: no value, not an error
    assert np.isnan(estimators.estimator("sdf").estimate(V, F, seed=0)).all()
    _, V, F, _ = cases["one zero-area facet"]  # that facet has no normal: NaN, the rest values
    values = estimators.estimator("trimesh_ray").estimate(V, F)
    assert np.isnan(values[-1]) and np.isfinite(values[:-1]).all()


def test_the_messages_say_what_to_do():
    cases = {c[0]: c for c in hostile_arrays()}
    expected = {"coordinates of 1e300": "rescale the mesh", "coordinates of 1e-300": "rescale",
                "every facet degenerate": "zero area", "text coordinates": "numbers",
                "NaN coordinate": "non-finite", "quads": "triangulate"}
    for name, words in expected.items():
        _, V, F, _ = cases[name]
        with pytest.raises(MeshError, match=words):
            estimators.estimator("t").estimate(V, F, seed=0)


def test_a_hostile_folder_in_the_workflow_skips_each_bad_file_in_one_line(tmp_path,
                                                                          warm_workflow_caches):
    warm_workflow_caches(tmp_path / "run")
    cases = write_hostile_meshes(tmp_path / "data")
    (tmp_path / "data" / "directory.obj").rmdir()  # a collection lists files
    config = tmp_path / "c.yaml"
    config.write_text(f"collections: {{fuzz: {tmp_path / 'data'}}}\nmethods: [sdf]\n")
    plan = subprocess.run(
        [sys.executable, "-m", "snakemake", "-s", str(REPO / "Snakefile"), "--directory",
         str(tmp_path / "run"), "-n", "--printshellcmds", "--configfile",
         str(REPO / "config/smoke.yaml"), str(config), "--", "results/tables/meshes.csv"],
        capture_output=True, text=True, check=False)
    assert plan.returncode == 0, plan.stderr[-3000:]
    skipping = [line for line in plan.stderr.splitlines() if line.startswith("skipping mesh fuzz-")]
    refused = {line.split(":")[0].removeprefix("skipping mesh fuzz-") for line in skipping}
    errors = {c.name for c in cases if c.expected == "error"} - {"directory.obj", "missing.obj"}
    assert errors <= refused, errors - refused
    # the odd but valid files are planned, except the lone triangle, which no surface holds
    planned = {c.name for c in cases if c.expected == "value"} - refused
    assert planned >= {"open_half.obj", "non_manifold.obj", "duplicate_facets.obj"}
    assert not any("Traceback" in line for line in plan.stderr.splitlines())
