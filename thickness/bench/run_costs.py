"""Where a finished workflow run's time went, and its floor: ``python -m thickness.bench.run_costs``.

Read from what every run leaves: Snakemake's job records (``.snakemake/metadata``: each job's
rule, start and end), the estimate jobs' ``benchmark:`` files and their info JSON (the
estimator's own seconds and the rays it cast). It prints

- the run's span (first job's start to last job's end), its job-seconds, and the core-seconds
  on which no job ran (until the last estimate job ended, and after it);
- the share of job-seconds per rule and, for the estimate jobs, per method;
- a job's fixed cost: its ``benchmark:`` wall time less the estimator's own seconds (the
  interpreter, Snakemake's script preamble, imports, reading and writing), the median over
  the estimate jobs and its sum;
- the floor of the run on ``cores`` cores, computed as the docs' earlier floors were: t's
  rays (first hits and occlusion rays, every variant's) at bare Embree's best measured rate
  for t's own mix of rays, δ_SDF's rays at its best measured rate, one neighbour walked per
  occlusion ray at its best measured time, and every other job at its measured cost (the
  other estimators' own seconds, the rest of the jobs whole), divided among the cores.

The rates are arguments, measured with ``python -m thickness.bench`` (rays over ``bare s``,
the same rays replayed with nothing around them) on the same machine.
"""

import argparse
import base64
import binascii
import json
import statistics
from collections import defaultdict
from pathlib import Path

#: The estimators whose rays go through our core, so that the floor counts their rays: t
#: (and its variants, whose base method is ``t``) and δ_SDF (``sdf``).
RAY_METHODS = ("t", "sdf")


def _job_records(workdir):
    """``{job_hash: (rule, start, end, output path)}`` from Snakemake's metadata."""
    jobs = {}
    for record in (Path(workdir) / ".snakemake" / "metadata").iterdir():
        try:
            path = base64.urlsafe_b64decode(record.name).decode()
            meta = json.loads(record.read_text())
        except (binascii.Error, UnicodeDecodeError, ValueError, OSError):
            continue
        if meta.get("incomplete") in (True, "True") or meta.get("starttime") is None:
            continue
        start, end = float(meta["starttime"]), float(meta["endtime"])
        jobs.setdefault(meta.get("job_hash") or path, (meta["rule"], start, end, path))
    return jobs


def _estimate_jobs(workdir):
    """One dict per estimate job with a benchmark file and an info JSON."""
    root = Path(workdir) / "results"
    rows = []
    for bench in sorted((root / "benchmarks").rglob("*.tsv")):
        relative = bench.relative_to(root / "benchmarks").with_suffix("")
        info_file = root / "runs" / relative.with_suffix(".json")
        if not info_file.is_file():
            continue
        rows.append(estimate_job(bench, info_file, relative.name))
    return rows


def estimate_job(bench_file, info_file, name=None):
    """One estimate job's wall time, its estimator's own seconds and the rays it cast.

    Parameters
    ----------
    bench_file : Path
        The job's ``benchmark:`` TSV.
    info_file : Path
        Its runs' info JSON.
    name : str, optional
        The name to give when the info holds none.

    Returns
    -------
    dict
        ``name, method, wall, own, rays, occlusion``; the job's fixed cost is ``wall - own``.
    """
    info = json.loads(Path(info_file).read_text())
    wall = float(Path(bench_file).read_text().splitlines()[1].split("\t")[0])
    # a deterministic estimator ran once: its info repeats that run's seconds and rays
    once = slice(1) if info.get("deterministic") else slice(None)
    return {"name": info.get("name", name), "method": info.get("method"), "wall": wall,
            "own": sum(info.get("seconds", [])[once]), "rays": sum(info.get("rays", [])[once]),
            "occlusion": sum(info.get("occlusion_rays", []))}


