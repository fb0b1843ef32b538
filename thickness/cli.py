"""``thickness MESH``: the estimators on any mesh file, from the command line."""

import argparse
import inspect
import sys
import time
import warnings
from pathlib import Path

import numpy as np
from tqdm import tqdm

from meshes import MeshError, load_mesh
from pipeline import atomic_output
from thickness import estimators
from thickness.bench.peak_memory import process_peak_bytes
from thickness.memory_needed import available_memory, format_size, memory_needed, parse_size
from thickness.write_colored_ply import write_colored_ply

OUT_SUFFIXES = (".npy", ".csv")

#: The command-line names and help of the estimators' settings: option -> (estimator, keyword,
#: help). An option's default and type are the keyword's default in the estimator's signature,
#: the single source of Table 3's defaults; every other setting of every registered estimator
#: gets an option --ESTIMATOR-KEYWORD of its own (_add_setting_options).
SETTING_OPTIONS = {
    "--n-tilde": ("t", "n_tilde", "normalised sampling size"),
    "--m": ("t", "m", "patch size in facets for k"),
    "--k": ("t", "k", "neighbours to average (overrides --m)"),
    "--k-over-n": ("t", "k_over_n", "hold k/n at this ratio"),
    "--t-rays": ("t", "rays", "rays per round"),
    "--t-cone-angle": ("t", "cone_angle", "first half-opening, degrees"),
    "--step": ("t", "step", "half-opening decrease per round"),
    "--tau": ("t", "tau", "variation threshold"),
    "--iterations": ("t", "iterations", "rounds after the first"),
    "--d-max": ("t", "d_max", "search bound / bbox diagonal"),
    "--normals": ("t", "normals", ("inward normal of samples and queries: the facet's, or "
                  "interpolated vertex normals {facet,vertex}")),
    "--vertex-weighting": ("t", "vertex_weighting", ("weighting of the facet normals into "
                           "vertex normals {angle,area}")),
    "--no-queries-in-cloud": ("t", "queries_in_cloud", ("leave the query points out of the "
                              "half-diameter cloud D")),
    "--unbounded-search": ("t", "bounded_search", ("the paper's Algorithm 3 literally: a query "
                           "that sees nothing walks all of D (default: it stops at "
                           "max(d_max, l_B) and is NaN)")),
    "--sdf-rays": ("sdf", "rays", "rays per facet"),
    "--sdf-cone-angle": ("sdf", "cone_angle", "half-opening, degrees"),
    "--smoothing-iterations": ("sdf", "smoothing_iterations", "bilateral passes"),
    "--libigl-rays": ("libigl_sdf", "rays", "directions per facet"),
    "--sphere-surface": ("inscribed_sphere", "surface", ("what the ball must not cross: the "
                         "triangles or the vertices {mesh,vertices}")),
}
#: The schema of the workflow's config, whose estimator blocks bound each setting.
SCHEMA = Path(__file__).resolve().parents[1] / "config" / "schema.yaml"
#: Keywords of an estimator that are not settings.
_NOT_SETTINGS = {"seed", "return_info", "progress", "coherent", "queries"}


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
    parser.add_argument("--view", type=Path, metavar="PAGE.html",
                        help="an interactive 3D page of the mesh coloured by each method, "
                        "panels side by side with linked cameras (opens from disk, no server)")
    parser.add_argument("--view-max-facets", type=int, default=200_000, metavar="N",
                        help="draw a larger mesh decimated to N facets in --view (default "
                        "200000)")
    parser.add_argument("--threads", type=int, help="ray-casting threads (default: every core)")
    parser.add_argument("--max-memory", metavar="SIZE",
                        help="refuse, before any work, a mesh whose estimate would need more "
                        "memory than this (e.g. 8G, 500M; default: what the machine has "
                        "available)")
    _add_setting_options(parser)
    return parser


def estimator_settings(method):
    """The settings of estimator ``method``: keyword -> its default, from its signature.

    Parameters
    ----------
    method : str
        A registered estimator.

    Returns
    -------
    dict
        Every keyword-only argument of its ``estimate`` with a default, but the seed, the
        progress and the return flags.
    """
    parameters = inspect.signature(estimators.estimator(method).estimate).parameters
    return {name: p.default for name, p in parameters.items()
            if p.kind is p.KEYWORD_ONLY and p.default is not p.empty and name not in _NOT_SETTINGS}


