"""Mirrored ellipsoid-grid cells: (lambda, mu, 1) is (mu, lambda, 1) turned 90 degrees about z.

The workflow computes one cell of each such pair and gives the other its twin's values
(``ellipsoid_grid.mirror``). That is exact only if the two meshes are congruent facet for
facet: these tests build both, turn one, and find the vertex and facet permutations.
"""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from scipy.spatial import cKDTree

from analytic import ellipsoid, facet_truth
from analytic.mesh_catalog import grid_mirror_is_exact, mesh_catalog
from metrics.accuracy_table import accuracy_table
from metrics.instability_table import instability_table

REPO = Path(__file__).resolve().parents[1]
QUARTER_TURN = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # about z


def quarter_turn_permutations(lam, mu, n_lon, n_lat):
    """Vertex and facet permutations taking the turned (lam, mu, 1) mesh onto (mu, lam, 1).

    Returns ``(vertex, facet, distance)``: vertex ``i`` of the turned mesh is vertex
    ``vertex[i]`` of the twin, up to ``distance`` (the largest gap); facet ``f`` of the
    turned mesh is facet ``facet[f]`` of the twin, same corners in the same cyclic order
    (same orientation), or ``facet`` is None when some facet has no counterpart.
    """
    V1, F1 = ellipsoid(lam, mu, 1.0, n_lon=n_lon, n_lat=n_lat)
    V2, F2 = ellipsoid(mu, lam, 1.0, n_lon=n_lon, n_lat=n_lat)
    distance, vertex = cKDTree(V2).query(V1 @ QUARTER_TURN.T)

    def cyclic(face):  # the same triangle with the same orientation has one key
        k = int(np.argmin(face))
        return tuple(np.roll(face, -k))

    index = {cyclic(face): f for f, face in enumerate(F2)}
    facet = np.array([index.get(cyclic(vertex[face]), -1) for face in F1])
    return vertex, (None if (facet < 0).any() else facet), float(distance.max())


