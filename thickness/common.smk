# Stage 3 planning: the runs files and what an estimate job reads from the config.
# (Functions and lists only; the rules are in rules.smk.) Only COMPUTED meshes have runs: a
# mirrored ellipsoid-grid cell's table rows read its twin's.

REFERENCE_RUNS = expand("results/runs/{mesh}/reference/{method}.npy", mesh=COMPUTED, method=METHODS)
DISTORTED_RUNS = [f"results/runs/{m}/{d}/{l}/{method}.npy"
                  for m, d, l in DISTORTED for method in METHODS]


def estimator_parameters(wildcards):
    """The config's Table 3 settings of the job's method."""
    return dict(config[wildcards.method])


def held_ratio_input(wildcards):
    """t on a distorted mesh reads k/n from the reference's t info (Section 5.3)."""
    if wildcards.method != "t":
        return {}
    return {"reference_info": f"results/runs/{wildcards.mesh}/reference/t.json"}
