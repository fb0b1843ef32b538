"""Checks of the estimators' arguments, where they enter."""

import numbers

import numpy as np

from meshes import check_mesh


def check_input(V, F):
    """Coerce and validate a mesh (see :func:`meshes.check_mesh`); reorient an inside-out one."""
    return check_mesh(V, F, reorient=True)


def check_count(name, value, minimum):
    """Raise a ValueError unless ``value`` is an integer of at least ``minimum``."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value!r}")
    return int(value)


def check_range(name, value, low, high, *, low_open=False, high_open=False):
    """Raise a ValueError unless ``value`` is a finite number within ``[low, high]``."""
    ok = isinstance(value, numbers.Real) and np.isfinite(value)
    ok = ok and (value > low if low_open else value >= low)
    ok = ok and (value < high if high_open else value <= high)
    if not ok:
        bounds = f"{'(' if low_open else '['}{low}, {high}{')' if high_open else ']'}"
        raise ValueError(f"{name} must lie in {bounds}, got {value!r}")
    return float(value)
