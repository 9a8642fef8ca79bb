"""Tests of nt_toolbox.weights: uniform, mean-value and intrinsic Delaunay weights."""

import warnings

import igl
import numpy as np
import pytest
import scipy.sparse as sp

import nt_toolbox as nt
from _meshes import grid_disk


def _planar_grid(k=9, seed=0, jitter=0.4):
    """A jittered planar grid of the unit square, random diagonals (obtuse angles)."""
    rng = np.random.default_rng(seed)
    x, y = np.meshgrid(np.linspace(0, 1, k), np.linspace(0, 1, k))
    V = np.column_stack([x.ravel(), y.ravel(), np.zeros(k * k)])
    inner = (V[:, 0] > 0) & (V[:, 0] < 1) & (V[:, 1] > 0) & (V[:, 1] < 1)
    h = 1 / (k - 1)
    V[inner, :2] += rng.uniform(-jitter * h, jitter * h, (inner.sum(), 2))
    i, j = np.meshgrid(np.arange(k - 1), np.arange(k - 1))
    a = (j * k + i).ravel()
    d = rng.random(a.size) < 0.5
    F1 = np.where(d[:, None], np.column_stack([a, a + 1, a + k + 1]), np.column_stack([a, a + 1, a + k]))
    F2 = np.where(d[:, None], np.column_stack([a, a + k + 1, a + k]), np.column_stack([a + 1, a + k + 1, a + k]))
    return V, np.concatenate([F1, F2])


# --- uniform -----------------------------------------------------------------


def test_uniform_weights_are_the_adjacency():
    V, F = _planar_grid()
    W = nt.uniform_weights(F)
    assert W.shape == (len(V), len(V))
    assert np.all(W.data == 1.0)
    assert W.nnz == 2 * len(nt.edges(F))
    assert abs(W - W.T).max() == 0
    assert W.diagonal().max() == 0


def test_uniform_weights_n_adds_isolated_vertices():
    W = nt.uniform_weights(np.array([[0, 1, 2]]), n=5)
    assert W.shape == (5, 5) and W[[3, 4]].nnz == 0


def test_uniform_weights_rejects_small_n():
    with pytest.raises(ValueError, match="n must exceed the largest index in F"):
        nt.uniform_weights(np.array([[0, 1, 2]]), n=2)
    with pytest.raises(TypeError, match="n must be an integer"):
        nt.uniform_weights(np.array([[0, 1, 2]]), n=3.0)


# --- mean value --------------------------------------------------------------


def test_mean_value_weights_of_a_right_triangle():
    V = np.array([[0.0, 0, 0], [2, 0, 0], [0, 2, 0]])
    W = nt.mean_value_weights(V, np.array([[0, 1, 2]]))
    # at 0: right angle, tan(pi/4) / 2; at 1 and 2: 45 degrees, tan(pi/8) / |edge|
    assert W[0, 1] == pytest.approx(0.5) and W[0, 2] == pytest.approx(0.5)
    assert W[1, 0] == pytest.approx(np.tan(np.pi / 8) / 2)
    assert W[1, 2] == pytest.approx(np.tan(np.pi / 8) / np.sqrt(8))


def test_mean_value_weights_positive_and_not_symmetric():
    V, F = nt.load_mesh("nefertiti")
    W = nt.mean_value_weights(V, F)
    assert W.nnz == 2 * len(nt.edges(F))
    assert W.data.min() > 0
    assert abs(W - W.T).max() > 1e-3


def test_mean_value_weights_match_igl_mvc_of_the_one_ring():
    # libigl's mvc gives the mean value coordinates of a point in a polygon:
    # for an interior vertex of a planar mesh, its 1-ring, counter-clockwise.
    V, F = _planar_grid(k=7, seed=3)
    W = nt.mean_value_weights(V, F)
    for v in (8, 17, 24, 40):
        ring = W[[v]].indices
        ang = np.arctan2(*(V[ring, :2] - V[v, :2]).T[::-1])
        ring = ring[np.argsort(ang)]
        ref = igl.mvc(V[[v], :2], V[ring, :2])[0]
        w = W[[v]].toarray()[0, ring]
        np.testing.assert_allclose(w / w.sum(), ref, rtol=1e-10, atol=1e-12)


