"""``python -m distortions NAME LEVEL IN OUT [--seed N]``: distort a mesh file."""

import argparse
import sys
from pathlib import Path

import numpy as np
import trimesh

from meshes import load_mesh
from pipeline import atomic_output

from . import apply, names

# Suffixes that trimesh writes as one self-contained file holding the faces.
FORMATS = ("obj", "off", "ply", "stl", "glb")


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        # One line, no usage block: the caller's log stays one line per failure.
        self.exit(2, f"{self.prog}: error: {message}\n")


def main(argv=None):
    """Run the command line; returns nothing, exits with status 2 on bad input."""
    parser = _Parser(
        prog="distortions",
        description="Write a distorted copy of a triangle mesh (Section 5.3).",
    )
    parser.add_argument("name", help="one of: " + ", ".join(names()))
    parser.add_argument("level", help="distortion level (python -c 'import distortions; "
                        "print(distortions.level_label(NAME))' says what it means)")
    parser.add_argument("input", type=Path, help="mesh file that trimesh reads")
    parser.add_argument("output", type=Path, help="output mesh, format from the suffix: "
                        + ", ".join("." + suffix for suffix in FORMATS))
    parser.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    args = parser.parse_args(argv)

    if args.name not in names():
        parser.error(f"unknown distortion {args.name!r}: choose one of {', '.join(names())}")
    suffix = args.output.suffix.lower().lstrip(".")
    if suffix not in FORMATS:
        parser.error(f"{args.output}: unknown output format {args.output.suffix!r}: "
                     f"use one of {', '.join('.' + s for s in FORMATS)}")
    try:
        level = float(args.level)
    except ValueError:
        parser.error(f"level {args.level!r} is not a number")
    try:
        V, F = load_mesh(args.input)
        V2, F2 = apply(args.name, V, F, level, seed=args.seed)
        _write(V2, F2, args.output, suffix)
    except (ValueError, OSError) as error:
        parser.error(str(error).splitlines()[0] if str(error) else type(error).__name__)
    print(f"{args.name} at level {level:g} (seed {args.seed}): {args.input} ({len(F)} facets, "
          f"{len(V)} vertices) -> {args.output} ({len(F2)} facets, {len(V2)} vertices)")


def _write(V, F, path, suffix):
    mesh = trimesh.Trimesh(np.asarray(V), np.asarray(F), process=False)
    # A reader (or an interrupted Snakemake job) never sees a half-written file.
    with atomic_output(path) as temporary:
        mesh.export(temporary, file_type=suffix)


if __name__ == "__main__":
    sys.exit(main())
