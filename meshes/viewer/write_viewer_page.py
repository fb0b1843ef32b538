"""Write the viewer page of one mesh and its per-facet layers."""

import base64
import html
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pipeline import atomic_output

from ..bounding_box_diagonal import bounding_box_diagonal
from .display_mesh import display_mesh

HERE = Path(__file__).parent
THREE = HERE / "vendor" / "three-0.187.0-orbit.iife.min.js"
#: The page's own files: part of what a viewer job computes with (its code fingerprint).
__native__ = {"sources": ["page.html", "viewer.js", "viewer.css",
                          "vendor/three-0.187.0-orbit.iife.min.js"]}
#: The kinds of layer, and how the page colours each: thickness and the local error on a
#: continuous scale (one colour map each), segments by a categorical palette.
KINDS = ("thickness", "error", "segments")


@dataclass(frozen=True)
class Layer:
    """One per-facet field of the page.

    Parameters
    ----------
    name : str
        Its label in the lists (``"t"``, ``"R under noise 0.001: t"``, ``"segments: t"``).
    kind : str
        ``"thickness"`` (a radius in mesh units), ``"error"`` (a fraction, shown in %) or
        ``"segments"`` (integer labels, -1 for none).
    values : (nf,) array
        One value per facet of the mesh, NaN (or -1) where there is none.
    """

    name: str
    kind: str
    values: np.ndarray


def _packed(arrays):
    """Concatenate arrays, each 4-byte aligned; return the bytes and [offset, count, dtype]."""
    blob, specs = bytearray(), []
    for array in arrays:
        raw = np.ascontiguousarray(array).tobytes()
        specs.append([len(blob), int(array.size), array.dtype.str.lstrip("<|=")])
        blob += raw + b"\0" * (-len(raw) % 4)
    return bytes(blob), specs


def _finite_range(values):
    finite = values[np.isfinite(values)]
    if not len(finite):
        return None
    return [float(np.percentile(finite, 1)), float(np.percentile(finite, 99))]


def write_viewer_page(path, V, F, layers, *, title, exact=None, max_facets=200_000, note="",
                      links=()):
    """Write a self-contained HTML page that shows ``(V, F)`` coloured by each layer.

    Parameters
    ----------
    path : str or Path
        The page (written atomically).
    V : (nv, 3) float
    F : (nf, 3) int
    layers : list of Layer
        At least one; each with one value per facet of ``F``.
    title : str
    exact : (nf,) float, optional
        The exact thickness per facet, where the mesh has one (an analytic shape): a click
        shows it and each thickness layer's relative error there.
    max_facets : int
        A larger mesh is decimated for display (:func:`display_mesh`) and the page says so.
    note : str
        A line under the title (what the layers come from).
    links : sequence of (str, str)
        ``(label, href)`` shown in the page's header (the report, the index).

    Returns
    -------
    dict
        ``facets`` drawn, ``facets_original``, ``bytes`` of the page and ``bytes_per_facet``.
    """
    V, F = np.asarray(V, dtype=np.float64), np.asarray(F, dtype=np.int64)
    if not layers:
        raise ValueError("a viewer page needs at least one layer")
    for layer in layers:
        if layer.kind not in KINDS or np.shape(layer.values) != (len(F),):
            raise ValueError(f"layer {layer.name!r}: kind must be one of {KINDS} and values "
                             f"one per facet ({len(F)}), got {layer.kind!r}, {np.shape(layer.values)}")
    shown_V, shown_F, original = display_mesh(V, F, max_facets)
    centre = (shown_V.max(axis=0) + shown_V.min(axis=0)) / 2
    arrays = [(shown_V - centre).astype("<f4"), shown_F.astype("<u4"), original.astype("<u4")]
    entries = []
    for layer in layers:
        values = np.asarray(layer.values)[original]
        if layer.kind == "segments":
            labels = values.astype(np.int64)
            arrays.append(labels.astype("<i4"))
            entries.append({"name": layer.name, "kind": layer.kind,
                            "count": len(np.unique(labels[labels >= 0]))})
        else:
            values = values.astype("<f4")
            arrays.append(values)
            entries.append({"name": layer.name, "kind": layer.kind,
                            "range": _finite_range(values.astype(np.float64))})
    if exact is not None:
        arrays.append(np.asarray(exact)[original].astype("<f4"))
    blob, specs = _packed(arrays)
    for entry, spec in zip(entries, specs[3:]):
        entry["array"] = spec
    manifest = {
        "title": title, "note": note, "links": [list(link) for link in links],
        "facets": len(shown_F), "facets_original": len(F), "vertices": len(shown_V),
        "diagonal": bounding_box_diagonal(V),
        "positions": specs[0], "faces": specs[1], "original": specs[2], "layers": entries,
        "exact": specs[-1] if exact is not None else None,
    }
    page = (HERE / "page.html").read_text()
    for key, value in {
        "TITLE": html.escape(str(title)),
        "STYLE": (HERE / "viewer.css").read_text(),
        "THREE": THREE.read_text(),
        "MANIFEST": json.dumps(manifest).replace("</", "<\\/"),
        "DATA": base64.b64encode(blob).decode(),
        "APP": (HERE / "viewer.js").read_text(),
    }.items():
        page = page.replace(f"@@{key}@@", value)
    path = Path(path)
    with atomic_output(path) as temporary:
        temporary.write_text(page, encoding="utf-8")
    size = path.stat().st_size
    return {"facets": len(shown_F), "facets_original": len(F), "bytes": size,
            "bytes_per_facet": size / len(shown_F)}

