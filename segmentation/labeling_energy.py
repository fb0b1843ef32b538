"""The energy that the segmentation's graph cut minimises."""

import numpy as np


def labeling_energy(labels, costs, pairs, weights):
    """``sum_f costs[f, labels[f]] + sum over edges with labels[f] != labels[g] of weights``.

    CGAL's ``alpha_expansion_graphcut`` energy with a Potts pairwise term.

    Parameters
    ----------
    labels : (nf,) int
        In ``0 .. k-1``.
    costs : (nf, k) float
    pairs : (ne, 2) int
    weights : (ne,) float

    Returns
    -------
    float
    """
    labels = np.asanyarray(labels)
    costs = np.asanyarray(costs, dtype=np.float64)
    pairs = np.asanyarray(pairs, dtype=np.int64).reshape(-1, 2)
    weights = np.asanyarray(weights, dtype=np.float64)
    if labels.shape != (len(costs),):
        raise ValueError(f"need one label per row of costs ({len(costs)}), got {labels.shape}")
    if weights.shape != (len(pairs),):
        raise ValueError(f"need one weight per pair ({len(pairs)}), got {weights.shape}")
    data = costs[np.arange(len(labels)), labels].sum()
    cut = labels[pairs[:, 0]] != labels[pairs[:, 1]]
    return float(data + weights[cut].sum())
