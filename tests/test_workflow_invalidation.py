"""A change reruns exactly what it changes: dry runs against one finished smoke run.

The smoke profile is run once (or its results are taken from ``THICKNESS_SMOKE_RUN``, a
checkout where CI has just run it) in a scratch copy of the repository; each test edits the
copy, counts the jobs a dry run plans, by rule and by the method or distortion they are for,
and puts the copy back.
"""

import contextlib
import os
import re
import shutil
from pathlib import Path

import pytest
import yaml
from repository_copy import REPO, copy_repository, snakemake

from pipeline.job_fingerprint import JobFingerprints

#: Rules whose jobs are one mesh, distortion or method each (the others are tables, figures
#: and the report, which read them all).
PER_JOB = ("analytic_mesh", "file_mesh", "analytic_parts", "distort", "pose_set_mesh", "mapping",
           "estimate_reference", "estimate_floor", "estimate_distorted", "estimate_k_sweep",
           "segment_reference", "segment_distorted")
STRETCH = '''"""A stretch along x (the invalidation test's new distortion)."""

import numpy as np

ONE_TO_ONE = True
LEVEL_LABEL = "stretch factor along x"


def apply(V, F, level, rng):
    return np.asarray(V, dtype=np.float64) * [float(level), 1.0, 1.0], np.array(F)
'''
TOY = '''"""A toy estimator: a tenth of the bounding-box diagonal everywhere."""

import numpy as np

LABEL = "toy"
DETERMINISTIC = True


def estimate(V, F, *, seed=0, return_info=False):
    values = np.full(len(F), 0.1 * np.linalg.norm(np.ptp(np.asarray(V), axis=0)))
    info = {"n": None, "k": None, "rays": 0, "seconds": 0.0}
    return (values, info) if return_info else values
'''


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    """A scratch copy of the repository with a finished smoke run in it."""
    copy = copy_repository(tmp_path_factory.mktemp("invalidation") / "repo")
    source = os.environ.get("THICKNESS_SMOKE_RUN")
    if source and (Path(source) / "results" / "report.html").is_file():
        for part in ("results", ".snakemake/metadata", ".snakemake/thickness-bench"):
            shutil.copytree(Path(source) / part, copy / part, symlinks=True)
    else:
        done = snakemake(copy, "--cores", "2", "--quiet", "all")
        assert done.returncode == 0, done.stderr[-3000:]
    return copy


@contextlib.contextmanager
def edited(copy, changes):
    """Apply ``changes`` (repository path -> new text, or None to delete) and undo them."""
    before = {name: (copy / name).read_text() if (copy / name).exists() else None
              for name in changes}
    try:
        for name, text in changes.items():
            (copy / name).write_text(text)
        yield
    finally:
        for name, text in before.items():
            if text is None:
                (copy / name).unlink()
            else:
                (copy / name).write_text(text)


def planned(copy, *configs, pythonpath=()):
    """The jobs a dry run plans: a list of (rule, wildcards dict, first output)."""
    done = snakemake(copy, "-n", configfiles=("smoke.yaml", *configs),
                     extra_path=pythonpath)
    assert done.returncode == 0, done.stderr[-3000:]
    jobs = []
    for block in re.split(r"\n(?=(?:local)?rule \w+:)", done.stdout):
        rule = re.match(r"(?:local)?rule (\w+):", block)
        if not rule:
            continue
        wildcards = re.search(r"^\s+wildcards: (.*)$", block, re.MULTILINE)
        output = re.search(r"^\s+output: ([^,\n]*)", block, re.MULTILINE)
        jobs.append((rule.group(1), dict(w.split("=", 1) for w in wildcards.group(1).split(", "))
                     if wildcards else {}, output.group(1) if output else ""))
    return jobs


def rules(jobs):
    return {rule for rule, _, _ in jobs}


def per_job(jobs):
    return [(rule, w, out) for rule, w, out in jobs if rule in PER_JOB]


def test_an_untouched_copy_of_a_finished_run_plans_nothing(finished):
    # a fresh clone (new files, new modification times) beside a finished results/
    assert planned(finished) == []


def test_comments_and_docstrings_in_every_package_rerun_nothing(finished):
    changes = {}
    for name in ("pipeline/workflow_step.py", "meshes/read_ply.py", "analytic/sphere.py",
                 "distortions/noise.py", "distortions/distorted_mesh.py", "thickness/estimators/sdf/shape_diameter.py",
                 "thickness/estimators/t/robust_distance.py", "thickness/estimators/t/__init__.py",
                 "thickness/steps/estimate_runs.py", "segmentation/segment_by_thickness.py",
                 "metrics/robustness.py", "reports/fig_distortion.py", "reports/style.py"):
        text = (finished / name).read_text()
        # a new module docstring and a comment after every definition line
        changes[name] = '"""Edited."""\n' + re.sub(r"^(def .*:)$", r"\1  # edited", text,
                                                    flags=re.MULTILINE) + "\n# a last comment\n"
    lib = (finished / "thickness/core/src/lib.rs").read_text()
    changes["thickness/core/src/lib.rs"] = "// edited\n" + lib.replace("\n", "  // x\n", 3)
    with edited(finished, changes):
        assert planned(finished) == []


