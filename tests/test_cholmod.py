"""CHOLMOD called directly (nt_toolbox._cholmod), against cvxopt.cholmod."""

import gc
import os
import threading

import numpy as np
import pytest
import scipy.sparse as sp

from nt_toolbox import _backends, _cholmod

cvxopt = pytest.importorskip("cvxopt")


def _grid(k, shift=0.1):
    """The 5-point Laplacian of a k x k grid plus ``shift`` I, CSR."""
    idx = np.arange(k * k).reshape(k, k)
    e = np.concatenate([np.c_[idx[:, :-1].ravel(), idx[:, 1:].ravel()],
                        np.c_[idx[:-1].ravel(), idx[1:].ravel()]])
    W = sp.coo_array((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(k * k, k * k))
    W = (W + W.T).tocsr()
    A = sp.csr_array(sp.diags_array(np.asarray(W.sum(axis=1)).ravel() + shift) - W)
    A.sort_indices()
    return A


def _hermitian(A, rng):
    """A complex Hermitian positive definite matrix of A's pattern."""
    U = sp.triu(A, k=1, format="csr")
    U.data = U.data * (1 + 0.3j * rng.standard_normal(U.nnz))
    H = sp.csr_array(U + U.conj().T + sp.diags_array(A.diagonal() + 2.0))
    H.sort_indices()
    return H


def _factor(A, order=None):
    return _cholmod.Cholesky(*_backends._lower_arrays(A), A.shape[0], order)


def test_the_library_of_cvxopts_wheels_passes_the_checks():
    """cvxopt's wheels link a CHOLMOD whose layouts read back as documented:
    the package calls it directly (and the "cvxopt" backend is this path)."""
    assert _cholmod.library() is not None
    assert isinstance(_backends.factor(_grid(4), "cvxopt", spd=True), _cholmod.Cholesky)
    common = _cholmod.library().common()
    head = _cholmod._CommonHead.from_buffer(common)
    # set by common(): silent, supernodal LL^T, one ordering
    assert (head.print, head.supernodal, head.nmethods) == (0, 2, 1)
    _cholmod.library().finish(common)


def test_another_cholmod_release_keeps_cvxopts_module(monkeypatch):
    """Only CHOLMOD 3 is called directly: another release could lay its
    structs out otherwise."""
    assert _cholmod.library().major() == 3
    try:
        with monkeypatch.context() as m:
            m.setattr(_cholmod._Library, "major", lambda self: 5)
            _cholmod.library.cache_clear()
            assert _cholmod.library() is None
    finally:
        _cholmod.library.cache_clear()
    assert _cholmod.library() is not None


def test_defaults_read_back_only_through_the_right_layout():
    """The layout check is one that can fail: a started cholmod_common reads
    as CHOLMOD's defaults, a zeroed or shifted one does not."""
    import ctypes

    lib = _cholmod.library()
    buffer = ctypes.create_string_buffer(_cholmod._COMMON_BYTES)
    assert lib.start(buffer)
    try:
        assert _cholmod._defaults_read_back(_cholmod._CommonHead.from_buffer(buffer))
        assert not _cholmod._defaults_read_back(_cholmod._CommonHead.from_buffer(buffer, 8))
    finally:
        lib.finish(buffer)
    assert not _cholmod._defaults_read_back(_cholmod._CommonHead())


def test_direct_calls_solve_as_cvxopts_module():
    """Real and complex Hermitian blocks, AMD's order and a given one, three
    columns in one call: the answers of cvxopt.cholmod (column by column,
    the reference) to rounding, and the residual of the system."""
    rng = np.random.default_rng(0)
    A = _grid(14)
    n = A.shape[0]
    for M in (A, _hermitian(A, rng)):
        rhs = rng.standard_normal((n, 3)).astype(M.dtype)
        for order in (None, rng.permutation(n)):
            got = _factor(M, order)(rhs)
            want = _backends._CvxoptCholesky(M, order)(rhs)
            assert got.dtype == M.dtype and got.shape == (n, 3)
            np.testing.assert_allclose(got, want, rtol=0, atol=1e-12 * np.abs(want).max())
            np.testing.assert_allclose(M @ got, rhs, rtol=0, atol=1e-11)
            one = np.column_stack([_factor(M, order)(rhs[:, [j]]) for j in range(3)])
            np.testing.assert_allclose(got, one, rtol=0, atol=1e-13 * np.abs(one).max())


def test_without_the_checked_library_the_module_serves(monkeypatch):
    """Where the library does not pass the checks, the backend "cvxopt"
    factors through cvxopt.cholmod: the same solution."""
    A = _grid(10)
    rhs = np.random.default_rng(1).standard_normal((A.shape[0], 2))
    direct = _backends.factor(A, "cvxopt", spd=True)(rhs)
    try:
        with monkeypatch.context() as m:
            m.setattr(_cholmod, "_defaults_read_back", lambda head: False)
            _cholmod.library.cache_clear()
            assert _cholmod.library() is None
            solve = _backends.factor(A, "cvxopt", spd=True)
            assert isinstance(solve, _backends._CvxoptCholesky)
            np.testing.assert_allclose(solve(rhs), direct, rtol=0, atol=1e-12)
            lower = _backends.lower_matrix(*_backends._lower_arrays(A), A.shape[0])
            assert isinstance(lower, cvxopt.spmatrix)
    finally:
        _cholmod.library.cache_clear()  # checked again, by the real check
    assert _cholmod.library() is not None


def test_errors():
    """A non-positive pivot, orders that are not permutations, and
    right-hand sides of the wrong shape are refused by name."""
    A = _grid(6)
    n = A.shape[0]
    for M in (sp.csr_array(-A), sp.csr_array(np.array([[1.0, 2.0], [2.0, 1.0]]))):
        with pytest.raises(_backends.NotPositiveDefinite):
            _factor(M)
    for order in (np.arange(n - 1), np.r_[np.arange(n - 1), 0], np.r_[np.arange(n - 1), n],
                  np.r_[-1, np.arange(1, n)]):
        with pytest.raises(ValueError, match=f"order must be a permutation of {n} unknowns"):
            _factor(A, order)
    solve = _factor(A)
    for bad in (np.ones(n), np.ones((n - 1, 2))):
        with pytest.raises(ValueError, match=rf"rhs must have shape \({n}, k\)"):
            solve(bad)
    assert solve(np.ones((n, 0))).shape == (n, 0)


def test_the_factor_is_freed_with_its_object():
    """CHOLMOD's factor and workspace go with the Python object (a
    finalizer that holds neither), and when the factorization fails."""
    solve = _factor(_grid(8))
    finalizer = solve._finalizer
    assert finalizer.alive
    del solve
    gc.collect()
    assert not finalizer.alive
    freed = []
    release = _cholmod._release
    try:
        _cholmod._release = lambda *args: freed.append(1) or release(*args)
        with pytest.raises(_backends.NotPositiveDefinite):
            _factor(sp.csr_array(-_grid(8)))
        gc.collect()
    finally:
        _cholmod._release = release
    assert freed == [1]


def test_threads_factor_and_solve_at_once():
    """Each factor has its own cholmod_common: threads that factor and solve
    at once, and threads that share one factor, get their answers (the
    direct calls release the GIL, so these run side by side)."""
    rng = np.random.default_rng(2)
    mats = [_grid(20, shift=s) for s in (0.1, 0.5, 1.0, 2.0)]
    rhs = rng.standard_normal((mats[0].shape[0], 2))
    want = [_backends._CvxoptCholesky(M)(rhs) for M in mats]
    got = [None] * 8
    shared = _factor(mats[0])

    def run(i):
        solve = _factor(mats[i % 4]) if i < 4 else shared
        for _ in range(5):
            got[i] = solve(rhs)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for i in range(8):
        np.testing.assert_allclose(got[i], want[i % 4 if i < 4 else 0], rtol=0, atol=1e-12)


def test_structures_that_would_read_out_of_bounds_are_refused():
    """Column pointers that go back, rows out of range, and orders of
    another kind than integers are refused before CHOLMOD reads a thing
    (it checks none of it); a complex right-hand side for a real factor
    too."""
    values, rows, colptr = np.array([2.0, 3.0]), np.array([0, 1]), np.array([0, 10**9, 2])
    with pytest.raises(ValueError, match=r"compressed columns of an \(2, 2\) matrix"):
        _backends.factor_lower(_backends.lower_matrix(values, rows, colptr, 2))
    for bad in ((values, rows, colptr), (values, np.array([0, 2]), np.array([0, 1, 2])),
                (values[:1], rows, np.array([0, 1, 2]))):
        with pytest.raises(ValueError, match=r"compressed columns of an \(2, 2\) matrix"):
            _cholmod.Cholesky(*bad, 2)
    A = _grid(4)
    with pytest.raises(ValueError, match="order must be a permutation of 16 unknowns"):
        _factor(A, np.arange(16) + 0.0)
    with pytest.raises(TypeError, match="rhs is complex and the factor real"):
        _factor(A)(np.ones((16, 1)) * 1j)


def test_exit_while_a_thread_solves_is_clean(tmp_path):
    """A daemon thread still solving when the interpreter exits: the factor
    is not freed under it at exit (the finalizer does not run then)."""
    import subprocess
    import sys

    script = tmp_path / "exit.py"
    script.write_text(
        "import threading, time, numpy as np\n"
        "from nt_toolbox import _cholmod as C\n"
        "n = 600\n"
        "G = np.random.default_rng(0).standard_normal((n, n))\n"
        "f = C.Cholesky(*C._lower_columns(G @ G.T + n * np.eye(n)), n)\n"
        "b = np.ones((n, 200))\n"
        "def loop():\n"
        "    while True:\n"
        "        f(b)\n"
        "threading.Thread(target=loop, daemon=True).start()\n"
        "time.sleep(0.3)\n")
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([root, os.environ.get("PYTHONPATH", "")]))
    for _ in range(3):
        done = subprocess.run([sys.executable, str(script)], env=env, capture_output=True,
                              text=True, timeout=60)
        assert done.returncode == 0, done.stderr
