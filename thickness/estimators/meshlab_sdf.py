"""MeshLab's Shape Diameter Function (its CPU filter, through pymeshlab), per facet, as a radius."""

import time

import numpy as np

from thickness.check_input import check_count, check_input, check_range

#: Its name in legends and tables. Its directions are a fixed Fibonacci set: deterministic.
LABEL = r"MeshLab SDF"
DETERMINISTIC = True
ORDER = 6


def meshlab_sdf(V, F, *, rays=64, cone_amplitude=90.0, seed=0, return_info=False):
    """MeshLab's filter "Shape Diameter Function" on every facet, halved.

    pymeshlab's ``compute_scalar_by_shape_diameter_function_per_vertex(rays, cone_amplitude)``
    (vcglib's ``EmbreeAdaptor::computeSDF``), with MeshLab's defaults: 64 rays, a cone
    amplitude of 90 degrees; the filter has no outlier or normalisation option (those of its
    ``_gpu`` variant, which needs an OpenGL context, are not run). From each facet's
    barycentre it casts up to ``rays`` of a Fibonacci set of directions that point against
    the facet's normal, and keeps the mean length of those that hit: a mean chord, a
    diameter. It writes that mean per facet and, averaged, per vertex; the facet values are
    taken as they are (no vertex-to-facet rule is needed) and halved, the radius every
    estimator of the benchmark gives. A facet none of whose rays hits is NaN.

    What the filter does with its cone, as measured (``tests/test_thickness_meshlab_sdf.py``):
    nothing. Its direction test compares each direction with the barycentre's position
    vector, not with the normal, so ``cone_amplitude`` 30, 90 and 120 give the same bits, and
    the values move when the mesh is translated.

    The mesh ``V, F``, ``seed`` (unused: the directions are fixed), ``return_info`` and the
    result are every estimator's (:mod:`thickness.estimators`); the info's ``rays`` is
    ``rays`` per facet, an upper bound (the filter reports no count), and it adds ``no_hit``.

    Parameters
    ----------
    rays : int
        Directions per facet, at least 1.
    cone_amplitude : float
        Degrees, in (0, 180]: passed to the filter as MeshLab's GUI does.
    """
    import pymeshlab

    began = time.perf_counter()
    V, F = check_input(V, F)
    rays = check_count("rays", rays, 1)
    cone_amplitude = check_range("cone_amplitude", cone_amplitude, 0.0, 180.0, low_open=True)
    meshes = pymeshlab.MeshSet()
    meshes.add_mesh(pymeshlab.Mesh(V, F))
    meshes.compute_scalar_by_shape_diameter_function_per_vertex(
        rays=rays, cone_amplitude=cone_amplitude)
    diameters = np.asarray(meshes.current_mesh().face_scalar_array(), dtype=np.float64)
    if diameters.shape != (len(F),):
        raise RuntimeError(f"MeshLab's filter gave {diameters.shape} facet values for {len(F)} "
                           "facets")
    values = np.where(np.isfinite(diameters), 0.5 * diameters, np.nan)
    if not return_info:
        return values
    return values, {
        "n": None, "k": None, "rays": rays * len(F), "seconds": time.perf_counter() - began,
        "no_hit": int(np.isnan(values).sum()),
    }


#: The registry's entry point (thickness.estimators).
estimate = meshlab_sdf
