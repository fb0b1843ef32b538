import igl
import numpy as np
import pytest
from scipy import sparse, stats
from scipy.spatial.distance import pdist

import analytic
import distortions
import meshes
from distortions import pose, rigid, smoothing


@pytest.fixture(scope="module")
def sphere():
    return analytic.sphere()


def edge_lengths(V, F):
    E = igl.edges(F)
    return np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)


def edge_count(F):
    return len(igl.edges(F))


# --- noise ---------------------------------------------------------------------------------

def test_noise_is_uniform_along_the_normals_and_bounded():
    V, F = analytic.sphere(n_lon=200, n_lat=200)
    s = 0.02
    half = s * meshes.bounding_box_diagonal(V) / 2
    V2, F2 = distortions.apply("noise", V, F, s, seed=1)
    assert np.array_equal(F2, F)
    N = igl.per_vertex_normals(V, F, igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_ANGLE)
    D = V2 - V
    amplitude = np.einsum("ij,ij->i", D, N)
    assert np.allclose(D, amplitude[:, None] * N, rtol=0, atol=1e-12)
    radial = np.einsum("ij,ij->i", N, V / np.linalg.norm(V, axis=1, keepdims=True))
    assert radial.min() > np.cos(np.radians(1.0))
    assert np.abs(amplitude).max() <= half
    assert np.abs(amplitude).max() > 0.999 * half
    # Mean |U| of U uniform on [-h, h] is h/2; the standard error here is 0.3% of it.
    assert abs(np.abs(amplitude).mean() / (half / 2) - 1) < 0.02
    assert abs(amplitude.mean()) < 0.02 * half
    assert stats.kstest(amplitude / half, "uniform", args=(-1, 2)).pvalue > 1e-3


def test_noise_of_level_zero_is_the_identity(sphere):
    V, F = sphere
    assert np.array_equal(distortions.apply("noise", V, F, 0.0)[0], V)


def test_noise_leaves_unreferenced_vertices_in_place(sphere):
    V, F = sphere
    V2, _ = distortions.apply("noise", np.vstack([V, [[5.0, 5.0, 5.0]]]), F, 0.01)
    assert np.array_equal(V2[-1], [5.0, 5.0, 5.0])


# --- smoothing -----------------------------------------------------------------------------

def uniform_laplacian_step(V, F, weight):
    E = igl.edges(F)
    A = sparse.coo_matrix((np.ones(len(E)), (E[:, 0], E[:, 1])), shape=(len(V),) * 2)
    A = (A + A.T).tocsr()
    return V + weight * (A @ V / np.asarray(A.sum(axis=1)) - V)


def test_taubin_is_lambda_then_mu_on_the_uniform_laplacian(sphere):
    V, F = sphere
    expected = V
    for _ in range(2):
        expected = uniform_laplacian_step(uniform_laplacian_step(expected, F, smoothing.LAMBDA),
                                          F, smoothing.MU)
    V2, F2 = distortions.apply("smoothing", V, F, 2)
    assert np.array_equal(F2, F)
    assert np.allclose(V2, expected, rtol=0, atol=1e-8)


def test_taubin_keeps_connectivity_and_shape(sphere):
    V, F = sphere
    V2, F2 = distortions.apply("smoothing", V, F, 10)
    assert np.array_equal(F2, F) and V2.shape == V.shape
    assert not np.allclose(V2, V)
    # Plain Laplacian smoothing (lambda steps only) shrinks this sphere by 5%.
    assert abs(np.linalg.norm(V2, axis=1).mean() - 1.0) < 0.01
    assert np.array_equal(distortions.apply("smoothing", V, F, 0)[0], V)


def test_taubin_keeps_the_vertices_of_a_soup(sphere):
    Vs, Fs = distortions.apply("soup", *sphere, 0.2)
    V2, F2 = distortions.apply("smoothing", Vs, Fs, 3)
    assert V2.shape == Vs.shape and np.array_equal(F2, Fs)


# --- soup ----------------------------------------------------------------------------------

