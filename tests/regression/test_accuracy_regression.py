"""Accuracy regression: the smoke profile's global figures against a committed baseline.

The baseline is ``test_accuracy_regression/smoke_global_figures.csv`` (one row per mesh,
distortion and level of the smoke profile, one column per metric and method). When an
estimator, a distortion or a metric changes on purpose, regenerate it and commit it with
the change:

    python -m pytest tests/regression --force-regen

The tables are computed in a scratch folder, unless ``THICKNESS_SMOKE_RUN`` names a folder
where the smoke profile already ran (``.ci/run`` runs it whole just before the tests).

Tolerances (per column, in TOLERANCES). On one machine the seeded runs are identical from
run to run; between CPUs they can differ only through floating point: Embree traverses in
float32 with kernels that depend on the SIMD width, and numpy may take SVML's sin/cos on
AVX-512. To size that, every mesh of the smoke profile was moved by 1e-9 relative (one
float32 ulp on some coordinates) and the tables recomputed: t moved by at most 4e-6
(accuracy), 3e-5 (instability) and 1.3e-3 (robustness, on the remeshing, whose
re-tessellation amplifies it); delta_SDF moved by 1e-8 on most meshes but by 0.8%
(accuracy), 3.3% (instability) and 0.75% (robustness) on the torus and the remeshed
sphere, where grazing rays flip between hitting and missing; alpha~ by 2e-9. The
tolerances are those maxima times 3 to 10. A real change trips them: 31 rays instead of
30 for delta_SDF fails 26 cells (instability and robustness of delta_SDF), tau = 0.75
instead of 0.8 for t fails 32 cells (accuracy, instability and robustness of t), while
the perturbed run passes every cell.
"""

import importlib.metadata
import json
import os
from pathlib import Path

import pandas as pd
import pytest

from analytic import articulated_figure
from meshes.mesh_fingerprint import mesh_fingerprint
from thickness import estimators

from .smoke import TABLES, global_figures, run_smoke_tables

#: The articulated figure's mesh at the default and at the smoke profile's arguments, as the
#: baseline was computed on it; regenerated with the baseline (``--force-regen``).
FIGURE_FINGERPRINTS = Path(__file__).with_suffix("") / "figure_fingerprints.json"
FIGURE_ARGUMENTS = {"default": {}, "smoke": {"n_torso": 36, "n_tail": 8, "iterations": 5}}
#: The libraries that build the figure: its union (manifold3d) and its remeshing (pymeshlab).
FIGURE_LIBRARIES = ("manifold3d", "pymeshlab")

#: Relative tolerances per column, from the perturbation study in the module docstring.
TOLERANCES = {
    "accuracy_t": {"rtol": 2e-4, "atol": 1e-9},
    "accuracy_sdf": {"rtol": 2.5e-2, "atol": 1e-9},
    "instability_t": {"rtol": 1e-3, "atol": 1e-9},
    "instability_sdf": {"rtol": 1e-1, "atol": 1e-9},
    "robustness_t": {"rtol": 1e-2, "atol": 1e-7},
    "robustness_sdf": {"rtol": 3e-2, "atol": 1e-7},
    # The ablation's variants of t (their robustness, floor and accuracy rows): as t's
    # robustness, the loosest of t's tolerances.
    "ablation_t_vertex_normals": {"rtol": 1e-2, "atol": 1e-7},
    "ablation_t_no_queries": {"rtol": 1e-2, "atol": 1e-7},
    # |alpha~ - alpha| / alpha is zero up to rounding: compare in absolute terms.
    "scaling_t": {"rtol": 0.0, "atol": 1e-6},
    "scaling_sdf": {"rtol": 0.0, "atol": 1e-6},
}
# The other estimators were not perturbed as above; each takes the tolerances of the one it
# resembles in how float32 rays can move it: libigl's SDF and the ablation's delta_SDF with
# CGAL's sampling cast cones of rays as delta_SDF does (grazing hits flip), the inscribed
# sphere shrinks from one ray to a converged ball as t converges, and CGAL computes in double
# precision with no float32 ray at all.
for _metric in ("accuracy", "instability", "robustness", "scaling"):
    TOLERANCES[f"{_metric}_libigl_sdf"] = TOLERANCES[f"{_metric}_sdf"]
    TOLERANCES[f"{_metric}_inscribed_sphere"] = TOLERANCES[f"{_metric}_t"]
    TOLERANCES[f"{_metric}_cgal_sdf"] = {"rtol": 1e-6, "atol": 1e-9}
