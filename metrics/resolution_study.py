"""R of noise on one shape at every resolution: ``python -m metrics.resolution_study``.

The armadillo subdivided by midpoints (:func:`thickness.bench.scan.subdivided_armadillo`:
29,170 facets at level 0, four times more at each level) under noise of 0.1% of the
bounding-box diagonal, with both seed protocols of :func:`metrics.seed_protocol.seed_protocol`
(the distorted runs with the reference's seeds, and with their own) and the floor. t's cloud
keeps its size (Eq. 10 sets it from the area), so Eq. 12 drives its ``k`` down as the
facets multiply; the ``t, k held`` row holds ``k`` at the value Eq. 12 gives at the first
level, which tells whether t's robustness falls with ``k``; ``t, vertex normals`` casts t's
cones about the interpolated vertex normals, which the noise tilts less than a small facet's.

Rows are appended to the CSV as they are done, so an interrupted study resumes where it
stopped.
"""

import argparse
import csv
import time
from pathlib import Path

from pipeline import atomic_output
from thickness.bench.scan import subdivided_armadillo

from .seed_protocol import seed_protocol

#: The study's rows: label -> (method, its parameters); ``k: "held"`` is filled in at run time.
VARIANTS = {"sdf": ("sdf", {}), "t": ("t", {}), "t, k held": ("t", {"k": "held"}),
            "t, vertex normals": ("t", {"normals": "vertex"})}
COLUMNS = ("level", "facets", "variant", "k", "q", "noise", "r_shared", "r_independent",
           "r_floor", "seconds_per_run")


def resolution_study(levels, out, *, q=4, noise=1e-3, variants=tuple(VARIANTS), log=print):
    """Measure every (level, variant) not yet in ``out`` and append it there.

    Parameters
    ----------
    levels : sequence of int
        Midpoint subdivisions of the armadillo, ascending; the first sets the held ``k``.
    out : str or Path
        The CSV of :data:`COLUMNS`, rewritten atomically after each row.
    q : int
        Runs per seed set (SPEC section 7: 4).
    noise : float
        Noise amplitude as a fraction of the bounding-box diagonal.
    variants : sequence of str
        Keys of :data:`VARIANTS`.
    log : callable
        Receives one line per finished row.

    Returns
    -------
    list of dict
        Every row of ``out``.
    """
    unknown = sorted(set(variants) - set(VARIANTS))
    if unknown:
        raise ValueError(f"unknown variants {unknown}: choose from {sorted(VARIANTS)}")
    out = Path(out)
    rows = []
    if out.is_file():
        with out.open(newline="") as handle:
            rows = list(csv.DictReader(handle))
    done = {(int(r["level"]), r["variant"]) for r in rows}
    held_k = next((int(r["k"]) for r in rows if r["variant"] == "t"
                   and int(r["level"]) == levels[0]), None)
    for level in levels:
        pending = [variant for variant in variants if (level, variant) not in done]
        if not pending:
            continue
        V, F = subdivided_armadillo(level)
        for variant in pending:
            method, parameters = VARIANTS[variant]
            if parameters.get("k") == "held":
                if held_k is None:
                    raise ValueError(f"'t, k held' needs the 't' row of level {levels[0]} first")
                parameters = {**parameters, "k": held_k}
            began = time.perf_counter()
            r = seed_protocol(V, F, method, level=noise, q=q, **parameters)
            if variant == "t" and level == levels[0]:
                held_k = r["k"]
            rows.append({"level": level, "facets": len(F), "variant": variant,
                         "k": "" if r["k"] is None else r["k"], "q": q, "noise": noise,
                         "r_shared": r["shared"], "r_independent": r["independent"],
                         "r_floor": r["floor"], "seconds_per_run": r["seconds"]})
            with atomic_output(out) as temporary, temporary.open("w", newline="") as handle:
                writer = csv.DictWriter(handle, COLUMNS)
                writer.writeheader()
                writer.writerows(rows)
            log(f"level {level} ({len(F):,} facets) {variant:10} k {rows[-1]['k'] or '-':>4}  "
                f"R shared {100 * r['shared']:.3f}%  independent {100 * r['independent']:.3f}%  "
                f"floor {100 * r['floor']:.3f}%  ({time.perf_counter() - began:.0f} s)")
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m metrics.resolution_study",
                                     description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out", help="the CSV to write (resumed if it exists)")
    parser.add_argument("--levels", type=int, nargs="+", default=[0, 1, 2, 3])
    parser.add_argument("--q", type=int, default=4, help="runs per seed set (default 4)")
    parser.add_argument("--noise", type=float, default=1e-3)
    parser.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=list(VARIANTS))
    args = parser.parse_args(argv)
    if sorted(args.levels) != args.levels or args.levels[0] < 0:
        parser.error("--levels must be ascending and >= 0, e.g. --levels 0 1 2 3")
    if args.q < 1 or not args.noise >= 0:
        parser.error(f"--q must be >= 1 and --noise >= 0, got {args.q} and {args.noise}")
    try:
        resolution_study(args.levels, args.out, q=args.q, noise=args.noise,
                         variants=args.variants, log=lambda line: print(line, flush=True))
    except (FileNotFoundError, ValueError) as error:
        parser.exit(2, f"error: {error}\n")


if __name__ == "__main__":
    main()
