"""The ``thickness`` command line: outputs, summary, and one-line errors."""

import json
import re
import subprocess
import sys

import numpy as np
import pytest
import trimesh

import analytic
import meshes

FAST = ["--n-tilde", "3000"]


def _thickness(*args):
    return subprocess.run(
        [sys.executable, "-m", "thickness.cli", *map(str, args)],
        capture_output=True, text=True, timeout=300, check=False,
    )


@pytest.fixture(scope="module")
def torus_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("mesh") / "torus.off"
    V, F = analytic.torus(2.0, 0.5, 20, 12)
    trimesh.Trimesh(V, F, process=False).export(path)
    return path


def test_both_methods_write_values_and_colored_meshes(torus_file, tmp_path):
    out, colored = tmp_path / "values.csv", tmp_path / "colored.ply"
    result = _thickness(torus_file, "--out", out, "--colored", colored, *FAST)
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0].startswith("t: 480 facets  n=") and "median" in lines[0]
    assert lines[1].startswith("sdf: 480 facets")
    table = np.loadtxt(out, delimiter=",", skiprows=1)
    assert table.shape == (480, 2)
    assert out.read_text().splitlines()[0] == "t,sdf"
    for method in ("t", "sdf"):
        mesh = trimesh.load(tmp_path / f"colored_{method}.ply", process=False)
        assert len(mesh.faces) == 480
        assert len(np.unique(mesh.visual.face_colors, axis=0)) > 5
    assert "from" in lines[-2]  # the value range of the colour scale is printed
    assert re.fullmatch(r"done in \d+\.\d s, peak memory \d+ MB", lines[-1])
    # progress for each stage, on stderr
    assert "t: cone rounds" in result.stderr and "t: queries" in result.stderr
    assert "sdf: facets cast" in result.stderr


def test_view_writes_the_viewer_page_with_a_layer_per_method(torus_file, tmp_path):
    page = tmp_path / "torus.html"
    result = _thickness(torus_file, "--method", "sdf,trimesh_ray", "--view", page, *FAST)
    assert result.returncode == 0, result.stderr
    assert f"wrote {page} (480 facets drawn" in result.stdout
    text = page.read_text()
    manifest = json.loads(re.search(r'id="viewer-manifest" type="application/json">(.*?)</script>',
                                    text).group(1))
    assert [layer["name"] for layer in manifest["layers"]] == ["δ_SDF", "trimesh ray"]
    assert manifest["facets"] == manifest["facets_original"] == 480


def test_a_mesh_too_large_for_the_memory_allowed_is_refused_before_any_work(torus_file, tmp_path):
    out = tmp_path / "values.csv"
    result = _thickness(torus_file, "--out", out, "--max-memory", "100M", *FAST)
    assert result.returncode == 2 and not out.exists()
    assert result.stderr.count("\n") == 1 and "t needs about" in result.stderr
    assert "more than --max-memory 100 MB" in result.stderr
    assert "cone rounds" not in result.stderr  # nothing was computed
    bad = _thickness(torus_file, "--max-memory", "lots", *FAST)
    assert bad.returncode == 2
    assert bad.stderr.strip() == ("thickness: error: --max-memory must be a size such as 8G "
                                  "or 500M, got 'lots'")


def test_runs_average_seeds_and_print_the_instability(torus_file, tmp_path):
    out = tmp_path / "t.npy"
    result = _thickness(torus_file, "--method", "t", "--runs", "2", "--seed", "5", "--out", out,
                        *FAST)
    assert result.returncode == 0, result.stderr
    assert "2 runs, global instability" in result.stdout
    V, F = meshes.load_mesh(torus_file)
    import thickness

    expected = (thickness.robust(V, F, seed=5, n_tilde=3000)
                + thickness.robust(V, F, seed=6, n_tilde=3000)) / 2
    np.testing.assert_allclose(np.load(out), expected, rtol=1e-12)


