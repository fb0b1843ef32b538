"""``python -m segmentation MESH``: segment any mesh file by its thickness."""

import argparse
import sys
import warnings
from pathlib import Path

import numpy as np

from meshes import MeshError, load_mesh
from pipeline import atomic_output

from .segment_by_thickness import segment_by_thickness
from .write_segment_ply import write_segment_ply

PROG = "segmentation"


class _Parser(argparse.ArgumentParser):
    # argparse's own errors print the usage first; every error here is one line
    def error(self, message):
        print(f"{PROG}: error: {message}", file=sys.stderr)
        raise SystemExit(2)


def build_parser():
    parser = _Parser(
        prog=f"python -m {PROG}",
        description="Segment a triangle mesh by its per-facet thickness (Shapira et al. as "
        "CGAL implements it; the paper's Section 5.4). Writes PREFIX_segments.ply (a colour "
        "per segment) and PREFIX_segments.npy (the segment of each facet, in face order).",
    )
    parser.add_argument("mesh", type=Path, help="any mesh file trimesh reads (.obj .off .ply ...)")
    # no argparse choices: a bad value gets the same one-line error as every other option
    parser.add_argument("--estimator", default="t", metavar="{t,sdf}",
                        help="thickness estimator to segment by, the robust t or delta_SDF "
                        "(default t); ignored with --values")
    parser.add_argument("--values", type=Path,
                        help="per-facet thickness instead of running the estimator: .npy of "
                        "shape (nf,), or (q, nf) runs, averaged over the runs (NaN allowed)")
    parser.add_argument("--runs", type=int, default=1,
                        help="average this many seeded runs of the estimator (default 1)")
    parser.add_argument("--clusters", type=int, default=5,
                        help="Gaussian components of the soft clustering (default 5)")
    parser.add_argument("--smoothing-lambda", type=float, default=0.26,
                        help="weight of the dihedral-angle term, >= 0 (default 0.26)")
    parser.add_argument("--seed", type=int, default=0,
                        help="seed of the estimator's first run and of the clustering (default 0)")
    parser.add_argument("--out", type=Path,
                        help="output prefix (default: the mesh path without its suffix)")
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        return _run(args)
    except (MeshError, ValueError, OSError) as error:
        print(f"{PROG}: error: {error}", file=sys.stderr)
        return 2


def _run(args):
    if args.estimator not in ("t", "sdf"):
        raise ValueError(f"--estimator must be 't' or 'sdf', got {args.estimator!r}")
    if args.clusters < 1:
        raise ValueError(f"--clusters must be at least 1, got {args.clusters}")
    if not np.isfinite(args.smoothing_lambda) or args.smoothing_lambda < 0:
        raise ValueError(f"--smoothing-lambda must be a finite number >= 0, "
                         f"got {args.smoothing_lambda}")
    if args.runs < 1:
        raise ValueError(f"--runs must be at least 1, got {args.runs}")
    prefix = args.out if args.out is not None else args.mesh.with_suffix("")

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        V, F = load_mesh(args.mesh)
    for warning in caught:
        print(f"{PROG}: warning: {warning.message}", file=sys.stderr)

    if args.values is not None:
        values, source = _read_values(args.values, len(F)), args.values.name
    else:
        values, source = _estimate(args.estimator, V, F, args.seed, args.runs), args.estimator

    segments, clusters = segment_by_thickness(
        V, F, values, clusters=args.clusters, smoothing_lambda=args.smoothing_lambda,
        seed=args.seed,
    )
    ply = prefix.with_name(f"{prefix.name}_segments.ply")
    npy = prefix.with_name(f"{prefix.name}_segments.npy")
    write_segment_ply(ply, V, F, segments)
    with atomic_output(npy) as temporary:
        np.save(temporary, segments)
    count = int(segments.max()) + 1
    print(f"{count} segments ({len(np.unique(clusters))} clusters, {len(F)} facets, "
          f"thickness from {source})")
    print(f"wrote {ply} and {npy}")
    return 0


def _read_values(path, nf):
    try:
        values = np.load(path, allow_pickle=False)
    except (OSError, ValueError) as error:
        raise ValueError(f"{path}: cannot read it as a .npy array ({error})") from None
    if not np.issubdtype(values.dtype, np.number) or values.ndim not in (1, 2):
        raise ValueError(f"{path}: need numbers of shape (nf,) or (q, nf), got {values.dtype} "
                         f"{values.shape}")
    if values.shape[-1] != nf:
        raise ValueError(f"{path}: {values.shape[-1]} values for a mesh of {nf} facets: give "
                         "one value per facet, in face order")
    values = values.astype(np.float64)
    if values.ndim == 2:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN facets stay NaN
            values = np.nanmean(values, axis=0)
    return values


def _estimate(method, V, F, seed, runs):
    import thickness

    estimator = thickness.robust if method == "t" else thickness.sdf
    runs = np.array([estimator(V, F, seed=seed + i) for i in range(runs)])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN facets stay NaN
        return np.nanmean(runs, axis=0)  # as the workflow averages the runs


if __name__ == "__main__":
    sys.exit(main())