def test_a_new_distortion_runs_only_its_own_jobs(finished):
    config = finished / "config" / "stretch.yaml"
    with edited(finished, {"distortions/stretch.py": STRETCH,
                           "config/stretch.yaml": "distortions: {stretch: {levels: [1.5]}}\n"}):
        jobs = planned(finished, str(config))
    own = per_job(jobs)
    assert own and all(w.get("distortion") == "stretch" for _, w, _ in own), own
    # its meshes (the smoke profile's two benchmark meshes) and every method on each; no
    # mapping (the stretch keeps the facets), no segmentation (segmentation.distortions
    # does not name it)
    assert {w["mesh"] for rule, w, _ in own if rule == "distort"} == {"sphere", "cigar"}
    methods = yaml.safe_load((REPO / "config" / "config.yaml").read_text())["methods"]
    assert {w["method"] for rule, w, _ in own if rule == "estimate_distorted"} == set(methods)
    assert {rule for rule, _, _ in own} == {"distort", "estimate_distorted"}
    # and its robustness figure, drawn by the generic figure rule
    assert any(rule == "fig_distortion" and w["figure"] == "fig_stretch" for rule, w, _ in jobs)


def test_a_new_estimator_runs_only_its_own_jobs(finished):
    config = finished / "config" / "toy.yaml"
    with edited(finished, {"thickness/estimators/toy.py": TOY,
                           "config/toy.yaml": "methods: [sdf, t, libigl_sdf, inscribed_sphere, "
                                              "cgal_sdf, toy]\n"}):
        jobs = planned(finished, str(config))
    estimates = [w for rule, w, _ in per_job(jobs)]
    assert estimates and all(w.get("method") == "toy" for w in estimates), estimates
    assert {"estimate_reference", "estimate_distorted", "segment_reference"} <= rules(jobs)


def _methods(jobs):
    return {w["method"] for rule, w, _ in jobs if "method" in w}


def test_a_change_in_t_reruns_only_t_and_its_variants(finished):
    name = "thickness/estimators/t/robust_distance.py"
    with edited(finished, {name: (finished / name).read_text() + "\nUNUSED = 1\n"}):
        jobs = planned(finished)
    assert _methods(jobs) == {"t", "t_vertex_normals", "t_no_queries"}
    assert "estimate_k_sweep" in rules(jobs)
    assert not {"distort", "analytic_mesh", "mapping"} & rules(jobs)


def test_a_change_in_delta_sdf_reruns_no_t_job(finished):
    name = "thickness/estimators/sdf/shape_diameter.py"
    with edited(finished, {name: (finished / name).read_text() + "\nUNUSED = 1\n"}):
        jobs = planned(finished)
    assert _methods(jobs) == {"sdf", "sdf_cgal_sampling"}
    assert "estimate_k_sweep" not in rules(jobs)


def test_a_change_in_the_rust_core_reruns_the_estimators_that_load_it(finished):
    fingerprints = JobFingerprints(finished)
    loading = {m for m in ("sdf", "t", "libigl_sdf", "inscribed_sphere", "cgal_sdf")
               if "thickness._core" in fingerprints.record(
                   ["thickness.steps.estimate_runs", f"thickness.estimators.{m}"])["native"]}
    assert {"sdf", "t"} <= loading and "cgal_sdf" not in loading
    name = "thickness/core/src/morton.rs"
    with edited(finished, {name: (finished / name).read_text() + "\nfn _unused() {}\n"}):
        jobs = planned(finished)
    variants = {"t_vertex_normals", "t_no_queries", "sdf_cgal_sampling"}
    assert _methods(jobs) == loading | variants


def test_a_moved_library_reruns_only_the_jobs_that_import_it(finished, tmp_path):
    # manifold3d at another version, as a new lock would install it: a distribution record
    # ahead of the real one on the path (its module is the real one)
    record = tmp_path / "manifold3d-99.0.0.dist-info"
    record.mkdir()
    (record / "METADATA").write_text("Metadata-Version: 2.1\nName: manifold3d\nVersion: 99.0.0\n")
    jobs = planned(finished, pythonpath=[str(tmp_path)])
    own = per_job(jobs)
    # the articulated figure (the smoke profile's "figure") is built by manifold3d's union
    assert own and {w["mesh"] for _, w, _ in own} == {"figure"}, own
    assert "analytic_mesh" in rules(jobs)


def test_a_new_mesh_runs_only_its_own_jobs(finished):
    config = finished / "config" / "egg.yaml"
    egg = ("analytic:\n  egg: {shape: ellipsoid, params: {a: 0.6, b: 0.6, c: 1.0}, "
           "resolution: {n_lon: 24, n_lat: 24}}\n")
    with edited(finished, {"config/egg.yaml": egg}):
        jobs = planned(finished, str(config))
    own = per_job(jobs)
    assert own and {w["mesh"] for _, w, _ in own} == {"egg"}, own
    assert {"analytic_mesh", "estimate_reference"} <= rules(jobs)


def test_t_settings_rerun_no_delta_sdf_job(finished):
    config = finished / "config" / "tau.yaml"
    with edited(finished, {"config/tau.yaml": "t: {tau: 0.7}\n"}):
        jobs = planned(finished, str(config))
    assert _methods(jobs) == {"t", "t_vertex_normals", "t_no_queries"}


def test_one_distortions_levels_touch_no_other_distortion(finished):
    config = finished / "config" / "noise.yaml"
    with edited(finished, {"config/noise.yaml": "distortions: {noise: {levels: [0.001, 0.02]}}\n"}):
        jobs = planned(finished, str(config))
    own = per_job(jobs)
    assert own and all(w.get("distortion") == "noise" and w.get("level") == "0.02"
                       for _, w, _ in own), own
