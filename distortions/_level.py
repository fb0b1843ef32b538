"""Coercion of a distortion level to a finite float, shared by the distortion modules."""

import math


def finite(level, what):
    """``level`` as a finite float, or a ValueError naming ``what`` and the valid range.

    Parameters
    ----------
    level : float or str
    what : str
        The level's meaning and its valid range, e.g. ``"shrink ratio r, in [0, 1)"``.

    Returns
    -------
    float
    """
    try:
        value = float(level)
    except (TypeError, ValueError):
        raise ValueError(f"{what}: got {level!r}, which is not a number") from None
    if not math.isfinite(value):
        raise ValueError(f"{what}: got {level!r}, which is not finite")
    return value


def out_of_range(level, what):
    """The ValueError for a finite ``level`` outside the range that ``what`` states."""
    return ValueError(f"{what}: got {level!r}")
