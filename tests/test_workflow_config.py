"""The workflow's config is checked before any job: a wrong key or value stops it, named."""

import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture
def dry_run(tmp_path, warm_workflow_caches):
    """``dry_run(text, *extra)``: ``snakemake -n`` in ``tmp_path`` with ``text`` as its config."""
    warm_workflow_caches(tmp_path)

    def run(text, *extra):
        return _dry_run(tmp_path, text, *extra)

    return run


def _dry_run(tmp_path, text, *extra):
    config = tmp_path / "config.yaml"
    config.write_text(text)
    return subprocess.run(
        [sys.executable, "-m", "snakemake", "-s", str(REPO / "Snakefile"), "--directory",
         str(tmp_path), "-n", *extra, "--configfile", str(config)],
        capture_output=True, text=True, check=False)


@pytest.mark.parametrize("text, named", [
    ("qq: 3\n", "'qq' was unexpected"),
    ("q: four\n", "key q:"),
    ("q: 1\n", "key q:"),
    ("t: {rayz: 5}\n", "key t:"),
    ("methods: [sdf, tt]\n", "key methods: unknown method 'tt'"),
    ("variants: {t_x: {base: t, parameters: {normals: vertx}}}\n",
     "key variants.t_x.parameters.normals:"),
    ("variants: {t_x: {base: t, parameters: {rayz: 3}}}\n", "key variants.t_x.parameters"),
    ("variants: {t: {base: t}}\n", "key variants.t: 't' is an estimator's name"),
    ("variants: {t_x: {base: tt}}\n", "key variants.t_x.base: unknown estimator 'tt'"),
    ("ablation: {variants: [t_nope]}\n", "key ablation.variants: unknown method 't_nope'"),
    ("ablation: {distortions: {blur: [1]}}\n", "ablation.distortions.blur"),
    ("robustness_seeds: same\n", "key robustness_seeds:"),
    ("mesh_families: {organic: [sphere]}\n", "mesh_families.organic"),
    ("distortions: {noise: {levels: [0.1], level: 3}}\n", "key distortions.noise:"),
    ("distortions: {nois: {levels: [0.1]}}\n", "distortions.nois"),
    ("benchmark_meshes: [sphere, spheer]\n", "benchmark_meshes"),
    ("analytic: {sphere: {shape: sphere, params: {radius: 1.0, r: 2.0}}}\n",
     "analytic.sphere.params"),
    ("figures: {closeup_mesh: nowhere}\n", "figures.closeup_mesh"),
])
def test_a_wrong_key_or_value_stops_the_run_naming_it(dry_run, text, named):
    done = dry_run(text)
    assert done.returncode != 0
    assert named in done.stderr, done.stderr[-2000:]
    assert "config error" in done.stderr
    assert "Job stats" not in done.stdout + done.stderr  # stopped before building any job


def test_the_default_config_is_valid_and_builds_the_paper_scale_dag(dry_run):
    done = dry_run("{}\n", "--quiet", "rules")
    assert done.returncode == 0, done.stderr[-2000:]
    out = done.stdout + done.stderr
    counts = {line.split()[0]: int(line.split()[1]) for line in out.splitlines()
              if len(line.split()) == 2 and line.split()[1].isdigit()}
    # sphere, torus, the articulated figure and 45 of the 81 ellipsoids (3 of them named):
    # the other 36 are mirrored
    assert counts["analytic_mesh"] == 3 + 45
    assert counts["analytic_parts"] == 1
    # the 8 estimators (delta_SDF, t, libigl's SDF, the inscribed sphere, CGAL's SDF, trimesh's
    # ray, MeshLab's SDF, the voxel local thickness) on every mesh, and the ablation's seven
    # variants (two of t, one of delta_SDF, two resolutions of the local thickness, two cones of
    # MeshLab's SDF) on the sphere, the torus, the 9 cells of the grid's diagonal and the other
    # three benchmark meshes (plate, general, figure)
    methods, variants = 8, 7
    assert counts["estimate_reference"] == methods * (3 + 45) + variants * 14
    # floors of the estimators and the variants on the 6 benchmark meshes
    assert counts["estimate_floor"] == (methods + variants) * 6
    # the variants on 4 ablation levels of 6 meshes, less the sphere's 5% simplification
    assert counts["estimate_distorted"] == methods * counts["distort"] + variants * (4 * 6 - 1)
    # Figure 5's four k on the figure
    assert counts["estimate_k_sweep"] == 4
    # every method on the 6 benchmark meshes' references, their smoothing (6 levels) and
    # simplification levels (6, less the 3 pruned), the figure's 37 other distortions but
    # its 6 triangle soups (no shared edge to segment along) and its 3% noise of Figure 17
    assert counts["segment_reference"] == methods * 6
    assert counts["segment_distorted"] == methods * (6 * 6 + 6 * 6 - 3 + (37 - 12 - 6) + 1)
    # simplification of the sphere (1,740 facets) to 5% and 1%, and of the torus to 1%
    assert "skipping simplification at 0.05 on sphere" in out
    assert "skipping simplification at 0.01 on torus" in out
    assert "skipping simplification at 0.01 on cigar" not in out


@pytest.mark.parametrize("grid, meshes, note", [
    # the sphere, the torus, the articulated figure and every cell computed
    ("{mirror: false}", 3 + 81, False),
    # a quarter turn is 7.5 longitudes: no mirror, and the named ellipsoids (n_lon 100) are
    # no longer grid cells
    ("{resolution: {n_lon: 30, n_lat: 30}}", 3 + 3 + 81, True),
])
def test_the_whole_grid_is_computed_when_mirroring_is_off_or_inexact(dry_run, grid, meshes,
                                                                      note):
    done = dry_run(f"ellipsoid_grid: {grid}\nablation: {{variants: []}}\n", "--quiet",
                   "rules")
    assert done.returncode == 0, done.stderr[-2000:]
    assert ("not mirroring the ellipsoid grid" in done.stderr) == note
    counts = {line.split()[0]: int(line.split()[1]) for line in done.stdout.splitlines()
              if len(line.split()) == 2 and line.split()[1].isdigit()}
    assert counts["estimate_reference"] == 8 * meshes  # the 8 estimators of config.yaml


def test_a_run_of_t_alone_still_runs_the_ablations_delta_sdf(dry_run):
    done = dry_run("methods: [t]\n", "--quiet", "rules")
    assert done.returncode == 0, done.stderr[-2000:]
