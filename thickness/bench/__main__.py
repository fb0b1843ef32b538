"""``python -m thickness.bench``: the estimators' time against bare Embree on the same rays.

For the paper's 1,740-facet sphere, a 19,800-facet ellipsoid and, when ``../shared/meshes``
is there, the armadillo and the three lion poses, at Table 3 settings and seed 0, on 1 and
on 2 threads, it prints per mesh and method:

- ``core s``: the wall time of the estimator with the core;
- ``bare s``: the wall time bare Embree takes for *the same rays*: every ray the core sent
  is logged in a second run and cast again with nothing around the calls, in the same
  calls (single rays, 16-ray packets) on the same number of threads; ``in embree`` is
  ``bare s / core s``;
- for every other registered estimator (libigl's SDF, the inscribed sphere, CGAL's SDF:
  :mod:`thickness.estimators`), ``core s`` is its wall time with its defaults and ``bare s``
  is empty: its rays are not cast through our core. libigl's SDF and the inscribed sphere
  use the threads they are given (libigl its own pool), and so does CGAL's ``sdf_values``
  (over ranges of facets, docs/cgal.md).

With ``--scan LEVEL ...`` it measures the armadillo subdivided ``LEVEL`` times instead
(:mod:`thickness.bench.scan`): per level and estimator, the wall time, rays per second over
the whole run against bare embreex's random inward rays on the same mesh, and the peak
memory beyond the mesh, each in a fresh process; ``--orders morton facet`` adds the rays
cast in facet order (``coherent=False``) beside the default Morton order; ``--split N`` adds
the armadillo with every facet split into ``N²``, for sizes between the powers of four.

With ``--mesh FILE ...`` it measures those files instead of the test meshes, and ``--only
METHOD ...`` times only those registered estimators. ``units`` is ``core s / bare s``: the
estimator's time in multiples of bare Embree's for the same rays; ``embreex`` is the
estimator's time in multiples of bare embreex's for as many random inward first-hit rays from
the mesh's centroids on the same threads (:func:`thickness.bench.scan.bare_embreex_rate`), the
unit of the speed issue's "t at or under bare Embree on the sphere".

With ``--walk`` it prints the best rate of t's neighbour walk alone on each mesh, in CPU
nanoseconds per neighbour on one thread (:mod:`thickness.bench.walk_rate`), the third term of
a run's floor (:mod:`thickness.bench.run_costs`).

With ``--compare REV [--against REV2]`` it times two revisions in one run instead
(:mod:`thickness.bench.compare`): REV (side A) against REV2 (side B, by default the checkout
as it is, ``WORKTREE``), each from its own locked environment in a scratch worktree, δ_SDF
and t (or ``--methods``) on the paper's sphere and bunny_hr, ``--rounds`` rounds alternating
the sides in fresh processes; it prints each side's minimum and median and B's median over
A's. The docs' speed
tables, and every "faster" in a commit message, come from it. With ``--jobs`` it times each
method's workflow job instead, its fixed cost (:mod:`thickness.bench.job_cost`).

The numpy implementation the core replaced is gone; its results on the test meshes are kept
in ``tests/data/numpy_path_seed0.npz``, which ``tests/test_thickness_core.py`` compares with
the core's.
"""

import argparse
import os
from pathlib import Path

import analytic
from meshes.load_mesh import load_mesh
from thickness import _core, estimators
from thickness.bench import compare, job_cost, scan, walk_rate
from thickness.rays.ray_caster import RayCaster

SHARED_MESHES = Path(__file__).resolve().parents[3] / "shared" / "meshes"
REAL_MESHES = ("armadillo.obj", "lion_pose0.obj", "lion_pose1.obj", "lion_pose2.obj")


def bench_meshes(shared=SHARED_MESHES):
    """``{label: (V, F)}``: the two analytic meshes, then the real ones found in ``shared``."""
    meshes = {
        "sphere": analytic.sphere(),
        "ellipsoid 0.5 x 0.8 x 1": analytic.ellipsoid(0.5, 0.8, 1.0),
    }
    for name in REAL_MESHES:
        if (shared / name).is_file():
            meshes[name.split(".")[0]] = load_mesh(shared / name)
    return meshes


