"""Tests of nt_toolbox.solve: every solver backend on small meshes.

Reference: libigl's ``igl.harmonic(V, F, b, bc, 1)`` (Eigen's sparse
Cholesky on the cotangent Laplacian), an independent implementation.
Speed is measured in benchmarks/bench_harmonic.py, never here.
"""

import warnings

import igl  # a test dependency (requirements.txt): missing, the run fails
import numpy as np
import pytest
import scipy.sparse as sp

import nt_toolbox as nt
from nt_toolbox import _backends, _cholmod
from nt_toolbox import solve as nt_solve
from nt_toolbox._ordering import geometric_ordering
from conftest import grid_mesh, have_solver, require_solver


PACKAGES = {"pardiso": "pypardiso", "cholmod": "scikit-sparse", "cvxopt": "cvxopt", "amg": "pyamg",
            "superlu": "scipy"}
# Accuracy expected of each backend: direct solvers to rounding, AMG-CG to its
# default relative residual 1e-10 (the error is a few times that here).
ATOL = {"pardiso": 1e-8, "cholmod": 1e-8, "cvxopt": 1e-8, "superlu": 1e-8, "amg": 1e-8, "auto": 1e-8}


def require(solver):
    if solver != "auto":
        require_solver(solver, PACKAGES[solver])


ALL = ["auto", *nt.SOLVERS]


@pytest.fixture(scope="module")
def nefertiti():
    V, F = nt.load_mesh("nefertiti")
    B = nt.boundary_loop(F)
    L = nt.laplacian(nt.cotangent_weights(V, F))
    return V, F, B, L


def grid(k=9, jitter=0.3, seed=0):
    """A planar triangulated square with jittered interior vertices."""
    x, y = np.meshgrid(np.linspace(0, 1, k), np.linspace(0, 1, k))
    V = np.column_stack([x.ravel(), y.ravel(), np.zeros(k * k)])
    inner = (x.ravel() > 0) & (x.ravel() < 1) & (y.ravel() > 0) & (y.ravel() < 1)
    rng = np.random.default_rng(seed)
    V[inner, :2] += rng.uniform(-jitter, jitter, (inner.sum(), 2)) / (k - 1)
    idx = np.arange(k * k).reshape(k, k)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel(), idx[1:, 1:].ravel(), idx[1:, :-1].ravel()
    F = np.concatenate([np.column_stack([a, b, c]), np.column_stack([a, c, d])])
    return V, F


@pytest.mark.parametrize("solver", ALL)
def test_agrees_with_igl_harmonic(nefertiti, solver):
    require(solver)
    V, F, B, L = nefertiti
    Z = nt.map_to_circle(V, B, spacing="arclength")
    UV = nt.harmonic_map(L, B, Z, solver=solver)
    ref = igl.harmonic(V, F, B, Z, 1)
    np.testing.assert_allclose(UV, ref, rtol=0, atol=ATOL[solver])


@pytest.mark.parametrize("solver", ALL)
def test_boundary_rows_exact(nefertiti, solver):
    require(solver)
    V, F, B, L = nefertiti
    Z = nt.map_to_square(V, B, shift=3)
    UV = nt.harmonic_map(L, B, Z, solver=solver)
    assert np.array_equal(UV[B], Z)


@pytest.mark.parametrize("solver", ALL)
def test_interior_rows_harmonic(nefertiti, solver):
    require(solver)
    V, F, B, L = nefertiti
    UV = nt.harmonic_map(L, B, nt.map_to_circle(V, B), solver=solver)
    interior = np.setdiff1d(np.arange(len(V)), B)
    assert np.abs((L @ UV)[interior]).max() < 1e-9


@pytest.mark.parametrize("solver", ALL)
def test_linear_precision(solver):
    """Cotan weights reproduce a planar mesh from its own boundary."""
    require(solver)
    V, F = grid()
    B = nt.boundary_loop(F)
    L = nt.laplacian(nt.cotangent_weights(V, F))
    UV = nt.harmonic_map(L, B, V[B, :2], solver=solver)
    np.testing.assert_allclose(UV, V[:, :2], rtol=0, atol=1e-9)


@pytest.mark.parametrize("solver", ALL)
def test_resolve_equals_fresh_solve(nefertiti, solver):
    require(solver)
    V, F, B, L = nefertiti
    S = nt.HarmonicSolver(L, B, solver=solver)
    S.solve(nt.map_to_square(V, B, shift=0))
    Z = nt.map_to_square(V, B, shift=5)
    again = S.solve(Z)
    fresh = nt.HarmonicSolver(L, B, solver=solver).solve(Z)
    np.testing.assert_allclose(again, fresh, rtol=0, atol=1e-12 if solver != "amg" else 1e-8)
    assert S.solver != "auto" and S.solver in nt.available_solvers()


def test_solve_any_number_of_columns(nefertiti):
    V, F, B, L = nefertiti
    S = nt.HarmonicSolver(L, B)
    Y = S.solve(V[B])  # three columns: a minimal-surface-like smoothing of V
    assert Y.shape == (len(V), 3)
    np.testing.assert_allclose(Y[:, :2], S.solve(V[B, :2]), atol=1e-12)
    # up to four columns are put in place one by one, more as rows: the same values
    Z = np.random.default_rng(2).standard_normal((len(B), 6))
    Y6 = S.solve(Z)
    np.testing.assert_allclose(Y6[:, :4], S.solve(Z[:, :4]), rtol=0, atol=1e-12)
    np.testing.assert_array_equal(Y6[B], Z)


@pytest.mark.parametrize("solver", nt.SOLVERS)
def test_every_backend_solves_0_to_4_columns(nefertiti, solver):
    # PARDISO solves one or two columns one at a time and more at once
    require(solver)
    V, F, B, L = nefertiti
    S = nt.HarmonicSolver(L, B, solver=solver)
    rng = np.random.default_rng(1)
    Z = rng.standard_normal((len(B), 4))
    Y = S.solve(Z)
    atol = 1e-8 if solver == "amg" else 1e-12
    for d in range(5):
        Yd = S.solve(Z[:, :d])
        assert Yd.shape == (len(V), d)
        np.testing.assert_allclose(Yd, Y[:, :d], rtol=0, atol=atol)


@pytest.mark.parametrize("solver", ALL)
@pytest.mark.parametrize("weights", ["cotangent", "mean_value"])
def test_every_backend_matches_the_spsolve_reference(solver, weights):
    """The fast path (split, order, factor, shift and scale Z) against the
    four-line reference with scipy.sparse.linalg.spsolve."""
    require(solver)
    V, F = grid_mesh(15, jitter=0.3)
    W = nt.cotangent_weights(V, F) if weights == "cotangent" else nt.mean_value_weights(V, F)
    if solver in ("cholmod", "cvxopt", "amg") and weights == "mean_value":
        pytest.skip("symmetric blocks only")
    L = nt.laplacian(W)
    B = nt.boundary_loop(F)
    Z = 1e3 + nt.map_to_circle(V, B)  # off the origin: the shift is exercised
    ref = nt_solve._reference_harmonic_map(L, B, Z)
    for ordering, X in (("solver", None), ("geometric", V)):
        UV = nt.harmonic_map(L, B, Z, solver=solver, V=X, ordering=ordering)
        np.testing.assert_allclose(UV, ref, rtol=0, atol=ATOL[solver] * 1e3)
    assert np.abs(nt_solve._reference_harmonic_map(L, B, Z)[B] - Z).max() == 0


def test_auto_takes_the_first_installed_of_its_order():
    V, F = grid()
    L = nt.laplacian(nt.cotangent_weights(V, F))
    S = nt.HarmonicSolver(L, nt.boundary_loop(F))
    assert S.symmetric
    order = _backends.auto_candidates(len(S.interior), True)
    assert S.solver == next(s for s in order if s in nt.available_solvers())


def _without_cvxopt(candidates):
    """What "auto" tries where cvxopt is not installed: the others keep
    their order."""
    return tuple(c for c in candidates if c != "cvxopt")


def test_auto_order():
    small, large, huge = 10_000, 200_000, 2_000_000
    assert _without_cvxopt(_backends.auto_candidates(small, True))[0] == "cholmod"
    assert _without_cvxopt(_backends.auto_candidates(large, True))[:2] == ("pardiso", "cholmod")
    assert "amg" not in _backends.auto_candidates(large, True)
    assert _backends.auto_candidates(huge, True) == ("cvxopt", "pardiso", "cholmod", "amg", "superlu")
    for n in (small, large, huge):
        # LU-type only for general blocks, and SuperLU always reachable
        assert set(_backends.auto_candidates(n, False)) == {"pardiso", "superlu"}
        assert "superlu" in _backends.auto_candidates(n, True)


@pytest.mark.parametrize("ordered", [False, True])
def test_auto_takes_cvxopt_first_then_pardiso_from_1_2m_given_an_order(ordered):
    # cvxopt's OpenBLAS is single-threaded: PARDISO goes first on the
    # largest blocks given an order; without one, its METIS analysis costs more
    for n in (1, 10_000, 50_000, 250_000, 1_199_999):
        assert _backends.auto_candidates(n, True, ordered)[0] == "cvxopt"
    for n in (1_200_000, 5_000_000):
        first = ("pardiso", "cvxopt") if ordered else ("cvxopt", "pardiso")
        assert _backends.auto_candidates(n, True, ordered)[:2] == first