def _add_setting_options(parser):
    """One option per setting of every registered estimator, its default its signature's."""
    named = {(method, keyword): option for option, (method, keyword, _) in SETTING_OPTIONS.items()}
    for method in estimators.names():
        group = parser.add_argument_group(f"{method} settings (defaults: Table 3, or the "
                                          "estimator's own)")
        for keyword, default in estimator_settings(method).items():
            option = named.get((method, keyword),
                               f"--{method}-{keyword}".replace("_", "-"))
            words = SETTING_OPTIONS.get(option, (None, None, (
                f"turn off {method}'s {keyword}" if default is True else
                f"{method}'s {keyword}")))[2]
            dest = f"{method}__{keyword}"
            if isinstance(default, bool):
                flag = option if option in SETTING_OPTIONS else (
                    f"--{method}-no-{keyword}".replace("_", "-") if default else option)
                group.add_argument(flag, dest=dest, action="store_false" if default
                                   else "store_true", help=words)
            else:
                kind = type(default) if default is not None else (
                    int if keyword == "k" else float)
                group.add_argument(option, dest=dest, type=kind, default=default,
                                   metavar=keyword.upper(),
                                   help=f"{words} (%(default)s)" if default is not None
                                   else words)


def _settings(method, args):
    """The settings of ``method`` that the command line gives (its defaults otherwise)."""
    return {keyword: getattr(args, f"{method}__{keyword}") for keyword in estimator_settings(method)}


def _check_settings(args):
    """Refuse, before the mesh is read, a setting outside what config/schema.yaml allows.

    Every estimator's settings are checked, whichever ``--method`` runs: a bad value of an
    option is a mistake even where it goes unused. Without the schema (an installed package
    beside no checkout) the estimators check their own settings when they run.
    """
    import jsonschema
    import yaml

    if not SCHEMA.is_file():
        return
    properties = yaml.safe_load(SCHEMA.read_text())["properties"]
    options = {(method, keyword): option for option, (method, keyword, _) in SETTING_OPTIONS.items()}
    for method in estimators.names():
        block = properties.get(method, {}).get("properties", {})
        for keyword, value in _settings(method, args).items():
            rule = block.get(keyword)
            if rule is None or value is None:
                continue
            option = options.get((method, keyword), f"--{method}-{keyword}".replace("_", "-"))
            if "enum" in rule and value not in rule["enum"]:
                raise ValueError(f"{option} must be " + " or ".join(map(repr, rule["enum"]))
                                 + f", got {value!r}")
            try:
                jsonschema.validate(value, {k: v for k, v in rule.items() if k != "default"})
            except jsonschema.ValidationError as error:
                raise ValueError(f"{option}: {error.message}") from None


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
    _check_settings(args)
    for method in methods:
        reason = estimators.unavailable(method)
        if reason is not None:
            raise ValueError(f"--method {method} cannot run here: {reason}")
    if args.out is not None and args.out.suffix.lower() not in OUT_SUFFIXES:
        raise ValueError(f"--out must end in .npy or .csv, got {args.out.name}")
    if args.colored is not None and args.colored.suffix.lower() != ".ply":
        raise ValueError(f"--colored must end in .ply, got {args.colored.name}")
    if args.view is not None and args.view.suffix.lower() not in (".html", ".htm"):
        raise ValueError(f"--view must end in .html, got {args.view.name}")
    if args.view_max_facets < 100:
        raise ValueError(f"--view-max-facets must be at least 100, got {args.view_max_facets}")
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
    if args.view is not None:
        _write_view(args, V, F, results)
    print(f"done in {time.perf_counter() - began:.1f} s, peak memory "
          f"{format_size(process_peak_bytes())}")
    return 0


def _write_view(args, V, F, results):
    from meshes.viewer import Layer, write_viewer_page

    layers = [Layer(estimators.plain_label(m), "thickness", values) for m, values in results.items()]
    runs = f"the mean of {args.runs} seeded runs of" if args.runs > 1 else "one run of"
    info = write_viewer_page(
        args.view, V, F, layers, title=f"{args.mesh.name}: thickness in 3D",
        max_facets=args.view_max_facets,
        note=f"{runs} each estimator ({', '.join(results)}) from thickness {args.mesh.name}; "
             "thickness is a radius in the mesh's units.")
    print(f"wrote {args.view} ({info['facets']:,} facets drawn, {info['bytes'] / 1e6:.1f} MB)")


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
    parameters = _settings(method, args)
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
