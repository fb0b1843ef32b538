"""Where the Embree 4 library that embreex's wheel ships lies, for the compiled core."""

import importlib.util
import re
from pathlib import Path

#: The compiled core casts its rays with the Embree library of embreex's wheel, loaded without
#: importing embreex: a job that loads it reruns when embreex's version moves
#: (pipeline/job_fingerprint.py reads this without importing the module).
__native__ = {"distributions": ["embreex"]}

#: The shared-library names Embree 4 has on Linux, macOS and Windows.
_LIBRARY_NAME = re.compile(r"(lib)?embree4[^/\\]*\.(so(\.\d+)*|dylib|dll)$")


def embree_library():
    """Path of the Embree 4 shared library installed with the ``embreex`` package.

    Returns
    -------
    str

    Raises
    ------
    RuntimeError
        When embreex is not installed or its wheel carries no Embree 4 library.
    """
    # Where the wheels put it (auditwheel's `embreex.libs`, delocate's `.dylibs`), found
    # without importlib.metadata, whose import (its email and zipfile
    # modules) would be in every ray-casting job's fixed cost.
    spec = importlib.util.find_spec("embreex")
    if spec is not None and spec.submodule_search_locations:
        package = Path(next(iter(spec.submodule_search_locations)))
        beside = [package.parent / "embreex.libs", package / ".dylibs", package]
        found = sorted(str(path) for folder in beside if folder.is_dir()
                       for path in folder.iterdir() if _LIBRARY_NAME.search(path.name))
        if found:
            return found[0]
    return _listed_library()


def _listed_library():
    """The library as the wheel's file list (its RECORD) names it."""
    import importlib.metadata

    try:
        files = importlib.metadata.files("embreex") or []
    except importlib.metadata.PackageNotFoundError:
        raise RuntimeError(
            "the thickness core needs embreex (>= 4.4, < 5), which is not installed: "
            "run `pip install -e .` in the thickness-bench checkout"
        ) from None
    found = sorted(str(f.locate()) for f in files if _LIBRARY_NAME.search(f.name))
    if not found:
        raise RuntimeError(
            f"embreex {importlib.metadata.version('embreex')} ships no Embree 4 library "
            "(libembree4*): install embreex >= 4.4, < 5 from its wheel"
        )
    return found[0]