def test_mean_value_weights_have_linear_precision():
    V, F = _planar_grid(k=11, seed=1)
    B = nt.boundary_loop(F)
    UV = nt.harmonic_map(nt.laplacian(nt.mean_value_weights(V, F)), B, V[B, :2])
    np.testing.assert_allclose(UV, V[:, :2], atol=1e-12)
    # uniform weights do not have it (the grid is jittered)
    UV = nt.harmonic_map(nt.laplacian(nt.uniform_weights(F)), B, V[B, :2])
    assert np.abs(UV - V[:, :2]).max() > 1e-3


def test_mean_value_weights_warn_on_degenerate_faces():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0]])
    F = np.array([[0, 1, 2], [0, 1, 3]])
    with pytest.warns(nt.DegenerateFaceWarning, match="1 of 2 faces have zero area"):
        W = nt.mean_value_weights(V, F)
    assert np.all(np.isfinite(W.data))


def test_mean_value_weights_validate_input():
    with pytest.raises(ValueError, match=r"pass V with shape \(n, 3\)"):
        nt.mean_value_weights(np.zeros((3, 2)), np.array([[0, 1, 2]]))


# --- intrinsic Delaunay ------------------------------------------------------


def _igl_weights(V, F):
    L, _, _ = igl.intrinsic_delaunay_cotmatrix(V, F)
    W = sp.csr_array(2.0 * L)  # libigl: L_ij = (cot a + cot b) / 2 off the diagonal
    W.setdiag(0)
    W.eliminate_zeros()
    return W


@pytest.mark.parametrize("name", ["nefertiti", "nefertiti-dense", "mannequin"])
def test_intrinsic_delaunay_matches_igl(name):
    V, F = nt.load_mesh(name)
    W = nt.intrinsic_delaunay_cotangent_weights(V, F)
    assert abs(W - _igl_weights(V, F)).max() < 1e-10
    assert abs(W - W.T).max() < 1e-12


def test_intrinsic_delaunay_interior_edges_are_non_negative():
    V, F = nt.load_mesh("mannequin")
    assert nt.cotangent_weights(V, F).data.min() < -1  # the mesh has obtuse angles
    W, F_int, lengths = nt.intrinsic_delaunay_cotangent_weights(V, F, return_triangulation=True)
    assert F_int.shape == F.shape and lengths.shape == F.shape
    # negative entries only on boundary edges (one angle each)
    B = nt.boundary_loop(F)
    on_boundary = np.zeros(len(V), dtype=bool)
    on_boundary[B] = True
    W = W.tocoo()
    neg = W.data < -1e-12
    assert np.all(on_boundary[W.row[neg]] & on_boundary[W.col[neg]])
    # the metric is unchanged: total area is preserved by the flips
    a, b, c = lengths.T
    area = 0.25 * np.sqrt((a + b + c) * (-a + b + c) * (a - b + c) * (a + b - c))
    P = V[F]
    ref = 0.5 * np.linalg.norm(np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]), axis=1)
    assert area.sum() == pytest.approx(ref.sum(), rel=1e-12)


def test_intrinsic_delaunay_of_a_delaunay_mesh_is_the_cotangent_weights():
    V, F = grid_disk(6)
    W = nt.intrinsic_delaunay_cotangent_weights(V, F)
    assert abs(W - nt.cotangent_weights(V, F)).max() < 1e-12


def test_intrinsic_delaunay_flips_a_thin_rhombus():
    V = np.array([[-1.0, 0, 0], [0, -0.2, 0], [1, 0, 0], [0, 0.2, 0]])
    F = np.array([[0, 1, 2], [0, 2, 3]])
    W, F_int, _ = nt.intrinsic_delaunay_cotangent_weights(V, F, return_triangulation=True)
    assert W[0, 2] == 0 and W[1, 3] > 0
    assert {frozenset(f) for f in F_int.tolist()} == {frozenset({0, 1, 3}), frozenset({1, 2, 3})}


def test_intrinsic_delaunay_rejects_inconsistent_orientation():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]])
    F = np.array([[0, 1, 2], [1, 2, 3]])  # edge 1 -> 2 used twice
    with pytest.raises(ValueError, match="not consistently oriented"):
        nt.intrinsic_delaunay_cotangent_weights(V, F)


