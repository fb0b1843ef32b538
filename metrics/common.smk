# Stage 4 planning: the rows of every metrics table and the files they read.
# (Functions and lists only; the rules are in rules.smk.)

import distortions as _distortions_registry

#: The distortion whose runs give the scale estimate (scaling.csv) rather than a robustness.
SCALING = "scaling"


def _runs(mesh, distortion, level, method):
    if distortion == "none":
        return f"results/runs/{mesh}/reference/{method}.npy"
    return f"results/runs/{mesh}/{distortion}/{level}/{method}.npy"


def _needs_mapping(distortion):
    return distortion != POSE_SET and not _distortions_registry.one_to_one(distortion)


def _computed(mesh):
    """The mesh whose files hold ``mesh``'s values: itself, or the twin it is mirrored from."""
    return MESHES[mesh].get("mirror_of") or mesh


MAPPINGS = [f"results/mappings/{m}/{d}/{l}.npy" for m, d, l in DISTORTED if _needs_mapping(d)]
# A mirrored ellipsoid-grid cell gets rows of its own that read its twin's runs and truth
# and name the twin in mirror_of ("" for every other row).
ACCURACY_ROWS = [
    {"mesh": m, "method": method, "runs": _runs(_computed(m), "none", "", method),
     "truth": f"results/truth/{_computed(m)}.npy", "mirror_of": MIRRORED.get(m, "")}
    for m, e in MESHES.items() if e["kind"] == "analytic" for method in METHODS
]
INSTABILITY_ROWS = [
    {"mesh": m, "distortion": "none", "level": "", "method": method,
     "runs": _runs(_computed(m), "none", "", method), "mirror_of": MIRRORED.get(m, "")}
    for m in MESHES for method in METHODS
] + [
    {"mesh": m, "distortion": d, "level": l, "method": method, "runs": _runs(m, d, l, method),
     "mirror_of": ""}
    for m, d, l in DISTORTED for method in METHODS
]
ROBUSTNESS_ROWS = [
    {"mesh": m, "distortion": d, "level": l, "method": method,
     "reference": _runs(m, "none", "", method), "distorted": _runs(m, d, l, method),
     "mapping": f"results/mappings/{m}/{d}/{l}.npy" if _needs_mapping(d) else None}
    for m, d, l in DISTORTED for method in METHODS if d != SCALING
]
SCALING_ROWS = [
    {"mesh": m, "distortion": d, "level": l, "method": method,
     "reference": _runs(m, "none", "", method), "distorted": _runs(m, d, l, method)}
    for m, d, l in DISTORTED for method in METHODS if d == SCALING
]
RUNTIME_ROWS = [
    {"mesh": r["mesh"], "distortion": r["distortion"], "level": r["level"],
     "method": r["method"], "info": r["runs"][:-len(".npy")] + ".json",
     "benchmark": r["runs"].replace("results/runs/", "results/benchmarks/")[:-len(".npy")] + ".tsv"}
    for r in INSTABILITY_ROWS if not r["mirror_of"]  # one row per estimate job
]
TYPICAL = {"names": {"sphere": config["figures"]["sphere"], "torus": config["figures"]["torus"]}}
for _key, _mesh in TYPICAL["names"].items():
    if _mesh in MESHES:
        TYPICAL[_key] = {method: _runs(_mesh, "none", "", method) for method in METHODS}
GRID = {m: list(e["grid"]) for m, e in MESHES.items() if e.get("grid")}

TABLES = expand("results/tables/{name}.csv", name=[
    "meshes", "skipped", "accuracy", "instability", "robustness", "scaling", "runtime", "summary"])


def row_files(rows, *keys):
    """Every file named in ``rows`` under ``keys``: the inputs of a table job."""
    return list(dict.fromkeys(row[k] for row in rows for k in keys if row.get(k)))
