"""``python -m segmentation``: outputs from given values or an estimator, and one-line errors."""

import subprocess
import sys

import numpy as np
import pytest
import trimesh
from test_segmentation_segment_by_thickness import THICK, THIN, two_slabs

import analytic
import meshes
import segmentation
from meshes.write_ply import write_ply


def _segmentation(*args):
    return subprocess.run(
        [sys.executable, "-m", "segmentation", *map(str, args)],
        capture_output=True, text=True, timeout=120, check=False,
    )


@pytest.fixture(scope="module")
def slab_files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("slabs")
    V, F, part = two_slabs(subdivisions=1)
    mesh = folder / "slabs.ply"
    write_ply(mesh, V, F)
    values = folder / "values.npy"
    np.save(values, np.where(part == 1, THIN, THICK))
    return mesh, values, part


def test_given_values_give_the_two_slabs_as_files(slab_files, tmp_path):
    mesh, values, part = slab_files
    result = _segmentation(mesh, "--values", values, "--out", tmp_path / "cut")
    assert result.returncode == 0, result.stderr
    assert result.stdout.splitlines()[0].startswith("2 segments (2 clusters")
    labels = np.load(tmp_path / "cut_segments.npy")
    assert labels.dtype == np.int64
    np.testing.assert_array_equal(labels, 1 - part)
    colored = trimesh.load(tmp_path / "cut_segments.ply", process=False)
    assert len(colored.faces) == len(part)
    colors = colored.visual.face_colors
    assert len(np.unique(colors, axis=0)) == 2
    np.testing.assert_array_equal(colors[labels == 0][0], colors[labels == 0][-1])


def test_runs_are_averaged_and_the_options_reach_the_segmentation(slab_files, tmp_path):
    mesh, _, part = slab_files
    rng = np.random.default_rng(0)
    runs = np.where(part == 1, THIN, THICK) * (1 + 0.05 * rng.standard_normal((3, len(part))))
    runs[0, :5] = np.nan  # a facet NaN in one run takes the other runs' mean
    np.save(tmp_path / "runs.npy", runs)
    result = _segmentation(mesh, "--values", tmp_path / "runs.npy", "--clusters", 3,
                           "--smoothing-lambda", 0.01, "--seed", 4, "--out", tmp_path / "r")
    assert result.returncode == 0, result.stderr
    V, F = meshes.load_mesh(mesh)
    with np.errstate(invalid="ignore"):
        mean = np.nanmean(runs, axis=0)
    expected, _ = segmentation.segment_by_thickness(V, F, mean, clusters=3,
                                                    smoothing_lambda=0.01, seed=4)
    np.testing.assert_array_equal(np.load(tmp_path / "r_segments.npy"), expected)


def test_without_values_the_estimator_runs_on_the_mesh(tmp_path):
    V, F = analytic.torus(2.0, 0.5, 24, 12)
    mesh = tmp_path / "torus.off"
    trimesh.Trimesh(V, F, process=False).export(mesh)
    result = _segmentation(mesh, "--estimator", "sdf", "--seed", 2)
    assert result.returncode == 0, result.stderr
    assert "thickness from sdf" in result.stdout
    import thickness

    V, F = meshes.load_mesh(mesh)
    expected, _ = segmentation.segment_by_thickness(V, F, thickness.sdf(V, F, seed=2), seed=2)
    np.testing.assert_array_equal(np.load(tmp_path / "torus_segments.npy"), expected)
    assert (tmp_path / "torus_segments.ply").is_file()


@pytest.mark.parametrize(
    "case, message",
    [
        ("missing", "no such file"),
        ("unreadable", "slabs.obj"),
        ("short values", "7 values for a mesh of"),
        ("not npy", "cannot read it as a .npy array"),
        ("clusters 0", "--clusters must be at least 1"),
        ("clusters text", "invalid int value"),
        ("negative lambda", "--smoothing-lambda must be a finite number >= 0"),
        ("estimator", "--estimator must be 't' or 'sdf'"),
    ],
)
def test_bad_input_exits_2_with_one_line(slab_files, tmp_path, case, message):
    mesh, values, _ = slab_files
    bad = tmp_path / "bad.npy"
    arguments = {
        "missing": [tmp_path / "nothing.ply"],
        "unreadable": [tmp_path / "slabs.obj"],
        "short values": [mesh, "--values", bad],
        "not npy": [mesh, "--values", tmp_path / "text.npy"],
        "clusters 0": [mesh, "--values", values, "--clusters", 0],
        "clusters text": [mesh, "--values", values, "--clusters", "five"],
        "negative lambda": [mesh, "--values", values, "--smoothing-lambda", -1],
        "estimator": [mesh, "--estimator", "shell"],
    }[case]
    (tmp_path / "slabs.obj").write_text("this is not a mesh\n")
    (tmp_path / "text.npy").write_text("1 2 3\n")
    np.save(bad, np.ones(7))
    result = _segmentation(*arguments, "--out", tmp_path / "never")
    assert result.returncode == 2
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("segmentation: error: "), result.stderr
    assert message in lines[0]
    assert not list(tmp_path.glob("*never*"))  # nothing written, not even half


def test_every_segment_gets_its_own_colour(tmp_path):
    V, F = analytic.sphere(1.0, 60, 30)  # 3,480 facets, each its own segment
    segments = np.random.default_rng(0).permutation(len(F))
    colors = segmentation.write_segment_ply(tmp_path / "many.ply", V, F, segments)
    assert colors.shape == (len(F), 4) and len(np.unique(colors, axis=0)) == len(F)
    read = trimesh.load(tmp_path / "many.ply", process=False).visual.face_colors
    np.testing.assert_array_equal(read, colors[segments])
