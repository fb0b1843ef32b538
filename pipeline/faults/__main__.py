"""``python -m pipeline.faults``: the fault campaign on the smoke profile, one table.

    python -m pipeline.faults                    # the long form: the whole smoke DAG
    python -m pipeline.faults --short --reference .   # CI's: 3 kills, 1 job kill, the corpus

The long form kills the whole run 10 times at seeded moments, one job's worker 5 times, fills
the disk twice and damages three results; the short form runs a part of the smoke DAG
(accuracy.csv and Figure 8) with 3 kills, 1 job kill and the hostile meshes. Each fault is
followed by the documented recovery, the plain command (docs/reliability.md).
"""

import argparse
import shutil
import sys
import time
from pathlib import Path

import numpy as np

from . import campaign
from .workflow_process import REPO

SHORT_TARGETS = ["results/tables/accuracy.csv", "results/figures/fig08_ellipsoids.png"]
FAULTS = ("kills", "job-kills", "disk", "damaged", "hostile")


def _parser():
    parser = argparse.ArgumentParser(prog="python -m pipeline.faults", description=__doc__.split("\n")[0])
    parser.add_argument("--short", action="store_true", help="CI's form (see above)")
    parser.add_argument("--workdir", type=Path, default=Path("/tmp/thickness-bench-faults"),
                        help="where the campaign's runs go (emptied first)")
    parser.add_argument("--reference", type=Path, default=None,
                        help="a finished uninterrupted run of the same targets and config to "
                             "compare against (default: run one first)")
    parser.add_argument("--seed", type=int, default=0, help="seeds the kill moments and choices")
    parser.add_argument("--kills", type=int, default=None, help="whole-run kills (10; short 3)")
    parser.add_argument("--job-kills", type=int, default=None, help="job kills (5; short 1)")
    parser.add_argument("--configfile", type=Path, default=REPO / "config" / "smoke.yaml")
    parser.add_argument("--faults", nargs="+", choices=FAULTS, default=None,
                        help="run only these (default: all of the form)")
    return parser


def main(argv=None):
    args = _parser().parse_args(argv)
    kills = args.kills if args.kills is not None else (3 if args.short else 10)
    job_kills = args.job_kills if args.job_kills is not None else (1 if args.short else 5)
    targets = SHORT_TARGETS if args.short else []
    if args.workdir.exists():
        shutil.rmtree(args.workdir)
    at = campaign.workflow_in(campaign.workspace(args.workdir), [args.configfile], targets)
    rng = np.random.default_rng(args.seed)
    reference, wall = args.reference, None
    if reference is None:
        began = time.perf_counter()
        status, _ = at("reference").run()
        wall = time.perf_counter() - began
        if status:
            sys.exit(f"faults: error: the uninterrupted reference run failed (exit {status}); "
                     f"see {args.workdir / 'reference.console.log'}")
        reference = args.workdir / "reference"
    wall = wall or (120.0 if args.short else 600.0)
    chosen = args.faults or [f for f in FAULTS if not args.short or f in ("kills", "job-kills", "hostile")]
    rows = []
    killed = at("killed")
    if {"job-kills", "damaged"} & set(chosen) and "kills" not in chosen:
        killed.run()  # a finished run to kill jobs of, or to damage
    trials = {
        "kills": lambda: campaign.whole_run_kills(killed, reference, kills, rng, wall),
        "job-kills": lambda: campaign.job_kills(killed, reference, job_kills, rng),
        "disk": lambda: _full_disk(args),
        "damaged": lambda: campaign.damaged_files(killed, reference),
        "hostile": lambda: campaign.hostile_meshes(args.workdir / "hostile"),
    }
    for fault in FAULTS:
        if fault in chosen:
            rows.append(trials[fault]())
            print(_line(rows[-1]), flush=True)
    print()
    print(_table(rows))
    print("SLURM: a job cancelled with scancel mid-way is .ci/slurm-smoke's, run by .ci/run.")
    return 0 if all(r.survived == r.trials for r in rows if r.trials) else 1


def _full_disk(args):
    """The disk trials run the short targets, each against an uninterrupted run of them."""
    at_short = campaign.workflow_in(args.workdir, [args.configfile], SHORT_TARGETS)
    if at_short("short_reference").run()[0]:
        sys.exit("faults: error: the uninterrupted run of the short targets failed")
    return campaign.full_disk(at_short, args.workdir / "short_reference", [0.3, 0.7])


def _line(row):
    return f"{row.fault}: {row.survived}/{row.trials} survived, data lost: {row.lost}. {row.note}"


def _table(rows):
    lines = ["| fault | trials | survived | data lost | note |", "|---|---|---|---|---|"]
    lines += [f"| {r.fault} | {r.trials} | {r.survived} | {r.lost} | {r.note} |" for r in rows]
    return "\n".join(lines)


if __name__ == "__main__":
    sys.exit(main())
