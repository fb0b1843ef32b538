"""The thickness estimators: delta_SDF (the baseline), the robust t, and the ones users reach for
(libigl's SDF, the inscribed sphere, CGAL's SDF when CGAL was built: docs/cgal.md, MeshLab's
SDF, trimesh's ray, voxel local thickness).

``thickness.robust``, ``thickness.sdf``, ``thickness.libigl_sdf``,
``thickness.inscribed_sphere``, ``thickness.cgal_sdf``, ``thickness.meshlab_sdf``,
``thickness.trimesh_ray`` and ``thickness.local_thickness`` are the estimators' functions; each
is imported on first use, so ``import thickness`` is cheap and loads no compiled code. The
estimators live in :mod:`thickness.estimators` (its registry, and one module or sub-package
each), the ray casting they share in :mod:`thickness.rays`, CGAL's runner in
:mod:`thickness.cgal`, the workflow's steps in :mod:`thickness.steps`.

A stage of the data flow
(pipeline -> meshes -> analytic -> distortions -> thickness -> segmentation -> metrics -> reports);
it imports only from ``pipeline``, ``meshes`` and
(in ``python -m thickness.bench``) ``analytic``.
"""

import importlib
from typing import TYPE_CHECKING

#: Public function -> the module that defines it (imported when the function is first used).
_PUBLIC = {
    "cgal_sdf": "thickness.estimators.cgal_sdf",
    "inscribed_sphere": "thickness.estimators.inscribed_sphere",
    "libigl_sdf": "thickness.estimators.libigl_sdf",
    "local_thickness": "thickness.estimators.local_thickness.voxel_local_thickness",
    "meshlab_sdf": "thickness.estimators.meshlab_sdf",
    "robust": "thickness.estimators.t.robust",
    "sdf": "thickness.estimators.sdf.shape_diameter",
    "trimesh_ray": "thickness.estimators.trimesh_ray",
}

__all__ = ["cgal_sdf", "inscribed_sphere", "libigl_sdf", "local_thickness", "meshlab_sdf", "robust",
           "sdf", "trimesh_ray"]


def __getattr__(name):
    if name not in _PUBLIC:
        raise AttributeError(f"module 'thickness' has no attribute {name!r}")
    function = getattr(importlib.import_module(_PUBLIC[name]), name)
    globals()[name] = function
    return function


def __dir__():
    return sorted(set(globals()) | set(_PUBLIC))


if TYPE_CHECKING:  # the same names for type checkers and for the workflow's code fingerprints
    from thickness.estimators.cgal_sdf import cgal_sdf
    from thickness.estimators.inscribed_sphere import inscribed_sphere
    from thickness.estimators.libigl_sdf import libigl_sdf
    from thickness.estimators.local_thickness.voxel_local_thickness import local_thickness
    from thickness.estimators.meshlab_sdf import meshlab_sdf
    from thickness.estimators.sdf.shape_diameter import sdf
    from thickness.estimators.t.robust import robust
    from thickness.estimators.trimesh_ray import trimesh_ray
