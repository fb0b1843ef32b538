"""The number of facets of an analytic shape's mesh, remembered across workflow runs."""

import json
from pathlib import Path

from pipeline.atomic_output import atomic_output
from pipeline.source_hash import source_hash

from .shape import make_shape


def shape_facets(shape, params, resolution, cache_file=None):
    """Facets of ``make_shape(shape, **params, **resolution)``, built once per code version.

    Every Snakemake process plans the whole DAG (on a cluster, each job's twice), and the
    articulated figure takes about a second to build; its facet count (and the fact that it
    builds) is kept in ``cache_file`` under the shape, its arguments and the hash of
    ``analytic/``'s sources, so a change of the builders builds it again.

    Parameters
    ----------
    shape : str
    params, resolution : dict
    cache_file : str or Path, optional
        A JSON file, replaced atomically when a new count is added.

    Returns
    -------
    int

    Raises
    ------
    ValueError
        From the shape's builder (bad parameters); never cached.
    """
    key = json.dumps([source_hash(Path(__file__).parent), shape, params, resolution],
                     sort_keys=True)
    cache = {}
    if cache_file is not None:
        try:
            cache = json.loads(Path(cache_file).read_text())
        except (OSError, ValueError):
            cache = {}
    if key in cache:
        return cache[key]
    _, F = make_shape(shape, **params, **resolution)
    cache[key] = len(F)
    if cache_file is not None:
        with atomic_output(cache_file) as temporary:
            Path(temporary).write_text(json.dumps(cache, indent=0))
    return len(F)
