"""Soft clustering of per-facet values: a 1-D Gaussian mixture fitted as CGAL fits it."""

import numbers

import numpy as np

#: CGAL_DEFAULT_MAXIMUM_ITERATION, of k-means and of EM alike.
MAXIMUM_ITERATIONS = 10
#: CGAL_DEFAULT_THRESHOLD: EM stops when the log-likelihood gains less than this, relative.
THRESHOLD = 1e-3
#: Smallest deviation of a component (CGAL has none; see below).
DEVIATION_FLOOR = 1e-3
#: CGAL_DEFAULT_SEED: the seed of CGAL's k-means++ generator (``seed=0`` here).
CGAL_SEED = 1340818006


def soft_clustering(x, clusters=5, *, seed=0):
    """Probability of each value under each of ``clusters`` Gaussians, thinnest first.

    CGAL's ``Expectation_maximization`` with ``K_MEANS_INITIALIZATION`` and one run, as its
    segmentation calls it: k-means++ seeding, one k-means run (at most 10 iterations, stopping
    when no value changes cluster), then EM from those centres with equal mixing coefficients
    and, as deviations, the RMS distance of the values nearest each centre; at most 10 EM
    iterations, stopping when the log-likelihood (CGAL's, without the ``sqrt(2 pi)`` of the
    density) gains less than ``1e-3 |L|``. Components are sorted by mean.

    The k-means++ draws are CGAL's own, bit for bit: its generator (``CGAL::Random``, Boost's
    ``rand48``) with its fixed seed 1340818006 at ``seed=0``, ``1340818006 + seed`` otherwise,
    drawn as CGAL's ``Selector::plus_plus_initialization`` draws. Measured against CGAL 5.5.1
    (the tool's ``stages`` command) on CGAL's own SDF values of fish.obj: the same k-means
    centres, probabilities within 1e-13.

    Differences from CGAL, all where CGAL would assert or divide by zero:

    - With fewer distinct values than ``clusters`` (where CGAL's k-means++ asserts), the number
      of components is the number of distinct values.
    - A component's deviation is at least ``1e-3`` of the unit range of ``x`` (CGAL treats a
      zero deviation as a point mass, density 1 at its mean and 0 elsewhere).
    - Densities are combined in the log domain, so a value far from every component (where
      CGAL's densities underflow to 0 / 0) still gets finite probabilities.

    Parameters
    ----------
    x : (n,) float
        Finite values, in [0, 1] as :func:`log_normalize` gives them.
    clusters : int
        At least 1.
    seed : int
        0 for CGAL's draws; another integer shifts CGAL's seed.

    Returns
    -------
    probabilities : (n, k) float64
        Posterior probability of each component per value, ``k <= clusters``; rows sum to 1.
    means : (k,) float64
        Increasing.
    """
    x = np.asanyarray(x, dtype=np.float64)
    if x.ndim != 1 or len(x) == 0 or not np.all(np.isfinite(x)):
        raise ValueError("x must be a non-empty (n,) array of finite values")
    if isinstance(clusters, bool) or not isinstance(clusters, (int, np.integer)) or clusters < 1:
        raise ValueError(f"clusters must be an integer >= 1, got {clusters!r}")
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral) or seed < 0:
        raise ValueError(f"seed must be an integer >= 0 (0: CGAL's own draws), got {seed!r}")
    rng = _CgalRandom(CGAL_SEED + int(seed))
    k = min(int(clusters), len(np.unique(x)))

    means = _k_means(x, _k_means_plus_plus(x, k, rng))
    nearest = _nearest(x, means)
    members = np.bincount(nearest, minlength=k)
    squared = np.bincount(nearest, weights=(x - means[nearest]) ** 2, minlength=k)
    deviations = np.sqrt(squared / np.maximum(members, 1))
    mixing = np.full(k, 1.0 / k)

    log_joint = _log_joint(x, means, deviations, mixing)
    likelihood = -np.inf
    for _ in range(MAXIMUM_ITERATIONS):
        responsibilities = np.exp(log_joint - _log_sum(log_joint)[:, None])
        means, deviations, mixing = _maximisation(x, responsibilities, means, deviations, mixing)
        log_joint = _log_joint(x, means, deviations, mixing)
        previous, likelihood = likelihood, float(np.sum(_log_sum(log_joint)))
        if likelihood - previous < THRESHOLD * abs(likelihood):
            break

    order = np.argsort(means, kind="stable")
    log_joint = log_joint[:, order]
    probabilities = np.exp(log_joint - _log_sum(log_joint)[:, None])
    return probabilities, means[order]


