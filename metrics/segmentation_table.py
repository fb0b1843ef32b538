"""Workflow step: how many segments each segmentation has and how well it keeps its parts."""

import numpy as np

from metrics._table import load_json, tabulate
from pipeline.read_array import read_array
from pipeline.workflow_step import run_step
from segmentation.rand_index import rand_index

COLUMNS = ["mesh", "distortion", "level", "method", "facets", "segments", "clusters",
           "reference_segments", "segment_change", "rand_index_reference", "rand_index_parts",
           "cgal_segments", "rand_index_cgal"]


def segmentation_table(rows, out):
    """Write ``segmentation.csv``: segment counts, their change and Rand indices.

    ``segment_change`` is ``|s - s_0| / s_0``, the relative change of the number of segments
    ``s`` against the undistorted mesh's ``s_0`` (Figure 18 of the paper). The Rand indices
    (:func:`segmentation.rand_index`, unweighted: every facet pair counts once, as in the
    Princeton Segmentation Benchmark) are taken on the reference facets: a distorted mesh's
    segment of reference facet ``f`` is that of ``f`` itself for one-to-one distortions and of
    its nearest facet (the robustness benchmark's mapping) otherwise. ``rand_index_reference``
    compares with the undistorted mesh's segmentation by the same method, ``rand_index_parts``
    with the ground-truth parts where the mesh has them (the articulated figure; empty
    elsewhere). ``cgal_segments`` and ``rand_index_cgal`` are CGAL's own segmentation of the
    same values and ours against it (:func:`segmentation.segment_runs`; empty where CGAL was
    not built or refused the mesh).

    Parameters
    ----------
    rows : list of dict
        ``mesh, distortion, level, method`` and the paths ``labels, info,
        reference_labels, reference_info`` with ``mapping`` and ``parts`` (None when not
        needed).
    out : str or Path

    Returns
    -------
    pandas.DataFrame
    """
    def values(row):
        info = load_json(row["info"])
        reference_segments = load_json(row["reference_info"])["segments"]
        labels = read_array(row["labels"])
        reference = read_array(row["reference_labels"])
        on_reference = labels[read_array(row["mapping"])] if row.get("mapping") else labels
        if len(on_reference) != len(reference):
            raise ValueError(f"{row['labels']} has {len(on_reference)} labels for the "
                             f"{len(reference)} reference facets: recompute the segmentation")
        parts = rand_index(on_reference, read_array(row["parts"])) if row.get("parts") else np.nan
        return {
            "facets": info["facets"], "segments": info["segments"], "clusters": info["clusters"],
            "reference_segments": reference_segments,
            "segment_change": abs(info["segments"] - reference_segments) / reference_segments,
            "rand_index_reference": rand_index(on_reference, reference),
            "rand_index_parts": parts,
            "cgal_segments": info.get("cgal_segments", np.nan),
            "rand_index_cgal": info.get("rand_index_cgal", np.nan),
        }

    return tabulate(rows, COLUMNS, out, values)


def _main(snakemake):
    segmentation_table(snakemake.params.rows, snakemake.output[0])


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