def bare_seconds(V, F, estimator, threads, **parameters):
    """Rays the estimator casts and the wall time bare Embree needs for exactly those rays."""
    _core.set_recording(True)
    try:
        estimator(V, F, **parameters)
    finally:
        _core.set_recording(False)
    corners = RayCaster(V, F, threads=threads).corners
    return _core.replay_recorded(corners, threads)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m thickness.bench", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threads", type=int, nargs="+", default=[2, 1])
    parser.add_argument("--scan", type=int, nargs="+", metavar="LEVEL",
                        help="the subdivided armadillo at these levels (0: 29,170 facets; each "
                        "level x4) instead of the test meshes")
    parser.add_argument("--split", type=int, nargs="+", default=[], metavar="N",
                        help="also the armadillo with every facet split into N² (N = 19: "
                        "10,530,370 facets)")
    parser.add_argument("--orders", nargs="+", choices=("morton", "facet"), default=["morton"],
                        help="with --scan: the ray orders to measure (default morton)")
    parser.add_argument("--compare", metavar="REV", help="time revision REV (side A) against "
                        "--against (side B) in one run")
    parser.add_argument("--against", metavar="REV2", default="WORKTREE",
                        help="with --compare: side B (default: this checkout as it is)")
    parser.add_argument("--rounds", type=int, default=5, help="with --compare: rounds per side")
    parser.add_argument("--jobs", action="store_true",
                        help="with --compare: each method's workflow job fixed cost (the smoke "
                        "sphere's reference runs rerun whole) instead of its estimate")
    parser.add_argument("--methods", nargs="+", default=["sdf", "t"], metavar="METHOD",
                        choices=estimators.names(),
                        help="with --compare: the estimators timed (default sdf t; each "
                        "revision must have it)")
    parser.add_argument("--scratch", type=Path, default=Path("/tmp/thickness-bench-compare"),
                        help="with --compare: where the revisions are checked out and built")
    parser.add_argument("--mesh", type=Path, nargs="+", default=[], metavar="FILE",
                        help="these mesh files instead of the test meshes (a real mesh of 50k "
                        "to 100k facets: ../shared/meshes/db/nefertiti_low.obj)")
    parser.add_argument("--walk", action="store_true",
                        help="the neighbour walk's best rate on t's own clouds (ns per "
                        "neighbour, one thread), the run floor's third term")
    parser.add_argument("--only", nargs="+", choices=estimators.names(), metavar="METHOD",
                        help="time only these registered estimators (default: every one)")
    args = parser.parse_args(argv)
    if args.compare:
        return _compare(args)
    if any(level < 0 for level in args.scan or []) or any(n < 1 for n in args.split):
        parser.error("--scan levels must be >= 0 and --split frequencies >= 1, e.g. --scan 0 1 "
                     "--split 19")
    if args.scan or args.split:
        return _scan(args)
    missing = [str(path) for path in args.mesh if not path.is_file()]
    if missing:
        parser.error(f"no mesh file {', '.join(missing)}: give paths to existing mesh files")
    meshes = ({path.stem: load_mesh(path) for path in args.mesh} if args.mesh
              else bench_meshes())
    if args.walk:
        return _walk(meshes, args.seed)
    chosen = args.only or estimators.names()
    header = (f"{'mesh':24} {'facets':>7} {'method':16} {'n':>7} {'k':>5} {'rays':>10} "
              f"{'core s':>7} {'bare s':>7} {'in embree':>9} {'units':>6} {'embreex':>7}")
    for threads in args.threads:
        os.environ["THICKNESS_THREADS"] = str(threads)
        print(f"\nthreads: {threads}")
        print(header, flush=True)
        for name, (V, F) in meshes.items():
            for method in [m for m in ("t", "sdf") if m in chosen]:  # their rays replay
                estimator = scan.ESTIMATORS[method]
                _, info = estimator(V, F, seed=args.seed, return_info=True)
                rays, bare = bare_seconds(V, F, estimator, threads, seed=args.seed)
                embreex = rays / scan.bare_embreex_rate(V, F, threads, args.seed, count=rays)
                print(
                    f"{name:24} {len(F):>7} {method:16} {info['n']:>7} {info['k'] or '-'!s:>5} "
                    f"{rays:>10} {info['seconds']:>7.2f} {bare:>7.2f} "
                    f"{bare / info['seconds']:>9.0%} {info['seconds'] / bare:>6.2f} "
                    f"{info['seconds'] / embreex:>7.2f}",
                    flush=True,
                )
            for method in chosen:
                if method in scan.ESTIMATORS or estimators.unavailable(method):
                    continue
                _, info = estimators.estimator(method).estimate(V, F, seed=args.seed,
                                                                return_info=True)
                print(f"{name:24} {len(F):>7} {method:16} {'-':>7} {'-':>5} {info['rays']:>10} "
                      f"{info['seconds']:>7.2f} {'-':>7} {'-':>9} {'-':>6} {'-':>7}", flush=True)

def _compare(args):
    if args.rounds < 1:
        raise SystemExit("thickness.bench: error: --rounds must be at least 1")
    args.scratch.mkdir(parents=True, exist_ok=True)
    try:
        a = compare.prepare(args.compare, args.scratch)
        b = compare.prepare(args.against, args.scratch)
    except ValueError as error:
        raise SystemExit(f"thickness.bench: error: {error}") from None
    threads = args.threads[0]
    if args.jobs:
        print(f"A: {a.revision} ({a.commit})  B: {b.revision} ({b.commit})  {args.rounds} "
              "rounds each, alternating: one workflow job per round, its benchmark wall less "
              "the estimator's seconds")
        print(job_cost.HEADER, flush=True)
        job_cost.job_costs(a, b, args.scratch, args.rounds, args.methods)
        return
    print(f"A: {a.revision} ({a.commit})  B: {b.revision} ({b.commit})  threads {threads}, "
          f"{args.rounds} rounds each, alternating, each in a fresh process")
    print(compare.HEADER, flush=True)
    compare.compare(a, b, compare.bench_cases(SHARED_MESHES), args.scratch, args.rounds, threads,
                    args.methods)


def _walk(meshes, seed):
    os.environ["THICKNESS_THREADS"] = "1"
    print(f"{'mesh':24} {'facets':>7} {'k':>5} {'points':>7} {'ns per neighbour':>16}")
    for name, (V, F) in meshes.items():
        nanoseconds, k, points = walk_rate.walk_nanoseconds(V, F, seed)
        print(f"{name:24} {len(F):>7} {k:>5} {points:>7} {nanoseconds:>16.1f}", flush=True)


def _scan(args):
    for threads in args.threads:
        print(f"\nthreads: {threads}  (ratio: M rays/s over embreex's on the same mesh; "
              "peak: beyond the mesh)")
        print(scan.HEADER, flush=True)
        meshes = [(level, 1) for level in args.scan or []] + [(0, n) for n in args.split]
        for level, frequency in meshes:
            for method in scan.ESTIMATORS:
                for order in args.orders:
                    row = scan.measure_in_child(level, method, threads, order == "morton",
                                                args.seed, frequency)
                    print(scan.format_row(row), flush=True)


if __name__ == "__main__":
    main()