def _grid_with_a_thin_triangle(d):
    """A planar 5 x 5 grid whose vertex (2, 2) lies at about d from the
    edge (2, 1)-(3, 2) of its link: every triangle keeps a positive area."""
    N = 5
    X, Y = np.meshgrid(np.arange(N), np.arange(N))
    Q = np.column_stack([X.ravel(), Y.ravel()]).astype(float)
    idx = lambda i, j: j * N + i  # noqa: E731
    F = np.array([f for j in range(N - 1) for i in range(N - 1) for f in
                  ([idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)],
                   [idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)])])
    Q[idx(2, 2)] = [2.5 - d, 1.5 + d]
    return Q, F


@pytest.mark.parametrize("d", [1e-9, 1e-10, 0.0])
def test_intrinsic_delaunay_flips_faces_flat_to_rounding(d):
    """A triangle of height 1e-9 over a base of 0.7 is flat for its edge
    lengths (Heron's product lost it to rounding): its long edge is flipped
    first, and the planar mesh is reproduced (it was off by 0.19, one face
    reported of zero area); with d = 0 the face is flat and flipped away."""
    Q, F = _grid_with_a_thin_triangle(d)
    V = np.column_stack([Q, np.zeros(len(Q))])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        W = nt.intrinsic_delaunay_cotangent_weights(V, F)
    B = nt.boundary_loop(F)
    UV = nt.harmonic_map(nt.laplacian(W), B, Q[B])
    np.testing.assert_allclose(UV, Q, atol=1e-8)
    assert W.data.min() > -1e-12  # intrinsic Delaunay: no negative weight


@pytest.mark.parametrize("s", [2.0**-700, 1e-150, 1e-80, 1e80, 1e150, 2.0**700])
def test_intrinsic_delaunay_and_mean_value_weights_at_any_scale(s):
    """Both squared lengths twice (Heron, norms) and broke past 1e+-77:
    wrong weights with no warning at 1e-80, NaN at 1e200."""
    V, F = nt.load_mesh("nefertiti")
    W = nt.intrinsic_delaunay_cotangent_weights(V, F)
    Ws = nt.intrinsic_delaunay_cotangent_weights(V * s, F)
    np.testing.assert_allclose(Ws.toarray(), W.toarray(), rtol=0, atol=1e-10 * abs(W).max())
    _, _, lengths = nt.intrinsic_delaunay_cotangent_weights(V * s, F, return_triangulation=True)
    _, _, ref = nt.intrinsic_delaunay_cotangent_weights(V, F, return_triangulation=True)
    np.testing.assert_allclose(lengths / s, ref, rtol=1e-12)
    M = nt.mean_value_weights(V, F)
    Ms = nt.mean_value_weights(V * s, F)  # scales as 1 / s
    assert Ms.nnz == M.nnz
    np.testing.assert_allclose((Ms * s).toarray(), M.toarray(), rtol=0, atol=1e-10 * abs(M).max())


