"""``thickness MESH``: the estimators on any mesh file, from the command line."""

import argparse
import sys
import time
import warnings
from pathlib import Path

import numpy as np
from tqdm import tqdm

from meshes import MeshError, load_mesh
from pipeline import atomic_output

from . import estimators
from .bench.peak_memory import process_peak_bytes
from .memory_needed import available_memory, format_size, memory_needed, parse_size
from .write_colored_ply import write_colored_ply

OUT_SUFFIXES = (".npy", ".csv")


def build_parser():
    parser = argparse.ArgumentParser(
        prog="thickness",
        description="Local thickness of a triangle mesh, per facet, as a radius: the robust "
        "t of the paper, the Shape Diameter Function delta_SDF, or any other estimator of "
        "the benchmark.",
    )
    parser.add_argument("mesh", type=Path, help="any mesh file trimesh reads (.obj .off .ply .stl ...)")
    # no argparse choices: a bad name gets the one-line error of every other option
    parser.add_argument("--method", default="both", metavar="{" + ",".join(estimators.names()) + ",both,all}",
                        help="an estimator, several separated by commas, both (t and sdf) or "
                        "all (default: both)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the first run (default 0)")
    parser.add_argument("--runs", type=int, default=1,
                        help="average this many seeded runs (seed, seed+1, ...) and print the "
                        "global instability (default 1)")
    parser.add_argument("--out", type=Path,
                        help="one value per facet in face order: .npy ((nf,), or (nf, m) with "
                        "a column per method in --method's order, t, sdf for both) or .csv "
                        "(a column per method)")
    parser.add_argument("--colored", type=Path,
                        help="PLY coloured by thickness (viridis); with several methods, one "
                        "file per method named STEM_METHOD.ply (STEM_t.ply, STEM_sdf.ply)")
    parser.add_argument("--threads", type=int, help="ray-casting threads (default: every core)")
    parser.add_argument("--max-memory", metavar="SIZE",
                        help="refuse, before any work, a mesh whose estimate would need more "
                        "memory than this (e.g. 8G, 500M; default: what the machine has "
                        "available)")
    t = parser.add_argument_group("t (robust thickness) parameters, Table 3 defaults")
    t.add_argument("--n-tilde", type=float, default=1e5, help="normalised sampling size (1e5)")
    t.add_argument("--m", type=float, default=72, help="patch size in facets for k (72)")
    t.add_argument("--k", type=int, help="neighbours to average (overrides --m)")
    t.add_argument("--k-over-n", type=float, help="hold k/n at this ratio")
    t.add_argument("--t-rays", type=int, default=5, help="rays per round (5)")
    t.add_argument("--t-cone-angle", type=float, default=25.0, help="first half-opening, degrees (25)")
    t.add_argument("--step", type=float, default=2.0, help="half-opening decrease per round (2)")
    t.add_argument("--tau", type=float, default=0.8, help="variation threshold (0.8)")
    t.add_argument("--iterations", type=int, default=10, help="rounds after the first (10)")
    t.add_argument("--d-max", type=float, default=0.2, help="search bound / bbox diagonal (0.2)")
    # no argparse choices: a bad value gets the one-line error of every other option
    t.add_argument("--normals", default="facet", metavar="{facet,vertex}",
                   help="inward normal of samples and queries: the facet's, or interpolated "
                   "vertex normals (facet)")
    t.add_argument("--vertex-weighting", default="angle", metavar="{angle,area}",
                   help="weighting of the facet normals into vertex normals (angle)")
    t.add_argument("--no-queries-in-cloud", dest="queries_in_cloud", action="store_false",
                   help="leave the query points out of the half-diameter cloud D")
    t.add_argument("--unbounded-search", dest="bounded_search", action="store_false",
                   help="the paper's Algorithm 3 literally: a query that sees nothing walks "
                        "all of D (default: it stops at max(d_max, l_B) and is NaN)")
    s = parser.add_argument_group("delta_SDF parameters, Table 3 defaults")
    s.add_argument("--sdf-rays", type=int, default=30, help="rays per facet (30)")
    s.add_argument("--sdf-cone-angle", type=float, default=60.0, help="half-opening, degrees (60)")
    s.add_argument("--smoothing-iterations", type=int, default=3, help="bilateral passes (3)")
    igl = parser.add_argument_group("libigl_sdf parameters")
    igl.add_argument("--libigl-rays", type=int, default=30, help="directions per facet (30)")
    sphere = parser.add_argument_group("inscribed_sphere parameters")
    sphere.add_argument("--sphere-surface", default="mesh", metavar="{mesh,vertices}",
                        help="what the ball must not cross: the triangles or the vertices (mesh)")
    return parser


