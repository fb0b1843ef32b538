"""The files of a mesh collection (a folder or a glob), each with a stable, unique mesh name."""

import glob
import hashlib
import re
from pathlib import Path

#: Characters a mesh name keeps from a file's path; any other makes the name carry a hash.
_PLAIN = re.compile(r"[A-Za-z0-9_.]+")


def collection_files(collection, pattern, root):
    """Mesh name -> file of every file a ``collections:`` entry matches.

    Parameters
    ----------
    collection : str
        The collection's name (its key under ``collections:``); every mesh name starts with it.
    pattern : str
        A folder (every file under it, at any depth) or a glob: ``**`` for any depth,
        ``{a,b}`` for alternatives, e.g. ``data/**/*.{obj,off,ply,stl}``. Relative to
        ``root`` unless absolute.
    root : str or Path
        The repository (relative patterns are relative to it, as every path of the config).

    Returns
    -------
    dict
        ``name -> Path``, sorted by path. The name is ``COLLECTION-`` followed by the file's
        path below the pattern's fixed folder (the folder itself, or the part of the glob
        before its first wildcard), ``/`` written ``-``: ``data/**/*.obj`` names
        ``data/lion/pose0.obj`` ``mine-lion-pose0.obj``. A path with any character outside
        ``A-Z a-z 0-9 _ .`` (spaces, dashes, accents) has those written ``_`` and the first 8
        hex digits of the path's sha1 appended, so names depend on the file's own path only
        (adding or removing other files never renames a mesh) and never collide.
        Hidden files and folders (a name starting with ``.``) are left out.

    Raises
    ------
    ValueError
        Naming the config key: a pattern that matches no file.
    """
    root = Path(root)
    given = Path(pattern)
    full = given if given.is_absolute() else root / given
    if full.is_dir():
        base, files = full, [p for p in full.rglob("*") if p.is_file()]
    else:
        base = _fixed_folder(full)
        files = {Path(p) for alternative in _expand_braces(str(full))
                 for p in glob.glob(alternative, recursive=True) if Path(p).is_file()}
    files = sorted(p for p in files if not any(part.startswith(".")
                                               for part in p.relative_to(base).parts))
    if not files:
        raise ValueError(f"config key collections.{collection}: {pattern!r} matches no file "
                         f"(looked under {base}); give a folder or a glob such as "
                         "'data/**/*.{obj,off,ply,stl}'")
    return {_mesh_name(collection, p.relative_to(base)): p for p in files}


def _mesh_name(collection, relative):
    text = "-".join(relative.parts)
    if all(_PLAIN.fullmatch(part) for part in relative.parts):
        return f"{collection}-{text}"
    digest = hashlib.sha1(relative.as_posix().encode()).hexdigest()[:8]
    plain = "-".join(re.sub(r"[^A-Za-z0-9_.]", "_", part) for part in relative.parts)
    return f"{collection}-{plain}-{digest}"


def _fixed_folder(pattern):
    """The deepest folder of ``pattern`` before its first wildcard."""
    parts = []
    for part in pattern.parts[:-1]:
        if any(c in part for c in "*?[{"):
            break
        parts.append(part)
    return Path(*parts) if parts else Path(".")


def _expand_braces(pattern):
    """``a{b,c}d`` -> ``abd, acd`` (nested braces too); glob itself has no braces."""
    match = re.search(r"\{([^{}]*)\}", pattern)
    if match is None:
        return [pattern]
    head, tail = pattern[:match.start()], pattern[match.end():]
    return [expanded for choice in match.group(1).split(",")
            for expanded in _expand_braces(head + choice + tail)]
