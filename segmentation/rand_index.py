"""Agreement of two segmentations of the same facets."""

import numpy as np


def rand_index(labels, reference, weights=None):
    """Rand index: the fraction of facet pairs that both labelings group alike.

    A pair agrees when both labelings put its two facets in one segment or both put them in
    different ones; 1 means the same partition, whatever the label names. Computed from the
    contingency table, in ``O(nf log nf)``.

    Without weights this is the Rand index of the Princeton Segmentation Benchmark (Chen,
    Golovinskiy and Funkhouser 2009), which counts facets, not area, and reports
    ``1 - rand_index`` as its "Rand Index" error; it equals ``sklearn.metrics.rand_score``.
    The benchmark weights by facet area only its Hamming distance and consistency errors;
    ``weights`` (e.g. facet areas) extends the same pair count to weighted pairs: pair
    ``(i, j)``, ``i < j``, counts ``w_i w_j``, so unit weights give the unweighted index and
    area weights make it the probability that two points drawn by area on two different
    facets are grouped alike.

    Parameters
    ----------
    labels, reference : (nf,) int
        Segment per facet; any integer names.
    weights : (nf,) float, optional
        Non-negative, finite.

    Returns
    -------
    float
        In [0, 1]; 1.0 when there is no pair (fewer than two facets of positive weight).
    """
    labels = np.asanyarray(labels)
    reference = np.asanyarray(reference)
    if labels.ndim != 1 or labels.shape != reference.shape:
        raise ValueError(
            f"labels and reference must be (nf,) arrays of one length, got {labels.shape} "
            f"and {reference.shape}"
        )
    if weights is None:
        weights = np.ones(len(labels))
    weights = np.asanyarray(weights, dtype=np.float64)
    if weights.shape != labels.shape:
        raise ValueError(f"need one weight per facet ({len(labels)}), got {weights.shape}")
    if not np.all(np.isfinite(weights)) or np.any(weights < 0):
        raise ValueError("weights must be finite and >= 0 (e.g. facet areas)")

    _, mine = np.unique(labels, return_inverse=True)
    _, theirs = np.unique(reference, return_inverse=True)
    _, cell = np.unique(np.column_stack([mine.ravel(), theirs.ravel()]), axis=0,
                        return_inverse=True)

    def paired(groups):
        # sum over i < j in one group of w_i w_j
        totals = np.bincount(groups.ravel(), weights=weights)
        return (np.sum(totals**2) - np.sum(weights**2)) / 2.0

    all_pairs = (weights.sum() ** 2 - np.sum(weights**2)) / 2.0
    if all_pairs <= 0:
        return 1.0
    disagree = paired(mine) + paired(theirs) - 2.0 * paired(cell)
    return float(min(1.0, max(0.0, 1.0 - disagree / all_pairs)))
