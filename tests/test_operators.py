"""Cotangent weights and Laplacians: exact values, libigl, degenerate geometry, scale."""

import os
from pathlib import Path

import igl
import numpy as np
import pytest
import scipy.sparse as sp

import nt_toolbox as nt
from nt_toolbox import DegenerateFaceWarning
from _meshes import grid_disk

DATA = os.environ.get("NT_TOOLBOX_DATA")
needs_data = pytest.mark.skipif(not DATA, reason="NT_TOOLBOX_DATA is not set")


def bumpy(k=6):
    return grid_disk(k, z=lambda x, y: 0.3 * np.sin(3 * x) * np.cos(2 * y))


def circle(p):
    t = 2 * np.pi * np.arange(p) / p
    return np.column_stack([np.cos(t), np.sin(t)])


def assert_finite_laplacian(W, n):
    assert W.shape == (n, n)
    assert np.all(np.isfinite(W.data))
    L = nt.laplacian(W)
    assert np.all(np.isfinite(L.data))
    np.testing.assert_allclose(L.sum(axis=1), 0, atol=1e-9 * max(1.0, abs(L).max()))
    assert abs(L - L.T).max() <= 1e-12 * max(1.0, abs(L).max())
    return L


# --- exact values and the reference --------------------------------------------


def test_right_isosceles_triangle():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    W = nt.cotangent_weights(V, np.array([[0, 1, 2]])).toarray()
    np.testing.assert_allclose(W, [[0, 1, 1], [1, 0, 0], [1, 0, 0]], atol=1e-15)


def test_zero_weights_store_no_entry():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
    W = nt.cotangent_weights(V, np.array([[0, 1, 2]]))  # (1, 2) is opposite the right angle
    assert W.nnz == 4 and np.all(W.data != 0)
    assert sorted(zip(*W.nonzero())) == [(0, 1), (0, 2), (1, 0), (2, 0)]


def test_exactly_symmetric_and_canonical_with_an_edge_of_four_faces():
    # each edge's terms are added once, in the upper triangle, so that even
    # four of them (whose sum depends on their order) give W[i, j] == W[j, i]
    # (adding them in each row's own order broke the tie on this mesh)
    V = np.random.default_rng(2).standard_normal((6, 3))
    F = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4], [1, 0, 5]])
    W = nt.cotangent_weights(V, F)
    assert (W != W.T).nnz == 0 and W.has_canonical_format
    from nt_toolbox.operators import _cotangent_weights_reference

    R = _cotangent_weights_reference(V, F)
    assert abs(W - R).max() <= 1e-14 * abs(R).max()
    assert W.nnz == 2 * 9  # the edges 01, 02, 12, 03, 13, 04, 14, 05, 15, both ways


def test_equilateral_pair():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0.5, np.sqrt(3) / 2, 0], [0.5, -np.sqrt(3) / 2, 0]])
    W = nt.cotangent_weights(V, np.array([[0, 1, 2], [0, 3, 1]]))
    c = 1 / np.sqrt(3)
    assert W[0, 1] == pytest.approx(2 * c) and W[0, 2] == pytest.approx(c)


def test_matches_libigl_cotmatrix():
    V, F = bumpy()
    L = nt.laplacian(nt.cotangent_weights(V, F))
    np.testing.assert_allclose((-0.5 * L).toarray(), igl.cotmatrix(V, F).toarray(), atol=1e-12)


@needs_data
def test_matches_libigl_on_nefertiti():
    V, F = nt.read_mesh(Path(DATA) / "nefertiti.off")
    L = nt.laplacian(nt.cotangent_weights(V, F))
    np.testing.assert_allclose((-0.5 * L).toarray(), igl.cotmatrix(V, F).toarray(), atol=1e-10)


def test_clamp_makes_weights_positive():
    V = np.array([[0.0, 0, 0], [4, 0, 0], [2, 0.2, 0], [2, -3, 0]])  # an obtuse face
    F = np.array([[0, 1, 2], [0, 3, 1]])
    assert nt.cotangent_weights(V, F).data.min() < 0
    assert nt.cotangent_weights(V, F, clamp=1e-2).data.min() > 0


# --- degenerate geometry --------------------------------------------------------


