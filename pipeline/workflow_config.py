"""The Snakefile's helpers: the config check before any job, wildcard alternatives."""

import re

import jsonschema
import yaml

#: libyaml's loader where PyYAML has it: every Snakemake process reads the schema.
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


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
        schema = yaml.load(handle, Loader=_LOADER)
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


BASE_METHODS = ("sdf", "t")


def method_catalog(config, schema_path):
    """Every estimator a (validated) config can run: the base methods and the named variants.

    A variant is a base method with some of its settings overridden; its parameters are the
    base's settings (``config[base]``) updated by the variant's, and checked against the
    base's settings schema, so a wrong key or value names the variant.

    Parameters
    ----------
    config : dict
        The merged workflow config, defaults filled in.
    schema_path : str or Path
        ``config/schema.yaml``.

    Returns
    -------
    dict
        Name -> ``{"base": "sdf" | "t", "parameters": dict, "label": str or None}``, the base
        methods first, then the variants in config order.

    Raises
    ------
    ValueError
        Naming the config key: an unknown method, a bad variant parameter.
    """
    with open(schema_path) as handle:
        schema = yaml.load(handle, Loader=_LOADER)
    catalog = {m: {"base": m, "parameters": dict(config[m]), "label": None} for m in BASE_METHODS}
    for name, variant in (config.get("variants") or {}).items():
        base = variant["base"]
        parameters = {**config[base], **(variant.get("parameters") or {})}
        validator = jsonschema.Draft202012Validator(schema["properties"][base])
        error = jsonschema.exceptions.best_match(validator.iter_errors(parameters))
        if error is not None:
            key = ".".join(str(p) for p in error.absolute_path)
            raise ValueError(f"config key variants.{name}.parameters.{key}: {error.message}")
        catalog[name] = {"base": base, "parameters": parameters, "label": variant.get("label")}
    for key, names in (("methods", config.get("methods") or []),
                       ("ablation.variants", (config.get("ablation") or {}).get("variants", []))):
        for name in names:
            if name not in catalog:
                raise ValueError(f"config key {key}: unknown method {name!r}: choose among "
                                 f"{', '.join(catalog)} (or define it under variants)")
    return catalog