@pytest.mark.parametrize(
    "options, parameters",
    [
        (["--normals", "vertex"], {"normals": "vertex"}),
        (["--normals", "vertex", "--vertex-weighting", "area", "--no-queries-in-cloud"],
         {"normals": "vertex", "vertex_weighting": "area", "queries_in_cloud": False}),
    ],
)
def test_normal_and_cloud_options_reach_t(torus_file, tmp_path, options, parameters):
    out = tmp_path / "t.npy"
    result = _thickness(torus_file, "--method", "t", "--out", out, *options, *FAST)
    assert result.returncode == 0, result.stderr
    V, F = meshes.load_mesh(torus_file)
    import thickness

    expected = thickness.robust(V, F, seed=0, n_tilde=3000, **parameters)
    np.testing.assert_array_equal(np.load(out), expected)
    assert not np.array_equal(expected, thickness.robust(V, F, seed=0, n_tilde=3000))


def test_a_shared_mesh(shared_meshes, tmp_path):
    result = _thickness(shared_meshes / "angle_block.stl", "--method", "sdf", "--out",
                        tmp_path / "v.npy")
    assert result.returncode == 0, result.stderr
    assert np.load(tmp_path / "v.npy").shape == (704,)


@pytest.mark.parametrize(
    "content, args, message",
    [
        (None, [], "no such file"),
        ("", [], "the file is empty"),
        ("this is not a mesh", [], "cannot read it as a mesh"),
        ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", [], "face index outside"),
        ("mesh", ["--out", "x.txt"], "--out must end in .npy or .csv"),
        ("mesh", ["--colored", "x.obj"], "--colored must end in .ply"),
        ("mesh", ["--view", "x.png"], "--view must end in .html"),
        ("mesh", ["--view", "x.html", "--view-max-facets", "5"], "--view-max-facets must be at least 100"),
        ("mesh", ["--runs", "0"], "--runs must be at least 1"),
        ("mesh", ["--k", "0", "--method", "t"], "k must be"),
        ("mesh", ["--normals", "x"], "--normals must be 'facet' or 'vertex', got 'x'"),
        ("mesh", ["--vertex-weighting", "cot", "--method", "sdf"],
         "--vertex-weighting must be 'angle' or 'area', got 'cot'"),
    ],
)
def test_bad_input_exits_2_with_one_line(torus_file, tmp_path, content, args, message):
    path = tmp_path / "input.off"
    if content == "mesh":
        path = torus_file
    elif content is not None:
        path.write_text(content)
    result = _thickness(path, *args, *FAST)
    assert result.returncode == 2
    assert len(result.stderr.strip().splitlines()) == 1, result.stderr
    assert result.stderr.startswith("thickness: error:") and message in result.stderr
    assert "Traceback" not in result.stderr
    assert not (tmp_path / "x.txt").exists()


def test_every_estimator_by_name_and_a_deterministic_one_computed_once(torus_file, tmp_path):
    out = tmp_path / "all.csv"
    done = _thickness(torus_file, "--method", "libigl_sdf,inscribed_sphere", "--runs", "3",
                      "--out", out)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[0].startswith("libigl_sdf: 480 facets  43200 rays")  # 3 runs of 30 rays
    assert lines[1].startswith("inscribed_sphere: 480 facets  480 rays")  # one run, one ray each
    assert "global instability 0 by construction (deterministic: computed once)" in lines[1]
    table = np.genfromtxt(out, delimiter=",", names=True)
    assert table.dtype.names == ("libigl_sdf", "inscribed_sphere") and len(table) == 480
    bad = _thickness(torus_file, "--method", "sdf,tt")
    assert bad.returncode == 2
    assert bad.stderr.strip() == ("thickness: error: --method: unknown estimator 'tt': choose "
                                  "among sdf, t, libigl_sdf, inscribed_sphere, cgal_sdf, "
                                  "trimesh_ray, meshlab_sdf, local_thickness, both or all")