def test_auto_order_with_geometric_ordering():
    # SuperLU with the geometric order (float32 + refinement) stays ahead of AMG up to 1.2M
    mid, huge = 400_000, 2_000_000
    assert "amg" in _backends.auto_candidates(mid, True, False)
    assert "amg" not in _backends.auto_candidates(mid, True, True)
    assert _backends.auto_candidates(huge, True, True) == ("pardiso", "cvxopt", "cholmod", "amg",
                                                           "superlu")
    # without cvxopt: PARDISO first from the geometric order's threshold on, CHOLMOD below it
    at = nt_solve._GEOMETRIC_MIN
    assert _without_cvxopt(_backends.auto_candidates(at, True, True))[0] == "pardiso"
    assert _without_cvxopt(_backends.auto_candidates(at - 1, True, True))[0] == "cholmod"
    assert _without_cvxopt(_backends.auto_candidates(at, True, False))[0] == "cholmod"


def test_auto_order_with_the_geometric_ordering():
    # the documented thresholds with an order (50,000 and 1,200,000 free vertices)
    assert _without_cvxopt(_backends.auto_candidates(60_000, True, ordered=True))[0] == "pardiso"
    assert _without_cvxopt(_backends.auto_candidates(60_000, True, ordered=False))[0] == "cholmod"
    assert "amg" not in _backends.auto_candidates(1_000_000, True, ordered=True)
    assert "amg" in _backends.auto_candidates(1_000_000, True, ordered=False)
    assert _backends.auto_candidates(1_200_000, True, ordered=True) == (
        "pardiso", "cvxopt", "cholmod", "amg", "superlu")


def test_auto_order_of_a_general_block_is_superlu_then_pardiso_below_100k():
    # the docstring: "SuperLU's, or PARDISO's above 100,000"
    assert _backends.auto_candidates(99_999, False) == ("superlu", "pardiso")
    assert _backends.auto_candidates(100_000, False) == ("pardiso", "superlu")
    assert _without_cvxopt(_backends.auto_candidates(99_999, True))[0] == "cholmod"
    assert _without_cvxopt(_backends.auto_candidates(100_000, True))[0] == "pardiso"


def test_auto_runs_amg_when_it_picks_it(nefertiti, monkeypatch):
    """With only SciPy and pyamg, "auto" on a huge block runs conjugate gradients."""
    require("amg")
    V, F, B, L = nefertiti
    monkeypatch.setattr(_backends, "AUTO", tuple(
        (spd, ordered, 10 if below < float("inf") else below, candidates)
        for spd, ordered, below, candidates in _backends.AUTO))
    real = _backends.module
    monkeypatch.setattr(_backends, "module",
                        lambda name: real(name) if name in ("amg", "superlu") else None)
    calls = []
    factor_amg = _backends._factor_amg
    monkeypatch.setattr(_backends, "_factor_amg", lambda *a, **k: calls.append(1) or factor_amg(*a, **k))
    S = nt.HarmonicSolver(L, B, V=V)
    assert (S.solver, S.ordering, len(calls)) == ("amg", "solver", 1)
    Z = nt.map_to_circle(V, B)
    np.testing.assert_allclose(S.solve(Z), nt.harmonic_map(L, B, Z, solver="superlu"),
                               rtol=0, atol=1e-8)


def test_available_solvers():
    names = nt.available_solvers()
    assert "superlu" in names
    assert set(names) <= set(nt.SOLVERS)


# -- non-symmetric and indefinite systems ------------------------------------

def random_walk_laplacian(L):
    """D^-1 L: not symmetric, same harmonic map (each row is only rescaled)."""
    return sp.csr_array(sp.diags_array(1 / L.diagonal()) @ L)


@pytest.mark.parametrize("solver", ["auto", "pardiso", "superlu"])
def test_nonsymmetric_goes_to_lu(nefertiti, solver):
    require(solver)
    V, F, B, L = nefertiti
    P = random_walk_laplacian(L)
    S = nt.HarmonicSolver(P, B, solver=solver)
    assert not S.symmetric
    assert S.solver in ("pardiso", "superlu")
    Z = nt.map_to_circle(V, B)
    np.testing.assert_allclose(S.solve(Z), nt.harmonic_map(L, B, Z, solver="superlu"),
                               rtol=0, atol=1e-10)


def test_nonsymmetric_random_weights_match_dense(nefertiti):
    V, F, B, L = nefertiti
    W = abs(nt.cotangent_weights(V, F))
    rng = np.random.default_rng(1)
    W = sp.csr_array((W.data * rng.uniform(0.5, 2, W.nnz), W.indices, W.indptr), shape=W.shape)
    Lw = nt.laplacian(W)
    Z = nt.map_to_circle(V, B)
    UV = nt.harmonic_map(Lw, B, Z)
    interior = np.setdiff1d(np.arange(len(V)), B)
    D = Lw.toarray()  # 299 x 299: fine for a reference
    ref = np.linalg.solve(D[np.ix_(interior, interior)], -D[np.ix_(interior, B)] @ Z)
    np.testing.assert_allclose(UV[interior], ref, rtol=0, atol=1e-10)


@pytest.mark.parametrize("solver", ["cholmod", "cvxopt", "amg"])
def test_nonsymmetric_rejected_by_spd_solvers(nefertiti, solver):
    require(solver)
    V, F, B, L = nefertiti
    with pytest.raises(ValueError, match="needs a symmetric interior block"):
        nt.HarmonicSolver(random_walk_laplacian(L), B, solver=solver)


@pytest.mark.parametrize("solver", ["auto", "pardiso", "superlu"])
def test_opposite_sign_convention(nefertiti, solver):
    """libigl's cotmatrix sign (negative definite) still solves, via an LU."""
    require(solver)
    V, F, B, L = nefertiti
    Z = nt.map_to_circle(V, B)
    np.testing.assert_allclose(nt.harmonic_map(-L, B, Z, solver=solver),
                               nt.harmonic_map(L, B, Z, solver="superlu"), rtol=0, atol=1e-10)


@pytest.mark.parametrize("solver", ["cholmod", "cvxopt"])
def test_opposite_sign_rejected_by_cholmod(nefertiti, solver):
    require(solver)
    V, F, B, L = nefertiti
    with pytest.raises(ValueError, match=f"solver='{solver}' needs a positive definite"):
        nt.HarmonicSolver(-L, B, solver=solver)


# -- error paths -----------------------------------------------------------

def test_bad_solver_name(nefertiti):
    V, F, B, L = nefertiti
    with pytest.raises(ValueError, match="solver must be one of .*got 'umfpack'"):
        nt.harmonic_map(L, B, nt.map_to_circle(V, B), solver="umfpack")
    with pytest.raises(TypeError, match="solver must be one of .*got int"):
        nt.HarmonicSolver(L, B, solver=3)


def test_bad_tol(nefertiti):
    V, F, B, L = nefertiti
    with pytest.raises(ValueError, match=r"tol must be a finite number in \(0, 1\); got 0"):
        nt.HarmonicSolver(L, B, tol=0)
    with pytest.raises(TypeError, match="tol must be a number; got str"):
        nt.HarmonicSolver(L, B, tol="1e-8")


@pytest.mark.parametrize("solver, package", [("cholmod", "scikit-sparse"), ("cvxopt", "cvxopt")])
def test_solver_not_installed(nefertiti, monkeypatch, solver, package):
    V, F, B, L = nefertiti
    real = _backends.module
    monkeypatch.setattr(_backends, "module", lambda s: None if s == solver else real(s))
    with pytest.raises(ValueError, match=f"needs the package '{package}'"):
        nt.HarmonicSolver(L, B, solver=solver)
    assert solver not in nt.available_solvers()


def test_bad_shapes(nefertiti):
    V, F, B, L = nefertiti
    S = nt.HarmonicSolver(L, B)
    with pytest.raises(ValueError, match=rf"shape \({len(B)}, d\); got \(3, 2\)"):
        S.solve(np.zeros((3, 2)))
    with pytest.raises(ValueError, match=rf"pass Z with shape \({len(B)}, 2\); got \({len(B)}, 3\)"):
        nt.harmonic_map(L, B, np.zeros((len(B), 3)))
    with pytest.raises(ValueError, match="L must be square"):
        nt.HarmonicSolver(sp.csr_array((3, 4)), [0])
    with pytest.raises(ValueError, match="B must not be empty"):
        nt.HarmonicSolver(L, np.array([], dtype=int))
    with pytest.raises(ValueError, match="Z must be finite"):
        S.solve(np.full((len(B), 2), np.nan))


@pytest.mark.parametrize("solver", ALL)
def test_unreferenced_vertex(solver):
    require(solver)
    V, F = grid(5)
    V = np.vstack([V, [[5.0, 5.0, 0.0]]])  # referenced by no face
    L = nt.laplacian(nt.cotangent_weights(V, F))
    with pytest.raises(ValueError, match="1 free vertices have no edges.*vertex 25"):
        nt.HarmonicSolver(L, nt.boundary_loop(F), solver=solver)


@pytest.mark.parametrize("solver", ALL)
def test_singular_block(solver):
    """A second component with no fixed vertex leaves the block singular."""
    require(solver)
    V, F = grid(6)
    V2 = np.vstack([V, V + [2.0, 0, 0]])
    F2 = np.vstack([F, F + len(V)])
    L = nt.laplacian(nt.cotangent_weights(V2, F2))
    B = nt.boundary_loop(F)  # fixes the first copy only
    with pytest.raises(ValueError, match="singular"):
        nt.HarmonicSolver(L, B, solver=solver)


