"""The meshes of the config's collections: every readable surface of a folder or a glob."""

import sys

from .collection_files import collection_files
from .mesh_file_facts import mesh_file_facts
from .mesh_source import mesh_source


def mesh_collections(config, root, cache_file=None):
    """Accepted meshes, skipped files and members of every ``collections:`` entry.

    A pattern that matches no file is a row of ``skipped`` (and a warning), not an error,
    so that a profile naming a folder that is absent on this machine still runs the rest.
    Each file is read once (then remembered, :func:`meshes.mesh_file_facts`) and checked as
    a reference mesh of the benchmark (:func:`meshes.load_benchmark_mesh`); a file that
    cannot be read or is refused (empty, not a mesh, a triangle soup, ...) is left out with
    its reason, so one bad file of a collection never stops the run.

    Parameters
    ----------
    config : dict
        A validated workflow config; ``config["collections"]`` maps a collection's name to
        a folder or glob (:func:`meshes.collection_files`).
    root : str or Path
        The repository (relative patterns are relative to it).
    cache_file : str or Path, optional

    Returns
    -------
    meshes : dict
        Mesh name -> catalog entry (kind ``file``, ``file``, ``collection``, ``given``,
        ``digest``, ``facets``, ``sources``), for :func:`analytic.mesh_catalog`.
    skipped : list of dict
        ``mesh, distortion ("" for a whole mesh), level (""), facets (None), reason`` of
        every file left out: rows of ``skipped.csv``.
    members : dict
        Collection name -> its accepted mesh names, in path order.

    Raises
    ------
    ValueError
        Naming the config key: a collection named like a mesh.
    """
    named = set(config.get("meshes") or {}) | set(config.get("pose_sets") or {}) | set(
        config.get("analytic") or {})
    meshes, skipped, members = {}, [], {}
    for collection, pattern in (config.get("collections") or {}).items():
        if collection in named:
            raise ValueError(f"config key collections.{collection}: {collection!r} is also "
                             "a mesh's name; rename the collection")
        try:
            files = collection_files(collection, pattern, root)
        except ValueError as error:  # an empty collection is reported, the others go on
            print(f"warning: {error}", file=sys.stderr)
            skipped.append({"mesh": collection, "distortion": "", "level": "", "facets": None,
                            "reason": str(error)})
            files = {}
        facts = mesh_file_facts([str(p) for p in files.values()], cache_file)
        members[collection] = []
        key = f"collections.{collection}"
        for name, path in files.items():
            fact = facts[str(path)]
            if fact["error"] is not None:
                skipped.append({"mesh": name, "distortion": "", "level": "", "facets": None,
                                "reason": fact["error"]})
                continue
            meshes[name] = {"kind": "file", "file": str(path), "collection": collection,
                            "given": str(path), "digest": fact["sha256"][:16],
                            "facets": fact["facets"], "sources": [mesh_source(str(path), key, root)]}
            members[collection].append(name)
    return meshes, skipped, members
