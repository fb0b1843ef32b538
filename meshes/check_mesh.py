"""Coerce and validate a triangle mesh where it enters the project."""

import warnings

import numpy as np

# The ray casters (Embree) work in float32, whose squared lengths overflow past ~1e19 and
# lose every digit below ~1e-19: a mesh must lie well inside that range to be measured.
LARGEST_COORDINATE = 1e15
SMALLEST_EXTENT = 1e-15


class MeshError(ValueError):
    """A mesh that the estimators cannot use; the message says what is wrong and how to fix it."""


def check_mesh(V, F, *, reorient=True):
    """Coerce ``(V, F)`` to float64 / int64 arrays and check them.

    Parameters
    ----------
    V : (nv, 3) array_like of float
        Vertex positions.
    F : (nf, 3) array_like of int
        Triangle vertex indices.
    reorient : bool
        When the mesh is closed and encloses a negative volume (inside-out), flip every
        facet and warn. Open meshes and triangle soups are left as they are.

    Returns
    -------
    V : (nv, 3) float64
    F : (nf, 3) int64

    Raises
    ------
    MeshError
        No vertices or faces, faces that are not triangles, indices out of range,
        non-finite coordinates, coordinates too large or too small for float32 rays, no
        facet of non-zero area.
    """
    try:
        V = np.asarray(V, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise MeshError(f"vertices must be an (n, 3) array of numbers ({error})") from None
    try:
        F = np.asarray(F)
    except ValueError as error:
        raise MeshError(f"faces must be an (m, 3) array of vertex indices ({error})") from None
    if V.ndim != 2 or V.shape[1] != 3 or len(V) == 0:
        raise MeshError(f"vertices must be an (n, 3) array with n > 0, got shape {V.shape}")
    if F.size == 0:
        raise MeshError("the mesh has no faces: give at least one triangle")
    if F.ndim != 2 or F.shape[1] != 3:
        raise MeshError(
            f"faces must be triangles, an (m, 3) array, got shape {F.shape}: "
            "triangulate the mesh first"
        )
    if not np.issubdtype(F.dtype, np.number) or (
            not np.issubdtype(F.dtype, np.integer) and not np.all(np.equal(np.mod(F, 1), 0))):
        raise MeshError("face indices must be integers")
    F = F.astype(np.int64)
    if F.min() < 0 or F.max() >= len(V):
        raise MeshError(
            f"face indices must lie in [0, {len(V) - 1}], found {F.min()} to {F.max()}"
        )
    if not np.all(np.isfinite(V)):
        bad = int(np.count_nonzero(~np.all(np.isfinite(V), axis=1)))
        raise MeshError(f"{bad} of {len(V)} vertices have non-finite (NaN or inf) coordinates: "
                        "remove or repair them")
    check_scale(V, F)
    if reorient and signed_volume(V, F) < 0 and is_closed(F):
        warnings.warn(
            "the mesh is closed but inside-out (negative volume): facets were reoriented",
            stacklevel=2,
        )
        F = F[:, ::-1].copy()
    return V, F


def check_scale(V, F):
    """Raise a MeshError unless the facets of ``(V, F)`` have an area at a measurable scale."""
    # a mask, not np.unique: the same vertices without a sort, nor numpy.ma's import (12 ms a job)
    in_a_facet = np.zeros(len(V), dtype=bool)
    in_a_facet[F.ravel()] = True
    used = V[in_a_facet]
    largest = float(np.abs(used).max())
    if largest > LARGEST_COORDINATE:
        raise MeshError(
            f"coordinates reach {largest:.3g}, beyond the {LARGEST_COORDINATE:.0e} that float32 "
            "ray casting can square: rescale the mesh (e.g. to metres or millimetres)"
        )
    extent = float(np.abs(used.max(axis=0) - used.min(axis=0)).max())
    if extent == 0.0:
        raise MeshError("the mesh has a zero bounding box: all its vertices coincide")
    if extent < SMALLEST_EXTENT:
        raise MeshError(
            f"the mesh spans {extent:.3g} units, below the {SMALLEST_EXTENT:.0e} that float32 "
            "ray casting resolves: rescale the mesh (e.g. to millimetres or micrometres)"
        )
    doubled_areas = np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)
    if not np.any(doubled_areas > 0):
        raise MeshError(
            f"all {len(F)} facets have zero area (each has two equal or three collinear "
            "vertices): the file holds no surface to measure"
        )


def signed_volume(V, F):
    """Volume enclosed by a closed mesh, positive when its facets face outward."""
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    centre = V.mean(axis=0)
    return float(np.einsum("ij,ij->", a - centre, np.cross(b - centre, c - centre)) / 6.0)


def is_closed(F):
    """Whether every undirected edge is shared by exactly two facets."""
    return bool(np.all(edge_facet_counts(F) == 2))


def edge_facet_counts(F):
    """``(ne,) int``: how many facets share each undirected edge of ``F`` (vertex indices)."""
    edges = np.sort(F[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    return np.unique(edges, axis=0, return_counts=True)[1]
