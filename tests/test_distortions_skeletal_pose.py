import numpy as np
import pymeshlab
import pytest

import analytic
import distortions
from analytic.articulated_skeleton import CAPSULE_NAMES
from distortions.skeletal_pose import STRIDE


@pytest.fixture(scope="module")
def figure():
    return analytic.articulated_figure(n_torso=36, n_tail=8, iterations=5)


def _self_intersecting(V, F):
    meshes = pymeshlab.MeshSet()
    meshes.add_mesh(pymeshlab.Mesh(vertex_matrix=V, face_matrix=F))
    meshes.compute_selection_by_self_intersections_per_face()
    return meshes.current_mesh().selected_face_number()


def test_level_zero_is_the_reference_pose(figure):
    V, F = figure
    V2, F2 = distortions.apply("skeletal_pose", V, F, 0)
    assert np.array_equal(V2, V) and np.array_equal(F2, F)


def test_the_stride_moves_the_feet_apart_and_keeps_the_facets(figure):
    V, F = figure
    V2, F2 = distortions.apply("skeletal_pose", V, F, 30)
    assert np.array_equal(F2, F)
    parts = analytic.articulated_figure_parts(V)
    front = np.isin(parts, [CAPSULE_NAMES.index(f"front_{s}_lower") for s in ("left", "right")])
    hind = np.isin(parts, [CAPSULE_NAMES.index(f"hind_{s}_lower") for s in ("left", "right")])
    # front feet reach forward (+x), hind feet back: the stride is not the reverse
    assert V2[front, 0].mean() > V[front, 0].mean() + 0.2
    assert V2[hind, 0].mean() < V[hind, 0].mean() - 0.2
    # the torso's middle is rigid (the root does not turn)
    middle = (parts == CAPSULE_NAMES.index("torso")) & (np.abs(V[:, 0]) < 0.2)
    assert np.array_equal(V2[middle], V[middle])


def test_up_to_the_largest_level_no_facet_crosses_another(figure):
    V, F = figure
    assert _self_intersecting(V, F) == 0
    V2, F2 = distortions.apply("skeletal_pose", V, F, 60)
    assert _self_intersecting(V2, F2) == 0
    # the limit is where it is for a reason: past it the limbs enter the torso
    from analytic.articulated_figure_pose import articulated_figure_pose
    far = articulated_figure_pose(V, {j: (80 * f if np.isscalar(f) else tuple(80 * np.asarray(f)))
                                      for j, f in STRIDE.items()})
    assert _self_intersecting(far, F) > 0


def test_another_mesh_is_refused_with_the_reason():
    with pytest.raises(ValueError, match="articulated figure only"):
        distortions.apply("skeletal_pose", *analytic.sphere(), 20)


def test_every_joint_of_the_stride_is_a_capsule():
    assert set(STRIDE) <= set(CAPSULE_NAMES)
