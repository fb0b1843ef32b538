"""A seeded corpus of hostile mesh files: what a fuzzer, a broken exporter or a typo gives.

Each entry is a file (or a path that is not one) and what the project must answer for it:
``"error"``, one line saying what is wrong and what to do, or ``"value"``, a mesh that is odd
but valid (open, non-manifold, one triangle, a name with spaces), whose thickness is computed.
"""

import struct
from dataclasses import dataclass
from pathlib import Path

import numpy as np


@dataclass(frozen=True)
class HostileMesh:
    """One case of the corpus: its file name, the answer expected and why."""

    name: str
    expected: str  # "error" or "value"
    why: str


def _octahedron():
    V = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
    F = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4],
                  [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    return V, F


def _obj(V, F, one_based=True):
    lines = [f"v {x!r} {y!r} {z!r}" for x, y, z in np.asarray(V, float).tolist()]
    lines += ["f " + " ".join(str(int(i) + one_based) for i in face) for face in F]
    return ("\n".join(lines) + "\n").encode()


def _off(V, F, counts=None):
    nv, nf = counts if counts is not None else (len(V), len(F))
    lines = ["OFF", f"{nv} {nf} 0"] + [f"{x!r} {y!r} {z!r}" for x, y, z in np.asarray(V, float).tolist()]
    lines += [f"3 {a} {b} {c}" for a, b, c in F]
    return ("\n".join(lines) + "\n").encode()


def _binary_ply(V, F):
    header = (f"ply\nformat binary_little_endian 1.0\nelement vertex {len(V)}\n"
              "property float x\nproperty float y\nproperty float z\n"
              f"element face {len(F)}\nproperty list uchar int vertex_indices\nend_header\n")
    body = np.asarray(V, "<f4").tobytes()
    body += b"".join(struct.pack("<B3i", 3, *map(int, face)) for face in F)
    return header.encode() + body


def _binary_stl(V, F, count=None):
    triangles = np.asarray(V, "<f4")[F]
    record = b"".join(b"\0" * 12 + t.tobytes() + b"\0\0" for t in triangles)
    return b"\0" * 80 + struct.pack("<I", len(F) if count is None else count) + record


def write_hostile_meshes(folder, seed=0):
    """Write the corpus into ``folder`` and return its cases.

    Parameters
    ----------
    folder : str or Path
        Created if missing; each case's ``name`` is a path inside it.
    seed : int
        Seeds the random bytes, so the corpus is the same file for file on every machine.

    Returns
    -------
    cases : list of HostileMesh
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(seed)
    V, F = _octahedron()
    sphere_V, sphere_F = _icosphere()
    cases, files = [], {}

    def add(name, expected, why, data=None):
        cases.append(HostileMesh(name, expected, why))
        if data is not None:
            files[name] = data

    add("random_bytes.ply", "error", "random bytes with a mesh's extension",
        rng.integers(0, 256, 4096, dtype=np.uint8).tobytes())
    add("random_bytes.obj", "error", "random bytes",
        rng.integers(0, 256, 4096, dtype=np.uint8).tobytes())
    add("random_bytes.stl", "error", "random bytes",
        rng.integers(0, 256, 4096, dtype=np.uint8).tobytes())
    add("garbage_text.off", "error", "text that is not OFF", b"hello, this is not a mesh\n" * 20)
    add("empty.obj", "error", "an empty file", b"")
    add("truncated.ply", "error", "a binary PLY cut in the middle of its facets",
        _binary_ply(sphere_V, sphere_F)[: -len(sphere_F) * 13 // 2])
    add("truncated.off", "error", "an OFF file cut in the middle of its vertices",
        _off(sphere_V, sphere_F)[:1200])
    add("wrong_counts.off", "error", "an OFF header announcing more vertices and facets",
        _off(V, F, counts=(len(V) + 10, len(F) + 10)))
    add("wrong_count.stl", "error", "a binary STL whose count exceeds its records",
        _binary_stl(V, F, count=1000))
    add("nan_coordinates.obj", "error", "a vertex at NaN",
        _obj(np.vstack([V[:-1], [np.nan, 0, 0]]), F))
    add("infinite_coordinates.obj", "error", "a vertex at infinity",
        _obj(np.vstack([V[:-1], [np.inf, 0, 0]]), F))
    add("huge_coordinates.obj", "error", "coordinates of 1e300 (squares overflow)", _obj(V * 1e300, F))
    add("tiny_coordinates.obj", "error", "coordinates of 1e-300 (squares underflow)",
        _obj(V * 1e-300, F))
    add("text_coordinates.obj", "error", "a coordinate that is not a number",
        _obj(V, F).replace(b"v 1.0 0.0 0.0", b"v one 0.0 0.0"))
    add("no_facets.obj", "error", "vertices and no facet", _obj(V, F[:0]))
    add("out_of_range_index.obj", "error", "a facet naming vertex 99 of 6",
        _obj(V, F) + b"f 1 2 99\n")
    add("negative_index.off", "error", "a negative vertex index in OFF",
        _off(V, np.vstack([F, [[0, 1, -5]]])))
    add("all_degenerate.obj", "error", "every facet of zero area", _obj(V, np.array([[0, 0, 0], [1, 1, 2], [3, 3, 3]])))
    add("all_points_equal.obj", "error", "every vertex at one point", _obj(np.zeros((6, 3)), F))
    add("directory.obj", "error", "a directory, not a file")
    (folder / "directory.obj").mkdir(exist_ok=True)
    add("missing.obj", "error", "a file that does not exist")
    add("one_triangle.obj", "value", "one triangle: open, every ray leaves it (NaN)",
        _obj(V[[0, 2, 4]], np.array([[0, 1, 2]])))
    add("open_half.obj", "value", "half an octahedron: an open mesh", _obj(V, F[:4]))
    add("non_manifold.obj", "value", "a fin: three facets on one edge",
        _obj(np.vstack([V, [[0.5, 0.5, 2.0]]]), np.vstack([F, [[0, 2, 6]]])))
    add("duplicate_facets.obj", "value", "every facet twice", _obj(V, np.vstack([F, F])))
    add("some_degenerate.obj", "value", "a closed mesh with one zero-area facet added",
        _obj(V, np.vstack([F, [[0, 0, 1]]])))
    add("tête de lion, épreuve.obj", "value", "a name with spaces and non-ASCII letters",
        _obj(sphere_V, sphere_F))
    for name, data in files.items():
        (folder / name).write_bytes(data)
    return cases


def _icosphere():
    import trimesh

    sphere = trimesh.creation.icosphere(subdivisions=2)
    return np.asarray(sphere.vertices), np.asarray(sphere.faces)


def hostile_arrays():
    """The corpus as arrays, for the Python API: ``(name, V, F, expected)`` per case.

    Returns
    -------
    cases : list of (str, object, object, str)
        ``V`` and ``F`` as a caller might pass them (lists, wrong shapes, text included);
        ``expected`` is ``"error"`` or ``"value"`` as in :func:`write_hostile_meshes`.
    """
    V, F = _octahedron()
    fin = np.vstack([V, [[0.5, 0.5, 2.0]]]), np.vstack([F, [[0, 2, 6]]])
    return [
        ("no vertices", np.empty((0, 3)), np.empty((0, 3), int), "error"),
        ("no facets", V, np.empty((0, 3), int), "error"),
        ("2-D vertices", V[:, :2], F, "error"),
        ("quads", V, np.hstack([F, F[:, :1]]), "error"),
        ("fractional indices", V, F + 0.5, "error"),
        ("index out of range", V, np.vstack([F, [[0, 1, 99]]]), "error"),
        ("negative index", V, np.vstack([F, [[0, 1, -5]]]), "error"),
        ("NaN coordinate", np.vstack([V[:-1], [np.nan, 0, 0]]), F, "error"),
        ("infinite coordinate", np.vstack([V[:-1], [np.inf, 0, 0]]), F, "error"),
        ("coordinates of 1e300", V * 1e300, F, "error"),
        ("coordinates of 1e-300", V * 1e-300, F, "error"),
        ("text coordinates", [["a", "b", "c"]] * 6, F, "error"),
        ("ragged facets", V, [[0, 1, 2], [0, 1]], "error"),
        ("every facet degenerate", V, np.array([[0, 0, 0], [1, 1, 2], [3, 3, 3]]), "error"),
        ("every vertex at one point", np.zeros((6, 3)), F, "error"),
        ("one triangle", V[[0, 2, 4]], [[0, 1, 2]], "value"),
        ("open half", V, F[:4], "value"),
        ("non-manifold fin", *fin, "value"),
        ("duplicate facets", V, np.vstack([F, F]), "value"),
        ("one zero-area facet", V, np.vstack([F, [[0, 0, 1]]]), "value"),
    ]
