import subprocess
import sys

import numpy as np
import pytest
import trimesh

import analytic
import meshes


def run(*args, cwd):
    return subprocess.run([sys.executable, "-m", "distortions", *map(str, args)], check=False,
                          cwd=cwd,
                          capture_output=True, text=True, timeout=120)


@pytest.fixture
def sphere_file(tmp_path):
    V, F = analytic.sphere()
    path = tmp_path / "sphere.ply"
    trimesh.Trimesh(V, F, process=False).export(path)
    return path


@pytest.mark.parametrize("suffix", [".ply", ".obj", ".off", ".stl"])
def test_written_soup_keeps_its_facets(suffix, sphere_file, tmp_path):
    out = tmp_path / f"soup{suffix}"
    result = run("soup", 0.3, sphere_file, out, cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert result.stdout.count("\n") == 1 and "1740 facets" in result.stdout
    V2, F2 = meshes.load_mesh(out)
    assert len(F2) == 1740 and len(V2) == 3 * 1740
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([sphere_file.name, out.name])


def test_seed_reaches_the_distortion(sphere_file, tmp_path):
    written = []
    for seed in (0, 0, 1):
        out = tmp_path / f"noise{len(written)}.ply"
        assert run("noise", 0.01, sphere_file, out, "--seed", seed, cwd=tmp_path).returncode == 0
        written.append(meshes.load_mesh(out)[0])
    assert np.array_equal(written[0], written[1]) and not np.allclose(written[0], written[2])


@pytest.mark.parametrize(
    "args, message",
    [
        (["noise", 0.01, "missing.obj", "out.ply"], "no such file"),
        (["noise", 0.01, "empty.obj", "out.ply"], "empty"),
        (["noise", 0.01, "garbage.ply", "out.ply"], "garbage.ply"),
        (["noise", "lots", "sphere.ply", "out.ply"], "not a number"),
        (["noise", -1, "sphere.ply", "out.ply"], ">= 0"),
        (["simplification", 0.01, "sphere.ply", "out.ply"], "fewer than 100"),
        (["blur", 1, "sphere.ply", "out.ply"], "unknown distortion 'blur'"),
        (["noise", 0.01, "sphere.ply", "out.xyz"], "unknown output format"),
        (["noise", 0.01, "sphere.ply", "sphere.ply/out.ply"], "sphere.ply"),
        (["noise", 0.01], "required"),
    ],
)
def test_bad_input_exits_2_with_one_line(args, message, sphere_file, tmp_path):
    (tmp_path / "empty.obj").touch()
    (tmp_path / "garbage.ply").write_bytes(b"ply\nthis is not a mesh\n\x00\x01")
    result = run(*args, cwd=tmp_path)
    assert result.returncode == 2
    assert result.stderr.startswith("distortions: error: ") and message in result.stderr
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr
    assert not (tmp_path / "out.ply").exists()