TOLERANCES["ablation_sdf_cgal_sampling"] = TOLERANCES["robustness_sdf"]
# trimesh's ray is one float32 Embree ray along the normal, as t's last hit is; MeshLab's SDF
# averages a cone of float32 rays, as delta_SDF does; the voxel local thickness thresholds
# double-precision winding numbers, where a voxel centre on the surface can flip, as t's
# robust distance can move with one point.
for _metric in ("accuracy", "instability", "robustness", "scaling"):
    TOLERANCES[f"{_metric}_trimesh_ray"] = TOLERANCES[f"{_metric}_t"]
    TOLERANCES[f"{_metric}_meshlab_sdf"] = TOLERANCES[f"{_metric}_sdf"]
    TOLERANCES[f"{_metric}_local_thickness"] = TOLERANCES[f"{_metric}_t"]
TOLERANCES["ablation_local_thickness_32"] = TOLERANCES["robustness_t"]
TOLERANCES["ablation_meshlab_sdf_cone_30"] = TOLERANCES["robustness_sdf"]
TOLERANCES["ablation_meshlab_sdf_cone_120"] = TOLERANCES["robustness_sdf"]


def _libraries():
    return {name: importlib.metadata.version(name) for name in FIGURE_LIBRARIES}


def _check_figures(force_regen):
    """Fail with one line naming the libraries when the figure is not the baseline's mesh.

    The figure is a manifold3d union remeshed by pymeshlab: a new version of either
    triangulates it differently (manifold3d 4.0.0 gives 22,596 facets at the default
    arguments where 3.5.4 gives 22,490), and every figure row of the baseline moves. That is
    a change of environment, not of our code, and this says so before any number is compared.
    """
    found = {name: mesh_fingerprint(*articulated_figure(**arguments))
             for name, arguments in FIGURE_ARGUMENTS.items()}
    if force_regen:
        FIGURE_FINGERPRINTS.write_text(json.dumps(
            {"figures": found, "libraries": _libraries()}, indent=1) + "\n")
        return
    expected = json.loads(FIGURE_FINGERPRINTS.read_text())
    for name, arguments in FIGURE_ARGUMENTS.items():
        have, want = found[name], expected["figures"][name]
        if have != want:
            then = ", ".join(f"{k} {v}" for k, v in expected["libraries"].items())
            here = ", ".join(f"{k} {v}" for k, v in _libraries().items())
            pytest.fail(
                f"the articulated figure at {name} arguments {arguments} is not the mesh the "
                f"baseline was computed on ({have['facets']} facets, hash {have['sha256']} "
                f"here under {here}; {want['facets']} facets, hash {want['sha256']} under "
                f"{then}): install the lock (`uv sync --locked --extra test`), or, moving the "
                "lock on purpose, regenerate the baseline (`.ci/refresh-lock --regen`)",
                pytrace=False)


def test_the_articulated_figure_is_the_mesh_of_the_baseline(request):
    _check_figures(request.config.getoption("force_regen"))


