"""Segmentation of a mesh from per-facet thickness: Shapira et al. as CGAL implements it."""

import numbers

import numpy as np

from meshes import check_mesh

from .alpha_expansion import alpha_expansion
from .connected_segments import connected_segments
from .data_costs import data_costs
from .fill_missing_values import fill_missing_values
from .interior_edges import interior_edges
from .log_normalize import log_normalize
from .smoothness_weights import smoothness_weights
from .soft_clustering import soft_clustering


def segment_by_thickness(V, F, values, *, clusters=5, smoothing_lambda=0.26, seed=0,
                         graph_cut="cgal"):
    """Segments of ``(V, F)`` from per-facet thickness, as CGAL's ``segmentation_from_sdf_values``.

    The method of Shapira, Shamir and Cohen-Or (2008) that the paper's Section 5.4 applies to
    both estimators, step for step as CGAL's ``Surface_mesh_segmentation`` package runs it
    with its defaults (5 clusters, lambda 0.26):

    1. Facets without a value (NaN) are filled from their edge neighbours, then with the
       minimum (:func:`fill_missing_values`).
    2. Values are normalised linearly to [0, 1], then ``log(5 x + 1) / log 6``
       (:func:`log_normalize`).
    3. A Gaussian mixture of ``clusters`` components is fitted to them, k-means++ and k-means
       then EM (:func:`soft_clustering`); each facet starts in its most probable cluster.
    4. Alpha expansion (:func:`alpha_expansion`) on
       ``sum_f -log(max(P(f | x_f), 5e-6)) + sum over edges cut of w_e``
       (:func:`data_costs`, :func:`labeling_energy`) with ``w_e`` from the dihedral angle of
       each interior edge, concave edges cheap and convex ones dear, scaled by
       ``100 lambda`` (:func:`smoothness_weights`). With ``graph_cut="cgal"`` (the default)
       as CGAL 5.5 computes it: one expansion move, of the thinnest cluster (CGAL's max-flow
       graph keeps its flow from move to move, so it never keeps a second move; see
       :func:`alpha_expansion`); with ``"converged"`` until no move lowers the energy.
    5. Segments are the connected pieces of each cluster, numbered by increasing mean
       thickness (:func:`connected_segments`).

    On the same values this gives CGAL's ``segmentation_from_sdf_values`` segments exactly
    (measured: fish, armadillo, the lion poses, the closed meshes of ``../shared/meshes/db``,
    Rand index 1.0; ``python -m segmentation.compare_cgal``, tests/test_segmentation_cgal.py).

    Differences from CGAL (each detailed where it happens), none of which arises on values
    without NaN: CGAL's SDF post-processing also
    smooths the values bilaterally, which is part of ``thickness.sdf`` already and not applied
    here to either estimator; NaN facets are filled by repeated rather than one-pass neighbour
    means; the k-means++ draws are CGAL's at ``seed=0`` (another seed shifts CGAL's);
    fewer distinct values than ``clusters`` give
    fewer clusters, and a component's deviation is floored, where CGAL asserts; a negative
    ``smoothing_lambda`` is refused (CGAL clamps it to 0); vertices at one position are merged
    and non-manifold edges count as borders, where CGAL needs a halfedge mesh; max-flow is
    PyMaxflow's (Boykov-Kolmogorov v3) rather than MAXFLOW 2.21.

    Parameters
    ----------
    V : (nv, 3) float
    F : (nf, 3) int
        Outward oriented (a closed inside-out mesh is reoriented with a warning, as
        :func:`meshes.check_mesh` does), since convex and concave edges differ.
    values : (nf,) float
        Thickness per facet, e.g. the mean of an estimator's runs; NaN for facets without a
        value. Any unit: only the values' order and ratios of differences matter.
    clusters : int
        Components of the mixture, at least 1.
    smoothing_lambda : float
        Weight of the dihedral-angle term, at least 0; CGAL suggests [0, 1]; 0 gives the soft
        clustering's own labels, larger values fewer segments.
    seed : int
        0 (the default) draws as CGAL does; the same seed gives the same labels.
    graph_cut : {"cgal", "converged"}
        CGAL 5.5's single expansion move, or alpha expansion run to convergence (what CGAL's
        Boost max-flow implementations and its versions before 5.0 compute).

    Returns
    -------
    segments : (nf,) int64
        Segment per facet, ``0 .. s-1``, thinnest on average first.
    clusters : (nf,) int64
        Cluster per facet after the graph cut, ``0 .. k-1`` by increasing mixture mean.
    """
    V, F = check_mesh(V, F)
    values = np.asanyarray(values, dtype=np.float64)
    if values.shape != (len(F),):
        raise ValueError(
            f"need one value per facet ({len(F)}), got shape {values.shape}: pass the values "
            "of this mesh, in face order"
        )
    if np.any(np.isinf(values)):
        raise ValueError("values must be finite or NaN (no value), found inf")
    if np.any(values < 0):
        raise ValueError("thickness values must be >= 0 (a radius), found negative ones")
    if isinstance(clusters, bool) or not isinstance(clusters, numbers.Integral) or clusters < 1:
        raise ValueError(f"clusters must be an integer >= 1, got {clusters!r}")
    if graph_cut not in ("cgal", "converged"):
        raise ValueError(f"graph_cut must be 'cgal' or 'converged', got {graph_cut!r}")

    pairs, corners = interior_edges(V, F)
    weights = smoothness_weights(V, corners, smoothing_lambda)
    filled = fill_missing_values(values, pairs)
    probabilities, _ = soft_clustering(log_normalize(filled), int(clusters), seed=seed)
    costs = data_costs(probabilities)
    labels = alpha_expansion(costs, pairs, weights, np.argmax(probabilities, axis=1),
                             as_cgal=graph_cut == "cgal")
    return connected_segments(labels, pairs, filled), labels