def _idle_core_seconds(intervals, cores, split):
    """Core-seconds on which no job ran, before and after ``split``.

    Parameters
    ----------
    intervals : iterable of (float, float)
        Each job's start and end, seconds.
    cores : int
    split : float
        The moment to split at (the end of the last estimate job).

    Returns
    -------
    (float, float)
        From the first job's start to ``split``, and from ``split`` to the last job's end:
        at every moment, ``cores`` less the jobs running, when positive.
    """
    events = sorted([(start, 1) for start, _ in intervals] + [(end, -1) for _, end in intervals]
                    + [(split, 0)])
    idle = [0.0, 0.0]
    running, previous = 0, events[0][0]
    for moment, change in events:
        idle[moment > split] += max(cores - running, 0) * (moment - previous)
        running, previous = running + change, moment
    return idle[0], idle[1]


def run_costs(workdir, *, t_rate, sdf_rate, walk_ns, cores=2):
    """The span, the shares, the fixed cost and the floor of a finished run in ``workdir``.

    Parameters
    ----------
    workdir : str or Path
        The workflow's directory (with ``.snakemake/metadata`` and ``results/``).
    t_rate, sdf_rate : float
        Bare Embree's best measured rate for t's and for δ_SDF's rays, rays per second on
        ``cores`` threads.
    walk_ns : float
        The best measured time of one neighbour walked in t's search, nanoseconds on one
        thread.
    cores : int

    Returns
    -------
    dict
        ``span``, ``job_seconds``, ``rules`` and ``methods`` (name -> (jobs, job-seconds)),
        ``fixed_median``, ``fixed_medians`` (method -> median), ``fixed_sum``,
        ``estimate_jobs``, ``floor`` (seconds), ``floor_parts`` (name -> seconds) and
        ``idle`` (core-seconds on which no job ran, until the last estimate job ended and
        after it: Snakemake's scheduling between jobs and the DAG's narrow parts).
    """
    jobs = _job_records(workdir)
    if not jobs:
        raise ValueError(f"{workdir} has no finished jobs in .snakemake/metadata: run the "
                         "workflow there first")
    span = max(end for *_, end, _ in jobs.values()) - min(start for _, start, *_ in jobs.values())
    rules = defaultdict(lambda: [0, 0.0])
    for rule, start, end, _ in jobs.values():
        rules[rule][0] += 1
        rules[rule][1] += end - start
    estimates = _estimate_jobs(workdir)
    methods = defaultdict(lambda: [0, 0.0])
    for row in estimates:
        methods[row["name"]][0] += 1
        methods[row["name"]][1] += row["wall"]
    fixed = [row["wall"] - row["own"] for row in estimates]
    fixed_by_method = defaultdict(list)
    for row, cost in zip(estimates, fixed):
        fixed_by_method[row["name"]].append(cost)
    t_rays = sum(row["rays"] for row in estimates if row["method"] == "t")
    walks = sum(row["occlusion"] for row in estimates if row["method"] == "t")
    sdf_rays = sum(row["rays"] for row in estimates if row["method"] == "sdf")
    others = sum(row["own"] for row in estimates if row["method"] not in RAY_METHODS)
    estimate_rules = {"estimate_reference", "estimate_floor", "estimate_distorted",
                      "estimate_k_sweep"}
    last_estimate = max((end for rule, _, end, _ in jobs.values() if rule in estimate_rules),
                        default=min(start for _, start, *_ in jobs.values()))
    idle = _idle_core_seconds([(start, end) for _, start, end, _ in jobs.values()], cores,
                             last_estimate)
    rest = sum(seconds for rule, (_, seconds) in rules.items() if rule not in estimate_rules)
    parts = {"t's rays": t_rays / t_rate, "δ_SDF's rays": sdf_rays / sdf_rate,
             "t's walked neighbours": walks * walk_ns * 1e-9 / cores,
             "the other estimators' own seconds": others / cores,
             "the other jobs": rest / cores}
    return {
        "span": span, "job_seconds": sum(s for _, s in rules.values()),
        "rules": dict(rules), "methods": dict(methods), "estimate_jobs": len(estimates),
        "fixed_median": statistics.median(fixed) if fixed else float("nan"),
        "fixed_medians": {name: statistics.median(costs) for name, costs in fixed_by_method.items()},
        "fixed_sum": sum(fixed), "floor": sum(parts.values()), "floor_parts": parts,
        "rays": {"t": t_rays, "t occlusion": walks, "sdf": sdf_rays}, "idle": idle,
    }


