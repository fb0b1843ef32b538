"""Meshes given by URL and sha256: downloaded once from a loopback server, checked, cached;
a mismatch fails that mesh's jobs with one line naming the file and both sums."""

import functools
import hashlib
import http.server
import os
import subprocess
import sys
import threading
from pathlib import Path

import pytest
import trimesh

from analytic import make_shape
from meshes import mesh_source
from pipeline.software_environment import LOG_PREFIX

REPO = Path(__file__).resolve().parents[1]
#: A well-formed sha256 that no test file has.
WRONG = hashlib.sha256(b"not the file").hexdigest()


@pytest.fixture
def server(tmp_path):
    """An HTTP server on 127.0.0.1 serving ``tmp_path / "www"``; ``.requests`` lists the paths asked."""
    www = tmp_path / "www"
    www.mkdir()
    requests = []

    class Handler(http.server.SimpleHTTPRequestHandler):
        def do_GET(self):
            requests.append(self.path)
            super().do_GET()

        def log_message(self, *args):
            pass

    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0),
                                            functools.partial(Handler, directory=str(www)))
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    httpd.www, httpd.requests = www, requests
    httpd.url = f"http://127.0.0.1:{httpd.server_address[1]}"
    yield httpd
    httpd.shutdown()
    httpd.server_close()


def _sha256(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _snakemake(tmp_path, config_text, *targets):
    config = tmp_path / "c.yaml"
    config.write_text(config_text)
    return subprocess.run(
        [sys.executable, "-m", "snakemake", "-s", str(REPO / "Snakefile"), "--directory",
         str(tmp_path / "run"), "--cores", "1", "--keep-going", "--configfile", str(config),
         "--", *targets],
        capture_output=True, text=True, check=False)


def test_a_remote_mesh_is_downloaded_once_checked_and_cached(tmp_path, server, warm_workflow_caches):
    warm_workflow_caches(tmp_path / "run")
    V, F = make_shape("sphere", radius=1.0, n_lon=10, n_lat=8)
    trimesh.Trimesh(V, F, process=False).export(server.www / "ball.obj")
    trimesh.Trimesh(2 * V, F, process=False).export(server.www / "other.obj")
    good = _sha256(server.www / "ball.obj")
    config = (f"meshes:\n"
              f"  ball: {{url: {server.url}/ball.obj, sha256: {good}}}\n"
              f"  changed: {{url: {server.url}/other.obj, sha256: {WRONG}}}\n")
    done = _snakemake(tmp_path, config, "results/meshes/ball/reference.ply",
                      "results/meshes/changed/reference.ply")
    run = tmp_path / "run"
    assert done.returncode != 0  # the changed file failed its jobs, and only those
    assert (run / "results/meshes/ball/reference.ply").is_file()
    assert _sha256(run / f"results/downloads/{good}.obj") == good
    assert not (run / f"results/downloads/{WRONG}.obj").exists()
    log = (run / f"results/logs/downloads/{WRONG}.obj.log").read_text().strip().splitlines()
    actual = _sha256(server.www / "other.obj")
    assert log[-1] == (f"error: {server.url}/other.obj: the download has sha256 {actual}, the "
                       f"config expects {WRONG}: the file changed at its source, or the "
                       "config's sha256 is wrong")
    assert server.requests.count("/ball.obj") == 1
    assert server.requests.count("/other.obj") == 3  # the rule retries a failed download twice
    # cached: with the server gone, a new job on the mesh needs no download
    server.shutdown()
    done = _snakemake(tmp_path, config, "results/meshes/ball/reference.ply",
                      "results/runs/ball/reference/sdf.npy")
    assert done.returncode == 0, done.stderr[-2000:]
    assert "download_mesh" not in done.stderr


def test_a_local_copy_is_used_when_present_and_checked_the_same_way(tmp_path, warm_workflow_caches):
    warm_workflow_caches(tmp_path / "run")
    V, F = make_shape("sphere", radius=1.0, n_lon=10, n_lat=8)
    trimesh.Trimesh(V, F, process=False).export(tmp_path / "ball.obj")
    good = _sha256(tmp_path / "ball.obj")
    unreachable = "http://127.0.0.1:9/ball.obj"  # the discard port: nothing answers
    config = (f"meshes:\n"
              f"  ball: {{url: {unreachable}, sha256: {good}, local: {tmp_path / 'ball.obj'}}}\n"
              f"  wrong: {{url: {unreachable}, sha256: {WRONG}, local: {tmp_path / 'ball.obj'}}}\n")
    done = _snakemake(tmp_path, config, "results/meshes/ball/reference.ply",
                      "results/meshes/wrong/reference.ply")
    assert done.returncode != 0
    run = tmp_path / "run"
    assert (run / "results/meshes/ball/reference.ply").is_file()
    assert not (run / "results/downloads").exists()
    log = (run / "results/logs/meshes/wrong.log").read_text().strip().splitlines()
    shown = os.path.relpath(tmp_path / "ball.obj", run)
    assert log[0].startswith(LOG_PREFIX)
    assert log[1:] == [(f"error: {shown} has sha256 {good}, the config expects {WRONG}: replace "
                    "the file or correct the config's sha256")]


@pytest.mark.parametrize("given, message", [
    ({"url": "http://x/m.obj", "sha256": "abc"}, r"meshes\.m\.sha256: 'abc' is not a sha256"),
    ({"url": "ftp://x/m.obj", "sha256": "a" * 64}, r"meshes\.m\.url: 'ftp://x/m.obj' is not an http"),
    ({"url": "http://x/mesh", "sha256": "a" * 64}, r"meshes\.m\.url: 'http://x/mesh' has no file extension"),
])
def test_a_bad_remote_entry_names_its_key(given, message):
    with pytest.raises(ValueError, match=message):
        mesh_source(given, "meshes.m", REPO)


def test_an_absent_local_copy_means_a_download_named_by_the_sha256(tmp_path):
    source = mesh_source({"url": "https://example.org/a/Fish.OBJ", "sha256": "B" * 64,
                          "local": str(tmp_path / "none.obj")}, "meshes.fish", tmp_path)
    assert source == {"file": f"results/downloads/{'b' * 64}.obj", "url": "https://example.org/a/Fish.OBJ",
                      "sha256": "b" * 64, "download": "https://example.org/a/Fish.OBJ"}
