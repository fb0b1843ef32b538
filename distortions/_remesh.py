"""pymeshlab's isotropic remeshing at a relative target edge length, shared by the remeshers."""

import numpy as np

from ._level import finite, out_of_range

RANGE = "remeshing target edge length (relative to the mean edge length) must be > 0"


def isotropic(V, F, level):
    """The isotropically remeshed mesh as the current mesh of a new ``pymeshlab.MeshSet``."""
    import pymeshlab

    relative = finite(level, RANGE)
    if relative <= 0:
        raise out_of_range(level, RANGE)
    V = np.asarray(V, dtype=np.float64)
    F = np.asarray(F, dtype=np.int64)
    meshes = pymeshlab.MeshSet()
    meshes.add_mesh(pymeshlab.Mesh(vertex_matrix=V, face_matrix=F))
    # every parameter given: pymeshlab keeps the values of an earlier call in the same
    # process for the ones left out (the articulated figure's build sets other ones)
    meshes.meshing_isotropic_explicit_remeshing(
        iterations=10, adaptive=False, selectedonly=False,
        targetlen=pymeshlab.PureValue(relative * mean_edge_length(V, F)), featuredeg=30.0,
        checksurfdist=True, maxsurfdist=pymeshlab.PercentageValue(1.0), splitflag=True,
        collapseflag=True, swapflag=True, smoothflag=True, reprojectflag=True,
    )
    return meshes


def mean_edge_length(V, F):
    """Mean length of the undirected edges of ``(V, F)``, each counted once."""
    import igl

    E = igl.edges(np.asarray(F, dtype=np.int64))
    return float(np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1).mean())
