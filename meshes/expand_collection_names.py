"""Let the config's mesh lists name a whole collection."""

import copy


def expand_collection_names(config, members):
    """A copy of ``config`` whose mesh lists have each collection's name replaced by its meshes.

    The lists are ``benchmark_meshes``, ``distortions.NAME.meshes``, ``ablation.meshes`` and
    ``mesh_families.FAMILY``: ``benchmark_meshes: [sphere, mine]`` distorts the sphere and
    every accepted mesh of collection ``mine`` (in path order, each once).

    Parameters
    ----------
    config : dict
        A validated workflow config.
    members : dict
        Collection name -> its accepted mesh names (:func:`meshes.mesh_collections`).

    Returns
    -------
    dict
    """
    def expand(names):
        if names is None:
            return None
        out = [member for name in names for member in members.get(name, [name])]
        return list(dict.fromkeys(out))

    config = copy.deepcopy(config)
    if "benchmark_meshes" in config:
        config["benchmark_meshes"] = expand(config["benchmark_meshes"])
    for entry in (config.get("distortions") or {}).values():
        if entry.get("meshes") is not None:
            entry["meshes"] = expand(entry["meshes"])
    if (config.get("ablation") or {}).get("meshes") is not None:
        config["ablation"]["meshes"] = expand(config["ablation"]["meshes"])
    for family, names in (config.get("mesh_families") or {}).items():
        config["mesh_families"][family] = expand(names)
    return config