@pytest.mark.parametrize("h", [1e-6, 1e-8, 1e-10])
def test_mean_value_weights_at_corners_near_pi(h):
    """tan(a / 2) for a near pi: |u x v| / (|u||v| + u.v) cancelled (80% off
    at h = 1e-8, the face dropped at 1e-10); the exact value is 1 / h."""
    V = np.array([[-1.0, 0, 0], [1, 0, 0], [0, h, 0]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        W = nt.mean_value_weights(V, np.array([[0, 1, 2]]))
    assert W.nnz == 6
    assert W[2, 0] == pytest.approx((1 / h) / np.sqrt(1 + h * h), rel=1e-12)


def test_uniform_weights_of_a_face_repeating_a_vertex_have_no_diagonal():
    W = nt.uniform_weights(np.array([[0, 1, 2], [1, 3, 2], [1, 1, 3]]))
    assert not np.any(W.diagonal())
    assert W[1, 3] == 1 and W[3, 1] == 1


@pytest.mark.parametrize("case", ["point", "edge"])
def test_intrinsic_delaunay_with_coincident_vertices(case):
    """A face with coincident corners keeps weight 0, as before the flat-face
    flips: marking all its longest edges flipped them onto a base of length
    0 (NaN lengths, or a vertex left with no weight)."""
    Q, F = _grid_with_a_thin_triangle(0.3)
    V = np.column_stack([Q, np.zeros(len(Q))])
    if case == "point":
        f = F[8]
        V[f[1]] = V[f[2]] = V[f[0]]
    else:
        V[6] = V[1]  # the edge (1, 6) of length 0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", nt.DegenerateFaceWarning)
        W = nt.intrinsic_delaunay_cotangent_weights(V, F)
    assert np.all(np.isfinite(W.data))
    B = nt.boundary_loop(F)
    UV = nt.harmonic_map(nt.laplacian(W), B, nt.map_to_circle(V, B))
    assert np.all(np.isfinite(UV))


def _rough_grid(k, seed):
    """A k x k grid of the unit square with random heights: intrinsic flips
    on it reach digons and self-folded triangles."""
    V, F = grid_disk(k)
    F = F.reshape(2, -1, 3).transpose(1, 0, 2).reshape(-1, 3)  # the two triangles of each cell in turn
    rng = np.random.default_rng(seed)
    V[:, 2] = rng.standard_normal(k * k) * rng.choice([0.3, 1, 3])
    return V, F


def _negative_interior_weights(W, F):
    on_boundary = np.zeros(W.shape[0], dtype=bool)
    on_boundary[nt.boundary_loop(F)] = True
    U = sp.triu(W, 1).tocoo()
    return U.data[(U.data < 0) & ~(on_boundary[U.row] & on_boundary[U.col])]


def test_intrinsic_delaunay_flips_into_self_folded_triangles():
    """A non-Delaunay edge whose two faces share a second edge (a vertex of
    degree 2 between them) was skipped: weight -1.13 left on an interior
    edge, and the harmonic map put that vertex outside the square. Its flip
    gives a self-folded triangle, as libigl's does."""
    V, F = _rough_grid(3, seed=9)
    W, F_int, _ = nt.intrinsic_delaunay_cotangent_weights(V, F, return_triangulation=True)
    assert _negative_interior_weights(W, F).size == 0
    assert abs(W - _igl_weights(V, F)).max() < 1e-12
    assert np.any((F_int[:, 0] == F_int[:, 1]) | (F_int[:, 1] == F_int[:, 2])
                  | (F_int[:, 2] == F_int[:, 0]))  # a self-folded triangle
    B = nt.boundary_loop(F)
    UV = nt.harmonic_map(nt.laplacian(W), B, nt.map_to_square(V, B))
    assert UV.min() >= -1e-12 and UV.max() <= 1 + 1e-12


@pytest.mark.parametrize("k", [3, 4, 6])
def test_intrinsic_delaunay_matches_igl_on_rough_grids(k):
    for seed in range(12):
        V, F = _rough_grid(k, seed)
        W = nt.intrinsic_delaunay_cotangent_weights(V, F)
        assert abs(W - _igl_weights(V, F)).max() < 1e-9 * max(1.0, abs(W).max()), seed


def test_intrinsic_delaunay_test_is_relative_to_each_edge():
    """One needle face (cot 3e11, not degenerate) made the tolerance -0.33 for
    every edge: edges with cot a + cot b = -0.2 elsewhere were left."""
    V, F = _rough_grid(6, seed=3)
    V[:, 2] = np.random.default_rng(3).standard_normal(len(V)) * 0.3
    base = np.linalg.norm(V[1] - V[0])
    tip = (V[0] + V[1]) / 2 + [0, -base / 3e-12, 0]  # a needle below boundary edge 0-1
    V2, F2 = np.r_[V, [tip]], np.r_[F, [[1, 0, len(V)]]]
    W = nt.intrinsic_delaunay_cotangent_weights(V2, F2)
    assert _negative_interior_weights(W, F2).size == 0
    assert abs(W[:36][:, :36] - _igl_weights(V2, F2)[:36][:, :36]).max() < 1e-12


def test_intrinsic_delaunay_stores_no_zero_and_warns_at_the_caller():
    """A collinear face's right angle gave stored zeros (the plain path drops
    them), and its DegenerateFaceWarning pointed into operators.py."""
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [2, 0, 0]])
    F = np.array([[0, 1, 2], [1, 3, 2], [0, 3, 1]])  # face 2 is collinear
    for kw in ({}, {"intrinsic_delaunay": True}):
        with pytest.warns(nt.DegenerateFaceWarning) as record:
            W = nt.cotangent_weights(V, F, **kw)
        assert record[0].filename == __file__
        assert np.all(W.data != 0)


def test_intrinsic_delaunay_names_a_face_that_repeats_a_vertex():
    """It was told its (fine) orientation was wrong."""
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    with pytest.raises(ValueError, match=r"repeat a vertex, e.g. face 1 = \[1, 1, 2\]"):
        nt.intrinsic_delaunay_cotangent_weights(V, np.array([[0, 1, 2], [1, 1, 2]]))
