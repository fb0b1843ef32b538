"""Workflow step: write a reference mesh (and, for an analytic shape, its exact thickness)."""

import numpy as np

from analytic import facet_truth, make_shape
from meshes import load_benchmark_mesh, load_mesh
from meshes.download_mesh import check_sha256
from meshes.weld_vertices import WELD_TOLERANCE
from meshes.write_ply import write_ply
from pipeline import atomic_output
from pipeline.workflow_step import run_step


def reference_mesh(spec, mesh_out, truth_out=None):
    """Write the reference mesh described by ``spec`` as a lossless PLY.

    Parameters
    ----------
    spec : dict
        An entry of :func:`analytic.mesh_catalog.mesh_catalog`: an analytic shape (built
        with its ``params`` and ``resolution``), a ``file`` (read with
        :func:`meshes.load_benchmark_mesh`: vertex copies welded, a triangle soup refused)
        or a ``pose_set`` (its first file, read with :func:`meshes.load_mesh`, unwelded
        so that its poses keep the same vertices); written in face order. A file given with
        a sha256 is checked against it first.
    mesh_out : str or Path
    truth_out : str or Path, optional
        For an analytic shape: ``(nf,)`` float64 .npy of the exact thickness g(f).

    Returns
    -------
    nf : int
        The number of facets written.
    """
    if spec["kind"] == "analytic":
        V, F = make_shape(spec["shape"], **spec["params"], **spec["resolution"])
        source = f"{spec['shape']} {spec['params']} {spec['resolution']}"
    else:
        path = spec["file"] if spec["kind"] == "file" else spec["files"][0]
        if spec["sources"][0]["sha256"]:
            check_sha256(path, spec["sources"][0]["sha256"])
        if spec["kind"] == "file":
            V, F, merged = load_benchmark_mesh(path)
            if merged:
                print(f"{path}: merged {merged} copies of vertices (closer than "
                      f"{WELD_TOLERANCE:g} of the bounding-box diagonal)")
        else:
            V, F = load_mesh(path)
        source = path
    write_ply(mesh_out, V, F)
    print(f"{source}: {len(F)} facets, {len(V)} vertices -> {mesh_out}")
    if truth_out is not None:
        if spec["kind"] != "analytic":
            raise ValueError("only an analytic shape has an exact thickness")
        truth = facet_truth(spec["shape"], V, F, **spec["params"])
        with atomic_output(truth_out) as temporary:
            np.save(temporary, truth)
        print(f"exact thickness from {truth.min():.6g} to {truth.max():.6g} -> {truth_out}")
    return len(F)


def _main(snakemake):
    truth = getattr(snakemake.output, "truth", None)
    reference_mesh(snakemake.params.spec, snakemake.output.mesh, truth)


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