def test_every_vertex_fixed():
    V, F = grid(3)
    L = nt.laplacian(nt.cotangent_weights(V, F))
    S = nt.HarmonicSolver(L, np.arange(len(V)))
    assert np.array_equal(S.solve(V[:, :2]), V[:, :2])


# -- helpers -------------------------------------------------------------------

def test_pardiso_factorization_solves_and_frees_its_memory(nefertiti):
    """The direct calls to MKL: Cholesky (upper triangle) and LU, 1 to 3
    columns, against SciPy; PARDISO's memory is freed with the object; an
    indefinite block is reported for the LU fallback."""
    require("pardiso")
    import gc

    V, F, B, L = nefertiti
    free = np.ones(len(V), dtype=bool)
    free[B] = False
    A = sp.csr_array(L[free][:, free])
    rhs = np.random.default_rng(3).standard_normal((A.shape[0], 3))
    ref = sp.linalg.spsolve(A.tocsc(), rhs)
    for spd in (True, False):
        P = _backends._factor_pardiso(A, spd, order=np.arange(A.shape[0])[::-1].copy())
        for k in (1, 2, 3):
            x = P.solve(rhs[:, :k])
            assert x.shape == (A.shape[0], k)
            np.testing.assert_allclose(x, ref[:, :k], rtol=0, atol=1e-10 * np.abs(ref).max())
        release = P._release
        assert release.alive
        del P
        gc.collect()
        assert not release.alive
    with pytest.raises(_backends.NotPositiveDefinite):
        _backends._factor_pardiso(-A, True)
    P = _backends._factor_pardiso(A, True)
    for bad in (rhs[:10], rhs[:, 0]):  # MKL would read and write past the ends
        with pytest.raises(ValueError, match=r"rhs must have shape \(\d+, k\)"):
            P.solve(bad)


