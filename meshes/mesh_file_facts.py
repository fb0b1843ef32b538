"""What the workflow must know of a mesh file while it plans: checksum, facets, or why not."""

import hashlib
import json
import os
from pathlib import Path

from pipeline.atomic_output import atomic_output

from .check_mesh import MeshError
from .load_benchmark_mesh import load_benchmark_mesh

#: Bump when :func:`load_benchmark_mesh` accepts or refuses differently, so cached verdicts
#: made by the old checks are not trusted.
CHECKS_VERSION = 1


def mesh_file_facts(paths, cache_file=None):
    """Sha256, facet count and refusal reason of each file, cached across workflow runs.

    Every Snakemake process (the main one and, on a cluster, each job's) plans the whole DAG,
    so a collection of hundreds of meshes must not be read every time: the facts of a file
    are kept in ``cache_file`` under its absolute path, size and modification time, and read
    again only when one of those changes.

    Parameters
    ----------
    paths : iterable of str or Path
    cache_file : str or Path, optional
        A JSON file (created if missing, replaced atomically when new facts were found).

    Returns
    -------
    dict
        ``path -> {"sha256": str or None, "facets": int or None, "error": str or None}``
        (``error``: the one line of :func:`load_benchmark_mesh`'s refusal, or why the file
        cannot be read; ``facets`` is None then).
    """
    cache = _read_cache(cache_file)
    facts, changed = {}, False
    for path in paths:
        key = _key(path)
        if key is not None and key in cache:
            facts[path] = cache[key]
            continue
        facts[path] = _facts(path)
        if key is not None:
            cache[key], changed = facts[path], True
    if changed and cache_file is not None:
        with atomic_output(cache_file) as temporary:
            Path(temporary).write_text(json.dumps(cache, indent=0, sort_keys=True))
    return facts


def _facts(path):
    try:
        digest = hashlib.sha256(Path(path).read_bytes()).hexdigest()
    except OSError as error:
        return {"sha256": None, "facets": None, "error": f"{path}: cannot read it ({error.strerror})"}
    try:
        _, F, _ = load_benchmark_mesh(path)
    except (MeshError, ValueError) as error:
        return {"sha256": digest, "facets": None, "error": str(error).splitlines()[0]}
    return {"sha256": digest, "facets": len(F), "error": None}


def _key(path):
    try:
        stat = os.stat(path)
    except OSError:
        return None
    return f"{CHECKS_VERSION}|{os.path.abspath(path)}|{stat.st_size}|{stat.st_mtime_ns}"


def _read_cache(cache_file):
    if cache_file is None:
        return {}
    try:
        return json.loads(Path(cache_file).read_text())
    except (OSError, ValueError):
        return {}
