"""The values the soft clustering sees: thickness mapped to [0, 1] on a log scale."""

import numpy as np

#: CGAL_NORMALIZATION_ALPHA.
ALPHA = 5.0


def log_normalize(values):
    """``log(alpha x + 1) / log(alpha + 1)`` of the values linearly normalised to [0, 1].

    CGAL's two steps: ``linear_normalize_sdf_values`` (``x = (v - min) / (max - min)``, the
    last step of its SDF post-processing) and ``log_normalize_sdf_values`` with
    ``alpha = 5``, which spreads the thin end, where parts differ most. Constant values (where
    CGAL warns and leaves them as they are) give 0 everywhere.

    Parameters
    ----------
    values : (nf,) float
        Finite.

    Returns
    -------
    (nf,) float64
        In [0, 1]: 0 at the minimum, 1 at the maximum.
    """
    values = np.asanyarray(values, dtype=np.float64)
    if values.ndim != 1 or not np.all(np.isfinite(values)):
        raise ValueError("values must be an (nf,) array of finite numbers: fill NaN facets first")
    low, high = values.min(), values.max()
    if high == low:
        return np.zeros_like(values)
    linear = (values - low) / (high - low)
    return np.log(ALPHA * linear + 1.0) / np.log(ALPHA + 1.0)
