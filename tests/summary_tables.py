"""The synthetic table set of the summary-table tests, with its expected rows known by hand.

Analytic meshes, organic meshes standing for the paper's articulated ones, the U part (the
paper's own mechanical mesh), another mechanical mesh and an unclassified one. Every table
also holds rows of a named variant (``t_vertex_normals``) with absurd values, and
``robustness.csv`` floor rows, so that a number of either leaking into the sdf/t rows shows.
Two more registered estimators, libigl_sdf (measured on some analytic cells only, as when its
jobs are skipped elsewhere) and inscribed_sphere (deterministic), enter the ranking rows only,
with values chosen so that each ranking is known by hand.
"""

import numpy as np
import pandas as pd

from metrics.summary_table import COLUMNS, summary_table

VARIANT = "t_vertex_normals"
LEAK = 9.0  # every variant value: 900% anywhere in the summary means it leaked

MESHES = [
    # mesh, kind, family, lambda, mu, source
    ("sphere", "analytic", "analytic", None, None, "analytic"),
    ("torus", "analytic", "analytic", None, None, "analytic"),
    ("cigar", "analytic", "analytic", 0.2, 0.2, "analytic"),
    ("plate", "analytic", "analytic", 1.0, 0.2, "analytic"),
    ("fish", "file", "organic", None, None, "../shared/meshes/fish.obj"),
    ("armadillo", "file", "organic", None, None, "../shared/meshes/armadillo.obj"),
    ("u", "file", "mechanical", None, None, "../shared/meshes/u.off"),
    ("wingnut", "file", "mechanical", None, None, "../shared/meshes/wingnut.obj"),
    ("lion", "pose_set", "organic", None, None, "a.obj, b.obj, c.obj"),
    ("blob", "file", "real", None, None, "blob.obj"),
]
GRID = {"cigar": [0.2, 0.2], "plate": [1.0, 0.2]}

#: (mesh, distortion, level) -> (sdf, t[, local_median sdf, t][, local_max sdf, t])
NOISE = {  # levels 0.0001, 0.001, 0.01
    "sphere": ([0.02, 0.04, 0.5], [0.002, 0.004, 0.5]),
    "cigar": ([0.06, 0.08, 0.5], [0.006, 0.008, 0.5]),
    "fish": ([0.01, 0.03, 0.5], [0.001, 0.003, 0.5]),
    "armadillo": ([0.05, 0.07, 0.5], [0.005, 0.007, 0.5]),
    "u": ([0.1, 0.1, 0.5], [0.02, 0.02, 0.5]),
    "wingnut": ([0.2, 0.2, 0.5], [0.3, 0.3, 0.5]),
    "blob": ([0.01, 0.01, 0.01], [0.02, 0.02, 0.02]),
}
NOISE_LEVELS = [0.0001, 0.001, 0.01]
FLOORS = {"sphere": (0.01, 0.001), "cigar": (0.03, 0.003), "fish": (0.02, 0.002),
          "armadillo": (0.04, 0.004), "u": (0.05, 0.03), "wingnut": (0.1, 0.1),
          "lion": (0.05, 0.02), "blob": (0.001, 0.001)}
POSES = [  # mesh, distortion, level, (sdf, t), (median sdf, t)
    ("cigar", "pose", 30, (0.1, 0.05), (0.08, 0.04)),
    ("cigar", "pose", 60, (0.2, 0.15), (0.12, 0.06)),
    ("lion", "pose_set", 1, (0.16, 0.11), (0.1, 0.07)),
    ("lion", "pose_set", 2, (0.12, 0.13), (0.14, 0.09)),
]
REMESH = {"sphere": ((0.03, 0.002), (0.05, 0.01)), "fish": ((0.02, 0.0023), (0.04, 0.02))}
SMOOTH = {"fish": ([0.01, 0.02], [0.001, 0.0015]), "u": ([0.2, 0.3], [0.12, 0.2])}
SOUP = {"blob": ([0.0005, 0.0008], [0.0009, 0.0007])}  # within the floors (0.1%)