@pytest.mark.parametrize("r", [0.0, 0.3, 0.9])
def test_soup_shrinks_every_facet_towards_its_centroid(r, sphere):
    V, F = sphere
    V2, F2 = distortions.apply("soup", V, F, r)
    assert np.array_equal(F2, np.arange(3 * len(F)).reshape(-1, 3))
    c = V[F].mean(axis=1, keepdims=True)
    assert np.allclose(V2[F2], c + (1 - r) * (V[F] - c), rtol=0, atol=1e-15)
    assert np.allclose(V2[F2].mean(axis=1), c[:, 0], rtol=0, atol=1e-15)


# --- simplification ------------------------------------------------------------------------

@pytest.mark.parametrize("fraction", [0.9, 0.5, 0.1])
def test_simplification_hits_its_edge_target(fraction, sphere):
    V, F = sphere
    F2 = distortions.apply("simplification", V, F, fraction)[1]
    assert abs(edge_count(F2) / (fraction * edge_count(F)) - 1) < 0.10
    assert meshes.is_closed(F2)


def test_simplification_refuses_fewer_than_100_facets(sphere):
    message = ("simplification to 0.01 of 1740 facets leaves 17 facets, fewer than 100: "
               "choose a fraction >= 0.058")
    with pytest.raises(ValueError, match=message):
        distortions.apply("simplification", *sphere, 0.01)
    F2 = distortions.apply("simplification", *sphere, 0.058)[1]
    assert len(F2) >= 95


def test_simplification_keeping_everything_is_the_identity(sphere):
    V2, F2 = distortions.apply("simplification", *sphere, 1.0)
    assert np.array_equal(V2, sphere[0]) and np.array_equal(F2, sphere[1])


# --- remeshing -----------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["remeshing", "quad_remeshing"])
@pytest.mark.parametrize("level", [0.7, 1.5])
def test_remeshing_stays_closed_at_the_target_edge_length(name, level):
    V, F = analytic.sphere(n_lon=40, n_lat=40)
    V2, F2 = distortions.apply(name, V, F, level)
    assert meshes.is_closed(F2)
    assert meshes.signed_volume(V2, F2) > 0
    ratio = edge_lengths(V2, F2).mean() / (level * edge_lengths(V, F).mean())
    assert abs(ratio - 1) < 0.20
    assert abs(np.linalg.norm(V2, axis=1).mean() - 1) < 0.02


def test_quad_route_retessellates_the_isotropic_mesh():
    V, F = analytic.sphere(n_lon=40, n_lat=40)
    Vi, Fi = distortions.apply("remeshing", V, F, 1.5 * np.sqrt(3))
    Vq, Fq = distortions.apply("quad_remeshing", V, F, 1.5)
    # The isotropic vertices, then one new vertex per isotropic facet, at its centroid.
    assert np.array_equal(Vq[:len(Vi)], Vi) and len(Vq) == len(Vi) + len(Fi)
    assert np.allclose(np.sort(Vq[len(Vi):], axis=0), np.sort(Vi[Fi].mean(axis=1), axis=0),
                       rtol=0, atol=1e-12)
    assert len(Fq) == 3 * len(Fi)
    shared = set(map(tuple, np.sort(Fi, axis=1))) & set(map(tuple, np.sort(Fq, axis=1)))
    assert not shared
    # sqrt(3) tessellation: each triangle has one isotropic vertex and two centroids.
    assert np.all(np.sum(Fq < len(Vi), axis=1) == 1)


