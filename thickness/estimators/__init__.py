"""The estimators of the benchmark: one module each, found by the registry.

Every estimator is a public module or sub-package of this package with

- ``estimate(V, F, *, seed=0, return_info=False, **settings)``: a ``(nf,)`` float64 array of
  thickness radii per facet (NaN where the estimator gives a facet no value) and, with
  ``return_info``, a dict with at least ``seconds`` (wall time) and ``rays`` (rays cast, 0 if
  none), and ``n`` and ``k`` (None unless the estimator has a point cloud and a neighbour
  count); its ``settings`` are the config block of the same name (``config/schema.yaml``);
- ``LABEL``: its name in legends and tables (matplotlib mathtext allowed);
- ``DETERMINISTIC``: True when the seed changes nothing, so its instability is 0 by
  construction (the figures and the report say so instead of plotting zeros);
- optionally ``ORDER``: a number, its place in the registry, hence in legends, tables and the
  colour cycle (the paper's two first: delta_SDF 0, t 1); without it, after those that have
  one, by name;
- optionally ``held_settings(reference_info) -> dict``: settings that a distorted mesh's runs
  take from the info of the reference mesh's runs (t holds k/n, Section 5.3);
- optionally ``unavailable() -> str or None``: why the estimator cannot run on this machine
  (a library that is not installed), in one line; the workflow then leaves it out with that
  reason in ``skipped.csv``.

An estimator that cannot take a mesh (CGAL refuses non-manifold ones) raises
:class:`MeshRefused` with the reason: the job then writes runs without a value and the
reason, the tables leave those runs out, and ``skipped.csv`` lists them.

The registry finds them (a module or sub-package of this package that defines ``estimate`` and
``LABEL``),
so adding one is adding its module: no list in this package changes, nor, therefore, the code
fingerprint of any other estimator's jobs. Modules import their heavy libraries inside
``estimate``: every process that plans the DAG imports this registry.
"""

import functools
import importlib
import importlib.util
import math
import pkgutil


class MeshRefused(ValueError):
    """An estimator cannot take this mesh (its message says why, in one line)."""


def _is_estimator(module):
    """Whether ``module`` (or None) is an estimator: it defines ``estimate`` and ``LABEL``."""
    return callable(getattr(module, "estimate", None)) and hasattr(module, "LABEL")


@functools.cache
def names():
    """Names of the registered estimators, in registry order (their ``ORDER``, then by name).

    Returns
    -------
    tuple of str
    """
    found = {}
    for entry in pkgutil.iter_modules(__path__):
        if entry.name.startswith("_"):
            continue
        module = importlib.import_module(f"{__name__}.{entry.name}")
        if _is_estimator(module):
            found[entry.name] = getattr(module, "ORDER", math.inf)
    return tuple(sorted(found, key=lambda name: (found[name], name)))


def estimator(name):
    """The module of estimator ``name``.

    Parameters
    ----------
    name : str

    Returns
    -------
    module
        With ``estimate``, ``LABEL``, ``DETERMINISTIC`` (see the package's docstring).

    Raises
    ------
    ValueError
        ``name`` is not registered.
    """
    # Only its own module: a job imports one estimator, not every one that names() imports.
    module = None
    if isinstance(name, str) and name.isidentifier() and not name.startswith("_") and (
            importlib.util.find_spec(f"{__name__}.{name}") is not None):
        module = importlib.import_module(f"{__name__}.{name}")
    if not _is_estimator(module):
        raise ValueError(f"unknown estimator {name!r}: choose one of {', '.join(names())}")
    return module


def label(name):
    """The legend label of estimator ``name`` (its ``LABEL``)."""
    return estimator(name).LABEL


def plain_label(name):
    """Estimator ``name``'s label as plain Unicode text (``"δ_SDF"``, ``"t"``): its ``LABEL``
    without the matplotlib mathtext, for pages and terminals."""
    text = label(name).replace("$", "").replace("\\delta", "δ").replace(" (robust)", "")
    return text.replace("_{", "_").replace("}", "")


def deterministic(name):
    """Whether estimator ``name`` gives the same values for every seed (its ``DETERMINISTIC``)."""
    return bool(estimator(name).DETERMINISTIC)


def holds_reference_settings(name):
    """Whether a distorted mesh's runs of estimator ``name`` read the reference's run info."""
    return hasattr(estimator(name), "held_settings")


def held_settings(name, reference_info):
    """Settings a distorted mesh's runs of ``name`` take from the reference's runs.

    Parameters
    ----------
    name : str
    reference_info : dict
        The info JSON of the reference mesh's runs (:func:`thickness.steps.estimate_runs`).

    Returns
    -------
    dict
        Empty for an estimator without ``held_settings``.
    """
    module = estimator(name)
    return module.held_settings(reference_info) if hasattr(module, "held_settings") else {}


def unavailable(name):
    """Why estimator ``name`` cannot run here, in one line, or None when it can."""
    module = estimator(name)
    return module.unavailable() if hasattr(module, "unavailable") else None
