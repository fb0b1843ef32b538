"""The benchmark: its bare-Embree replay, the scan meshes, the memory measurement."""

import numpy as np
import pytest
import trimesh

import analytic
from thickness import robust, sdf
from thickness.bench import scan
from thickness.bench.__main__ import bare_seconds, main
from thickness.bench.peak_memory import peak_memory


def test_the_replay_casts_every_ray_the_estimator_cast():
    V, F = analytic.torus(n_u=30, n_v=20)
    for estimator, parameters in ((robust, {"n_tilde": 5e3}), (sdf, {})):
        _, info = estimator(V, F, seed=1, return_info=True, **parameters)
        rays, seconds = bare_seconds(V, F, estimator, 2, seed=1, **parameters)
        assert rays == info["rays"] > 0 and seconds > 0


def test_the_peak_memory_of_a_call_counts_what_it_allocated():
    size = 200 * 2**20
    _, peak = peak_memory(lambda: np.ones(size // 8).sum())
    assert 0.95 * size <= peak < 2 * size  # the array, give or take a few pages
    _, small = peak_memory(lambda: sum(range(1000)))
    assert small < 20 * 2**20


def test_the_scan_levels_split_every_facet_into_four(shared_meshes):
    V0, F0 = scan.subdivided_armadillo(0, shared=shared_meshes)
    V1, F1 = scan.subdivided_armadillo(1, shared=shared_meshes)
    assert (len(F0), len(F1)) == (29_170, 116_680)
    np.testing.assert_allclose(V1.min(axis=0), V0.min(axis=0))  # midpoints: same extent
    assert scan.bare_embreex_rate(V0, F0, threads=2) > 0


def test_a_split_armadillo_has_frequency_squared_facets_and_the_same_surface(shared_meshes):
    V0, F0 = scan.subdivided_armadillo(0, shared=shared_meshes)
    V3, F3 = scan.subdivided_armadillo(0, 3, shared=shared_meshes)
    assert len(F3) == 9 * 29_170
    area = [trimesh.Trimesh(V, F, process=False).area for V, F in ((V0, F0), (V3, F3))]
    np.testing.assert_allclose(area[1], area[0], rtol=1e-12)


def test_a_scan_row_is_measured_in_a_fresh_process(shared_meshes):
    row = scan.measure_in_child(0, "sdf", 2)
    assert row["facets"] == 29_170 and row["order"] == "Morton" and row["k"] is None
    assert row["rays"] >= 29_170 * 31 and row["peak_bytes"] > 0
    assert "29,170 sdf" in scan.format_row(row)


def test_a_split_frequency_below_one_is_refused_in_one_line(capsys):
    from thickness.bench.__main__ import main

    with pytest.raises(SystemExit) as exit_:
        main(["--split", "0"])
    assert exit_.value.code == 2 and "--split frequencies >= 1" in capsys.readouterr().err


def test_a_mesh_file_that_is_not_there_is_refused_in_one_line(capsys, tmp_path):
    with pytest.raises(SystemExit) as stop:
        main(["--mesh", str(tmp_path / "nothing.obj")])
    assert stop.value.code == 2
    assert capsys.readouterr().err.strip().splitlines()[-1].endswith(
        f"no mesh file {tmp_path / 'nothing.obj'}: give paths to existing mesh files")


def test_a_mesh_file_is_timed_against_bare_embree_in_units(capsys, tmp_path):
    from meshes.write_ply import write_ply

    write_ply(tmp_path / "sphere.ply", *analytic.sphere(1.0, 12, 10))
    main(["--mesh", str(tmp_path / "sphere.ply"), "--threads", "1", "--only", "t"])
    rows = [line.split() for line in capsys.readouterr().out.splitlines()
            if line.startswith("sphere")]
    assert len(rows) == 1 and rows[0][2] == "t"  # --only t: no other estimator
    in_embree, units = float(rows[0][-3].rstrip("%")) / 100, float(rows[0][-2])
    assert units > 1 and units * in_embree == pytest.approx(1, rel=0.02)
    assert float(rows[0][-1]) > 0  # and in units of bare embreex's random first hits


def test_bare_embreex_casts_as_many_rays_as_asked_from_a_small_mesh(monkeypatch):
    import embreex.rtcore_scene

    cast = []

    class CountingScene(embreex.rtcore_scene.EmbreeScene):
        def run(self, origins, directions):
            cast.append(len(origins))
            return super().run(origins, directions)

    monkeypatch.setattr(embreex.rtcore_scene, "EmbreeScene", CountingScene)
    V, F = analytic.sphere(1.0, 12, 10)
    assert scan.bare_embreex_rate(V, F, threads=2, count=5 * len(F)) > 0
    assert sum(cast) == 5 * len(F)  # drawn with replacement: more rays than facets
    cast.clear()
    scan.bare_embreex_rate(V, F, threads=1)
    assert cast == [len(F)]  # one per facet, at most


def test_a_program_started_from_a_large_process_reports_its_own_peak(tmp_path):
    import subprocess
    import sys

    ballast = np.ones(400 * 2**20 // 8)  # 400 MB in this process, the parent
    ballast[::512] = 2.0
    child = "from thickness.bench.peak_memory import process_peak_bytes; print(process_peak_bytes())"
    out = subprocess.run([sys.executable, "-c", child], capture_output=True, text=True,
                         check=True).stdout
    assert 1 * 2**20 < int(out) < 200 * 2**20  # the child's own, not the parent's 400 MB
    del ballast


def test_the_walk_rate_is_timed_on_ts_own_cloud():
    from thickness.bench.walk_rate import walk_nanoseconds
    from thickness.estimators.t.robust import robust

    V, F = analytic.sphere(1.0, 12, 10)
    _, info = robust(V, F, seed=0, n_tilde=2000, return_info=True)
    nanoseconds, k, points = walk_nanoseconds(V, F, seed=0, repeats=1, n_tilde=2000)
    assert (k, points) == (info["k"], info["points"]) and nanoseconds > 0


def test_the_walk_rates_print_a_row_per_mesh(capsys, tmp_path, monkeypatch):
    from meshes.write_ply import write_ply
    from thickness.bench import walk_rate

    write_ply(tmp_path / "ball.ply", *analytic.sphere(1.0, 12, 10))
    monkeypatch.setattr(walk_rate, "walk_nanoseconds", lambda V, F, seed: (61.25, 7, 900))
    main(["--walk", "--mesh", str(tmp_path / "ball.ply")])
    rows = [line.split() for line in capsys.readouterr().out.splitlines()]
    assert rows[0][-3:] == ["ns", "per", "neighbour"] and rows[1] == ["ball", "216", "7", "900",
                                                                       "61.2"]
