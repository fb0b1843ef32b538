"""Byte-compile the project's own modules once per run, so that no job compiles them again."""

import importlib.util
import py_compile
import struct
from pathlib import Path

#: The project's top-level packages: the modules the workflow's jobs import from the checkout.
PACKAGES = ("pipeline", "meshes", "analytic", "distortions", "thickness", "segmentation",
            "metrics", "reports")


def compile_project_bytecode(root, packages=PACKAGES):
    """Write each module's ``__pycache__`` bytecode where it is missing or out of date.

    The install byte-compiles the libraries it installs (``compile-bytecode`` in
    ``pyproject.toml``), not the project's own modules, which the editable install imports
    from the checkout. Where ``PYTHONDONTWRITEBYTECODE`` is set (many container images, this
    project's CI), Python never writes their bytecode, so every job compiled the forty or so
    modules it imports again, 0.03 to 0.06 s of its CPU (docs/results.md, "A job's fixed
    cost"). Python checks bytecode against its source's modification time and size, so a
    module edited after this call is compiled in memory, as before, until the next run.

    Parameters
    ----------
    root : str or Path
        The checkout (the folder of the Snakefile).
    packages : iterable of str
        Top-level package folders under ``root``.

    Returns
    -------
    bool
        True when every module's bytecode is written and current. False where it could not
        be (a read-only checkout, a module that does not compile): the jobs then compile those
        modules in memory, and a module that does not compile fails its job with its own
        error.
    """
    written = True
    for package in packages:
        for module in sorted((Path(root) / package).rglob("*.py")):
            try:
                _compile_if_stale(module)
            except (OSError, py_compile.PyCompileError):
                written = False
    return written


def _compile_if_stale(module):
    """Compile ``module`` unless its bytecode holds its source's time and size, as an import
    checks them (``compileall`` checks only the time, and misses an edit within its second)."""
    cached = importlib.util.cache_from_source(str(module))
    source = module.stat()
    expected = struct.pack("<4sLLL", importlib.util.MAGIC_NUMBER, 0,
                           int(source.st_mtime) & 0xFFFF_FFFF, source.st_size & 0xFFFF_FFFF)
    try:
        with open(cached, "rb") as handle:
            if handle.read(16) == expected:
                return
    except OSError:
        pass
    py_compile.compile(str(module), cached, doraise=True,
                       invalidation_mode=py_compile.PycInvalidationMode.TIMESTAMP)