def _methods(choice):
    """The estimators ``--method`` names, in its order."""
    if choice == "both":
        return ["t", "sdf"]
    if choice == "all":
        return list(estimators.names())
    methods = [m.strip() for m in choice.split(",") if m.strip()]
    for method in methods:
        if method not in estimators.names():
            raise ValueError(f"--method: unknown estimator {method!r}: choose among "
                             f"{', '.join(estimators.names())}, both or all")
    if not methods:
        raise ValueError("--method names no estimator")
    return list(dict.fromkeys(methods))


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return _run(args)
    except (MeshError, ValueError, OSError) as error:
        print(f"thickness: error: {error}", file=sys.stderr)
        return 2


def _run(args):
    if args.runs < 1:
        raise ValueError(f"--runs must be at least 1, got {args.runs}")
    methods = _methods(args.method)
    for method in methods:
        reason = estimators.unavailable(method)
        if reason is not None:
            raise ValueError(f"--method {method} cannot run here: {reason}")
    if args.out is not None and args.out.suffix.lower() not in OUT_SUFFIXES:
        raise ValueError(f"--out must end in .npy or .csv, got {args.out.name}")
    if args.colored is not None and args.colored.suffix.lower() != ".ply":
        raise ValueError(f"--colored must end in .ply, got {args.colored.name}")
    if args.sphere_surface not in ("mesh", "vertices"):
        raise ValueError(f"--sphere-surface must be 'mesh' or 'vertices', got {args.sphere_surface!r}")
    if args.normals not in ("facet", "vertex"):
        raise ValueError(f"--normals must be 'facet' or 'vertex', got {args.normals!r}")
    if args.vertex_weighting not in ("angle", "area"):
        raise ValueError(
            f"--vertex-weighting must be 'angle' or 'area', got {args.vertex_weighting!r}"
        )
    if args.threads is not None:
        if args.threads < 1:
            raise ValueError(f"--threads must be at least 1, got {args.threads}")
        import os

        os.environ["THICKNESS_THREADS"] = str(args.threads)

    allowed = parse_size(args.max_memory) if args.max_memory is not None else available_memory()
    began = time.perf_counter()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        V, F = load_mesh(args.mesh)
    for warning in caught:
        print(f"thickness: warning: {warning.message}", file=sys.stderr)
    _check_memory(methods, F.shape[0], V.shape[0], allowed, args.max_memory is not None)

    results = {}
    for method in methods:
        mean, info, instability = _estimate(method, V, F, args)
        results[method] = mean
        print(_summary(method, len(F), info, mean, instability, args.runs), flush=True)

    if args.out is not None:
        _write_values(args.out, results)
        print(f"wrote {args.out}")
    if args.colored is not None:
        for method, values in results.items():
            path = args.colored
            if len(results) > 1:
                path = path.with_name(f"{path.stem}_{method}{path.suffix}")
            low, high = write_colored_ply(path, V, F, values)
            print(f"wrote {path} (viridis, {method} from {low:.6g} to {high:.6g})")
    print(f"done in {time.perf_counter() - began:.1f} s, peak memory "
          f"{format_size(process_peak_bytes())}")
    return 0


