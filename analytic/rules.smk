# Stage 1: the reference meshes (analytic shapes with their exact thickness, mesh files).

ANALYTIC = [m for m, e in MESHES.items() if e["kind"] == "analytic"]
FROM_FILES = [m for m, e in MESHES.items() if e["kind"] != "analytic"]


def mesh_spec(wildcards):
    """The catalog entry of a mesh, with file paths relative to the working directory."""
    spec = dict(MESHES[wildcards.mesh])
    spec.pop("facets", None)
    if "file" in spec:
        spec["file"] = os.path.relpath(spec["file"])
    if "files" in spec:
        spec["files"] = [os.path.relpath(f) for f in spec["files"]]
    return spec


rule analytic_mesh:
    output:
        mesh="results/meshes/{mesh}/reference.ply",
        truth="results/truth/{mesh}.npy",
    wildcard_constraints:
        mesh=_alternatives(ANALYTIC),
    params:
        spec=mesh_spec,
        code=CODE["analytic"],
    log:
        "results/logs/meshes/{mesh}.log",
    script:
        "reference_mesh.py"


rule file_mesh:
    output:
        mesh="results/meshes/{mesh}/reference.ply",
    wildcard_constraints:
        mesh=_alternatives(FROM_FILES),
    params:
        spec=mesh_spec,
        code=CODE["analytic"],
    log:
        "results/logs/meshes/{mesh}.log",
    script:
        "reference_mesh.py"


rule mesh_table:
    input:
        meshes=expand("results/meshes/{mesh}/reference.ply", mesh=MESHES),
    output:
        "results/tables/meshes.csv",
    params:
        catalog=MESHES,
        code=CODE["analytic"],
    log:
        "results/logs/tables/meshes.log",
    script:
        "mesh_table.py"
