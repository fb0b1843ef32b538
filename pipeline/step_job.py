"""A ``script:`` job's ``snakemake`` object without importing Snakemake in the job.

Snakemake starts every ``script:`` job with a preamble that unpickles its
``snakemake.iocontainers.Snakemake`` object and imports ``snakemake.logging``. Either import
runs Snakemake's package ``__init__``, which imports its shell, utilities and asyncio: about
0.1 s of every job's fixed cost, in a DAG of thousands of jobs. The step modules use none of
it: they read ``snakemake.input``, ``output``, ``params``, ``wildcards``, ``log``, ``threads``
and ``resources`` by name or position (:mod:`pipeline.workflow_step`).

:func:`use_light_preamble`, called once by the Snakefile, has Snakemake write a preamble that
unpickles the same values as a :class:`StepJob` of this module instead. Snakemake still builds
its own object first, with its own conversions (plain strings for files, its params as
restored), and the light object is a copy of it. A job whose object would still need Snakemake
to unpickle (a param holding one of its classes) gets Snakemake's own preamble, and so does
every job under a Snakemake whose preamble is not the one this copies (:data:`SNAKEMAKE_SERIES`).
"""

import io
import os
import pickle

#: The Snakemake releases whose Python preamble this replaces (the lock holds 9.27): its
#: ``generate_preamble`` arguments and the lines it writes are those of that series.
SNAKEMAKE_SERIES = "9."

#: What a light job holds, in the order Snakemake's object holds it.
FIELDS = ("input", "output", "params", "wildcards", "threads", "resources", "log", "config",
          "rule", "bench_iteration", "scriptdir")
_NAMED_LISTS = ("input", "output", "params", "wildcards", "resources", "log")
_FILE_LISTS = ("input", "output", "log")


class StepList(list):
    """A list whose items also have names, as Snakemake's ``Namedlist``: ``input.mesh``,
    ``output[0]``, ``len(log)``, ``getattr(input, "reference_info", None)``.

    Parameters
    ----------
    items : iterable
    names : dict
        ``{name: value}``: the value of ``self.name``, an item or a list of items.
    """

    def __init__(self, items=(), names=None):
        super().__init__(items)
        self._names = list(names or {})
        for name, value in (names or {}).items():
            setattr(self, name, value)

    def keys(self):
        """The names, in the order Snakemake gave them."""
        return list(self._names)

    def items(self):
        """``(name, value)`` pairs, in the order of :meth:`keys`."""
        return [(name, getattr(self, name)) for name in self._names]

    def get(self, name, default=None):
        """The value named ``name``, or ``default``."""
        return getattr(self, name) if name in self._names else default


class StepJob:
    """What a step reads of its job: the attributes of Snakemake's ``snakemake`` object
    (:data:`FIELDS`), the named lists among them as :class:`StepList`."""

    def __init__(self, **fields):
        for name in FIELDS:
            setattr(self, name, fields[name])


def light_job(snakemake_object):
    """The :class:`StepJob` copy of Snakemake's ``snakemake`` object.

    Parameters
    ----------
    snakemake_object : snakemake.iocontainers.Snakemake

    Returns
    -------
    StepJob
    """
    fields = {}
    for name in FIELDS:
        value = getattr(snakemake_object, name)
        if name in _FILE_LISTS:  # a named range of files (input.meshes) is a plain list
            value = StepList(value, {key: _plain(item) for key, item in value.items()})
        elif name in _NAMED_LISTS:
            value = StepList(value, dict(value.items()))
        fields[name] = value
    return StepJob(**fields)


def _plain(value):
    """A named range of Snakemake's file list as a plain list; a file as it is."""
    if isinstance(value, list) and type(value).__module__.startswith("snakemake"):
        return list(value)
    return value


class _NoSnakemake(pickle.Unpickler):
    """Unpickles what needs no Snakemake module, and refuses the rest."""

    def find_class(self, module, name):
        if module == "snakemake" or module.startswith("snakemake."):
            raise pickle.UnpicklingError(f"{module}.{name}")
        return super().find_class(module, name)


def light_pickle(snakemake_object):
    """The pickle of :func:`light_job`, or None when unpickling it would import Snakemake.

    Protocol 4, as Snakemake's own preamble uses for the Pythons it supports.
    """
    data = pickle.dumps(light_job(snakemake_object), protocol=4)
    try:
        _NoSnakemake(io.BytesIO(data)).load()
    except pickle.UnpicklingError:
        return None
    return data


def use_light_preamble():
    """Have Snakemake start this workflow's Python ``script:`` jobs with the light preamble.

    Returns
    -------
    bool
        Whether it is in use: False under a Snakemake outside :data:`SNAKEMAKE_SERIES`, whose
        own preamble then stays.
    """
    import snakemake
    from snakemake.common import get_snakemake_searchpaths
    from snakemake.iocontainers import Snakemake
    from snakemake.script import PythonScript

    if not snakemake.__version__.startswith(SNAKEMAKE_SERIES):
        return False
    stock = getattr(PythonScript.generate_preamble, "_stock", PythonScript.generate_preamble)

    def generate_preamble(path, cache_path, source, basedir, input_, output, params, wildcards,
                          threads, resources, log, config, rulename, conda_env, container_img,
                          singularity_args, env_modules, bench_record, jobid, bench_iteration,
                          cleanup_scripts, shadow_dir, is_local, preamble_addendum=""):
        data = None
        if container_img is None and resources.get("shell_exec") is None:
            data = light_pickle(Snakemake(
                input_, output, params, wildcards, threads, resources, log, config, rulename,
                bench_iteration, path.get_basedir().get_path_or_uri(secret_free=True)))
        if data is None:  # Snakemake's own, for what the light job cannot carry
            return stock(path, cache_path, source, basedir, input_, output, params, wildcards,
                         threads, resources, log, config, rulename, conda_env, container_img,
                         singularity_args, env_modules, bench_record, jobid, bench_iteration,
                         cleanup_scripts, shadow_dir, is_local,
                         preamble_addendum=preamble_addendum)
        # the search paths Snakemake's preamble appends, so the script imports as it would
        searchpaths = get_snakemake_searchpaths()
        if cache_path and os.path.dirname(cache_path):
            searchpaths.append(os.path.dirname(cache_path))
        if is_local:
            searchpaths.append(path.get_basedir().get_path_or_uri(secret_free=True))
        return "\n".join([
            "######## snakemake preamble start (automatically inserted, do not edit) ########",
            (f"import sys; sys.path.extend({searchpaths!r}); import pickle; "
             f"snakemake = pickle.loads({data!r}); {preamble_addendum}"),
            "######## snakemake preamble end #########\n",
        ])

    generate_preamble._stock = stock
    PythonScript.generate_preamble = staticmethod(generate_preamble)
    return True
