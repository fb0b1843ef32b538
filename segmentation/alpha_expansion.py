"""Alpha-expansion graph cut of a labelling with a Potts pairwise term."""

import maxflow
import numpy as np

from .labeling_energy import labeling_energy

#: CGAL's ``tolerance``: a move must lower the energy by more than this, relative.
TOLERANCE = 1e-10


def alpha_expansion(costs, pairs, weights, labels):
    """Minimise :func:`labeling_energy` by expansion moves, from ``labels``.

    The algorithm of Boykov, Veksler and Zabih (2001) as CGAL's ``alpha_expansion_graphcut``
    runs it: for each label ``alpha`` in turn, the best labelling in which any facet may switch
    to ``alpha`` is one binary minimum cut. A facet node is joined to the source with its cost
    of ``alpha`` and to the sink with its cost of its current label (an uncuttable capacity if
    that is ``alpha``); ending on the sink side means taking ``alpha``. An edge whose facets
    share a label other than ``alpha`` is one edge of its weight; an edge whose facets differ
    gets an auxiliary node joined to both (weight 0 towards a facet already ``alpha``) and to
    the sink by the weight. A move is kept when it lowers the energy by more than ``1e-10``
    relative; sweeps over the labels repeat until no move lowers it. With two labels the result
    is a global minimum (the binary energy is submodular, so a labelling that neither move
    improves cannot be beaten); with more it is within a factor 2 of the minimum for a Potts
    term.

    CGAL cuts with Boykov-Kolmogorov's MAXFLOW 2.21; this uses the same algorithm's
    v3 through PyMaxflow, and compares energies computed from the labelling rather than the
    flow.

    Parameters
    ----------
    costs : (nf, k) float
        Non-negative data costs.
    pairs : (ne, 2) int
    weights : (ne,) float
        Non-negative.
    labels : (nf,) int
        The initial labelling, in ``0 .. k-1``.

    Returns
    -------
    labels : (nf,) int64
    """
    costs = np.asanyarray(costs, dtype=np.float64)
    pairs = np.asanyarray(pairs, dtype=np.int64).reshape(-1, 2)
    weights = np.asanyarray(weights, dtype=np.float64)
    labels = np.array(labels, dtype=np.int64)
    nf, k = costs.shape if costs.ndim == 2 else (0, 0)
    if costs.ndim != 2 or not np.all(np.isfinite(costs)) or np.any(costs < 0):
        raise ValueError("costs must be an (nf, k) array of finite non-negative numbers")
    if labels.shape != (nf,) or (nf and (labels.min() < 0 or labels.max() >= k)):
        raise ValueError(f"labels must be (nf,) = ({nf},) integers in [0, {k - 1}]")
    if weights.shape != (len(pairs),) or not np.all(np.isfinite(weights)) or np.any(weights < 0):
        raise ValueError(f"weights must be ({len(pairs)},) finite non-negative numbers")
    if len(pairs) and (pairs.min() < 0 or pairs.max() >= nf):
        raise ValueError(f"pairs must index facets in [0, {nf - 1}]")

    # more than any labelling's energy, so more than the minimum cut of any move
    uncuttable = costs.max(axis=1).sum() + weights.sum() + 1.0
    energy = labeling_energy(labels, costs, pairs, weights)
    improved = k > 1
    while improved:
        improved = False
        for alpha in range(k):
            moved = _expansion_move(costs, pairs, weights, labels, alpha, uncuttable)
            moved_energy = labeling_energy(moved, costs, pairs, weights)
            if energy - moved_energy > TOLERANCE * moved_energy:
                labels, energy, improved = moved, moved_energy, True
    return labels


def _expansion_move(costs, pairs, weights, labels, alpha, uncuttable):
    nf = len(labels)
    p, q = pairs[:, 0], pairs[:, 1]
    label_p, label_q = labels[p], labels[q]
    same = (label_p == label_q) & (label_p != alpha)
    differ = label_p != label_q
    n_aux = int(np.count_nonzero(differ))

    graph = maxflow.Graph[float](nf + n_aux, 2 * n_aux + np.count_nonzero(same))
    graph.add_nodes(nf + n_aux)
    nodes = np.arange(nf + n_aux)  # a fresh graph numbers its nodes from 0
    facets, aux = nodes[:nf], nodes[nf:]
    keep = np.where(labels == alpha, uncuttable, costs[np.arange(nf), labels])
    graph.add_grid_tedges(facets, costs[:, alpha], keep)
    if np.any(same):
        graph.add_edges(facets[p[same]], facets[q[same]], weights[same], weights[same])
    if n_aux:
        w = weights[differ]
        to_p = np.where(label_p[differ] == alpha, 0.0, w)
        to_q = np.where(label_q[differ] == alpha, 0.0, w)
        graph.add_edges(aux, facets[p[differ]], to_p, to_p)
        graph.add_edges(aux, facets[q[differ]], to_q, to_q)
        graph.add_grid_tedges(aux, np.zeros(n_aux), w)
    graph.maxflow()
    takes_alpha = graph.get_grid_segments(facets)
    return np.where(takes_alpha, alpha, labels)
