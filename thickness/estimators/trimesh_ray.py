"""trimesh's ray thickness, the one 3D-printing wall checks use, per facet, as a radius."""

import time

import numpy as np

from meshes import bounding_box_diagonal
from thickness.check_input import check_input
from thickness.rays.facet_frames import facet_frames

#: Its name in legends and tables. One ray per facet, no draw: deterministic.
LABEL = r"trimesh ray"
DETERMINISTIC = True
ORDER = 5


def trimesh_ray(V, F, *, seed=0, return_info=False):
    """``trimesh.proximity.thickness(mesh, centroids, method="ray")`` per facet, halved.

    From each facet centroid, trimesh casts one ray along the inward normal of the facet
    closest to it (its own) and returns the distance to the first hit farther than its
    ``tol.planar`` (1e-5, an absolute length) with Embree when embreex is installed, as it is
    here. That distance is a diameter; half of it is returned, the radius every estimator of
    the benchmark gives. A ray that hits nothing (an open mesh, a facet facing out of it) is
    trimesh's infinity, NaN here; a degenerate facet, whose normal trimesh leaves at zero, is
    NaN too.

    It has no setting of its own. The mesh ``V, F``, ``seed`` (unused: one ray along the
    normal draws nothing), ``return_info`` and the result are every estimator's
    (:mod:`thickness.estimators`); the info's ``rays`` is one per facet cast from, and it adds
    ``degenerate`` and ``no_hit``.
    """
    import trimesh

    began = time.perf_counter()
    V, F = check_input(V, F)
    mesh = trimesh.Trimesh(V, F, process=False)
    _, _, _, degenerate = facet_frames(V, F, bounding_box_diagonal(V))
    cast_from = np.flatnonzero(~degenerate)
    diameters = trimesh.proximity.thickness(mesh, mesh.triangles_center[cast_from],
                                            method="ray")
    values = np.full(len(F), np.nan)
    values[cast_from] = np.where(np.isfinite(diameters), 0.5 * diameters, np.nan)
    if not return_info:
        return values
    return values, {
        "n": None, "k": None, "rays": len(cast_from), "seconds": time.perf_counter() - began,
        "degenerate": int(degenerate.sum()), "no_hit": int(np.isnan(values[cast_from]).sum()),
    }


#: The registry's entry point (thickness.estimators).
estimate = trimesh_ray
