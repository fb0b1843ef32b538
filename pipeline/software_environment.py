"""The Python environment a run computes with, against the lock (``uv.lock``) it was tested with.

Every number of the benchmark depends on the libraries' versions as much as on our code (a
new manifold3d triangulates the articulated figure differently, and every figure row moves).
The workflow therefore writes, for each run, the lock's SHA-256 beside the installed versions
(``results/logs/environment.json``, a first line in every job's log, the report's Software
section), and says at once when what is installed is not what the lock holds.
"""

import json
import os
import platform
import re
import sys
from pathlib import Path

from .atomic_output import atomic_output
from .recorded_sha256 import file_sha256

#: The lock file, at the repository's root.
LOCK = Path(__file__).resolve().parents[1] / "uv.lock"

#: The packages whose versions move the benchmark's numbers; each job's log names them.
KEY_PACKAGES = ("numpy", "scipy", "embreex", "trimesh", "libigl", "pymeshlab", "manifold3d",
                "fast-simplification", "pymaxflow", "snakemake")

#: The first line of every job's log starts with this, then the lock's hash.
LOG_PREFIX = "environment: uv.lock sha256 "


def software_environment(lock=LOCK):
    """The installed packages of this Python, and how they differ from the lock.

    Parameters
    ----------
    lock : str or Path
        A ``uv.lock`` file.

    Returns
    -------
    dict
        ``lock`` (its path), ``lock_sha256`` (hex digest, ``None`` when the file is absent),
        ``python``, ``platform``, ``packages`` (normalised name -> installed version, every
        distribution this Python sees), ``differ`` (list of ``[name, installed, locked]`` for
        each locked package installed at another version) and ``unlocked`` (installed packages
        the lock does not hold, sorted).
    """
    lock = Path(lock)
    installed = _installed()
    locked = _locked_versions(lock) if lock.is_file() else {}
    differ = [[name, installed[name], " or ".join(sorted(versions))]
              for name, versions in sorted(locked.items())
              if name in installed and installed[name] not in versions]
    project = normalised_name("thickness-bench")
    unlocked = sorted(name for name in installed if name not in locked and name != project)
    return {
        "lock": str(lock),
        "lock_sha256": lock_sha256(lock),
        "python": platform.python_version(),
        "platform": platform.platform(),
        "packages": dict(sorted(installed.items())),
        "differ": differ,
        "unlocked": unlocked if locked else [],
    }


def lock_sha256(lock=LOCK):
    """SHA-256 of the lock file's bytes (hex), or ``None`` when there is no such file."""
    lock = Path(lock)
    if not lock.is_file():
        return None
    return file_sha256(lock)


def environment_log_line(lock=LOCK):
    """One line for a job's log: the lock's hash, Python, and :data:`KEY_PACKAGES`' versions.

    Cheap, so every job can afford it: the versions are read from the names of the
    ``NAME-VERSION.dist-info`` folders on ``sys.path`` (the first of a name wins, as for
    ``importlib.metadata.version``, which is imported only for a package not found so: its
    import alone costs a job 12 ms).
    """
    digest = lock_sha256(lock) or "none (no uv.lock beside the code)"
    found = _dist_info_versions()
    versions = [f"{name} {found.get(normalised_name(name)) or _metadata_version(name)}"
                for name in KEY_PACKAGES]
    return f"{LOG_PREFIX}{digest}; python {platform.python_version()}; " + ", ".join(versions)


def read_environment_log_line(line):
    """``(lock_sha256, versions)`` of a line :func:`environment_log_line` wrote, else ``None``.

    ``versions`` is the rest of the line (Python and the key packages), as written.
    """
    if not line.startswith(LOG_PREFIX):
        return None
    digest, _, versions = line[len(LOG_PREFIX):].strip().partition(";")
    return digest.strip(), versions.strip()


def environment_mismatch(environment):
    """One line saying how the installed packages differ from the lock, or ``None``.

    Parameters
    ----------
    environment : dict
        As returned by :func:`software_environment`.
    """
    if environment["lock_sha256"] is None:
        return (f"no lock at {environment['lock']}: the installed versions are whatever pip "
                "resolved, so the numbers may differ from the committed baseline")
    differ = environment["differ"]
    if not differ:
        return None
    shown = ", ".join(f"{name} {have} (lock: {want})" for name, have, want in differ[:6])
    more = f" and {len(differ) - 6} more" if len(differ) > 6 else ""
    return (f"the installed packages differ from uv.lock: {shown}{more}; the numbers may "
            "differ from the committed baseline (install the lock with `uv sync --locked "
            "--extra test`)")


def write_environment(path, lock=LOCK):
    """Write :func:`software_environment` as JSON to ``path`` (atomically); return it."""
    environment = software_environment(lock)
    with atomic_output(path) as temporary:
        Path(temporary).write_text(json.dumps(environment, indent=1) + "\n")
    return environment


def _dist_info_versions():
    """Normalised name -> version of the ``.dist-info`` folders on ``sys.path``, first wins."""
    versions = {}
    for folder in sys.path:
        try:
            entries = os.listdir(folder or ".")
        except OSError:
            continue
        for entry in entries:
            if entry.endswith(".dist-info"):
                name, _, version = entry[: -len(".dist-info")].partition("-")
                versions.setdefault(normalised_name(name), version)
    return versions


def _metadata_version(name):
    import importlib.metadata

    try:
        return importlib.metadata.version(name)
    except importlib.metadata.PackageNotFoundError:
        return "not installed"


def normalised_name(name):
    """PEP 503's normalised form of a distribution name."""
    return re.sub(r"[-_.]+", "-", name).lower()


def _installed():
    import importlib.metadata

    versions = {}
    for distribution in importlib.metadata.distributions():
        name = distribution.metadata["Name"]
        if name:
            versions.setdefault(normalised_name(name), distribution.version)
    return versions


def _locked_versions(lock):
    """Normalised name -> set of versions the lock holds (more than one only where it forks)."""
    import tomllib

    with open(lock, "rb") as handle:
        packages = tomllib.load(handle).get("package", [])
    locked = {}
    for package in packages:
        source = package.get("source", {})
        if "editable" in source or "virtual" in source:  # the project itself
            continue
        locked.setdefault(normalised_name(package["name"]), set()).add(package["version"])
    return locked
