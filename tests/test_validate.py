"""The argument checks of nt_toolbox._validate: what each accepts, returns and refuses.

The public functions' own error tests match their messages; these pin the
boundaries of the ranges (open or closed) and the TypeError / ValueError rule.
"""

import numpy as np
import pytest
import scipy.sparse as sp

from nt_toolbox._validate import (as_image_shape, as_index_array, as_square_sparse, as_vertices,
                                  check_choice, check_int, check_real)


def test_check_real_ranges_are_open_or_closed():
    assert check_real(0, "x", at_least=0) == 0.0 and type(check_real(np.float32(0.5), "x")) is float
    assert check_real(1, "x", above=0, at_most=1) == 1.0
    for value, kw, match in [
        (0, {"above": 0}, r"x must be a finite number > 0; got 0"),
        (1, {"above": 0, "below": 1}, r"x must be a finite number in \(0, 1\); got 1"),
        (-1e-300, {"at_least": 0}, r"x must be a finite number >= 0"),
        (np.nan, {}, r"x must be a finite number; got nan"),
        (np.inf, {"above": 0}, r"x must be a finite number > 0; got inf"),
    ]:
        with pytest.raises(ValueError, match=match):
            check_real(value, "x", **kw)
    for value in (True, np.bool_(False), "1", None, 1j):
        with pytest.raises(TypeError, match="x must be a number; got"):
            check_real(value, "x")
    assert check_real(None, "x", allow_none=True) is None


def test_check_int_takes_integers_only():
    assert check_int(np.int64(3), "k", at_least=3, at_most=3) == 3
    assert type(check_int(np.uint8(2), "k")) is int
    with pytest.raises(ValueError, match=r"k must be an integer in \[0, 5\]; got 6"):
        check_int(6, "k", at_least=0, at_most=5)
    with pytest.raises(ValueError, match="k must be an integer >= 1; got 0"):
        check_int(0, "k", at_least=1)
    for value in (2.0, True, "2", None):  # 2.0 is a float: counts are integers
        with pytest.raises(TypeError, match="k must be an integer; got"):
            check_int(value, "k")
    with pytest.raises(TypeError, match="k must be an integer or None; got float"):
        check_int(1.5, "k", allow_none=True)


def test_check_choice_type_then_value():
    assert check_choice("b", "mode", {"a", "b"}) == "b"
    with pytest.raises(ValueError, match=r"mode must be one of \{'a', 'b'\}; got 'c'"):
        check_choice("c", "mode", {"b", "a"})  # a set is listed sorted
    with pytest.raises(ValueError, match=r"one of \{'z', 'a'\} or an array; got 'c'"):
        check_choice("c", "mode", ("z", "a"), alternative="an array")  # a sequence in its order
    for value in (["a"], {"a": 1}, 1, None):  # unhashable ones included: no bare TypeError
        with pytest.raises(TypeError, match=f"mode must be one of .*got {type(value).__name__}"):
            check_choice(value, "mode", {"a"})


def test_as_index_array_options():
    np.testing.assert_array_equal(as_index_array([2, 2, 0], 3, "J", distinct=False), [2, 2, 0])
    with pytest.raises(ValueError, match="B must not repeat a vertex; 2 appears 2 times"):
        as_index_array([2, 2, 0], 3)
    with pytest.raises(ValueError, match="c must hold at least 3 positions in B; got 2"):
        as_index_array([0, 1], 5, "c", at_least=3, of="positions in B")
    with pytest.raises(ValueError, match="B must not be empty"):
        as_index_array([], 5, at_least=1)
    with pytest.raises(ValueError, match=r"c holds indices in \[0, 5\], out of range for 5 positions in B \(0 to 4\)"):
        as_index_array([0, 5], 5, "c", of="positions in B")
    with pytest.raises(ValueError, match=r"J holds indices in \[-1, 2\], out of range \(0-based"):
        as_index_array([-1, 2], None, "J")


def test_as_vertices_rows_and_any_columns():
    Z = as_vertices(np.zeros((4, 5)), "Z", dim=None, rows=4)
    assert Z.shape == (4, 5) and Z.dtype == np.float64
    with pytest.raises(ValueError, match=r"Z must have one row per fixed vertex, shape \(3, d\); got \(4, 5\)"):
        as_vertices(np.zeros((4, 5)), "Z", dim=None, rows=3, per="fixed vertex")
    with pytest.raises(ValueError, match=r"pass UV with shape \(4, 2\); got \(4, 3\)"):
        as_vertices(np.zeros((4, 3)), "UV", dim=2, rows=4)
    with pytest.raises(ValueError, match=r"pass Z with shape \(n, d\); got \(4,\)"):
        as_vertices(np.zeros(4), "Z", dim=None)


def test_as_image_shape():
    assert as_image_shape((np.int64(3), 4), "shape") == (3, 4)
    for bad in ((3.0, 4), (0, 4), (3,), (3, 4, 1), 7, (True, 4)):
        with pytest.raises(ValueError, match=r"shape must be \(h, w\), two positive integers"):
            as_image_shape(bad, "shape")


def test_as_square_sparse_canonical_csr_of_any_input():
    """A canonical CSR float64 copy (the arrays may be shared, never changed):
    repeated entries summed, indices sorted, whatever the input's format."""
    D = np.array([[2.0, -1, 0], [-1, 2, -1], [0, -1, 2]])
    for M in (sp.csr_array(D), sp.csr_matrix(D), sp.csc_array(D), sp.coo_array(D),
              sp.csr_array(D.astype(np.int64))):
        A = as_square_sparse(M, "L")
        assert A.format == "csr" and A.dtype == np.float64 and A.has_canonical_format
        np.testing.assert_array_equal(A.toarray(), D)
    # each entry of row 0 stored twice over and out of order: summed on a copy
    U = sp.csr_array((np.r_[-0.5, 1.0, -0.5, 1.0], np.r_[1, 0, 1, 0], np.r_[0, 4, 4, 4]),
                     shape=(3, 3))
    before = U.data.copy()
    A = as_square_sparse(U, "L")
    assert A.has_canonical_format and A.nnz == 2 and A.toarray()[0].tolist() == [2.0, -1.0, 0.0]
    np.testing.assert_array_equal(U.data, before)
    # a flag SciPy knows to be false stays false: the copy is sorted, not trusted
    S = sp.csr_array((np.r_[-1.0, 2.0], np.r_[1, 0], np.r_[0, 2, 2, 2]), shape=(3, 3))
    S.has_sorted_indices = False
    A = as_square_sparse(S, "L")
    assert A.indices.tolist() == [0, 1] and A.data.tolist() == [2.0, -1.0]
    with pytest.raises(TypeError, match="L must be a scipy.sparse"):
        as_square_sparse(D, "L")
    with pytest.raises(ValueError, match="NaN or inf"):
        as_square_sparse(sp.csr_array(np.array([[np.inf, 0], [0, 1.0]])), "L")