@pytest.mark.parametrize("lam, mu, n_lon, n_lat", [
    (0.2, 1.0, 100, 100),  # the paper's grid resolution (19,800 facets): ellipsoid_0.2_1 / plate
    (0.5, 0.8, 100, 100),  # general and ellipsoid_0.8_0.5
    (0.3, 0.9, 40, 40),    # the smoke profile's resolution
    (0.4, 0.7, 12, 7),
])
def test_a_quarter_turn_maps_a_grid_ellipsoid_onto_its_twin_facet_for_facet(lam, mu, n_lon, n_lat):
    assert grid_mirror_is_exact({"n_lon": n_lon, "n_lat": n_lat})
    vertex, facet, distance = quarter_turn_permutations(lam, mu, n_lon, n_lat)
    V1, F1 = ellipsoid(lam, mu, 1.0, n_lon=n_lon, n_lat=n_lat)
    V2, F2 = ellipsoid(mu, lam, 1.0, n_lon=n_lon, n_lat=n_lat)
    assert distance < 1e-14  # the vertex sets coincide (to rounding of sin and cos)
    assert np.array_equal(np.sort(vertex), np.arange(len(V2)))  # a permutation
    assert facet is not None and np.array_equal(np.sort(facet), np.arange(len(F2)))
    assert np.array_equal(F2[facet], vertex[F1])  # corner for corner, orientation kept
    # it is the quarter of a turn of longitudes: ring vertex j goes to j + n_lon / 4
    ring = np.arange(1, len(V1) - 1)
    shifted = 1 + ((ring - 1) // n_lon) * n_lon + ((ring - 1) % n_lon + n_lon // 4) % n_lon
    assert np.array_equal(vertex[ring], shifted)
    # so the exact thickness, hence the accuracy (a mean over facets), is the twin's
    g1 = facet_truth("ellipsoid", V1, F1, a=lam, b=mu, c=1.0)
    g2 = facet_truth("ellipsoid", V2, F2, a=mu, b=lam, c=1.0)
    np.testing.assert_allclose(g2[facet], g1, rtol=1e-9)


@pytest.mark.parametrize("n_lon", [30, 42, 7])
def test_without_n_lon_a_multiple_of_4_the_turned_mesh_is_another_mesh(n_lon):
    assert not grid_mirror_is_exact({"n_lon": n_lon})
    _, facet, distance = quarter_turn_permutations(0.3, 0.9, n_lon, 20)
    assert distance > 1e-3 and facet is None


def test_the_default_n_lon_is_the_builders():
    assert grid_mirror_is_exact({})  # ellipsoid's n_lon defaults to 100


def _config(*names):
    """The merged config of ``config/NAME.yaml`` files, dictionaries merged key by key."""
    config = {}
    for name in names:
        for key, value in yaml.safe_load((REPO / "config" / f"{name}.yaml").read_text()).items():
            if isinstance(value, dict) and isinstance(config.get(key), dict):
                value = {**config[key], **value}
            config[key] = value
    return config


def test_the_paper_grid_computes_45_cells_and_mirrors_36_the_named_meshes_computed():
    config = _config("config")
    catalog = mesh_catalog(config, REPO)
    grid = {name: e for name, e in catalog.items() if e.get("grid")}
    mirrored = {name: e["mirror_of"] for name, e in grid.items() if e["mirror_of"]}
    assert len(grid) == 81 and len(mirrored) == 36 and len(grid) - len(mirrored) == 45
    for name, twin in mirrored.items():
        assert catalog[twin]["grid"] == tuple(reversed(catalog[name]["grid"]))
        assert not catalog[twin]["mirror_of"]
    # named (benchmark) meshes keep their own runs; the plate's twin is mirrored from it
    assert not any(catalog[m]["mirror_of"] for m in ("cigar", "plate", "general"))
    assert mirrored["ellipsoid_0.2_1"] == "plate"
    assert mirrored["ellipsoid_0.8_0.5"] == "general"
    assert all(grid[m]["grid"][0] > grid[m]["grid"][1] for m in mirrored if m != "ellipsoid_0.2_1")
    assert "ellipsoid_1_0.2" not in catalog  # the plate is that cell


def test_the_smoke_profile_mirrors_one_cell_from_the_plate():
    catalog = mesh_catalog(_config("config", "smoke"), REPO)
    assert {m: e["mirror_of"] for m, e in catalog.items() if e.get("mirror_of")} == {
        "ellipsoid_0.2_1": "plate"}


@pytest.mark.parametrize("change", [
    {"mirror": False},
    {"resolution": {"n_lon": 30, "n_lat": 30}},  # a quarter turn is 7.5 longitudes
])
def test_no_mirror_when_switched_off_or_inexact(change):
    config = {"ellipsoid_grid": {"lambda": [0.2, 0.5], "mu": [0.2, 0.5], **change}}
    catalog = mesh_catalog(config, REPO)
    assert len(catalog) == 4 and not any(e["mirror_of"] for e in catalog.values())


def test_a_cell_the_config_uses_by_name_is_computed():
    grid = {"lambda": [0.2, 0.5], "mu": [0.2, 0.5]}
    assert mesh_catalog({"ellipsoid_grid": grid}, REPO)["ellipsoid_0.5_0.2"]["mirror_of"] \
        == "ellipsoid_0.2_0.5"
    config = {"ellipsoid_grid": grid, "benchmark_meshes": ["ellipsoid_0.5_0.2"]}
    catalog = mesh_catalog(config, REPO)
    assert catalog["ellipsoid_0.2_0.5"]["mirror_of"] == "ellipsoid_0.5_0.2"
    assert catalog["ellipsoid_0.5_0.2"]["mirror_of"] is None
    config = {"ellipsoid_grid": grid, "figures": {"instability_mesh": "ellipsoid_0.5_0.2",
                                                  "closeup": {"noise": "ellipsoid_0.2_0.5"}}}
    assert not any(e["mirror_of"] for e in mesh_catalog(config, REPO).values())


def test_a_cell_without_a_twin_in_the_grid_is_computed():
    catalog = mesh_catalog({"ellipsoid_grid": {"lambda": [0.2, 0.5], "mu": [0.2, 0.9]}}, REPO)
    assert not any(e["mirror_of"] for e in catalog.values())


def test_a_mirrored_row_carries_its_twins_values_and_names_it(tmp_path):
    rng = np.random.default_rng(0)
    np.save(tmp_path / "runs.npy", 1.0 + 0.01 * rng.random((3, 50)))
    np.save(tmp_path / "truth.npy", np.ones(50))
    runs, truth = str(tmp_path / "runs.npy"), str(tmp_path / "truth.npy")
    rows = [{"mesh": "a", "method": "t", "runs": runs, "truth": truth, "mirror_of": ""},
            {"mesh": "b", "method": "t", "runs": runs, "truth": truth, "mirror_of": "a"}]
    accuracy_table(rows, tmp_path / "accuracy.csv")
    rows = [{**r, "distortion": "none", "level": ""} for r in rows]
    instability_table(rows, tmp_path / "instability.csv")
    for name in ("accuracy", "instability"):
        table = pd.read_csv(tmp_path / f"{name}.csv").set_index("mesh")
        assert table.loc["a", "value"] == table.loc["b", "value"]
        assert pd.isna(table.loc["a", "mirror_of"]) and table.loc["b", "mirror_of"] == "a"
