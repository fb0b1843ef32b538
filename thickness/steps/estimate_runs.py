"""Workflow step: the q seeded runs of one estimator on one mesh, in one process."""

import json
import time

import numpy as np

from meshes.read_ply import read_ply
from pipeline import atomic_output, file_sha256
from pipeline.workflow_step import run_step
from thickness import estimators


def estimate_runs(mesh, runs_out, info_out, *, method, q, parameters, first_seed=0,
                  reference_info=None, name=None):
    """Run ``method`` with seeds ``first_seed .. first_seed + q - 1`` on ``mesh``; write the runs.

    Parameters
    ----------
    mesh : str or Path
    runs_out : str or Path
        ``.npy`` of shape ``(q, nf)``, float64, NaN where a facet has no estimate.
    info_out : str or Path
        JSON: ``method, name, facets, q, seeds, parameters, n, k, k_over_n`` (t),
        ``held`` (the settings taken from the reference), ``deterministic``, ``rays`` and
        ``seconds`` per run, and the estimator's counts (one per run). A deterministic
        estimator runs once and its values fill every run: its rays and seconds are the
        one run's, repeated.
    method : str
        A registered estimator (:func:`thickness.estimators.names`; a variant's base method).
    q : int
    parameters : dict
        Keyword arguments of the estimator (Table 3 settings from the config, with a
        variant's overrides).
    first_seed : int
        Seed of the first run: 0 for a reference mesh, ``q`` for the runs of a distorted
        mesh that must be independent of the reference's (the robustness protocol).
    reference_info : str or Path, optional
        Info JSON of the undistorted mesh's runs of the same method, for an estimator with
        ``held_settings`` (t holds ``k / n`` at its value, as the distortion benchmarks
        require, Section 5.3).
    name : str, optional
        The method's name in the workflow (a variant's name; default ``method``).

    Returns
    -------
    (q, nf) float64
        All NaN when the estimator refused the mesh (:class:`thickness.estimators.MeshRefused`):
        the info JSON then holds ``refused``, its reason, and the job succeeds.
    """
    module = estimators.estimator(method)
    reason = estimators.unavailable(method)
    if reason is not None:
        raise RuntimeError(f"{method} cannot run here: {reason}")
    V, F = read_ply(mesh)
    parameters = dict(parameters)
    held = {}
    if reference_info is not None and estimators.holds_reference_settings(method):
        with open(reference_info) as handle:
            held = estimators.held_settings(method, json.load(handle))
        parameters.update(held)
    seeds = list(range(int(first_seed), int(first_seed) + q))
    runs = np.empty((q, len(F)), dtype=np.float64)
    infos = []
    began = time.perf_counter()
    deterministic = estimators.deterministic(method)
    for run, seed in enumerate(seeds):
        if deterministic and run > 0:  # every seed gives the first run's values
            runs[run] = runs[0]
            infos.append(infos[0])
            continue
        try:
            values, info = module.estimate(V, F, seed=seed, return_info=True, **parameters)
        except estimators.MeshRefused as refusal:
            return _write_refusal(runs_out, info_out, method, name, mesh, len(F), q, seeds,
                                  parameters, str(refusal))
        values = np.asarray(values, dtype=np.float64)
        if values.shape != (len(F),):
            raise ValueError(f"{method} returned shape {values.shape} for {len(F)} facets")
        runs[run] = values
        infos.append(info)
        print(f"{method} seed {seed}: {info['seconds']:.2f} s, {info['rays']} rays, "
              f"{int(np.isnan(values).sum())} facets without a value"
              + (f" (deterministic: the same for seeds {seeds[1]}..{seeds[-1]})"
                 if deterministic and q > 1 else ""))
    if np.isnan(runs).all():
        raise ValueError(f"{method} gave no value on any facet of {mesh}")
    summary = {
        "method": method, "name": name or method, "mesh": str(mesh), "facets": len(F),
        "q": int(q), "seeds": seeds, "parameters": parameters,
        "n": infos[0].get("n"), "k": infos[0].get("k"),
        "k_over_n": held.get("k_over_n", (
            infos[0]["k"] / infos[0]["n"] if infos[0].get("k") is not None else None)),
        "k_over_n_held": "k_over_n" in held,
        "held": held,
        "deterministic": deterministic,
        "rays": [int(i["rays"]) for i in infos],
        "seconds": [float(i["seconds"]) for i in infos],
        "seconds_job": time.perf_counter() - began,
    }
    for key in infos[0]:
        if key not in summary:  # the estimator's counts, one per run
            summary[key] = [i[key] for i in infos]
    _write_runs(runs_out, info_out, runs, summary)
    print(f"{q} runs of {method} on {len(F)} facets in {summary['seconds_job']:.2f} s "
          f"(n={summary['n']}, k={summary['k']}) -> {runs_out}")
    return runs


def _write_refusal(runs_out, info_out, method, name, mesh, nf, q, seeds, parameters, reason):
    """Runs without a value and the estimator's reason, for the tables and skipped.csv."""
    runs = np.full((q, nf), np.nan)
    summary = {"method": method, "name": name or method, "mesh": str(mesh), "facets": nf,
               "q": int(q), "seeds": seeds, "parameters": parameters, "n": None, "k": None,
               "refused": reason}
    _write_runs(runs_out, info_out, runs, summary)
    print(f"{method} refused {mesh}: {reason}")
    return runs


def _main(snakemake):
    estimate_runs(
        snakemake.input.mesh, snakemake.output.runs, snakemake.output.info,
        method=snakemake.params.base, q=snakemake.params.q,
        parameters=snakemake.params.parameters, first_seed=snakemake.params.first_seed,
        reference_info=getattr(snakemake.input, "reference_info", None),
        name=snakemake.wildcards.method,
    )


def _write_runs(runs_out, info_out, runs, summary):
    """Write the runs and their info, which records the runs' SHA-256 for their readers."""
    with atomic_output(runs_out) as temporary:
        np.save(temporary, runs)
        summary["runs_sha256"] = file_sha256(temporary)
    with atomic_output(info_out) as temporary, open(temporary, "w") as handle:
        json.dump(summary, handle, indent=1, default=float)


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821