@pytest.mark.parametrize("block", [1, 7, 64])
def test_blocks_of_faces_give_the_same_weights(monkeypatch, block):
    # the cotangents are computed one block of faces at a time; blocks that do
    # not divide m, and zero-area faces in several blocks, change nothing
    from nt_toolbox import _geometry

    V, F = bumpy(9)
    F = np.vstack([F, F[:3, [0, 2, 1]]])  # three half-edges shared the same way
    V = np.vstack([V, [[0, 0, 0], [1, 0, 0], [2, 0, 0]]])
    n = len(V)
    reference = igl.cotmatrix(V, F).toarray()  # (libigl's is NaN on zero-area faces)
    F = np.vstack([F[:100], [[n - 3, n - 2, n - 1]], F[100:], [[n - 1, n - 2, n - 3]]])
    monkeypatch.setattr(_geometry, "_BLOCK", block)
    with pytest.warns(DegenerateFaceWarning, match=f"2 of {len(F)} faces have zero area"):
        W = nt.cotangent_weights(V, F)
    assert W.has_canonical_format
    np.testing.assert_allclose((-0.5 * nt.laplacian(W)).toarray(), reference, atol=1e-12)


def test_zero_area_face_warns_and_contributes_nothing():
    V, F = grid_disk(4)
    V = np.vstack([V, [0.5, -0.5, 0], [1.5, -0.5, 0]])
    F2 = np.vstack([F, [[16, 17, 0]]])  # 16, 17 and 0 are not collinear ...
    V[0] = [1.0, -0.5, 0]  # ... until vertex 0 moves between them
    with pytest.warns(DegenerateFaceWarning, match="1 of 19 faces have zero area"):
        W = nt.cotangent_weights(V, F2)
    assert_finite_laplacian(W, len(V))
    np.testing.assert_array_equal(W.toarray(), nt.cotangent_weights(V, F).toarray())


def test_coincident_vertices():
    V, F = grid_disk(4)
    V[5] = V[6]  # two vertices of shared faces at the same place
    with pytest.warns(DegenerateFaceWarning, match="faces have zero area"):
        W = nt.cotangent_weights(V, F)
    assert_finite_laplacian(W, len(V))


def test_all_vertices_at_one_point():
    V, F = grid_disk(3)
    with pytest.warns(DegenerateFaceWarning, match="8 of 8 faces"):
        W = nt.cotangent_weights(np.zeros_like(V), F)
    assert W.nnz == 0 or np.all(W.data == 0)


def test_face_repeating_a_vertex_is_a_zero_area_face():
    V, F = grid_disk(3)
    with pytest.warns(DegenerateFaceWarning, match="1 of 9 faces"):
        W = nt.cotangent_weights(V, np.vstack([F, [[0, 0, 4]]]))
    np.testing.assert_array_equal(W.toarray(), nt.cotangent_weights(V, F).toarray())


@pytest.mark.parametrize("height", [1e-3, 1e-6, 1e-9, 1e-11])
def test_needle_triangles_stay_finite_without_warning(height):
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0.5, height, 0], [0.5, -1, 0]])
    F = np.array([[0, 1, 2], [0, 3, 1]])
    W = nt.cotangent_weights(V, F)
    L = assert_finite_laplacian(W, 4)
    # the angle at the needle's apex is nearly pi: cot = (h^2 - 1/4) / h,
    # plus cot = 3/4 from the other face
    assert W[0, 1] == pytest.approx((height**2 - 0.25) / height + 0.75, rel=1e-9)
    assert np.abs(L.data).max() < 1e13


@pytest.mark.parametrize("height", [1e-13, 1e-16, 0.0])
def test_flatter_than_rounding_counts_as_zero_area(height):
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0.5, height, 0], [0.5, -1, 0]])
    with pytest.warns(DegenerateFaceWarning, match="1 of 2"):
        W = nt.cotangent_weights(V, np.array([[0, 1, 2], [0, 3, 1]]))
    assert_finite_laplacian(W, 4)


def test_unreferenced_vertex_gets_an_empty_row():
    V, F = grid_disk(3)
    W = nt.cotangent_weights(np.vstack([V, [[7, 7, 7]]]), F)
    assert W.shape == (10, 10) and W[[9]].nnz == 0


# --- scale -----------------------------------------------------------------------


@pytest.mark.parametrize("s", [2.0**-600, 2.0**-40, 0.5, 2.0**40, 2.0**600])
def test_weights_are_exactly_invariant_to_power_of_two_scales(s):
    V, F = bumpy()
    np.testing.assert_array_equal(nt.cotangent_weights(s * V, F).toarray(), nt.cotangent_weights(V, F).toarray())