def test_pardiso_solver_copy_pickle_and_threads():
    """A PARDISO factorization is not copied (two owners would free it
    twice); two threads solving with one solver get the right answers
    (unguarded, PARDISO's shared handle gave wrong ones, silently)."""
    require("pardiso")
    import copy
    import pickle
    import threading

    V, F = grid(150)  # 22k vertices: solves long enough to overlap
    B = nt.boundary_loop(F)
    L = nt.laplacian(nt.cotangent_weights(V, F))
    S = nt.HarmonicSolver(L, B, solver="pardiso")
    for dup in (copy.deepcopy, pickle.dumps):
        with pytest.raises(TypeError, match="cannot be copied or pickled"):
            dup(S)
    Z = np.random.default_rng(0).standard_normal((len(B), 2))
    ref = S.solve(Z)
    wrong = []

    def work():
        for _ in range(80):
            wrong.append(np.abs(S.solve(Z) - ref).max() > 1e-12 * np.abs(ref).max())

    threads = [threading.Thread(target=work) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(wrong) == 160 and not any(wrong)


def _interior_block(L, B):
    free = np.ones(L.shape[0], dtype=bool)
    free[B] = False
    A = sp.csr_array(L[free][:, free])
    A.sort_indices()
    return A


def test_cvxopt_factorization_matches_superlu_and_spsolve(nefertiti):
    """CHOLMOD through cvxopt, in AMD's order and in a given one, 0 to 3
    columns in one call, against SciPy's spsolve and SuperLU's Cholesky."""
    require("cvxopt")
    V, F, B, L = nefertiti
    A = _interior_block(L, B)
    n = A.shape[0]
    rhs = np.random.default_rng(4).standard_normal((n, 3))
    ref = sp.linalg.spsolve(A.tocsc(), rhs)
    lu = _backends.factor(A, "superlu", spd=True)(rhs)
    orders = (None, np.arange(n)[::-1].copy(), np.random.default_rng(0).permutation(n))
    for order in orders:
        solve = _backends.factor(A, "cvxopt", spd=True, order=order)
        for k in (0, 1, 2, 3):
            x = solve(rhs[:, :k])
            assert x.shape == (n, k)
            for other in (ref, lu):
                np.testing.assert_allclose(x, other[:, :k], rtol=0,
                                           atol=1e-10 * np.abs(ref).max())
        for bad in (rhs[:10], rhs[:, 0]):
            with pytest.raises(ValueError, match=rf"rhs must have shape \({n}, k\)"):
                solve(bad)


def _factor_entries(solve):
    """Entries of the Cholesky factor L of a cvxopt factorization (CHOLMOD
    called directly, or through cvxopt.cholmod)."""
    from cvxopt import cholmod

    if isinstance(solve, _cholmod.Cholesky):
        return solve.entries
    return _backends._cvxopt_call({}, cholmod.getfactor, solve._factor).V.size[0]


def _grid_graph(k):
    """The 5-point Laplacian of a k x k grid plus 0.1 I (positive definite),
    the vertices numbered row by row."""
    idx = np.arange(k * k).reshape(k, k)
    e = np.concatenate([np.c_[idx[:, :-1].ravel(), idx[:, 1:].ravel()],
                        np.c_[idx[:-1].ravel(), idx[1:].ravel()]])
    W = sp.coo_array((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(k * k, k * k))
    W = (W + W.T).tocsr()
    A = sp.csr_array(sp.diags_array(np.asarray(W.sum(axis=1)).ravel() + 0.1) - W)
    A.sort_indices()
    return A


def test_cvxopt_factors_in_the_given_order():
    """Orders that fill more than AMD's are used as given: CHOLMOD does not
    compare them with AMD and keep the better one."""
    require("cvxopt")
    k = 30
    A = _grid_graph(k)
    n = A.shape[0]
    amd = _factor_entries(_backends.factor(A, "cvxopt", spd=True))
    # row by row: a band of k + 1 entries in each column of L (and the
    # zeros CHOLMOD stores to make its supernodes dense)
    banded = _factor_entries(_backends.factor(A, "cvxopt", spd=True, order=np.arange(n)))
    assert amd < banded
    shuffled = _factor_entries(_backends.factor(
        A, "cvxopt", spd=True, order=np.random.default_rng(1).permutation(n)))
    assert shuffled > 3 * amd


def test_cvxopt_not_positive_definite_and_the_lu_fallback(nefertiti, monkeypatch):
    """Negative definite and indefinite blocks raise NotPositiveDefinite,
    with and without a given order, whatever cvxopt's options say (its
    simplicial LDL^T would factor them); "auto", which tries cvxopt first,
    then takes an LU. The caller's cvxopt options are left as they were."""
    require("cvxopt")
    from cvxopt import cholmod

    V, F, B, L = nefertiti
    A = _interior_block(L, B)
    indefinite = sp.csr_array(np.array([[1.0, 2.0], [2.0, 1.0]]))
    monkeypatch.setattr(cholmod, "options", {"supernodal": 0, "nmethods": 2})
    for M in (-A, indefinite):
        for order in (None, np.arange(M.shape[0])[::-1].copy()):
            with pytest.raises(_backends.NotPositiveDefinite):
                _backends.factor(M, "cvxopt", spd=True, order=order)
    assert cholmod.options == {"supernodal": 0, "nmethods": 2}
    assert _backends.auto_candidates(2, True)[0] == "cvxopt"
    tried = []
    factor = _backends.factor
    monkeypatch.setattr(_backends, "factor",
                        lambda A, solver, **kw: tried.append(solver) or factor(A, solver, **kw))
    Lp = sp.csr_array(np.array([[1.0, -1, 0, 0], [-1, 1, 2, 0], [0, 2, 1, -1], [0, 0, -1, 1]]))
    S = nt.HarmonicSolver(Lp, [0, 3])
    assert tried[0] == "cvxopt" and S.solver == tried[-1] != "cvxopt"
    np.testing.assert_allclose(S.solve(np.array([[0.0], [1.0]])).ravel(), [0, 2 / 3, -1 / 3, 1],
                               rtol=0, atol=1e-14)


def test_cvxopt_solver_in_threads():
    """cvxopt's CHOLMOD has one state for the process: threads that factor
    and solve at once, each with its own factorization, get their answers."""
    require("cvxopt")
    import threading

    V, F = grid(60)
    B = nt.boundary_loop(F)
    L = nt.laplacian(nt.cotangent_weights(V, F))
    Z = np.random.default_rng(0).standard_normal((len(B), 2))
    ref = nt.harmonic_map(L, B, Z, solver="superlu")
    S = nt.HarmonicSolver(L, B, solver="cvxopt")
    errors = []

    def solves():
        for _ in range(40):
            errors.append(np.abs(S.solve(Z) - ref).max())

    def factors():
        for k in range(10):
            errors.append(np.abs(nt.HarmonicSolver(L, B, solver="cvxopt", V=V if k % 2 else None,
                                                   ordering="auto" if k % 2 else "solver")
                                 .solve(Z) - ref).max())

    threads = [threading.Thread(target=f) for f in (solves, solves, factors)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(errors) == 90 and max(errors) < 1e-10 * np.abs(ref).max()


def test_upper_triangle_equals_triu():
    rng = np.random.default_rng(7)
    A = sp.csr_array(rng.random((60, 60)) * (rng.random((60, 60)) < 0.15))
    D = (A + A.T + sp.eye_array(60)).toarray()
    D[5, :] = D[:, 5] = 0  # an empty row
    A = sp.csr_array(D)
    assert A.has_canonical_format and A.indptr[6] == A.indptr[5]
    for M in (A, sp.csr_matrix(A), sp.csr_array((4, 4))):
        U = _backends._upper(M)
        T = sp.triu(M, format="csr")
        T.sort_indices()
        assert U.has_sorted_indices
        for name in ("indptr", "indices", "data"):
            np.testing.assert_array_equal(getattr(U, name), getattr(T, name))
    B = sp.csr_array(A.toarray())  # unsorted copy: the fallback
    B.indices[:2], B.data[:2] = B.indices[1::-1].copy(), B.data[1::-1].copy()
    B.has_sorted_indices = False
    np.testing.assert_array_equal(_backends._upper(B).toarray(), np.triu(A.toarray()))


def test_is_symmetric():
    rng = np.random.default_rng(5)
    A = sp.csr_array(rng.random((40, 40)) * (rng.random((40, 40)) < 0.2))
    S = sp.csr_array(A + A.T)
    S.sort_indices()
    assert _backends.is_symmetric(S)
    P = S.copy()
    P.data[0] *= 1 + 1e-9  # one entry off by 1e-9: not symmetric
    assert not _backends.is_symmetric(P)
    # An explicit zero on one side only: a different pattern, the same matrix.
    Z = sp.csr_array((np.r_[1.0, 1.0, 0.0], (np.r_[0, 1, 0], np.r_[1, 0, 2])), shape=(3, 3))
    Z.sort_indices()
    assert _backends.is_symmetric(Z)
    N = sp.csr_array((np.r_[1.0, 2.0], (np.r_[0, 1], np.r_[1, 0])), shape=(2, 2))
    assert not _backends.is_symmetric(N)
    N.data[:] = [1.0, np.nan]
    assert not _backends.is_symmetric(N)
    assert _backends.is_symmetric(sp.csr_array((3, 3)))
    U = sp.csr_array((np.r_[2.0, 1.0], (np.r_[0, 0], np.r_[1, 0])), shape=(2, 2))  # unsorted
    U.has_sorted_indices = False
    assert not U.has_canonical_format and not _backends.is_symmetric(U)
    C = sp.csc_array([[1.0, 2.0], [5.0, 1.0]])  # other formats: not symmetric, left as they were
    assert not _backends.is_symmetric(C) and C.data.tolist() == [1.0, 5.0, 2.0, 1.0]
    assert _backends.is_symmetric(sp.csc_array(S)) and not _backends.is_symmetric(sp.coo_array(P))
    big = S * 1e300  # the scale of the matrix does not matter
    assert _backends.is_symmetric(big) and not _backends.is_symmetric(P * 1e-300)


def test_auto_takes_an_lu_for_an_indefinite_symmetric_block():
    """Symmetric, positive diagonal, invertible but indefinite ([[1, 2], [2, 1]]):
    CHOLMOD's Cholesky fails; "auto" goes on to an LU (as for mean-value weights)."""
    L = sp.csr_array(np.array([[1.0, -1, 0, 0], [-1, 1, 2, 0], [0, 2, 1, -1], [0, 0, -1, 1]]))
    B, Z = np.array([0, 3]), np.array([[0.0], [1.0]])
    S = nt.HarmonicSolver(L, B)
    np.testing.assert_allclose(S.solve(Z).ravel(), [0, 2 / 3, -1 / 3, 1], rtol=0, atol=1e-14)
    assert S.solver in ("superlu", "pardiso")
    for solver in ("cholmod", "cvxopt"):
        if have_solver(solver):
            with pytest.raises(ValueError, match=f"solver='{solver}'.*not positive definite"):
                nt.HarmonicSolver(L, B, solver=solver)


@pytest.mark.parametrize("solver", ALL)
def test_duplicate_entries_are_summed(nefertiti, solver):
    """A CSR L that stores each entry as two halves is the same matrix (SciPy
    sums repeated entries; CHOLMOD alone would keep one of them)."""
    require(solver)
    V, F, B, L = nefertiti
    L = sp.csr_array(L)
    L.sort_indices()
    k = np.diff(L.indptr)
    rows = np.repeat(np.arange(L.shape[0]), k)
    order = np.argsort(np.concatenate([rows, rows]), kind="stable")  # each row twice over
    doubled = sp.csr_array(((np.concatenate([L.data, L.data]) / 2)[order],
                            np.concatenate([L.indices, L.indices])[order],
                            np.concatenate([[0], np.cumsum(2 * k)])), shape=L.shape)
    assert not doubled.has_canonical_format and abs(doubled - L).max() == 0
    Z = nt.map_to_circle(V, B)
    before = doubled.data.copy()
    atol = 1e-9 if solver == "amg" else 1e-12  # CG to 1e-10: not to the last bits
    np.testing.assert_allclose(nt.harmonic_map(doubled, B, Z, solver=solver),
                               nt.harmonic_map(L, B, Z, solver=solver), rtol=0, atol=atol)
    np.testing.assert_array_equal(doubled.data, before)  # the caller's matrix is untouched


@pytest.mark.parametrize("solver", ALL)
@pytest.mark.parametrize("sL, sZ", [(1.0, 1e-300), (1.0, 1e300), (1e-200, 1.0),
                                    (1e200, 1e100), (1e-300, 1e-300)])
def test_any_scale_of_L_and_Z(nefertiti, solver, sL, sZ):
    """The map is linear in Z and unchanged when L is scaled: scales where
    L_IB @ Z or CG's inner products would underflow or overflow give the
    same map, scaled."""
    require(solver)
    V, F, B, L = nefertiti
    Z = nt.map_to_circle(V, B)
    ref = nt.harmonic_map(L, B, Z, solver=solver)
    Y = nt.harmonic_map(L * sL, B, Z * sZ, solver=solver)
    np.testing.assert_allclose(Y / sZ, ref, rtol=0, atol=1e-9)
    assert np.array_equal(Y[B], Z * sZ)


def test_solve_rejects_sparse_and_ragged_z(nefertiti):
    V, F, B, L = nefertiti
    S = nt.HarmonicSolver(L, B)
    with pytest.raises(TypeError, match="Z must be a dense array"):
        S.solve(sp.csr_array(np.ones((len(B), 2))))
    with pytest.raises(TypeError, match=rf"Z must be an array of shape \({len(B)}, d\)"):
        S.solve([[0.0, 1.0]] * (len(B) - 1) + [[0.0]])


def test_empty_list_b_and_complex_l(nefertiti):
    V, F, B, L = nefertiti
    with pytest.raises(ValueError, match="B must not be empty"):
        nt.HarmonicSolver(L, [])
    with pytest.raises(TypeError, match="L must be real; got dtype complex128"):
        nt.HarmonicSolver(L * 1j, B)
    with pytest.raises(TypeError, match="W must be real; got dtype complex128"):
        nt.laplacian(sp.csr_array(L) * 1j)


def test_vertex_only_in_zero_area_faces():
    """Its row of L is empty: the message says why (not "unreferenced")."""
    V, F = grid(5, jitter=0.0)
    B = nt.boundary_loop(F)
    V = np.vstack([V, V[6] + [0.01, 0.0, 0.0]])  # a new vertex on the edge 6 -> 7
    F = np.vstack([F, [6, 7, len(V) - 1]])  # collinear: zero area
    with pytest.warns(nt.DegenerateFaceWarning):
        L = nt.laplacian(nt.cotangent_weights(V, F))
    with pytest.raises(ValueError, match=rf"vertex {len(V) - 1}\).*only in faces of zero area"):
        nt.HarmonicSolver(L, B)


@pytest.mark.parametrize("solver", ALL)
def test_columns_of_very_different_scales(nefertiti, solver):
    """Each column of Z is scaled by its own power of two: one of 1e300
    does not push another of 1e-20 into subnormals."""
    require(solver)
    V, F, B, L = nefertiti
    Z = nt.map_to_circle(V, B)
    ref = nt.harmonic_map(L, B, Z, solver=solver)
    Y = nt.harmonic_map(L, B, Z * [1e300, 1e-20], solver=solver)
    tol = 1e-9 if solver == "amg" else 1e-12
    np.testing.assert_allclose(Y[:, 0] / 1e300, ref[:, 0], rtol=0, atol=tol)
    np.testing.assert_allclose(Y[:, 1] / 1e-20, ref[:, 1], rtol=0, atol=tol)


def test_harmonic_map_z_and_amg_errors(nefertiti):
    V, F, B, L = nefertiti
    with pytest.raises(TypeError, match="Z must be a dense array"):
        nt.harmonic_map(L, B, sp.csr_array(np.ones((len(B), 2))))
    require("amg")
    with pytest.raises(ValueError, match="'amg' needs a positive definite"):
        nt.HarmonicSolver(-L, B, solver="amg")


def test_asymmetry_of_small_entries_beside_large_ones_is_seen():
    """Symmetry was judged against max|A|: weights of 1e-5 differing by
    1e-7 of their size beside weights of 1e8 passed, and a Cholesky solved
    another matrix (4.7e-7 off, silently)."""
    V, F = grid(12)
    B = nt.boundary_loop(F)
    E = nt.edges(F)
    rng = np.random.default_rng(0)
    w = np.where(rng.random(len(E)) < 0.5, 1e8, 1e-5)
    back = np.where(w < 1, w * (1 + 1e-7 * rng.random(len(E))), w)  # w_ji != w_ij, slightly
    W = sp.coo_array((np.r_[w, back], (np.r_[E[:, 0], E[:, 1]], np.r_[E[:, 1], E[:, 0]])),
                     shape=(len(V), len(V))).tocsr()
    L = nt.laplacian(W)
    assert not _backends.is_symmetric(sp.csr_array(L))
    Z = nt.map_to_circle(V, B)
    free = np.setdiff1d(np.arange(len(V)), B)
    ref = sp.linalg.spsolve(sp.csc_array(L[free][:, free]), -(L[free][:, B] @ Z))
    for solver in ("auto", "superlu") + (("pardiso",) if have_solver("pardiso") else ()):
        Y = nt.HarmonicSolver(L, B, solver=solver).solve(Z)
        np.testing.assert_allclose(Y[free], ref, rtol=0, atol=1e-10)


def test_positions_that_do_not_separate_the_graph_fall_back_to_the_solver_order():
    """All at one point, or on a line unrelated to the graph: the geometric
    order filled like a dense matrix (13.8 s instead of 0.3 s for PARDISO at
    18k vertices); the backend's own order is taken instead."""
    V, F = grid(30)
    p = np.random.default_rng(0).permutation(len(V))
    V, F = V[p], np.argsort(p)[F]
    B = nt.boundary_loop(F)
    L = nt.laplacian(nt.cotangent_weights(V, F))
    Z = nt.map_to_circle(V, B)
    ref = nt.HarmonicSolver(L, B, V=V, ordering="geometric").solve(Z)
    line = np.c_[np.arange(len(V), dtype=float), np.zeros((len(V), 2))]
    for X in (np.zeros_like(V), line):
        S = nt.HarmonicSolver(L, B, V=X, ordering="geometric")
        assert S.ordering == "solver"
        np.testing.assert_allclose(S.solve(Z), ref, atol=1e-10)
    assert nt.HarmonicSolver(L, B, V=V, ordering="geometric").ordering == "geometric"


def test_solver_keeps_a_read_only_copy_of_B():
    """The caller's B changed in place after the factorization put Z on other
    rows than the ones solved for: a silent wrong map."""
    V, F = grid_mesh(8, jitter=0.2)
    L = nt.laplacian(nt.cotangent_weights(V, F))
    B = nt.boundary_loop(F)
    solver = nt.HarmonicSolver(L, B)
    Z = nt.map_to_circle(V, B)
    expected = solver.solve(Z)
    B[:] = np.roll(B, 3)
    np.testing.assert_array_equal(solver.solve(Z), expected)
    assert not solver.B.flags.writeable and not solver.interior.flags.writeable
    with pytest.raises(ValueError, match="read-only"):
        solver.B[0] = 0


def test_ragged_positions_are_named():
    V, F = grid_mesh(4)
    L = nt.laplacian(nt.cotangent_weights(V, F))
    with pytest.raises(TypeError, match="V must be an array of shape"):
        nt.HarmonicSolver(L, nt.boundary_loop(F), V=[[0.0, 1.0], [1.0]])


@pytest.mark.parametrize("solver", ALL)
def test_solver_state_is_read_only_and_not_copied(solver):
    """Rebinding solver.B after the factorization gave a wrong map silently;
    copies and pickles failed with four different errors by backend."""
    require(solver)
    import copy
    import pickle

    V, F = grid_mesh(8, jitter=0.2)
    S = nt.HarmonicSolver(nt.laplacian(nt.cotangent_weights(V, F)), nt.boundary_loop(F),
                          solver=solver)
    for name in ("B", "interior", "n", "solver", "ordering", "symmetric", "tol"):
        with pytest.raises(AttributeError):
            setattr(S, name, getattr(S, name))
    assert not S.B.flags.writeable and not S.interior.flags.writeable
    assert repr(S) == (f"HarmonicSolver(n=64, fixed=28, free=36, solver={S.solver!r}, "
                       f"ordering='solver', symmetric=True)")
    for attempt in (copy.deepcopy, copy.copy, pickle.dumps):
        with pytest.raises(TypeError, match="cannot be copied or pickled"):
            attempt(S)


def test_a_required_backend_that_is_missing_fails(monkeypatch):
    """CI names the backends it installed in NT_REQUIRE_SOLVERS: one that stops
    loading must fail its tests, not skip them."""
    monkeypatch.setattr(nt, "available_solvers", lambda: ("superlu",))
    monkeypatch.setenv("NT_REQUIRE_SOLVERS", "superlu pardiso")
    with pytest.raises(pytest.fail.Exception, match="NT_REQUIRE_SOLVERS asks for it"):
        require_solver("pardiso", "pypardiso")
    monkeypatch.setenv("NT_REQUIRE_SOLVERS", "")
    with pytest.raises(pytest.skip.Exception, match="needs pypardiso, which is not installed"):
        require_solver("pardiso", "pypardiso")


def _sliver_grid(height):
    """A 12 x 12 grid disk with one vertex pushed to ``height`` (relative)
    from the diagonal of its cell: a sliver, not a zero-area face."""
    V, F = grid_mesh(12)
    V = V.copy()
    k = 12
    va, vb, vc = 5 * k + 5, 5 * k + 6, 6 * k + 6
    mid = (V[va] + V[vc]) / 2
    u = (V[vb] - mid) / np.linalg.norm(V[vb] - mid)
    V[vb] = mid + height * np.linalg.norm(V[vc] - V[va]) * u
    return V, F


@pytest.mark.parametrize("solver", ["pardiso", "cholmod", "cvxopt", "superlu"])
def test_ill_conditioned_is_not_singular(solver):
    """A sliver of relative height 2e-12 (condition number 2e12) was called
    singular, with a hint about detached components; the map is fine."""
    require(solver)
    V, F = _sliver_grid(2e-12)
    assert nt.check_mesh(V, F).ok
    L = nt.laplacian(nt.cotangent_weights(V, F))
    B = nt.boundary_loop(F)
    Z = nt.map_to_circle(V, B)
    free = np.setdiff1d(np.arange(len(V)), B)
    A = L[free][:, free]
    ref = np.zeros((len(V), 2))
    ref[B] = Z
    ref[free] = np.linalg.solve(A.toarray(), -(L[free][:, B] @ Z))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", nt.IllConditionedWarning)  # backend-dependent
        UV = nt.HarmonicSolver(L, B, solver=solver).solve(Z)
    assert np.abs(UV - ref).max() < 1e-5


@pytest.mark.parametrize("solver", ["pardiso", "cholmod", "cvxopt", "superlu"])
def test_attached_but_numerically_singular_and_ill_conditioned_blocks(solver):
    """0 -d- 1 -1- 2 with B = [0]: condition ~1/d. Up to a probe error of 1e-2
    the block is solved with a warning; beyond, it is numerically singular,
    and the message does not blame a detached component."""
    require(solver)

    def path(d):
        return nt.laplacian(sp.csr_array(np.array([[0, d, 0], [d, 0, 1.0], [0, 1.0, 0]])))

    nt.HarmonicSolver(path(1e-6), [0], solver=solver)  # silent
    with pytest.warns(nt.IllConditionedWarning, match="ill-conditioned: a probe solve is"):
        S = nt.HarmonicSolver(path(1e-11), [0], solver=solver)
    np.testing.assert_allclose(S.solve(np.array([[2.0]])), 2.0, rtol=1e-4)  # constants
    with pytest.raises(ValueError, match="singular .*negative weights that cancel"):
        nt.HarmonicSolver(path(1e-14), [0], solver=solver)


def test_a_boundary_far_from_the_origin_keeps_its_digits():
    """The solve was accurate relative to |Z|: a circle of radius 1e-3 at 1e6
    was 1.6e-4 of its radius off. Constants are harmonic, so Z is moved to
    the origin for the solve."""
    V, F = grid_mesh(20, jitter=0.3)
    L = nt.laplacian(nt.uniform_weights(F))
    B = nt.boundary_loop(F)
    Z = 1e-3 * nt.map_to_circle(V, B)
    S = nt.HarmonicSolver(L, B)
    ref = S.solve(Z)
    for offset in (1e6, -3e7):
        UV = S.solve(Z + offset)
        assert np.array_equal(UV[B], Z + offset)
        assert np.abs(UV - offset - ref).max() < 1e-6 * 1e-3 * max(1.0, abs(offset) / 1e6)
    W = nt.cotangent_weights(V, F)
    not_laplacian = (nt.laplacian(W) + sp.diags_array(np.full(len(V), 0.1))).tocsr()
    S2 = nt.HarmonicSolver(not_laplacian, B)  # rows do not sum to zero: no shift
    free = S2.interior
    A = not_laplacian[free][:, free].toarray()
    Zs = Z + 10.0
    expected = np.linalg.solve(A, -(not_laplacian[free][:, B] @ Zs))
    np.testing.assert_allclose(S2.solve(Zs)[free], expected, rtol=1e-10)


def test_singular_by_cancellation_is_not_taken_for_ill_conditioned():
    """A symmetric indefinite block with an exact zero eigenvalue, every free
    vertex attached: its probe (a consistent right-hand side) could pass to
    1e-2, and it was solved with a mere warning (trials 121, 234 and 274 of
    this sequence). A random right-hand side gives it away."""
    rng = np.random.default_rng(1)
    solvers = ["superlu"] + (["pardiso"] if have_solver("pardiso") else [])
    for trial in range(275):
        m = int(rng.choice([8, 30, 80]))
        Q, _ = np.linalg.qr(rng.standard_normal((m, m)))
        lam = rng.uniform(0.5, 2, m) * rng.choice([-1, 1], m)
        lam[0] = 0.0
        A = (Q * lam) @ Q.T
        A = (A + A.T) / 2
        L = np.zeros((m + 1, m + 1))
        L[0, 0] = 1
        L[1:, 1:] = A
        L[1:, 0] = rng.standard_normal(m)
        if trial not in (121, 234, 274):
            continue
        for solver in solvers:
            with pytest.raises(ValueError, match="singular"):
                nt.HarmonicSolver(sp.csr_array(L), [0], solver=solver)


def test_detached_groups_are_found_at_any_size_and_despite_stored_zeros():
    """The detached-group test compared a whole group's summed row sums with
    one global bound (a detached 72k-vertex copy of a mesh was missed), and a
    stored 0.0 on the only edge to B counted as an edge."""
    V, F = grid_mesh(40, jitter=0.3)
    n = len(V)
    W = nt.cotangent_weights(V, F)
    W2 = sp.block_diag([W, 1e3 * W], format="csr")  # a second, detached copy
    L = nt.laplacian(W2)
    B = nt.boundary_loop(F)
    A = L[np.setdiff1d(np.arange(2 * n), B)][:, np.setdiff1d(np.arange(2 * n), B)]
    L_IB = L[np.setdiff1d(np.arange(2 * n), B)][:, B]
    floating, _ = nt_solve._floating_components(sp.csr_array(A), sp.csr_array(L_IB))
    assert floating.size == 1
    # a stored zero between the copy and a fixed vertex is no edge
    C = sp.coo_array(L)
    Lz = sp.csr_array((np.r_[C.data, 0.0, 0.0],
                       (np.r_[C.row, n + 1, B[0]], np.r_[C.col, B[0], n + 1])), shape=L.shape)
    assert np.count_nonzero(Lz.data == 0) == 2
    with pytest.raises(ValueError, match="have no edge to a fixed vertex"):
        nt.HarmonicSolver(Lz, B, solver="superlu")


def test_the_ill_conditioned_warning_points_at_the_callers_line():
    L = nt.laplacian(sp.csr_array(np.array([[0, 1e-11, 0], [1e-11, 0, 1.0], [0, 1.0, 0]])))
    for call in (lambda: nt.HarmonicSolver(L, [0], solver="superlu"),
                 lambda: nt.harmonic_map(L, [0], np.zeros((1, 2)), solver="superlu")):
        with pytest.warns(nt.IllConditionedWarning) as record:
            call()
        assert record[0].filename == __file__


def test_harmonic_map_solves_its_probe_with_the_boundary_columns(monkeypatch):
    """The one-shot map defers the probe of cvxopt's CHOLMOD to its only
    solve: one backend call of three columns (the probe's A x last), not one
    of one and one of two, and the same map as a HarmonicSolver's."""
    require("cvxopt")
    V, F = grid_mesh(12, jitter=0.3)
    L = nt.laplacian(nt.cotangent_weights(V, F))
    B = nt.boundary_loop(F)
    Z = nt.map_to_square(V, B)
    factor_lower, widths = _backends.factor_lower, []

    def counting(*args, **kwargs):
        solve = factor_lower(*args, **kwargs)

        def counted(rhs):
            widths.append(np.shape(rhs)[1])
            return solve(rhs)
        return counted

    monkeypatch.setattr(_backends, "factor_lower", counting)
    UV = nt.harmonic_map(L, B, Z, solver="cvxopt")
    assert widths == [3]
    del widths[:]
    S = nt.HarmonicSolver(L, B, solver="cvxopt")
    assert widths == [1]  # the probe, at the factorization
    np.testing.assert_allclose(S.solve(Z), UV, rtol=0, atol=1e-14)
    assert widths == [1, 2]
    free = S.interior
    assert np.abs(L[free] @ UV).max() < 1e-12


def test_the_deferred_probe_through_cvxopts_own_module(monkeypatch):
    """Where CHOLMOD cannot be called directly, the same three columns go
    through cvxopt.cholmod (column by column there): the same map."""
    require("cvxopt")
    V, F = grid_mesh(12, jitter=0.3)
    L = nt.laplacian(nt.cotangent_weights(V, F))
    B = nt.boundary_loop(F)
    Z = nt.map_to_circle(V, B)
    direct = nt.harmonic_map(L, B, Z, solver="cvxopt")
    monkeypatch.setattr(_cholmod, "library", lambda: None)
    M = _backends.lower_matrix(np.ones(1), np.zeros(1, np.int64), np.array([0, 1]), 1)
    assert not isinstance(M, _backends._LowerColumns)  # cvxopt's spmatrix: its module
    np.testing.assert_allclose(nt.harmonic_map(L, B, Z, solver="cvxopt"), direct,
                               rtol=0, atol=1e-13)


@pytest.mark.parametrize("solver", ["auto", "cvxopt"])
def test_a_deferred_probe_that_fails_warns_or_raises_as_the_solver_does(solver):
    """The one-shot map's probe, failing in its solve, falls back to the
    checked factorization: ill-conditioned blocks warn once, numerically
    singular ones raise, as HarmonicSolver does."""
    require("cvxopt")

    def path(d):
        return nt.laplacian(sp.csr_array(np.array([[0, d, 0], [d, 0, 1.0], [0, 1.0, 0]])))

    Z = np.array([[2.0, -1.0]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        UV = nt.harmonic_map(path(1e-6), [0], Z, solver=solver)  # silent
    np.testing.assert_allclose(UV, [Z[0]] * 3, rtol=1e-9)
    with pytest.warns(nt.IllConditionedWarning, match="ill-conditioned: a probe solve") as record:
        UV = nt.harmonic_map(path(1e-11), [0], Z, solver=solver)
    assert len(record) == 1 and record[0].filename == __file__
    np.testing.assert_allclose(UV, [Z[0]] * 3, rtol=1e-4)  # constants
    with pytest.raises(ValueError, match="singular .*negative weights that cancel"):
        nt.harmonic_map(path(1e-14), [0], Z, solver=solver)


def test_split_equals_scipy_slicing():
    """HarmonicSolver's one-pass split against scipy's fancy indexing, with B
    in any order and an explicit zero stored."""
    V, F = grid_mesh(9, jitter=0.3)
    L = sp.csr_array(nt.laplacian(nt.cotangent_weights(V, F)))
    L.data[3] = 0.0
    rng = np.random.default_rng(0)
    B = rng.permutation(nt.boundary_loop(F))
    free = np.ones(len(V), dtype=bool)
    free[B] = False
    I = np.flatnonzero(free)
    A, L_IB = nt_solve._split(L, free, B)
    assert A.has_sorted_indices
    np.testing.assert_array_equal(A.toarray(), L[I][:, I].toarray())
    np.testing.assert_array_equal(L_IB.toarray(), L[I][:, B].toarray())
    assert A.nnz == L[I][:, I].nnz  # the stored zero kept, as slicing keeps it


def test_split_lower_equals_scipy_slicing():
    """The one-pass split for cvxopt (the lower triangle of L[I][:, I] as
    triplets, L[I][:, B] as CSR) against scipy's fancy indexing, with B in
    any order."""
    V, F = grid_mesh(9, jitter=0.3)
    L = sp.csr_array(nt.laplacian(nt.cotangent_weights(V, F)))
    B = np.random.default_rng(0).permutation(nt.boundary_loop(F))
    free = np.ones(len(V), dtype=bool)
    free[B] = False
    I = np.flatnonzero(free)
    (values, rows, colptr), L_IB = nt_solve._split_lower(L, free, B)
    k = len(I)
    assert rows.dtype == colptr.dtype == np.int64 and len(colptr) == k + 1
    assert np.all(rows >= np.repeat(np.arange(k), np.diff(colptr)))  # on or below the diagonal
    lower = sp.csc_array((values, rows, colptr), shape=(k, k))
    assert lower.has_canonical_format  # rows ascending in each column, none repeated
    np.testing.assert_array_equal(lower.toarray(), np.tril(L[I][:, I].toarray()))
    np.testing.assert_array_equal(L_IB.toarray(), L[I][:, B].toarray())
    x = np.random.default_rng(1).standard_normal((len(I), 1))
    np.testing.assert_allclose(nt_solve._Interior(L, I) @ x, L[I][:, I] @ x, rtol=0, atol=1e-13)
    # int64 indices (scipy's choice past 2**31 entries): the same split
    L64 = sp.csr_array((L.data, L.indices.astype(np.int64), L.indptr.astype(np.int64)),
                       shape=L.shape)
    (values64, rows64, colptr64), L_IB64 = nt_solve._split_lower(L64, free, B)
    for a, b in ((values64, values), (rows64, rows), (colptr64, colptr), (L_IB64.indptr, L_IB.indptr),
                 (L_IB64.indices, L_IB.indices), (L_IB64.data, L_IB.data)):
        np.testing.assert_array_equal(a, b)


def test_factor_lower_equals_the_factor_of_the_whole_matrix():
    """factor_lower, from cvxopt's copy of the lower triangle's compressed
    columns (lower_matrix), solves as factor does from the CSR matrix, in
    AMD's order or a given one; a negative definite triangle is refused."""
    require("cvxopt")
    A = _grid_graph(12)
    n = A.shape[0]
    T = sp.csc_array(sp.tril(A))
    T.sort_indices()
    rows, colptr = T.indices.astype(np.int64), T.indptr.astype(np.int64)
    rhs = np.random.default_rng(0).standard_normal((n, 2))
    M = _backends.lower_matrix(T.data, rows, colptr, n)
    x = _backends.factor_lower(M)(rhs)
    np.testing.assert_allclose(x, _backends.factor(A, "cvxopt", spd=True)(rhs), rtol=0, atol=1e-13)
    np.testing.assert_allclose(A @ x, rhs, rtol=0, atol=1e-12)
    order = np.random.default_rng(1).permutation(n)
    y = _backends.factor_lower(M, order)(rhs)
    np.testing.assert_allclose(y, x, rtol=0, atol=1e-12)
    with pytest.raises(_backends.NotPositiveDefinite):
        _backends.factor_lower(_backends.lower_matrix(-T.data, rows, colptr, n))


def test_cvxopt_sparse_through_the_c_api_equals_the_triplet_constructor():
    """The spmatrix made by cvxopt's C API and filled from compressed columns
    is the one cvxopt's constructor makes from the triplets (the plain
    reference), real and complex, with an empty column and a stored zero;
    columns that do not fit the shape are refused before any copy."""
    require("cvxopt")
    assert _backends._spmatrix_new() is not None  # cvxopt's wheels have the C API
    rng = np.random.default_rng(3)
    D = np.tril(rng.standard_normal((7, 7)) * (rng.random((7, 7)) < 0.5))
    D[6, 0] = 1.0  # an entry in the last row
    D[:, 3] = 0.0  # an empty column
    C = sp.csc_array(D)
    C.data[0] = 0.0  # a stored zero stays stored
    rows, colptr = C.indices.astype(np.int64), C.indptr.astype(np.int64)
    for values in (C.data, C.data + 1j * rng.standard_normal(C.nnz)):
        got = _backends._cvxopt_sparse(values, rows, colptr, 7)
        want = _backends._cvxopt_sparse_of_triplets(values, rows, colptr, 7)
        assert got.size == want.size == (7, 7) and got.typecode == want.typecode
        for a, b in zip(got.CCS, want.CCS):
            np.testing.assert_array_equal(np.array(a), np.array(b))
    empty = _backends._cvxopt_sparse(np.zeros(0), np.zeros(0, np.int64), np.zeros(5, np.int64), 4)
    assert empty.size == (4, 4) and len(empty.V) == 0
    with pytest.raises(ValueError, match="compressed columns"):
        _backends._cvxopt_sparse(C.data, rows, colptr[:-1], 7)
    with pytest.raises(ValueError, match="compressed columns"):
        _backends._cvxopt_sparse(C.data, rows + 1, colptr, 7)  # a row past the last
    j = int(np.argmax(np.diff(colptr) >= 2))  # a column of two rows or more
    swapped = rows.copy()
    swapped[colptr[j]:colptr[j] + 2] = swapped[colptr[j]:colptr[j] + 2][::-1]
    with pytest.raises(ValueError, match="must ascend"):
        _backends._cvxopt_sparse(C.data, swapped, colptr, 7)
    # columns empty at both ends, rows descending from one column to the next
    got = _backends._cvxopt_sparse(np.r_[1.0, 2, 3], np.r_[2, 3, 1], np.r_[0, 0, 2, 3, 3], 4)
    np.testing.assert_array_equal(np.array(got.I).ravel(), [2, 3, 1])


def test_cvxopt_without_its_c_api_gives_the_same_map(monkeypatch):
    """Where cvxopt's C API is not found, the triplet constructor builds the
    matrix: the same harmonic map, bit for bit."""
    require("cvxopt")
    V, F = grid_mesh(12, jitter=0.3)
    B = nt.boundary_loop(F)
    L = nt.laplacian(nt.cotangent_weights(V, F))
    Z = nt.map_to_circle(V, B) + 5.0  # off the origin: the shift of Z is used
    monkeypatch.setattr(_cholmod, "library", lambda: None)  # through cvxopt.cholmod
    fast = nt.harmonic_map(L, B, Z, solver="cvxopt")
    monkeypatch.setattr(_backends, "_SPMATRIX_NEW", [None])
    built = []
    reference = _backends._cvxopt_sparse_of_triplets
    monkeypatch.setattr(_backends, "_cvxopt_sparse_of_triplets",
                        lambda *args: built.append(1) or reference(*args))
    np.testing.assert_array_equal(nt.harmonic_map(L, B, Z, solver="cvxopt"), fast)
    assert built  # the reference made the matrix


def test_cvxopt_factors_a_csr_with_unsorted_and_repeated_entries():
    """A product ``A^H A`` has unsorted rows, an assembly repeated entries:
    the factorization is the canonical matrix's, real and complex."""
    require("cvxopt")
    rng = np.random.default_rng(5)
    G = sp.random_array((40, 12), density=0.3, random_state=rng) + sp.eye_array(40, 12)
    for G in (G, G * (1 + 0.5j)):
        H = sp.csr_array(G.conj().T @ G)
        H.sum_duplicates()  # canonical: the reference
        b = rng.standard_normal((12, 2)).astype(H.dtype)
        want = _backends.factor(H, "cvxopt", spd=True)(b)
        np.testing.assert_allclose(H @ want, b, rtol=0, atol=1e-10)
        # each row's entries reversed (unsorted), and each entry split in two halves
        rows = np.repeat(np.arange(12), np.diff(H.indptr))
        order = np.lexsort((-H.indices, rows))
        unsorted = sp.csr_array((H.data[order], H.indices[order], H.indptr), shape=H.shape)
        assert not unsorted.has_sorted_indices
        # (from arrays: a (data, (i, j)) constructor would sum the repeats itself)
        order = np.argsort(np.r_[rows, rows], kind="stable")
        twice = sp.csr_array((np.r_[H.data, H.data][order] / 2,
                              np.r_[H.indices, H.indices][order], 2 * H.indptr), shape=H.shape)
        assert not twice.has_canonical_format
        for A in (unsorted, twice):
            np.testing.assert_allclose(_backends.factor(A, "cvxopt", spd=True)(b), want,
                                       rtol=0, atol=1e-12)


def test_cvxopt_c_api_only_for_the_releases_of_its_table(monkeypatch):
    """Another major version of cvxopt may have another C API table: the
    constructor serves, no function of the table is called."""
    require("cvxopt")
    import cvxopt

    monkeypatch.setattr(cvxopt, "__version__", "2.0.0")
    monkeypatch.setattr(_backends, "_SPMATRIX_NEW", [])
    assert _backends._spmatrix_new() is None
    M = _backends._cvxopt_sparse(np.r_[2.0, 1.0], np.r_[0, 1], np.r_[0, 2, 2], 2)
    np.testing.assert_array_equal(np.array(M.I).ravel(), [0, 1])


def test_cvxopt_from_the_laplacian_in_one_pass_equals_the_reference(monkeypatch):
    """With cvxopt first in "auto", a symmetric L goes to CHOLMOD straight
    from its own entries (_factor_of_L), in AMD's order or, given V, the
    geometric one: the map is the plain reference's (spsolve) and the
    general path's (_split, then _backends.factor) to rounding, B in any
    order; the general path is not taken. An indefinite block goes the
    general way."""
    require("cvxopt")
    V, F = grid_mesh(15, jitter=0.3)
    L = nt.laplacian(nt.cotangent_weights(V, F))
    B = np.random.default_rng(2).permutation(nt.boundary_loop(F))
    Z = np.random.default_rng(3).standard_normal((len(B), 2)) + 1e3  # far from 0: the shift
    ref = nt_solve._reference_harmonic_map(L, B, Z)
    with monkeypatch.context() as m:
        m.setattr(nt_solve.HarmonicSolver, "_factor_of_L", lambda self, *a: False)
        S = nt.HarmonicSolver(L, B, solver="cvxopt", V=V, ordering="geometric")
        assert S.solver == "cvxopt" and S.ordering == "geometric"
        general = S.solve(Z)
    split = nt_solve._split
    monkeypatch.setattr(nt_solve, "_split", lambda *a: pytest.fail("the general path ran"))
    assert _backends.auto_candidates(len(V) - len(B), True)[0] == "cvxopt"
    for solver in ("auto", "cvxopt"):
        for given, ordering in (({}, "solver"), ({"V": V, "ordering": "geometric"}, "geometric")):
            S = nt.HarmonicSolver(L, B, solver=solver, **given)
            assert S.solver == "cvxopt" and S.symmetric and S.ordering == ordering
            assert (S.ordering_seconds > 0) == (ordering == "geometric")
            Y = S.solve(Z)
            np.testing.assert_array_equal(Y[B], Z)
            for other in (ref, general):
                np.testing.assert_allclose(Y, other, rtol=0, atol=1e-12 * np.abs(Z).max())
    monkeypatch.setattr(nt_solve, "_split", split)
    Lp = sp.csr_array(np.array([[1.0, -1, 0, 0], [-1, 1, 2, 0], [0, 2, 1, -1], [0, 0, -1, 1]]))
    assert nt.HarmonicSolver(Lp, [0, 3]).solver != "cvxopt"  # indefinite: an LU


def test_one_pass_keeps_one_copy_of_the_triangle_and_none_after(monkeypatch):
    """The one-pass path holds one copy of the lower triangle while CHOLMOD
    factors, and none after (the peak memory at 1.15M vertices is then the
    factor's and L's), with or without V: CHOLMOD called directly reads
    _split_lower's arrays in place, and they go once the factor is made;
    through cvxopt.cholmod, which copies them, they go before the
    factorization."""
    import gc
    import weakref

    require("cvxopt")
    V, F = grid_mesh(15, jitter=0.3)
    L = nt.laplacian(nt.cotangent_weights(V, F))
    B = nt.boundary_loop(F)
    split, factor_lower = nt_solve._split_lower, _backends.factor_lower
    made, during, after = [], [], []

    def recording_split(*args):
        lower, L_IB = split(*args)
        made.extend(weakref.ref(a) for a in lower)
        return lower, L_IB

    def checking_factor(M, order=None):
        gc.collect()
        during.append([r() is not None for r in made])
        return factor_lower(M, order)

    monkeypatch.setattr(nt_solve, "_split_lower", recording_split)
    monkeypatch.setattr(_backends, "factor_lower", checking_factor)
    for direct in (True, False):
        if not direct:
            monkeypatch.setattr(_cholmod, "library", lambda: None)
        for given in ({}, {"V": V, "ordering": "geometric"}):
            made.clear()
            S = nt.HarmonicSolver(L, B, solver="cvxopt", **given)
            assert S.ordering == ("geometric" if given else "solver")
            assert isinstance(S._solve, _cholmod.Cholesky) == direct
            gc.collect()
            after.append([r() is not None for r in made])
    assert during == [[True] * 3] * 2 + [[False] * 3] * 2
    assert after == [[False] * 3] * 4


def test_interior_order_is_the_whole_order_without_the_fixed_vertices():
    """_interior_order: the geometric order of all vertices from L's own
    structure, the fixed ones taken out, numbered among the free ones (a
    permutation of them); None where the positions do not separate the
    graph."""
    V, F = grid_mesh(20, jitter=0.3)
    L = sp.csr_array(nt.laplacian(nt.cotangent_weights(V, F)))
    B = nt.boundary_loop(F)
    free = np.ones(len(V), dtype=bool)
    free[B] = False
    I = np.flatnonzero(free)
    order = nt_solve._interior_order(L, V, free)
    np.testing.assert_array_equal(np.sort(order), np.arange(len(I)))
    whole = geometric_ordering(L.indptr, L.indices, V)
    np.testing.assert_array_equal(I[order], [v for v in whole if free[v]])
    flat = np.zeros_like(V)  # all at one point: no plane separates them
    assert nt_solve._interior_order(L, flat, free) is None
    if have_solver("cvxopt"):  # then the one-pass factorization keeps AMD's order
        S = nt.HarmonicSolver(L, B, solver="cvxopt", V=flat, ordering="geometric")
        assert S.solver == "cvxopt" and S.ordering == "solver"
        Z = nt.map_to_circle(V, B)
        np.testing.assert_allclose(S.solve(Z), nt_solve._reference_harmonic_map(L, B, Z),
                                   rtol=0, atol=1e-12)


@pytest.mark.parametrize("mmd_max", [0, 10**9])
def test_superlu_own_orders_match_the_reference(monkeypatch, mmd_max):
    """SuperLU without a given order: COLAMD (mmd_max 0) and minimum degree
    on A + A^T, both against spsolve."""
    monkeypatch.setattr(_backends, "SUPERLU_MMD_MAX", mmd_max)
    V, F = grid_mesh(20, jitter=0.3)
    L = nt.laplacian(nt.cotangent_weights(V, F))
    B = nt.boundary_loop(F)
    Z = nt.map_to_circle(V, B)
    UV = nt.harmonic_map(L, B, Z, solver="superlu", ordering="solver")
    np.testing.assert_allclose(UV, nt_solve._reference_harmonic_map(L, B, Z), rtol=0, atol=1e-12)


# -- complex Hermitian positive definite blocks (LSCM's A_f^H A_f) --

def _hermitian_block(n=40, seed=0):
    """A small sparse Hermitian positive definite matrix B^H B + I (canonical
    CSR), a dense copy, and a complex right-hand side of three columns."""
    rng = np.random.default_rng(seed)
    B = sp.random_array((n, n), density=0.1, rng=rng)
    B = B + 1j * sp.random_array((n, n), density=0.1, rng=rng)
    H = sp.csr_array(B.conj().T @ B + sp.eye_array(n))
    H.sort_indices()
    b = rng.standard_normal((n, 3)) + 1j * rng.standard_normal((n, 3))
    return H, H.toarray(), b


@pytest.mark.parametrize("solver", nt.SOLVERS)
def test_complex_hermitian_factorization_matches_a_dense_solve(solver):
    """Every backend factors a complex Hermitian positive definite block,
    in its own order and in a given one, complex in and complex out (AMG
    through the real form); the probe reads the complex solve."""
    require(solver)
    from nt_toolbox._conditioning import probe_error

    H, D, b = _hermitian_block()
    assert np.abs(D - D.conj().T).max() == 0 and np.abs(D.imag).max() > 0.1
    ref = np.linalg.solve(D, b)
    atol = ATOL[solver] * np.abs(ref).max()
    for order in (None, np.random.default_rng(1).permutation(H.shape[0])):
        solve = _backends.factor(H, solver, spd=True, order=order)
        for k in (0, 1, 3):
            x = solve(b[:, :k])
            assert x.shape == (H.shape[0], k) and x.dtype == np.complex128
            np.testing.assert_allclose(x, ref[:, :k], rtol=0, atol=atol)
        assert probe_error(H, solve) < 1e-8
        # a real right-hand side is a complex one with no imaginary part
        np.testing.assert_allclose(solve(b.real), np.linalg.solve(D, b.real), rtol=0, atol=atol)


def test_complex_blocks_without_complex_arithmetic_go_through_the_real_form(monkeypatch):
    """SuperLU's float32 path has no complex arithmetic: from SINGLE_MIN
    real unknowns (2n for n complex ones) the block is factored in its real
    form [[Re H, -Im H], [Im H, Re H]] with the order [u_0, v_0, u_1, ...],
    and the solve is still complex in and out; below, the complex LU."""
    H, D, b = _hermitian_block()
    n = H.shape[0]
    ref = np.linalg.solve(D, b)
    seen = []
    mixed = _backends._MixedPrecision
    monkeypatch.setattr(_backends, "_MixedPrecision",
                        lambda C: seen.append((C.shape, C.dtype)) or mixed(C))
    order = np.random.default_rng(2).permutation(n)
    x = _backends.factor(H, "superlu", spd=True, order=order)(b)
    assert not seen  # n complex unknowns: 2n < SINGLE_MIN
    np.testing.assert_allclose(x, ref, rtol=0, atol=1e-12 * np.abs(ref).max())
    monkeypatch.setattr(_backends, "SINGLE_MIN", 2 * n)
    x = _backends.factor(H, "superlu", spd=True, order=order)(b)
    assert seen == [((2 * n, 2 * n), np.float64)]
    assert x.dtype == np.complex128
    np.testing.assert_allclose(x, ref, rtol=0, atol=1e-12 * np.abs(ref).max())
    assert _backends._real_order(np.array([2, 0, 1])).tolist() == [2, 5, 0, 3, 1, 4]
    with pytest.raises(ValueError, match=rf"rhs must have shape \({n}, k\)"):
        _backends._complex_solve(lambda r: r, n)(b[:5])


def test_real_form_of_a_hermitian_matrix():
    """Q = [[Re H, -Im H], [Im H, Re H]] acts on [Re z; Im z] as H on z, and
    z^H H z = [u; v]^T Q [u; v]; Q is symmetric, its indices sorted."""
    H, D, b = _hermitian_block(seed=3)
    n = H.shape[0]
    Q = _backends._real_form(H)
    Qd = Q.toarray()
    np.testing.assert_array_equal(Qd, np.block([[D.real, -D.imag], [D.imag, D.real]]))
    assert Q.has_sorted_indices and Q.has_canonical_format and _backends.is_symmetric(Q)
    z = b[:, 0]
    x = np.concatenate([z.real, z.imag])
    Hz = D @ z
    np.testing.assert_allclose(Qd @ x, np.concatenate([Hz.real, Hz.imag]), rtol=1e-14, atol=1e-13)
    assert x @ Qd @ x == pytest.approx((z.conj() @ Hz).real, rel=1e-13)
    assert Q.shape == (2 * n, 2 * n)


def test_complex_blocks_that_are_not_positive_definite():
    """-H: CHOLMOD through cvxopt stops at the first pivot; PARDISO's
    complex Hermitian Cholesky hands over to its complex LU, which solves it."""
    H, D, b = _hermitian_block(seed=4)
    M = sp.csr_array(-H)
    if "cvxopt" in nt.available_solvers():
        with pytest.raises(_backends.NotPositiveDefinite):
            _backends.factor(M, "cvxopt", spd=True)
    if "pardiso" in nt.available_solvers():
        x = _backends.factor(M, "pardiso", spd=True)(b)
        np.testing.assert_allclose(x, np.linalg.solve(-D, b), rtol=0, atol=1e-10)
    x = _backends.factor(M, "superlu", spd=False)(b)
    np.testing.assert_allclose(x, np.linalg.solve(-D, b), rtol=0, atol=1e-10)