#: The ranking's other estimators. libigl_sdf has no row on cigar at s = 0.01%, where t's R is
#: low: over its own cells t's mean (17%) would beat libigl_sdf's, over the cells all four
#: share (5) libigl_sdf's is the lowest (17.14% against 20.28%).
EXTRA_NOISE = {  # (mesh, level) -> (libigl_sdf or None, inscribed_sphere)
    ("sphere", 0.0001): (0.001, 0.5), ("sphere", 0.001): (0.002, 0.5),
    ("sphere", 0.01): (0.4, 0.5), ("cigar", 0.0001): (None, 0.5),
    ("cigar", 0.001): (0.004, 0.5), ("cigar", 0.01): (0.45, 0.5),
    ("fish", 0.0001): (None, 0.0001), ("fish", 0.001): (None, 0.0001),
    ("fish", 0.01): (None, 0.0001), ("armadillo", 0.0001): (None, 0.0001),
    ("armadillo", 0.001): (None, 0.0001), ("armadillo", 0.01): (None, 0.0001),
}
#: mesh -> accuracy of (libigl_sdf or None, inscribed_sphere); sdf, t are in write_tables.
EXTRA_ACCURACY = {"sphere": (0.01, 0.02), "torus": (0.5, 0.005), "cigar": (0.015, 0.3),
                  "plate": (None, 0.1)}


def _rob(mesh, distortion, level, method, value, median=None, local_max=None,
         seeds="independent"):
    return {"mesh": mesh, "distortion": distortion, "level": level, "method": method,
            "value": value, "left_out": 0, "facets": 100,
            "local_median": value if median is None else median,
            "local_p90": value, "local_max": value if local_max is None else local_max,
            "mapping": "identity", "seeds": seeds}