@pytest.mark.parametrize("s", [1e-300, 1e-150, 1e-8, 3.7, 1e8, 1e150, 1e300])
def test_weights_are_invariant_to_any_scale(s):
    V, F = bumpy()
    W = nt.cotangent_weights(V, F).toarray()
    np.testing.assert_allclose(nt.cotangent_weights(s * V, F).toarray(), W, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("s", [1e-200, 1e-5, 1e5, 1e200])
def test_harmonic_map_is_invariant_to_scale(s):
    V, F = bumpy(7)
    B = nt.boundary_loop(F)
    Z = circle(len(B))
    UV = nt.harmonic_map(nt.laplacian(nt.cotangent_weights(V, F)), B, Z)
    UVs = nt.harmonic_map(nt.laplacian(nt.cotangent_weights(s * V, F)), B, Z)
    np.testing.assert_allclose(UVs, UV, atol=1e-12)
    np.testing.assert_allclose(nt.map_to_circle(s * V, B), nt.map_to_circle(V, B), atol=1e-12)


# --- arrays passed directly ---------------------------------------------------------


def _with_row(V, row, value):
    V = V.copy()
    V[row] = value
    return V


@pytest.mark.parametrize(
    "make, error, message",
    [
        (lambda V, F: (np.zeros((3, 16)), F), ValueError, "V with shape .* — transpose it"),
        (lambda V, F: (V[:, :2], F), ValueError, "a planar mesh\\? add a zero z column"),
        (lambda V, F: (V, F.T), ValueError, "F with shape .* — transpose it"),
        (lambda V, F: (V, F.astype(float)), TypeError, "convert with F.astype\\(np.int64\\)"),
        (lambda V, F: (V, F + 1), ValueError, "vertex index 16, out of range"),
        (lambda V, F: (V, F - 1), ValueError, "negative vertex index -1"),
        (lambda V, F: (_with_row(V, 3, np.nan), F), ValueError, r"V must be finite; rows \[3\]"),
        (lambda V, F: (_with_row(V, 5, np.inf), F), ValueError, "V must be finite; rows \\[5\\]"),
        (lambda V, F: (V.astype(str), F), TypeError, "V must hold real numbers; got dtype <U"),
        (lambda V, F: (V + 1j, F), TypeError, "V must hold real numbers"),
        (lambda V, F: (sp.csr_array(V), F), TypeError, "V must be a dense array"),
        (lambda V, F: ([[0, 0, 0], [1, 1]], F), TypeError, "V must be an array of shape \\(n, 3\\)"),
        (lambda V, F: (V, sp.csr_array(F)), TypeError, "F must be a dense array"),
    ],
)
def test_bad_arrays(make, error, message):
    V, F = make(*grid_disk(4))
    with pytest.raises(error, match=message):
        nt.cotangent_weights(V, F)


@pytest.mark.parametrize("clamp, error", [("0.01", TypeError), (True, TypeError), (np.nan, ValueError), (np.inf, ValueError)])
def test_bad_clamp(clamp, error):
    V, F = grid_disk(3)
    with pytest.raises(error, match="clamp must be"):
        nt.cotangent_weights(V, F, clamp=clamp)


def test_intrinsic_delaunay_flag_delegates_to_weights():
    V, F = bumpy()
    W = nt.cotangent_weights(V, F, intrinsic_delaunay=True)
    assert abs(W - nt.intrinsic_delaunay_cotangent_weights(V, F)).max() == 0
    # the mesh has non-Delaunay edges, so the flag does change the weights
    assert nt.cotangent_weights(V, F).data.min() < 0 <= W.data.min()
    assert abs(nt.cotangent_weights(V, F, intrinsic_delaunay=False) - nt.cotangent_weights(V, F)).max() == 0
    assert abs(nt.cotangent_weights(V, F, intrinsic_delaunay=np.True_) - W).max() == 0


@pytest.mark.parametrize("flag", [1, 0, "yes", None, 1.0])
def test_bad_intrinsic_delaunay(flag):
    V, F = grid_disk(3)
    with pytest.raises(TypeError, match="intrinsic_delaunay must be True or False"):
        nt.cotangent_weights(V, F, intrinsic_delaunay=flag)


def test_intrinsic_delaunay_is_not_combined_with_clamp():
    V, F = grid_disk(3)
    with pytest.raises(ValueError, match="cannot be combined"):
        nt.cotangent_weights(V, F, clamp=1e-2, intrinsic_delaunay=True)
    with pytest.raises(TypeError, match="clamp must be"):  # clamp is checked first
        nt.cotangent_weights(V, F, clamp="0.01", intrinsic_delaunay=True)


@pytest.mark.parametrize(
    "W, error, message",
    [
        (np.eye(3), TypeError, "W must be a scipy.sparse matrix.*got ndarray"),
        (sp.csr_array(np.ones((2, 3))), ValueError, "W must be square; got shape \\(2, 3\\)"),
        (sp.csr_array(np.array([[0, np.nan], [1, 0]])), ValueError, "W holds NaN or inf"),
    ],
)
def test_bad_weight_matrix(W, error, message):
    with pytest.raises(error, match=message):
        nt.laplacian(W)


# -- the fast kernel against the tour's plain loop ------------------------------

def _reference_meshes():
    from _meshes import punctured_torus

    meshes = {"grid": grid_disk(5), "bumpy": bumpy(9), "punctured torus": punctured_torus()}
    if DATA:
        for name in ("nefertiti", "mannequin", "torus"):
            meshes[name] = nt.read_mesh(Path(DATA) / f"{name}.off")
    return meshes


@pytest.mark.parametrize("name", list(_reference_meshes()))
def test_cotangent_weights_equal_the_tours_reference(name):
    from nt_toolbox.operators import _cotangent_weights_reference

    V, F = _reference_meshes()[name]
    W = nt.cotangent_weights(V, F)
    R = _cotangent_weights_reference(V, F)
    assert abs(W - R).max() <= 1e-12 * abs(R).max()
    Wc = nt.cotangent_weights(V, F, clamp=1e-2)
    Rc = _cotangent_weights_reference(V, F, clamp=1e-2)
    assert abs(Wc - Rc).max() <= 1e-12 * abs(Rc).max()
    assert Wc.data.min() > 0


def test_corner_cotangents_are_those_of_the_angles():
    from nt_toolbox._geometry import corner_angles, corner_cotangents

    V, F = bumpy(7)
    cot, degenerate = corner_cotangents(V, F)
    assert not degenerate.any()
    np.testing.assert_allclose(cot.T, 1 / np.tan(corner_angles(V[F])), rtol=1e-10, atol=1e-12)


def test_the_fast_kernel_and_double_areas_agree_on_degenerate_faces():
    """One zero-area test: the blocked kernel's mask is double_areas' on faces
    whose height straddles the 1e-12 threshold, at any scale."""
    from nt_toolbox._geometry import corner_cotangents, double_areas, unit_scale

    h = np.geomspace(1e-14, 1e-10, 41)  # apex heights over a base of 1: 2 area = h
    m = len(h)
    V = np.concatenate([np.column_stack([np.zeros(m), np.zeros(m), np.zeros(m)]),
                        np.column_stack([np.ones(m), np.zeros(m), np.zeros(m)]),
                        np.column_stack([np.full(m, 0.5), h, np.zeros(m)])])
    F = np.column_stack([np.arange(m), np.arange(m) + m, np.arange(m) + 2 * m])
    for s in (1e-200, 1.0, 3e150):
        _, mask = double_areas(unit_scale(s * V)[F])  # (it expects unit-size input)
        _, degenerate = corner_cotangents(s * V, F)
        assert 0 < mask.sum() < m
        np.testing.assert_array_equal(degenerate, mask)


def test_laplacian_equals_diagonal_of_row_sums_minus_weights():
    """laplacian(W) against its plain reference diags(W.sum(axis=1)) - W
    (the diagonal of W taken out first): the same pattern, the same entries
    to the rounding of the row sums (summed in another order), exactly off
    the diagonal; for cotangent weights, non-symmetric ones with an empty
    row, and weights with a diagonal."""
    V, F = bumpy(9)
    W = nt.cotangent_weights(V, F)
    rng = np.random.default_rng(0)
    N = sp.random_array((30, 30), density=0.2, rng=rng, format="csr")
    N = sp.csr_array(N - sp.diags_array(N.diagonal()))
    N = sp.csr_array(N.multiply(np.arange(30)[:, None] != 7))  # row 7 empty
    Wd = sp.csr_array(W + sp.diags_array(rng.uniform(1, 2, W.shape[0])))
    for weights in (W, N, Wd):
        off = sp.csr_array(weights - sp.diags_array(weights.diagonal()))
        off.eliminate_zeros()
        R = sp.csr_array(sp.diags_array(np.asarray(off.sum(axis=1)).ravel()) - off)
        R.sort_indices()
        R.eliminate_zeros()
        L = nt.laplacian(weights)
        np.testing.assert_array_equal(L.indptr, R.indptr)
        np.testing.assert_array_equal(L.indices, R.indices)
        on = np.repeat(np.arange(L.shape[0]), np.diff(L.indptr)) == L.indices
        np.testing.assert_array_equal(L.data[~on], R.data[~on])
        np.testing.assert_allclose(L.data[on], R.data[on], rtol=1e-15, atol=0)
