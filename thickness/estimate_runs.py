"""Workflow step: the q seeded runs of one estimator on one mesh, in one process."""

import json
import time

import numpy as np

from meshes.read_ply import read_ply
from pipeline import atomic_output
from pipeline.workflow_step import run_step
from thickness import robust, sdf

ESTIMATORS = {"sdf": sdf, "t": robust}


def estimate_runs(mesh, runs_out, info_out, *, method, q, parameters, first_seed=0,
                  reference_info=None, name=None):
    """Run ``method`` with seeds ``first_seed .. first_seed + q - 1`` on ``mesh``; write the runs.

    Parameters
    ----------
    mesh : str or Path
    runs_out : str or Path
        ``.npy`` of shape ``(q, nf)``, float64, NaN where a facet has no estimate.
    info_out : str or Path
        JSON: ``method, name, facets, q, seeds, parameters, n, k, k_over_n`` (t), ``rays``
        and ``seconds`` per run, and the estimator's counts (one per run).
    method : {"sdf", "t"}
        The estimator (a variant's base method).
    q : int
    parameters : dict
        Keyword arguments of the estimator (Table 3 settings from the config, with a
        variant's overrides).
    first_seed : int
        Seed of the first run: 0 for a reference mesh, ``q`` for the runs of a distorted
        mesh that must be independent of the reference's (the robustness protocol).
    reference_info : str or Path, optional
        Info JSON of the undistorted mesh's t runs: ``k / n`` is held at its value
        (``k_over_n=``), as the distortion benchmarks require (Section 5.3).
    name : str, optional
        The method's name in the workflow (a variant's name; default ``method``).

    Returns
    -------
    (q, nf) float64
    """
    if method not in ESTIMATORS:
        raise ValueError(f"unknown method {method!r}: choose one of {', '.join(ESTIMATORS)}")
    V, F = read_ply(mesh)
    parameters = dict(parameters)
    held = None
    if reference_info is not None and method == "t":
        with open(reference_info) as handle:
            reference = json.load(handle)
        held = reference["k"] / reference["n"]
        parameters["k_over_n"] = held
    seeds = list(range(int(first_seed), int(first_seed) + q))
    runs = np.empty((q, len(F)), dtype=np.float64)
    infos = []
    began = time.perf_counter()
    for run, seed in enumerate(seeds):
        values, info = ESTIMATORS[method](V, F, seed=seed, return_info=True, **parameters)
        if values.shape != (len(F),):
            raise ValueError(f"{method} returned shape {values.shape} for {len(F)} facets")
        runs[run] = values
        infos.append(info)
        print(f"{method} seed {seed}: {info['seconds']:.2f} s, {info['rays']} rays, "
              f"{int(np.isnan(values).sum())} facets without a value")
    if np.isnan(runs).all():
        raise ValueError(f"{method} gave no value on any facet of {mesh}")
    summary = {
        "method": method, "name": name or method, "mesh": str(mesh), "facets": len(F),
        "q": int(q), "seeds": seeds, "parameters": parameters,
        "n": infos[0]["n"], "k": infos[0]["k"],
        "k_over_n": held if held is not None else (
            infos[0]["k"] / infos[0]["n"] if infos[0]["k"] is not None else None),
        "k_over_n_held": held is not None,
        "rays": [int(i["rays"]) for i in infos],
        "seconds": [float(i["seconds"]) for i in infos],
        "seconds_job": time.perf_counter() - began,
    }
    for key in infos[0]:
        if key not in summary:  # the estimator's counts, one per run
            summary[key] = [i[key] for i in infos]
    with atomic_output(runs_out) as temporary:
        np.save(temporary, runs)
    with atomic_output(info_out) as temporary, open(temporary, "w") as handle:
        json.dump(summary, handle, indent=1, default=float)
    print(f"{q} runs of {method} on {len(F)} facets in {summary['seconds_job']:.2f} s "
          f"(n={summary['n']}, k={summary['k']}) -> {runs_out}")
    return runs


def _main(snakemake):
    estimate_runs(
        snakemake.input.mesh, snakemake.output.runs, snakemake.output.info,
        method=snakemake.params.base, q=snakemake.params.q,
        parameters=snakemake.params.parameters, first_seed=snakemake.params.first_seed,
        reference_info=getattr(snakemake.input, "reference_info", None),
        name=snakemake.wildcards.method,
    )


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
