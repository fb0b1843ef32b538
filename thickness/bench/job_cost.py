"""A workflow job's fixed cost on two revisions in one run: ``python -m thickness.bench --compare REV --jobs``.

A job's fixed cost is what it spends around its estimator: the interpreter, the ``script:``
preamble, the imports, reading the mesh and writing the runs. As in
:mod:`thickness.bench.run_costs`, it is the job's ``benchmark:`` wall time less the estimator's
own seconds from its info JSON. Each round reruns one job of each method through Snakemake,
the smoke profile's reference runs of its sphere (480 facets, so the estimate itself is small),
in a scratch folder of each side, A and B alternating; the rounds' planning is not timed.
"""

import statistics
import subprocess
from pathlib import Path

from thickness.bench.run_costs import estimate_job

#: The job timed: the smoke profile's reference runs of the sphere, by method.
TARGET = "results/runs/sphere/reference/{method}.npy"


def _rerun(side, work, method):
    """Rerun ``method``'s job on ``side`` in ``work``; its fixed cost in seconds."""
    target = TARGET.format(method=method)
    done = subprocess.run(
        [str(side.python), "-m", "snakemake", "--snakefile", str(side.tree / "Snakefile"),
         "--directory", str(work), "--configfile", str(side.tree / "config" / "smoke.yaml"),
         "--cores", "1", "--quiet", "all", "--forcerun", "estimate_reference", "--", target],
        capture_output=True, text=True, check=False)
    if done.returncode:
        raise RuntimeError(f"{side.revision}: the {method} job failed: "
                           f"{done.stderr.strip()[-300:]}")
    results = Path(work) / "results"
    job = estimate_job(results / "benchmarks" / "sphere" / "reference" / f"{method}.tsv",
                       results / "runs" / "sphere" / "reference" / f"{method}.json")
    return job["wall"] - job["own"]


def job_costs(a, b, scratch, rounds=5, methods=("sdf", "t")):
    """Each method's job fixed cost on sides ``a`` and ``b``, interleaved; return the rows.

    Parameters
    ----------
    a, b : thickness.bench.compare.Side
    scratch : Path
        Holds each side's workflow folder (``jobs-<commit>``).
    rounds : int
    methods : sequence of str

    Returns
    -------
    list of dict
        ``method, a_min, a_median, b_min, b_median, ratio`` (B's median over A's), seconds.
    """
    works = []
    for side in (a, b):
        work = Path(scratch) / f"jobs-{side.commit}"
        work.mkdir(parents=True, exist_ok=True)
        works.append(work)
    rows = []
    for method in methods:
        for side, work in zip((a, b), works):  # the mesh and the first run, untimed
            _rerun(side, work, method)
        costs = ([], [])
        for index in range(rounds):
            for side in ((0, 1) if index % 2 == 0 else (1, 0)):
                costs[side].append(_rerun((a, b)[side], works[side], method))
        row = {"method": method, "a_min": min(costs[0]), "a_median": statistics.median(costs[0]),
               "b_min": min(costs[1]), "b_median": statistics.median(costs[1])}
        row["ratio"] = row["b_median"] / row["a_median"]
        rows.append(row)
        print(format_row(row), flush=True)
    return rows


HEADER = f"{'job (fixed cost, s)':26} {'A min':>7} {'A median':>8} {'B min':>7} {'B median':>8} {'B/A':>6}"


def format_row(row):
    return (f"{row['method']:26} {row['a_min']:7.3f} {row['a_median']:8.3f} "
            f"{row['b_min']:7.3f} {row['b_median']:8.3f} {row['ratio']:6.3f}")