def _check_memory(methods, facets, vertices, allowed, given):
    """Refuse a mesh whose estimates would need more memory than ``allowed`` bytes."""
    if allowed is None:
        return
    method = max(methods, key=lambda m: memory_needed(m, facets, vertices))
    needed = memory_needed(method, facets, vertices)
    if needed > allowed:
        limit = f"--max-memory {format_size(allowed)}" if given else (
            f"the {format_size(allowed)} this machine has available")
        raise ValueError(f"{method} needs about {format_size(needed)} for {facets:,} facets, "
                         f"more than {limit}: simplify the mesh, or raise --max-memory if "
                         "you know better")


def _estimate(method, V, F, args):
    if method == "t":
        parameters = {
            "n_tilde": args.n_tilde, "m": args.m, "k": args.k, "k_over_n": args.k_over_n,
            "rays": args.t_rays, "cone_angle": args.t_cone_angle, "step": args.step,
            "tau": args.tau, "iterations": args.iterations, "d_max": args.d_max,
            "normals": args.normals, "vertex_weighting": args.vertex_weighting,
            "queries_in_cloud": args.queries_in_cloud, "bounded_search": args.bounded_search,
        }
    elif method == "sdf":
        parameters = {
            "rays": args.sdf_rays, "cone_angle": args.sdf_cone_angle,
            "smoothing_iterations": args.smoothing_iterations,
        }
    elif method == "libigl_sdf":
        parameters = {"rays": args.libigl_rays}
    elif method == "inscribed_sphere":
        parameters = {"surface": args.sphere_surface}
    else:  # an estimator registered without command-line settings: its defaults
        parameters = {}
    estimate = estimators.estimator(method).estimate
    runs, infos = [], []
    seeds = range(args.seed, args.seed + args.runs)
    if estimators.deterministic(method):  # every seed gives the same values: run it once
        seeds = seeds[:1]
    if method == "t":
        parameters["progress"] = True
    for seed in tqdm(seeds, desc=f"{method}: runs", unit="run", disable=len(seeds) == 1):
        if method == "sdf":
            with tqdm(total=len(F), desc="sdf: facets cast", unit="facet") as bar:
                values, info = estimate(V, F, seed=seed, return_info=True,
                                        progress=bar.update, **parameters)
        else:
            values, info = estimate(V, F, seed=seed, return_info=True, **parameters)
        runs.append(values)
        infos.append(info)
    runs = np.array(runs if len(runs) == args.runs else runs * args.runs)
    mean = runs.mean(axis=0)
    instability = None
    if args.runs > 1:
        with np.errstate(invalid="ignore", divide="ignore"):
            local = runs.std(axis=0) / mean
        instability = float(np.nanmean(local)) if np.isfinite(local).any() else float("nan")
    info = dict(infos[0])
    info["rays"] = sum(i["rays"] for i in infos)
    info["seconds"] = sum(i["seconds"] for i in infos)
    return mean, info, instability


def _summary(method, nf, info, values, instability, runs):
    finite = values[np.isfinite(values)]
    if len(finite):
        spread = (f"min {finite.min():.6g}  median {np.median(finite):.6g}  "
                  f"max {finite.max():.6g}")
    else:
        spread = "no finite value"
    parts = [f"{method}: {nf} facets"]
    if info.get("k") is not None:
        parts.append(f"n={info['n']} k={info['k']}")
    parts.append(f"{info['rays']} rays  {info['seconds']:.2f} s")
    if runs > 1 and estimators.deterministic(method):
        parts.append(f"{runs} runs, global instability 0 by construction (deterministic: "
                     "computed once)")
    elif runs > 1:
        parts.append(f"{runs} runs, global instability {100 * instability:.3f}%")
    parts.append(spread)
    missing = nf - len(finite)
    if missing:
        parts.append(f"{missing} facets without a value (NaN)")
    return "  ".join(parts)


def _write_values(path, results):
    with atomic_output(path) as temporary:
        if path.suffix.lower() == ".npy":
            values = list(results.values())
            np.save(temporary, values[0] if len(values) == 1 else np.column_stack(values))
        else:
            columns = list(results)
            table = np.column_stack([results[c] for c in columns])
            np.savetxt(temporary, table, delimiter=",", header=",".join(columns), comments="",
                       fmt="%.17g")


if __name__ == "__main__":
    sys.exit(main())
