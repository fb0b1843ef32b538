"""Accuracy regression: the smoke profile's global figures against a committed baseline.

The baseline is ``test_accuracy_regression/smoke_global_figures.csv`` (one row per mesh,
distortion and level of the smoke profile, one column per metric and method). When an
estimator, a distortion or a metric changes on purpose, regenerate it and commit it with
the change:

    python -m pytest tests/regression --force-regen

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

import json

import pandas as pd
import pytest

from .smoke import global_figures, run_smoke_tables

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


@pytest.fixture(scope="module")
def smoke_tables(tmp_path_factory):
    return run_smoke_tables(tmp_path_factory.mktemp("smoke"))


def test_smoke_global_figures(smoke_tables, dataframe_regression):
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
    assert set(floor["method"]) == {"sdf", "t"}
    assert (floor["value"] > 0).all() and (robustness["seeds"] == "independent").all()