def _k_means_plus_plus(x, k, rng):
    # CGAL's Selector::plus_plus_initialization: the first centre is a uniform index, each next
    # one is drawn with probability proportional to the squared distance to the closest centre
    # so far (std::upper_bound on the running sum, so a value already chosen, at distance 0,
    # is never drawn again)
    centres = [x[rng.index(len(x))]]
    closest = np.full(len(x), np.finfo(np.float64).max)
    for _ in range(1, k):
        closest = np.minimum(closest, (centres[-1] - x) ** 2)
        cumulative = np.cumsum(closest)  # sequential, as CGAL's running sum
        pick = rng.real(cumulative[-1])
        centres.append(x[min(np.searchsorted(cumulative, pick, side="right"), len(x) - 1)])
    return np.array(centres)


class _CgalRandom:
    """``CGAL::Random(seed)`` as CGAL 5.5's k-means draws from it, bit for bit.

    CGAL's generator is Boost's ``rand48`` (the 48-bit linear congruential generator of
    ``drand48``, 31-bit outputs), seeded with ``(seed << 16) | 0x330e``; its constructor
    draws once (``get_int(0, 1 << 15)``). ``index(n)`` is ``random(n)`` (Boost's
    ``uniform_int`` on ``[0, n - 1]``: buckets of ``2^31 // n`` outputs, rejecting the
    remainder) and ``real(high)`` is ``get_double(0, high)`` (Boost's ``uniform_real``:
    ``output / 2^31 * high``, redrawn if it reaches ``high``).
    """

    _A, _C, _MASK = 0x5DEECE66D, 0xB, (1 << 48) - 1

    def __init__(self, seed):
        self._x = ((int(seed) & 0xFFFFFFFF) << 16 | 0x330E) & self._MASK
        self.index(1 << 15)

    def _next(self):
        self._x = (self._A * self._x + self._C) & self._MASK
        return self._x >> 17

    def index(self, n):
        bucket = (1 << 31) // n
        while True:
            drawn = self._next() // bucket
            if drawn < n:
                return drawn

    def real(self, high):
        while True:
            drawn = self._next() / float(1 << 31) * high
            if drawn < high:
                return drawn


def _k_means(x, centres):
    centres = centres.copy()
    k = len(centres)
    assignment = None
    for _ in range(MAXIMUM_ITERATIONS):
        new = _nearest(x, centres)
        changed = assignment is None or np.any(new != assignment)
        assignment = new
        counts = np.bincount(assignment, minlength=k)
        sums = np.bincount(assignment, weights=x, minlength=k)
        # an empty cluster keeps its mean, as CGAL's K_means_center::calculate_mean
        centres = np.where(counts > 0, sums / np.maximum(counts, 1), centres)
        if not changed:
            break
    return np.sort(centres)


def _nearest(x, centres):
    # first centre on ties, as CGAL's strict comparison
    return np.argmin(np.abs(x[:, None] - centres[None, :]), axis=1)


def _log_joint(x, means, deviations, mixing):
    deviations = np.maximum(deviations, DEVIATION_FLOOR)
    z = (x[:, None] - means[None, :]) / deviations[None, :]
    with np.errstate(divide="ignore"):
        return -0.5 * z**2 - np.log(deviations)[None, :] + np.log(mixing)[None, :]


def _log_sum(log_joint):
    top = log_joint.max(axis=1)
    top = np.where(np.isfinite(top), top, 0.0)
    return top + np.log(np.sum(np.exp(log_joint - top[:, None]), axis=1))


def _maximisation(x, responsibilities, means, deviations, mixing):
    total = responsibilities.sum(axis=0)
    alive = total > 0
    safe = np.where(alive, total, 1.0)
    new_means = np.where(alive, responsibilities.T @ x / safe, means)
    spread = np.einsum("ij,ij->j", responsibilities, (x[:, None] - new_means[None, :]) ** 2)
    new_deviations = np.where(alive, np.sqrt(spread / safe), deviations)
    return new_means, new_deviations, np.where(alive, total / len(x), mixing)
