# Stage 3: the seeded runs. One job = the q runs (seeds 0..q-1) of one method on one mesh,
# in one process, written as a (q, nf) array and an info JSON. The reference runs of a mesh
# are computed once and shared by its accuracy, its instability and all its benchmarks.

REFERENCE_RUNS = expand("results/runs/{mesh}/reference/{method}.npy", mesh=MESHES, method=METHODS)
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


rule estimate_reference:
    input:
        mesh="results/meshes/{mesh}/reference.ply",
    output:
        runs="results/runs/{mesh}/reference/{method}.npy",
        info="results/runs/{mesh}/reference/{method}.json",
    params:
        q=config["q"],
        parameters=estimator_parameters,
        code=CODE["thickness"],
    threads: config["estimate_threads"]
    log:
        "results/logs/estimate/{mesh}/reference/{method}.log",
    benchmark:
        "results/benchmarks/{mesh}/reference/{method}.tsv"
    script:
        "estimate_runs.py"


rule estimate_distorted:
    input:
        unpack(held_ratio_input),
        mesh="results/meshes/{mesh}/{distortion}/{level}.ply",
    output:
        runs="results/runs/{mesh}/{distortion}/{level}/{method}.npy",
        info="results/runs/{mesh}/{distortion}/{level}/{method}.json",
    params:
        q=config["q"],
        parameters=estimator_parameters,
        code=CODE["thickness"],
    threads: config["estimate_threads"]
    log:
        "results/logs/estimate/{mesh}/{distortion}/{level}/{method}.log",
    benchmark:
        "results/benchmarks/{mesh}/{distortion}/{level}/{method}.tsv"
    script:
        "estimate_runs.py"
