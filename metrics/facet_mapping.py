"""Workflow step: the image f' of every reference facet in a re-tessellated mesh."""

import numpy as np

from meshes.read_ply import read_ply
from metrics import nearest_facets
from pipeline import atomic_output
from pipeline.workflow_step import run_step


def facet_mapping(reference, distorted, out):
    """Write ``(nf,)`` int64: the facet of ``distorted`` nearest to each reference centroid.

    For the distortions that do not keep the facets one-to-one (simplification,
    remeshing), SPEC section 7: point-to-triangle distance from the centroid of ``f``.

    Parameters
    ----------
    reference, distorted : str or Path
        Mesh files.
    out : str or Path
        ``.npy``.

    Returns
    -------
    (nf,) int64
    """
    V, F = read_ply(reference)
    V2, F2 = read_ply(distorted)
    mapping = nearest_facets(V, F, V2, F2)
    with atomic_output(out) as temporary:
        np.save(temporary, mapping)
    print(f"{len(F)} reference facets -> {len(F2)} facets ({len(np.unique(mapping))} used)")
    return mapping


def _main(snakemake):
    facet_mapping(snakemake.input.reference, snakemake.input.distorted, snakemake.output[0])


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