def test_a_figure_built_by_other_libraries_fails_with_one_line_naming_them(tmp_path, monkeypatch):
    recorded = json.loads(FIGURE_FINGERPRINTS.read_text())
    # as the committed fingerprints would read had manifold3d 4.0.0 made them
    recorded["figures"]["default"] = {"facets": 22596, "vertices": 11300, "sha256": "0" * 16}
    recorded["libraries"]["manifold3d"] = "4.0.0"
    other = tmp_path / "figure_fingerprints.json"
    other.write_text(json.dumps(recorded))
    monkeypatch.setitem(globals(), "FIGURE_FINGERPRINTS", other)
    with pytest.raises(pytest.fail.Exception) as failure:
        _check_figures(force_regen=False)
    message = str(failure.value)
    here = importlib.metadata.version("manifold3d")
    built = mesh_fingerprint(*articulated_figure())
    assert "\n" not in message and "at default arguments {}" in message
    assert f"({built['facets']} facets, hash {built['sha256']} here under manifold3d {here}" in message
    assert "22596 facets, hash 0000000000000000 under manifold3d 4.0.0" in message
    assert "uv sync --locked" in message


#: A folder where the smoke profile already ran (CI runs it whole before the tests, with the
#: same config and command): its tables are read instead of computed a second time.
SMOKE_RUN = "THICKNESS_SMOKE_RUN"


@pytest.fixture(scope="module")
def smoke_tables(tmp_path_factory):
    if os.environ.get(SMOKE_RUN):
        tables = Path(os.environ[SMOKE_RUN]) / "results" / "tables"
        missing = [name for name in TABLES if not (tables / f"{name}.csv").is_file()]
        if missing:
            pytest.fail(f"{SMOKE_RUN}={os.environ[SMOKE_RUN]} holds no smoke run: "
                        f"{', '.join(missing)} missing in {tables}", pytrace=False)
        return tables
    return run_smoke_tables(tmp_path_factory.mktemp("smoke"))


def test_smoke_global_figures(smoke_tables, dataframe_regression, request):
    # the cause first: a figure built by other libraries moves its rows, whatever our code does
    _check_figures(request.config.getoption("force_regen"))
    frame = global_figures(smoke_tables)
    assert len(frame) > 20, "the smoke profile lost its experiments"
    dataframe_regression.check(frame, basename="smoke_global_figures", tolerances=TOLERANCES)


def test_smoke_mirrored_grid_cells_carry_their_twins_values(smoke_tables):
    """The smoke grid mirrors ellipsoid (0.2, 1) from the plate (1, 0.2): same rows, same values."""
    for name in ("accuracy", "instability"):
        table = pd.read_csv(smoke_tables / f"{name}.csv")
        mirrored = table[table["mirror_of"].notna()]
        assert set(mirrored["mesh"]) == {"ellipsoid_0.2_1"}, name
        for _, row in mirrored.iterrows():
            twin = table[(table["mesh"] == row["mirror_of"]) & (table["method"] == row["method"])
                         & (table["distortion"] == row["distortion"])]
            assert len(twin) == 1 and twin["value"].iloc[0] == row["value"]


def test_smoke_seed_protocol(smoke_tables):
    """Distorted runs use seeds q..2q-1 (independent), scaling 0..q-1, floors q..2q-1."""
    runs = smoke_tables.parent / "runs"

    def seeds(path):
        return json.loads((runs / path).read_text())["seeds"]

    assert seeds("cigar/reference/t.json") == [0, 1]
    assert seeds("cigar/noise/0.01/t.json") == [2, 3]
    assert seeds("cigar/noise/0.01/sdf.json") == [2, 3]
    assert seeds("cigar/pose/90/t.json") == [2, 3]
    assert seeds("cigar/scaling/1000/t.json") == [0, 1]
    assert seeds("cigar/floor/t.json") == [2, 3]
    assert seeds("cigar/floor/t_vertex_normals.json") == [2, 3]
    robustness = pd.read_csv(smoke_tables / "robustness.csv")
    floor = robustness[robustness["distortion"] == "floor"]
    # the benchmark meshes, and the articulated figure (distorted by its skeletal poses)
    assert set(floor["mesh"]) == {"sphere", "cigar", "figure"}
    assert set(floor["method"]) == set(estimators.names())
    # a deterministic estimator's two seed sets give the same values: its floor is exactly 0
    fixed = floor["method"].map(estimators.deterministic)
    assert (floor.loc[~fixed, "value"] > 0).all() and (floor.loc[fixed, "value"] == 0).all()
    assert (robustness["seeds"] == "independent").all()
