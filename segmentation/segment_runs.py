"""Workflow step: segment one mesh from the per-facet mean of an estimator's runs."""

import json
import time
import warnings

import numpy as np

from meshes.read_ply import read_ply
from pipeline import atomic_output
from pipeline.read_array import read_array
from pipeline.workflow_step import run_step
from segmentation.cgal_segmentation import cgal_segmentation
from segmentation.fill_missing_values import fill_missing_values
from segmentation.interior_edges import interior_edges
from segmentation.rand_index import rand_index
from segmentation.segment_by_thickness import segment_by_thickness
from thickness.cgal.run import CGAL_TOOL


def segment_runs(mesh, runs, labels_out, info_out, *, clusters, smoothing_lambda, seed,
                 graph_cut="cgal"):
    """Segment ``mesh`` from the facet-wise mean of ``runs`` and write the segment labels.

    Parameters
    ----------
    mesh : str or Path
        The mesh the runs were computed on.
    runs : str or Path
        ``.npy`` of shape ``(q, nf)``: the estimator's seeded runs (NaN where a facet has
        no value; a facet NaN in every run is filled by :func:`segment_by_thickness`).
    labels_out : str or Path
        ``.npy``, ``(nf,)`` int64: the segment of every facet, ``0 .. s - 1``; all -1 (and
        ``segments`` NaN in the info) when no run gives any facet a value (a refused mesh).
    info_out : str or Path
        JSON: ``facets, segments, clusters`` (the number of non-empty clusters),
        ``clusters_asked, smoothing_lambda, seed, graph_cut, seconds``; and CGAL's own
        segmentation of the same values beside ours (``segmentation_from_sdf_values``, when
        CGAL was built): ``cgal_segments``, ``rand_index_cgal`` (ours against CGAL's, 1 when
        they agree on every facet pair), ``cgal_seconds``, or ``cgal_error`` (CGAL's reason).
    clusters, smoothing_lambda, seed, graph_cut
        As in :func:`segment_by_thickness`.

    Returns
    -------
    (nf,) int64
    """
    V, F = read_ply(mesh)
    values = read_array(runs)
    if values.ndim != 2 or values.shape[1] != len(F):
        raise ValueError(f"{runs} holds shape {values.shape}, not (q, {len(F)}) for the "
                         f"{len(F)} facets of {mesh}: recompute the runs")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # a facet NaN in every run stays NaN
        mean = np.nanmean(values, axis=0)
    began = time.perf_counter()
    if np.isnan(mean).all():  # the estimator refused the mesh (its runs' info says why)
        return _write_unsegmented(labels_out, info_out, len(F), clusters, smoothing_lambda, seed)
    segments, cluster_labels = segment_by_thickness(
        V, F, mean, clusters=clusters, smoothing_lambda=smoothing_lambda, seed=seed,
        graph_cut=graph_cut)
    info = {"facets": len(F), "segments": int(segments.max()) + 1,
            "clusters": len(np.unique(cluster_labels)), "clusters_asked": int(clusters),
            "smoothing_lambda": float(smoothing_lambda), "seed": int(seed),
            "graph_cut": graph_cut, "seconds": time.perf_counter() - began}
    info.update(_beside_cgal(V, F, mean, segments, clusters, smoothing_lambda))
    with atomic_output(labels_out) as temporary:
        np.save(temporary, np.asarray(segments, dtype=np.int64))
    with atomic_output(info_out) as temporary, open(temporary, "w") as handle:
        json.dump(info, handle, indent=1)
    print(f"{info['segments']} segments ({info['clusters']} clusters) of {len(F)} facets in "
          f"{info['seconds']:.2f} s -> {labels_out}")
    return segments


def _beside_cgal(V, F, mean, segments, clusters, smoothing_lambda):
    """CGAL's segmentation of the same (filled) values, and how far ours is from it."""
    if not CGAL_TOOL.exists():
        return {"cgal_error": "CGAL is not built (docs/cgal.md)"}
    began = time.perf_counter()
    try:
        filled = fill_missing_values(mean, interior_edges(V, F)[0])
        theirs = cgal_segmentation(V, F, filled, clusters=clusters,
                                   smoothing_lambda=smoothing_lambda)
    except ValueError as error:  # CGALError is one: CGAL refused or failed on this mesh
        return {"cgal_error": str(error).splitlines()[0]}
    return {"cgal_segments": int(theirs.max()) + 1,
            "rand_index_cgal": float(rand_index(segments, theirs)),
            "cgal_seconds": time.perf_counter() - began}


def _write_unsegmented(labels_out, info_out, nf, clusters, smoothing_lambda, seed):
    """Labels -1 and no segment count, for runs without any value."""
    segments = np.full(nf, -1, dtype=np.int64)
    info = {"facets": nf, "segments": float("nan"), "clusters": 0,
            "clusters_asked": int(clusters), "smoothing_lambda": float(smoothing_lambda),
            "seed": int(seed), "seconds": 0.0, "refused": "the runs give no facet a value"}
    with atomic_output(labels_out) as temporary:
        np.save(temporary, segments)
    with atomic_output(info_out) as temporary, open(temporary, "w") as handle:
        json.dump(info, handle, indent=1)
    print(f"not segmented: the runs give no facet a value -> {labels_out}")
    return segments


def _main(snakemake):
    segment_runs(snakemake.input.mesh, snakemake.input.runs, snakemake.output.labels,
                 snakemake.output.info, **snakemake.params.settings)


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
