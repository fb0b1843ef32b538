"""Workflow step: the ground-truth part of every facet of the articulated figure."""

import numpy as np

from analytic.articulated_figure_parts import articulated_figure_parts
from meshes.read_ply import read_ply
from pipeline import atomic_output
from pipeline.workflow_step import run_step


def reference_parts(mesh, out):
    """Write ``(nf,)`` int64: the capsule each facet's centroid belongs to.

    Parameters
    ----------
    mesh : str or Path
        The articulated figure's reference mesh.
    out : str or Path
        ``.npy``.

    Returns
    -------
    (nf,) int64
    """
    V, F = read_ply(mesh)
    parts = np.asarray(articulated_figure_parts(V[F].mean(axis=1)), dtype=np.int64)
    with atomic_output(out) as temporary:
        np.save(temporary, parts)
    print(f"{len(F)} facets in {len(np.unique(parts))} parts -> {out}")
    return parts


def _main(snakemake):
    reference_parts(snakemake.input.mesh, snakemake.output[0])


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
