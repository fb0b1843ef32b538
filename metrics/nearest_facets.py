"""Facet mapping for distortions that change the tessellation (simplification, remeshing)."""

import igl
import numpy as np

from meshes import check_mesh


def nearest_facets(V, F, V2, F2):
    """For every facet of ``(V, F)``, the facet of ``(V2, F2)`` nearest to its centroid.

    The distance is the exact point-to-triangle distance (libigl's AABB tree,
    ``igl.point_mesh_squared_distance``), not the distance between centroids, which picks a
    wrong facet wherever the second mesh has large or elongated triangles. This is the
    image ``f'`` of SPEC section 7 for distortions that lose the one-to-one mapping; pass it
    as ``mapping`` to :func:`metrics.robustness`.

    Parameters
    ----------
    V : (nv, 3) array_like of float
        Vertices of the reference mesh.
    F : (nf, 3) array_like of int
        Its triangles.
    V2 : (nv2, 3) array_like of float
        Vertices of the distorted mesh.
    F2 : (nf2, 3) array_like of int
        Its triangles.

    Returns
    -------
    mapping : (nf,) int64
        Indices into ``F2``. When a centroid is equidistant from several facets (it lies on
        a shared edge or vertex of ``F2``) the tree returns one of them; which one is not
        specified.

    Raises
    ------
    meshes.MeshError
        Either mesh is malformed (a ValueError).
    """
    # Orientation is irrelevant to a distance, so do not let check_mesh flip or warn.
    V, F = check_mesh(V, F, reorient=False)
    V2, F2 = check_mesh(V2, F2, reorient=False)
    centroids = np.ascontiguousarray(V[F].mean(axis=1))
    _, index, _ = igl.point_mesh_squared_distance(
        centroids, np.ascontiguousarray(V2), np.ascontiguousarray(F2)
    )
    return np.asarray(index, dtype=np.int64)
