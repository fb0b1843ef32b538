"""The 3D viewer page of one benchmark mesh, from the runs that exist (nothing recomputed)."""

from meshes.read_ply import read_ply
from meshes.viewer import Layer, write_viewer_page
from metrics import robustness
from pipeline.read_array import read_array
from pipeline.workflow_step import run_step
from reports._data import facet_means
from thickness import estimators


def _label(method):
    """A registered estimator's plain label; a variant's own name."""
    return estimators.plain_label(method) if method in estimators.names() else method



def viewer_page(mesh, ply, runs, out, *, truth=None, segments=None, parts=None, errors=(),
                max_facets=200_000, links=()):
    """Write ``results/viewer/MESH.html``: the mesh with every estimator's mean, segments and
    local errors as layers.

    Parameters
    ----------
    mesh : str
        The mesh's name.
    ply : str
        Its reference PLY.
    runs : dict
        Method -> its ``(q, nf)`` runs on the reference mesh.
    out : str
    truth : str, optional
        The exact thickness per facet (analytic shapes).
    segments : dict, optional
        Method -> its segment labels of the reference mesh.
    parts : str, optional
        The ground-truth parts (the articulated figure).
    errors : list of dict
        ``label, method, reference, distorted, mapping``: the local error R(f) of a method
        under one distortion level, on the reference facets.
    max_facets : int
    links : sequence of (str, str)
    """
    V, F = read_ply(ply)
    layers = [Layer(_label(m), "thickness", facet_means(p)) for m, p in runs.items()]
    for error in errors:
        mapping = read_array(error["mapping"]) if error.get("mapping") else None
        local = robustness(read_array(error["reference"]), read_array(error["distorted"]), mapping).local
        layers.append(Layer(f"R, {error['label']}: {_label(error['method'])}", "error", local))
    for method, path in (segments or {}).items():
        layers.append(Layer(f"segments: {_label(method)}", "segments", read_array(path)))
    if parts:
        layers.append(Layer("ground-truth parts", "segments", read_array(parts)))
    note = (f"The mean over the runs of each estimator on the reference mesh ({len(F):,} facets), "
            "its segments and its local error R under the distortions named; thickness is a "
            "radius in the mesh's units.")
    info = write_viewer_page(out, V, F, layers, title=f"{mesh}: thickness in 3D",
                             exact=read_array(truth) if truth else None, max_facets=max_facets,
                             note=note, links=links)
    print(f"{info['facets']:,} facets drawn, {info['bytes']:,} bytes "
          f"({info['bytes_per_facet']:.0f} per facet) -> {out}")


def _main(snakemake):
    viewer_page(out=snakemake.output[0], **snakemake.params.page)


if "snakemake" in globals():
    run_step(snakemake, _main)  # noqa: F821