def write_tables(path, with_families=True):
    """The synthetic table set under ``path``; returns the paths as a dict."""
    path.mkdir(parents=True, exist_ok=True)
    meshes = pd.DataFrame([{"mesh": m, "kind": k, "family": f, "shape": "", "lambda": lam,
                            "mu": mu, "mirror_of": "", "source": s, "facets": 100}
                           for m, k, f, lam, mu, s in MESHES])
    if not with_families:
        meshes = meshes.drop(columns="family")
    rob = []
    for mesh, (sdf, t) in NOISE.items():
        for level, a, b in zip(NOISE_LEVELS, sdf, t):
            rob += [_rob(mesh, "noise", level, "sdf", a), _rob(mesh, "noise", level, "t", b),
                    _rob(mesh, "noise", level, VARIANT, LEAK)]
    for mesh, distortion, level, (a, b), (ma, mb) in POSES:
        rob += [_rob(mesh, distortion, level, "sdf", a, ma), _rob(mesh, distortion, level, "t", b, mb),
                _rob(mesh, distortion, level, VARIANT, LEAK, LEAK)]
    for mesh, ((a, b), (xa, xb)) in REMESH.items():
        rob += [_rob(mesh, "quad_remeshing", 1, "sdf", a, local_max=xa),
                _rob(mesh, "quad_remeshing", 1, "t", b, local_max=xb),
                _rob(mesh, "quad_remeshing", 1, VARIANT, LEAK, local_max=LEAK)]
    for mesh, (sdf, t) in SMOOTH.items():
        for level, a, b in zip([1, 20], sdf, t):
            rob += [_rob(mesh, "smoothing", level, "sdf", a), _rob(mesh, "smoothing", level, "t", b),
                    _rob(mesh, "smoothing", level, VARIANT, LEAK)]
    for mesh, (sdf, t) in SOUP.items():
        for level, a, b in zip([0.1, 0.2], sdf, t):
            rob += [_rob(mesh, "soup", level, "sdf", a), _rob(mesh, "soup", level, "t", b)]
    for mesh, (a, b) in FLOORS.items():
        rob += [_rob(mesh, "floor", np.nan, "sdf", a), _rob(mesh, "floor", np.nan, "t", b),
                _rob(mesh, "floor", np.nan, VARIANT, 7.0)]
    for (mesh, level), (libigl, inscribed) in EXTRA_NOISE.items():
        rob.append(_rob(mesh, "noise", level, "inscribed_sphere", inscribed))
        if libigl is not None:
            rob.append(_rob(mesh, "noise", level, "libigl_sdf", libigl))
    rob += [_rob("sphere", "floor", np.nan, "libigl_sdf", 0.004),
            _rob("cigar", "floor", np.nan, "libigl_sdf", 0.006),
            _rob("sphere", "floor", np.nan, "inscribed_sphere", 0.0),
            _rob("cigar", "floor", np.nan, "inscribed_sphere", 0.0)]
    accuracy = []
    for mesh, (a, b) in {"sphere": (0.35, 0.05), "torus": (0.04, 0.01), "cigar": (0.02, 0.1),
                         "plate": (0.5, 0.2)}.items():
        libigl, inscribed = EXTRA_ACCURACY[mesh]
        for method, value in (("sdf", a), ("t", b), (VARIANT, LEAK), ("libigl_sdf", libigl),
                              ("inscribed_sphere", inscribed)):
            if value is not None:
                accuracy.append({"mesh": mesh, "distortion": "none", "level": np.nan,
                                 "method": method, "value": value, "left_out": 0,
                                 "facets": 100, "mirror_of": ""})
    instability = []
    levels = {"analytic": (0.02, 0.002), "organic": (0.03, 0.005), "u": (0.02, 0.021),
              "wingnut": (0.01, 0.01), "blob": (0.01, 0.01)}
    for mesh, kind, family, *_ in MESHES:
        a, b = levels.get(mesh) or levels[family]
        # the deterministic estimator's runs are one run repeated: a measured 0
        extra = [("inscribed_sphere", 0.0)] + ([("libigl_sdf", 0.001)] if family == "analytic"
                                                else [])
        for method, value in (("sdf", a), ("t", b), (VARIANT, LEAK), *extra):
            instability.append({"mesh": mesh, "distortion": "none", "level": np.nan,
                                "method": method, "value": value, "left_out": 0,
                                "facets": 100, "q": 4, "mirror_of": ""})
        instability.append({"mesh": mesh, "distortion": "noise", "level": 0.01, "method": "t",
                            "value": 5.0, "left_out": 0, "facets": 100, "q": 4,
                            "mirror_of": ""})
    scaling = [{"mesh": m, "distortion": "scaling", "level": 10, "method": method, "alpha": 10,
                "alpha_estimate": 10, "relative_error": e, "left_out": 0}
               for m, errors in {"sphere": (3e-5, 1e-5), "fish": (4e-5, 2e-5)}.items()
               for method, e in zip(("sdf", "t", VARIANT), (*errors, 0.5))]
    runs = {}
    for method, values in (("sdf", [[0.6, 0.62, 0.64, 0.61, 0.63]] * 2),
                           ("t", [[0.9, 0.95, 1.0, 0.92, 0.97]] * 2)):
        runs[method] = path / f"sphere_{method}.npy"
        np.save(runs[method], np.array(values))
    paths = {}
    for name, frame in (("meshes", meshes), ("robustness", pd.DataFrame(rob)),
                        ("accuracy", pd.DataFrame(accuracy)),
                        ("instability", pd.DataFrame(instability)),
                        ("scaling", pd.DataFrame(scaling))):
        paths[name] = path / f"{name}.csv"
        frame.to_csv(paths[name], index=False)
    paths["typical"] = {"names": {"sphere": "sphere", "torus": "torus"}, "sphere": runs}
    return paths


def summary_of(tmp_path, with_families=True, meshes=True):
    p = write_tables(tmp_path / "tables", with_families)
    out = tmp_path / "summary.csv"
    frame = summary_table(p["accuracy"], p["instability"], p["robustness"], p["scaling"],
                          p["typical"], GRID, "quad_remeshing", out,
                          meshes=p["meshes"] if meshes else None)
    written = pd.read_csv(out)
    assert list(written.columns) == COLUMNS
    assert len(written) == len(frame)
    return written


def row_of(summary, quantity, method):
    rows = summary[(summary["quantity"] == quantity) & (summary["method"] == method)]
    assert len(rows) == 1, (quantity, method, list(summary["quantity"].unique()))
    return rows.iloc[0]
