"""Alpha-expansion graph cut of a labelling with a Potts pairwise term."""

import maxflow
import numpy as np

from .labeling_energy import labeling_energy

#: CGAL's ``tolerance``: a move must lower the energy by more than this, relative.
TOLERANCE = 1e-10


def alpha_expansion(costs, pairs, weights, labels, *, as_cgal=False):
    """Minimise :func:`labeling_energy` by expansion moves, from ``labels``; or CGAL's one move.

    The algorithm of Boykov, Veksler and Zabih (2001) as CGAL's ``alpha_expansion_graphcut``
    runs it: for each label ``alpha`` in turn, the best labelling in which any facet may switch
    to ``alpha`` is one binary minimum cut. In CGAL's graph a facet node is joined to the
    source with its cost of ``alpha`` and to the sink with its cost of its current label (an
    uncuttable capacity if that is ``alpha``); ending on the sink side means taking ``alpha``.
    An edge whose facets share a label other than ``alpha`` is one edge of its weight; an edge
    whose facets differ gets an auxiliary node joined to both (weight 0 towards a facet
    already ``alpha``) and to the sink by the weight. A move is kept when it lowers the energy by more than ``1e-10``
    relative; sweeps over the labels repeat until no move lowers it. With two labels the result
    is a global minimum (the binary energy is submodular, so a labelling that neither move
    improves cannot be beaten); with more it is within a factor 2 of the minimum for a Potts
    term.

    CGAL cuts with Boykov-Kolmogorov's MAXFLOW 2.21; this uses the same algorithm's
    v3 through PyMaxflow, and compares energies computed from the labelling rather than the
    flow. Where several cuts are minimal, a facet that neither terminal's search tree reaches
    takes ``alpha``, as MAXFLOW 2.21's ``what_segment`` decides (its v3 would keep the label):
    the graph is built with its terminals swapped, so that "takes alpha" is v3's default side.

    ``as_cgal=True`` does what CGAL 5.5's ``alpha_expansion_graphcut`` with its default
    implementation (``Alpha_expansion_MaxFlow_tag``) actually computes. It reuses one
    ``MaxFlow::Graph`` for all moves, and ``Graph::clear()`` frees the nodes and arcs but does
    not reset the graph's running ``flow``; so the flow ``max_flow()`` returns for each move
    after the first is the sum of all flows so far, never below the best one, and no move
    after the first is ever kept. The result is the single expansion move of label 0 (the
    thinnest cluster), kept whatever its energy (CGAL's first comparison is against
    ``DBL_MAX``). Measured on fish.obj with CGAL's own SDF and probabilities: energy 279,728
    at the start, 141,583 after that move (CGAL's result, its reported cut equal to it),
    53,035 at convergence (``as_cgal=False``), and only 39% of the facets labelled alike.
    CGAL's Boost-graph implementations (``Alpha_expansion_boost_adjacency_list_tag``, ...),
    which compute every flow afresh, converge as ``as_cgal=False`` does.

    Parameters
    ----------
    costs : (nf, k) float
        Non-negative data costs.
    pairs : (ne, 2) int
    weights : (ne,) float
        Non-negative.
    labels : (nf,) int
        The initial labelling, in ``0 .. k-1``.
    as_cgal : bool
        CGAL 5.5's result (one move) instead of the converged one.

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
    if as_cgal:
        return _expansion_move(costs, pairs, weights, labels, 0, uncuttable) if k else labels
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
    # terminals swapped (see the docstring): the source side takes alpha, the sink keeps
    keep = np.where(labels == alpha, uncuttable, costs[np.arange(nf), labels])
    graph.add_grid_tedges(facets, keep, costs[:, alpha])
    if np.any(same):
        graph.add_edges(facets[p[same]], facets[q[same]], weights[same], weights[same])
    if n_aux:
        w = weights[differ]
        to_p = np.where(label_p[differ] == alpha, 0.0, w)
        to_q = np.where(label_q[differ] == alpha, 0.0, w)
        graph.add_edges(aux, facets[p[differ]], to_p, to_p)
        graph.add_edges(aux, facets[q[differ]], to_q, to_q)
        graph.add_grid_tedges(aux, w, np.zeros(n_aux))
    graph.maxflow()
    takes_alpha = ~graph.get_grid_segments(facets)
    return np.where(takes_alpha, alpha, labels)
