# Stage 4: the metrics tables (Section 5.1.2), long form, under results/tables/.

import distortions as _distortions_registry

#: The distortion whose runs give the scale estimate (scaling.csv) rather than a robustness.
SCALING = "scaling"


def _runs(mesh, distortion, level, method):
    if distortion == "none":
        return f"results/runs/{mesh}/reference/{method}.npy"
    return f"results/runs/{mesh}/{distortion}/{level}/{method}.npy"


def _needs_mapping(distortion):
    return distortion != POSE_SET and not _distortions_registry.one_to_one(distortion)


MAPPINGS = [f"results/mappings/{m}/{d}/{l}.npy" for m, d, l in DISTORTED if _needs_mapping(d)]
ACCURACY_ROWS = [
    {"mesh": m, "method": method, "runs": _runs(m, "none", "", method),
     "truth": f"results/truth/{m}.npy"}
    for m in ANALYTIC for method in METHODS
]
INSTABILITY_ROWS = [
    {"mesh": m, "distortion": "none", "level": "", "method": method,
     "runs": _runs(m, "none", "", method)}
    for m in MESHES for method in METHODS
] + [
    {"mesh": m, "distortion": d, "level": l, "method": method, "runs": _runs(m, d, l, method)}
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
    for r in INSTABILITY_ROWS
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
    return [row[k] for row in rows for k in keys if row.get(k)]


rule mapping:
    input:
        reference="results/meshes/{mesh}/reference.ply",
        distorted="results/meshes/{mesh}/{distortion}/{level}.ply",
    output:
        "results/mappings/{mesh}/{distortion}/{level}.npy",
    params:
        code=CODE["metrics"],
    log:
        "results/logs/mappings/{mesh}/{distortion}/{level}.log",
    script:
        "facet_mapping.py"


rule accuracy_table:
    input:
        row_files(ACCURACY_ROWS, "runs", "truth"),
    output:
        "results/tables/accuracy.csv",
    params:
        rows=ACCURACY_ROWS,
        code=CODE["metrics"],
    log:
        "results/logs/tables/accuracy.log",
    script:
        "accuracy_table.py"


rule instability_table:
    input:
        row_files(INSTABILITY_ROWS, "runs"),
    output:
        "results/tables/instability.csv",
    params:
        rows=INSTABILITY_ROWS,
        code=CODE["metrics"],
    log:
        "results/logs/tables/instability.log",
    script:
        "instability_table.py"


rule robustness_table:
    input:
        row_files(ROBUSTNESS_ROWS, "reference", "distorted", "mapping"),
    output:
        "results/tables/robustness.csv",
    params:
        rows=ROBUSTNESS_ROWS,
        code=CODE["metrics"],
    log:
        "results/logs/tables/robustness.log",
    script:
        "robustness_table.py"


rule scaling_table:
    input:
        row_files(SCALING_ROWS, "reference", "distorted"),
    output:
        "results/tables/scaling.csv",
    params:
        rows=SCALING_ROWS,
        code=CODE["metrics"],
    log:
        "results/logs/tables/scaling.log",
    script:
        "scaling_table.py"


rule runtime_table:
    input:
        row_files(RUNTIME_ROWS, "info", "benchmark"),
    output:
        "results/tables/runtime.csv",
    params:
        rows=RUNTIME_ROWS,
        code=CODE["metrics"],
    log:
        "results/logs/tables/runtime.log",
    script:
        "runtime_table.py"


rule summary_table:
    input:
        [p for k in ("sphere", "torus") for p in TYPICAL.get(k, {}).values()],
        accuracy="results/tables/accuracy.csv",
        instability="results/tables/instability.csv",
        robustness="results/tables/robustness.csv",
        scaling="results/tables/scaling.csv",
    output:
        "results/tables/summary.csv",
    params:
        typical=TYPICAL,
        grid=GRID,
        remeshing=config["figures"]["remeshing"],
        code=CODE["metrics"],
    log:
        "results/logs/tables/summary.log",
    script:
        "summary_table.py"
