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


def method_catalog(config, schema_path, registered):
    """Every estimator a (validated) config can run: the registered ones and the named variants.

    A registered estimator (``registered``) runs with the config block of
    its name (``config[name]``, empty when the schema has none). A variant is an estimator
    with some of its settings overridden; its parameters are the base's block updated by the
    variant's, checked against the base's block in the schema, so a wrong key or value names
    the variant.

    Parameters
    ----------
    config : dict
        The merged workflow config, defaults filled in.
    schema_path : str or Path
        ``config/schema.yaml``.
    registered : sequence of str
        The registered estimators, :func:`thickness.estimators.names` (this package comes
        before ``thickness`` in the data flow, so the Snakefile passes them).

    Returns
    -------
    dict
        Name -> ``{"base": str, "parameters": dict, "label": str or None}``, the registered
        estimators first, then the variants in config order.

    Raises
    ------
    ValueError
        Naming the config key: an unknown method or base, a variant named like an
        estimator, a bad variant parameter.
    """
    registered = tuple(registered)
    with open(schema_path) as handle:
        schema = yaml.load(handle, Loader=_LOADER)
    catalog = {m: {"base": m, "parameters": dict(config.get(m) or {}), "label": None}
               for m in registered}
    for name, variant in (config.get("variants") or {}).items():
        base = variant["base"]
        if name in registered:
            raise ValueError(f"config key variants.{name}: {name!r} is an estimator's name; "
                             "give the variant another name")
        if base not in registered:
            raise ValueError(f"config key variants.{name}.base: unknown estimator {base!r}: "
                             f"choose one of {', '.join(registered)}")
        parameters = {**(config.get(base) or {}), **(variant.get("parameters") or {})}
        block = schema["properties"].get(base, {"type": "object", "additionalProperties": False})
        validator = jsonschema.Draft202012Validator(block)
        error = jsonschema.exceptions.best_match(validator.iter_errors(parameters))
        if error is not None:
            key = ".".join(str(p) for p in error.absolute_path) or "(its parameters)"
            raise ValueError(f"config key variants.{name}.parameters.{key}: {error.message}")
        catalog[name] = {"base": base, "parameters": parameters, "label": variant.get("label")}
    for key, names_given in (("methods", config.get("methods") or []),
                             ("ablation.variants",
                              (config.get("ablation") or {}).get("variants", []))):
        for name in names_given:
            if name not in catalog:
                raise ValueError(f"config key {key}: unknown method {name!r}: choose among "
                                 f"{', '.join(catalog)} (or define it under variants)")
    return catalog
