# Stage 1 planning: which reference meshes are made, and how a job sees its catalog entry.
# (Functions and lists only; the rules are in rules.smk.)

ANALYTIC = [m for m in COMPUTED if MESHES[m]["kind"] == "analytic"]
FROM_FILES = [m for m in COMPUTED if MESHES[m]["kind"] != "analytic"]


def mesh_spec(wildcards):
    """The catalog entry of a mesh, with file paths relative to the working directory."""
    spec = dict(MESHES[wildcards.mesh])
    spec.pop("facets", None)
    if "file" in spec:
        spec["file"] = os.path.relpath(spec["file"])
    if "files" in spec:
        spec["files"] = [os.path.relpath(f) for f in spec["files"]]
    return spec
#: Analytic meshes with ground-truth parts (per-facet labels, for the segmentation metrics).
WITH_PARTS = [m for m in ANALYTIC if MESHES[m]["shape"] == "articulated_figure"]
