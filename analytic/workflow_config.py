"""The Snakefile's helpers: the config check before any job, wildcard alternatives."""

import re

import jsonschema
import yaml


def config_error(config, schema_path):
    """The one line that names the first wrong key or value of ``config``, or None.

    Parameters
    ----------
    config : dict
        The merged workflow config, before defaults are filled in.
    schema_path : str or Path
        ``config/schema.yaml``.

    Returns
    -------
    str or None
        ``"config error at key KEY: MESSAGE"`` (``KEY`` dotted, ``(top level)`` for an
        unexpected top-level key).
    """
    with open(schema_path) as handle:
        schema = yaml.safe_load(handle)
    validator = jsonschema.Draft202012Validator(schema)
    error = jsonschema.exceptions.best_match(validator.iter_errors(config))
    if error is None:
        return None
    key = ".".join(str(p) for p in error.absolute_path) or "(top level)"
    return f"config error at key {key}: {error.message}"


def alternatives(names):
    """A regex matching exactly these names (and nothing when there is none).

    Parameters
    ----------
    names : iterable of str

    Returns
    -------
    str
        For ``wildcard_constraints``.
    """
    names = list(names)
    return "|".join(re.escape(n) for n in names) if names else "(?!x)x"