def _print(costs, cores):
    total = costs["job_seconds"]
    print(f"span {costs['span'] / 60:.1f} min; {sum(n for n, _ in costs['rules'].values())} "
          f"jobs, {total / 60:.1f} job-minutes ({total / costs['span']:.2f} cores busy on average)")
    before, after = costs["idle"]
    print(f"idle cores: {(before + after) / 60:.1f} core-minutes with no job on them, "
          f"{before / 60:.1f} until the last estimate job ended (Snakemake's scheduling between "
          f"jobs, the DAG's narrow parts) and {after / 60:.1f} after it (the tables, figures "
          "and report)")
    print(f"\n{'rule':24} {'jobs':>6} {'job-s':>9} {'share':>6}")
    for rule, (n, seconds) in sorted(costs["rules"].items(), key=lambda item: -item[1][1]):
        print(f"{rule:24} {n:>6} {seconds:>9.0f} {seconds / total:>6.1%}")
    estimate_total = sum(s for _, s in costs["methods"].values())
    print(f"\n{'method (estimate jobs)':24} {'jobs':>6} {'job-s':>9} {'share':>6} "
          f"{'fixed s':>8}")
    for name, (n, seconds) in sorted(costs["methods"].items(), key=lambda item: -item[1][1]):
        print(f"{name:24} {n:>6} {seconds:>9.0f} {seconds / estimate_total:>6.1%} "
              f"{costs['fixed_medians'][name]:>8.3f}")
    print(f"\nfixed cost of an estimate job (benchmark wall less the estimator's seconds): median "
          f"{costs['fixed_median']:.3f} s over {costs['estimate_jobs']} jobs, "
          f"{costs['fixed_sum']:.0f} job-s in all")
    rays = costs["rays"]
    print(f"rays: t {rays['t']:,} ({rays['t occlusion']:,} occlusion), δ_SDF {rays['sdf']:,}")
    print(f"\nfloor on {cores} cores: {costs['floor'] / 60:.1f} min "
          f"(the span is {costs['span'] / costs['floor']:.2f} times it)")
    for part, seconds in costs["floor_parts"].items():
        print(f"  {part:36} {seconds / 60:>6.1f} min")


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m thickness.bench.run_costs",
                                     description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("workdir", type=Path, help="the workflow directory of a finished run")
    parser.add_argument("--t-rate", type=float, required=True,
                        help="bare Embree's best rate for t's rays, rays/s on --cores threads")
    parser.add_argument("--sdf-rate", type=float, required=True,
                        help="bare Embree's best rate for δ_SDF's rays, rays/s")
    parser.add_argument("--walk-ns", type=float, required=True,
                        help="one neighbour walked in t's search, ns on one thread")
    parser.add_argument("--cores", type=int, default=2)
    args = parser.parse_args(argv)
    if min(args.t_rate, args.sdf_rate, args.walk_ns) <= 0 or args.cores < 1:
        parser.error("the rates and --walk-ns must be positive and --cores at least 1")
    try:
        costs = run_costs(args.workdir, t_rate=args.t_rate, sdf_rate=args.sdf_rate,
                          walk_ns=args.walk_ns, cores=args.cores)
    except (ValueError, OSError) as error:
        parser.exit(2, f"{parser.prog}: error: {error}\n")
    _print(costs, args.cores)


if __name__ == "__main__":
    main()