def border_edge_count(F):
    E = np.sort(F[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    return int(np.sum(np.unique(E, axis=0, return_counts=True)[1] == 1))


def test_quad_route_keeps_the_border_of_an_open_mesh():
    V, F = analytic.sphere(n_lon=40, n_lat=40)
    F = F[V[F].mean(axis=1)[:, 2] > 0]
    Fi = distortions.apply("remeshing", V, F, 1.5 * np.sqrt(3))[1]
    Fq = distortions.apply("quad_remeshing", V, F, 1.5)[1]
    assert len(Fq) == 3 * len(Fi)
    assert border_edge_count(Fq) == border_edge_count(Fi) > 0
    assert sorted(map(tuple, np.sort(Fq, axis=1))) == sorted(set(map(tuple, np.sort(Fq, axis=1))))
    half_edges = Fq[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)
    assert len(np.unique(half_edges, axis=0)) == len(half_edges)


# --- scaling and rigid motions -------------------------------------------------------------

@pytest.mark.parametrize("alpha", [1e-3, 0.5, 1e3])
def test_scaling_is_exact_about_the_bounding_box_centre(alpha):
    V, F = analytic.ellipsoid(3.0, 2.0, 1.0, n_lon=20, n_lat=20)
    V = V + [10.0, -4.0, 2.0]
    V2, F2 = distortions.apply("scaling", V, F, alpha)
    centre = (V.min(axis=0) + V.max(axis=0)) / 2
    assert np.array_equal(F2, F)
    assert np.allclose(V2, centre + alpha * (V - centre), rtol=1e-14, atol=0)
    assert np.allclose((V2.min(axis=0) + V2.max(axis=0)) / 2, centre, rtol=1e-14)
    assert np.isclose(meshes.bounding_box_diagonal(V2),
                      alpha * meshes.bounding_box_diagonal(V), rtol=1e-14)


def fitted_linear_part(V, V2):
    """The 3 x 3 matrix R and the shift t with V2 = V R^T + t, by least squares."""
    X = np.hstack([V, np.ones((len(V), 1))])
    solution = np.linalg.lstsq(X, V2, rcond=None)[0]
    return solution[:3].T, solution[3]


@pytest.mark.parametrize("angle", [0.0, 30.0, -135.0])
def test_rigid_motion_is_exact(angle, sphere):
    V, F = analytic.ellipsoid(3.0, 2.0, 1.0, n_lon=20, n_lat=20)
    V2, F2 = distortions.apply("rigid", V, F, angle)
    assert np.array_equal(F2, F)
    assert np.allclose(pdist(V2), pdist(V), rtol=0, atol=1e-13)
    R, _ = fitted_linear_part(V, V2)
    assert np.allclose(R @ R.T, np.eye(3), atol=1e-13) and np.isclose(np.linalg.det(R), 1)
    assert np.allclose(R @ rigid.AXIS, rigid.AXIS, atol=1e-13)
    assert np.isclose(np.trace(R), 1 + 2 * np.cos(np.radians(angle)), atol=1e-13)
    shift = meshes.bounding_box_diagonal(V) * rigid.DIRECTION
    centre = (V.min(axis=0) + V.max(axis=0)) / 2
    assert np.allclose(V2.mean(axis=0), R @ (V.mean(axis=0) - centre) + centre + shift)
    if angle == 0.0:
        assert np.allclose(V2 - V, shift, rtol=0, atol=1e-14)


# --- pose ----------------------------------------------------------------------------------

def test_pose_bends_one_side_rigidly_about_the_hinge():
    # Long axis x (length 6), hinge along y (the middle extent), blend zone |x| < 0.3.
    V, F = analytic.ellipsoid(3.0, 1.0, 0.5, n_lon=60, n_lat=60)
    angle = 40.0
    V2, F2 = distortions.apply("pose", V, F, angle)
    assert np.array_equal(F2, F)
    half_zone = pose.BLEND * 6.0 / 2
    fixed, moved = V[:, 0] <= -half_zone, V[:, 0] >= half_zone
    blend = ~fixed & ~moved
    assert fixed.sum() > 100 and moved.sum() > 100 and blend.sum() > 10
    assert np.array_equal(V2[fixed], V[fixed])
    c, s = np.cos(np.radians(angle)), np.sin(np.radians(angle))
    about_y = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    assert np.allclose(V2[moved], V[moved] @ about_y.T, rtol=0, atol=1e-13)
    assert np.allclose(pdist(V2[moved]), pdist(V[moved]), rtol=0, atol=1e-13)
    # Edges outside the blend zone keep their length, those inside it change.
    E = igl.edges(F)
    outside = (fixed[E[:, 0]] & fixed[E[:, 1]]) | (moved[E[:, 0]] & moved[E[:, 1]])
    before, after = edge_lengths(V, F), edge_lengths(V2, F2)
    assert np.allclose(after[outside], before[outside], rtol=0, atol=1e-13)
    assert not np.allclose(after[~outside], before[~outside], rtol=1e-6)
    # The blend squeezes the inner side of the elbow (edges down to 1 - 1.5 angle z / width
    # of their length) but folds no facet over.
    up = np.array([0.0, 0.0, 1.0])
    turn = np.einsum("ij,ij->i", igl.per_face_normals(V, F, up), igl.per_face_normals(V2, F, up))
    assert turn.min() > 0
    assert np.array_equal(distortions.apply("pose", V, F, 0.0)[0], V)
