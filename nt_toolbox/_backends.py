"""Sparse backends behind one interface: ``factor(A, solver, ...) -> solve``.

``solve(rhs)`` takes an (n, k) array and returns ``A^-1 rhs``, of ``A``'s
dtype: float64, or complex128 for a complex ``A`` (Hermitian positive
definite for the Cholesky-type backends, as LSCM's ``A_f^H A_f``; see
:func:`factor`). The backends:

``"pardiso"``
    Intel MKL PARDISO (``pypardiso`` finds and loads MKL; called through
    MKL's C interface, see :class:`_Pardiso`): multithreaded supernodal
    Cholesky or LU.
``"cholmod"``
    SuiteSparse CHOLMOD through ``scikit-sparse``: supernodal Cholesky,
    symmetric positive definite blocks only.
``"cvxopt"``
    The same CHOLMOD as bundled in CVXOPT's wheels (no system libraries;
    CVXOPT is GPL-3, hence optional): supernodal Cholesky in AMD's order
    (CVXOPT's CHOLMOD has no METIS) on one thread (its OpenBLAS has none),
    symmetric positive definite blocks only. Its functions are called
    directly (:mod:`._cholmod`: our arrays read in place, all columns of a
    solve in one call, the GIL released), once the library passes that
    module's checks; else through ``cvxopt.cholmod`` (:class:`_CvxoptCholesky`).
``"amg"``
    Conjugate gradients preconditioned by smoothed-aggregation algebraic
    multigrid (``pyamg``) to a relative residual ``tol``; symmetric positive
    definite blocks only, no ordering.
``"superlu"``
    SciPy's SuperLU, always installed: symmetric mode with diagonal pivots
    for symmetric positive definite blocks (in float32, refined to float64
    accuracy, from ``SINGLE_MIN`` unknowns with a given order), a pivoting
    LU otherwise.

Given a fill-reducing ``order`` (a permutation of the unknowns), the direct
backends factor ``A[order][:, order]`` with it instead of their own
ordering. :data:`AUTO` is the one table of what ``solver="auto"`` tries.
"""

import ctypes
import importlib
import os
import threading
import typing
import weakref

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from . import _cholmod
from ._cholmod import NotPositiveDefinite

__all__ = ["SOLVERS", "AUTO", "available_solvers", "auto_candidates", "factor",
           "is_symmetric", "NotPositiveDefinite"]

#: Every backend name accepted by ``solver=``, besides ``"auto"``.
SOLVERS = ("pardiso", "cholmod", "cvxopt", "amg", "superlu")

_MODULES = {"pardiso": "pypardiso", "cholmod": "sksparse.cholmod", "cvxopt": "cvxopt.cholmod",
            "amg": "pyamg"}
PACKAGES = {"pardiso": "pypardiso", "cholmod": "scikit-sparse", "cvxopt": "cvxopt", "amg": "pyamg"}

_INF = float("inf")
#: What ``solver="auto"`` tries, fastest first, by the kind of block, whether
#: a fill-reducing order is given, and the number of unknowns (the first row
#: whose bound is above it). Measured with benchmarks/bench_harmonic.py
#: and bench_vs_libigl.py (benchmarks/README.md): CHOLMOD through cvxopt
#: comes first for positive definite blocks, ahead of PARDISO and of
#: scikit-sparse's CHOLMOD (linked to the system's BLAS), though cvxopt's
#: wheels bundle a single-threaded OpenBLAS. Without an order PARDISO
#: orders by METIS, whose serial analysis costs more than its threads gain
#: on 2 cores (the harmonic map without ``V``, in turns: 1.29 to 1.54 s
#: against 1.67 to 2.14 s at 288k vertices, 6.9 and 9.4 s against 9.3 and
#: 11.3 s at 1.15M). Given the geometric order, cvxopt is ahead up to 1.2M
#: unknowns (the harmonic map given ``V``, in turns: 0.81 to 0.88 s against
#: 1.02 to 1.09 s at 288k; at 1.15M 4.93 and 5.39 s against 5.84 and 4.89 s,
#: and 1.65 GB of peak memory against 1.73 GB; LSCM at 288k 2.35 s for
#: both), and PARDISO's threads take over above. Behind them: small
#: blocks factor in a fraction of a second and PARDISO's thread start-up
#: dominates, so CHOLMOD and SuperLU come first; without a given order,
#: SuperLU's own (COLAMD) falls behind PARDISO's METIS from about 10,000
#: unknowns; large blocks go to PARDISO; AMG-CG beats SuperLU's own ordering
#: on huge blocks, and SuperLU with a given order until its fill passes 3 GB.
AUTO = (
    # positive definite, ordered, below n: backends
    (False, None, 100_000, ("superlu", "pardiso")),
    (False, None, _INF, ("pardiso", "superlu")),
    (True, False, 10_000, ("cvxopt", "cholmod", "superlu", "pardiso")),
    (True, False, 100_000, ("cvxopt", "cholmod", "pardiso", "superlu")),
    (True, False, 250_000, ("cvxopt", "pardiso", "cholmod", "superlu")),
    (True, False, _INF, ("cvxopt", "pardiso", "cholmod", "amg", "superlu")),
    (True, True, 50_000, ("cvxopt", "cholmod", "superlu", "pardiso")),
    (True, True, 1_200_000, ("cvxopt", "pardiso", "cholmod", "superlu")),
    (True, True, _INF, ("pardiso", "cvxopt", "cholmod", "amg", "superlu")),
)
#: From this many unknowns, SuperLU with a given order factors in float32
#: and refines (:class:`_MixedPrecision`): faster, a third less memory.
SINGLE_MIN = 250_000


#: Below this many unknowns, SuperLU orders a symmetric positive definite
#: block by minimum degree on A + A^T (less fill than COLAMD there: 222k
#: against 273k entries at 4,429 unknowns); above, by COLAMD, as the minimum
#: degree's own cost grows faster (0.58 s against 0.19 s at 17,849).
SUPERLU_MMD_MAX = 5_000


def auto_candidates(n, spd, ordered=False):
    """The backends of :data:`AUTO` for ``n`` unknowns, best first."""
    for row_spd, row_ordered, below, candidates in AUTO:
        if row_spd == spd and (row_ordered is None or row_ordered == ordered) and n < below:
            return candidates
    raise AssertionError("AUTO covers every case")  # pragma: no cover


_FOUND = {"superlu": spla}


def module(name):
    """The Python module of backend ``name``, or None when it is not installed
    (looked up once: a failed import searches the file system each time)."""
    if name not in _FOUND:
        try:
            _FOUND[name] = importlib.import_module(_MODULES[name])
        except (ImportError, OSError):  # pypardiso raises OSError without MKL
            _FOUND[name] = None
    return _FOUND[name]


def available_solvers():
    """Names of the installed solver backends.

    Returns
    -------
    names : tuple of str
        The installed subset of :data:`SOLVERS`, in that order; always
        contains ``"superlu"``.

    Examples
    --------
    >>> import nt_toolbox as nt
    >>> "superlu" in nt.available_solvers()
    True
    """
    return tuple(s for s in SOLVERS if module(s) is not None)


class Singular(Exception):
    """The backend found the matrix exactly singular (its message says how)."""


def factor(A, solver, *, spd, order=None, tol=1e-10, maxiter=None):
    """Factor the square CSR matrix ``A`` (canonical) with backend ``solver``.

    Parameters
    ----------
    A : (n, n) CSR matrix, float64 or complex128
        Sorted indices; symmetric (Hermitian when complex) when ``spd``.
    solver : str
        One of :data:`SOLVERS` (installed).
    spd : bool
        Whether ``A`` may be symmetric (Hermitian) positive definite: a
        Cholesky-type factorization then (PARDISO falls back to its LU when
        it is not).
    order : (n,) int array, optional
        Fill-reducing order for the direct backends (ignored by ``"amg"``
        and by SuperLU's pivoting LU).
    tol, maxiter : float, int
        Conjugate gradients' relative residual and iteration bound
        (``"amg"`` only).

    Returns
    -------
    solve : callable
        ``solve(rhs)`` for an (n, k) array, k >= 0, of ``A``'s dtype.

    Raises
    ------
    NotPositiveDefinite
        CHOLMOD (``"cholmod"`` or ``"cvxopt"``) met a non-positive pivot.
    Singular
        The factorization is exactly singular.

    Notes
    -----
    A complex ``A`` is factored as it is by both CHOLMODs, SuperLU and
    PARDISO (complex Hermitian ``mtype`` 4, complex LU 13): a complex
    Cholesky of n unknowns takes about half the flops and memory of the
    real one of 2n. AMG, and SuperLU's float32 path (from
    :data:`SINGLE_MIN` real unknowns), have no complex arithmetic: they
    factor the real form ``[[Re A, -Im A], [Im A, Re A]]`` of ``A``
    (:func:`_real_form`, symmetric positive definite when ``A`` is
    Hermitian positive definite), and the solve goes through it, complex in
    and complex out.
    """
    if A.dtype.kind == "c" and (
            solver == "amg"
            or (solver == "superlu" and order is not None and 2 * A.shape[0] >= SINGLE_MIN)):
        real = factor(_real_form(A), solver, spd=spd, order=_real_order(order), tol=tol,
                      maxiter=maxiter)
        return _complex_solve(real, A.shape[0])
    if solver == "amg":
        return _factor_amg(A, tol, maxiter or max(1000, 10 * int(np.sqrt(A.shape[0]))))
    if solver == "cholmod":
        return _factor_cholmod(A, order)
    if solver == "cvxopt":
        return _factor_cvxopt(A, order)
    if solver == "pardiso":
        try:
            return _factor_pardiso(A, spd, order).solve
        except NotPositiveDefinite:
            pass  # the failed Cholesky is freed before the LU
        return _factor_pardiso(A, False, order).solve
    return _factor_superlu(A, spd, order, single=order is not None and A.shape[0] >= SINGLE_MIN)


def lower_matrix(values, rows, colptr, n):
    """The real symmetric (or complex Hermitian) (n, n) matrix whose lower
    triangle, diagonal included, is given by its compressed columns, as
    :func:`factor_lower` takes it: column ``j`` has the values
    ``values[colptr[j]:colptr[j + 1]]`` in the rows
    ``rows[colptr[j]:colptr[j + 1]]``, ascending, none repeated, all
    ``>= j`` (int64 indices). The caller that has the triangle skips the
    CSR matrix. Where CHOLMOD is called directly (:mod:`._cholmod`), the
    arrays themselves (checked), which CHOLMOD reads in place; else cvxopt's
    copy (a ``cvxopt.spmatrix``), and the caller can drop its arrays before
    the factorization (at 1.15M unknowns they are 83 MB)."""
    if _cholmod.library() is None:
        return _cvxopt_sparse(values, rows, colptr, n)
    return _LowerColumns(*_checked_columns(values, rows, colptr, n), n)


class _LowerColumns(typing.NamedTuple):
    """The checked compressed columns of :func:`lower_matrix`."""

    values: np.ndarray
    rows: np.ndarray
    colptr: np.ndarray
    n: int


def factor_lower(M, order=None):
    """cvxopt's CHOLMOD (``"cvxopt"``) of the matrix ``M`` of
    :func:`lower_matrix`, in the fill-reducing ``order`` (a permutation of
    the unknowns) or AMD's. Returns ``solve`` as :func:`factor` does; raises
    :class:`NotPositiveDefinite` as it does."""
    if isinstance(M, _LowerColumns):
        return _cholmod.Cholesky(*M, order)
    return _CvxoptCholesky.of_matrix(M, order)


def _factor_cvxopt(A, order=None):
    """CHOLMOD as cvxopt bundles it, of a symmetric (Hermitian) CSR ``A``:
    called directly (:class:`._cholmod.Cholesky`) where its library passes
    :func:`._cholmod.library`'s checks, else through ``cvxopt.cholmod``
    (:class:`_CvxoptCholesky`, the reference)."""
    if _cholmod.library() is None:
        return _CvxoptCholesky(A, order)
    return _cholmod.Cholesky(*_lower_arrays(A), A.shape[0], order)


def _real_form(H):
    """The real matrix ``[[Re H, -Im H], [Im H, Re H]]`` of a complex (m, m)
    CSR matrix with sorted indices, as CSR with sorted indices: each row of
    ``H`` gives a row of the top half, its columns then the same plus
    ``m``, and one of the bottom half (no sort needed).

    With ``z = u + i v``, ``H z = b`` is ``Q [u; v] = [Re b; Im b]`` for
    this ``Q``, and ``z^H H z = [u; v]^T Q [u; v]`` for a Hermitian ``H``.
    """
    m = H.shape[0]
    p, j, h = H.indptr, H.indices, H.data
    nnz = len(j)
    count = np.diff(p)
    row = np.repeat(np.arange(m), count)
    first = 2 * p[:-1][row] + (np.arange(nnz) - p[:-1][row])  # Re part's place in the top row
    second = first + count[row]  # -Im part's place
    indices = np.empty(4 * nnz, dtype=j.dtype)
    data = np.empty(4 * nnz)
    indices[first], indices[second] = j, j + m
    indices[2 * nnz + first], indices[2 * nnz + second] = j, j + m
    data[first], data[second] = h.real, -h.imag
    data[2 * nnz + first], data[2 * nnz + second] = h.imag, h.real
    indptr = np.concatenate([2 * p[:-1], 2 * nnz + 2 * p])
    Q = sp.csr_array((data, indices, indptr), shape=(2 * m, 2 * m))
    Q.has_sorted_indices = True
    return Q


def _real_order(order):
    """An order of the real form's unknowns ``[u; v]`` from one of the
    complex ``z = u + i v``: ``u_i`` and ``v_i`` one after the other, so that
    the real form's factor is the complex one's with 2 x 2 blocks."""
    return None if order is None else np.column_stack([order, order + len(order)]).ravel()


def _complex_solve(solve, n):
    """The solve of a complex (n, n) matrix from ``solve``, its real form's
    (:func:`_real_form`): ``[Re x; Im x] = Q^-1 [Re b; Im b]``."""
    def complex_solve(rhs):
        rhs = np.asarray(rhs)
        if rhs.ndim != 2 or rhs.shape[0] != n:
            raise ValueError(f"rhs must have shape ({n}, k); got {rhs.shape}")
        x = np.asarray(solve(np.concatenate([rhs.real, rhs.imag])))
        return x[:n] + 1j * x[n:]

    return complex_solve


def is_symmetric(A, rtol=1e-12):
    """Whether the CSR matrix ``A`` equals its transpose, entry by entry, to
    ``rtol`` times the larger of ``|a_ij|`` and ``|a_ji|`` (entry by entry,
    so that small weights beside large ones are judged at their own scale).

    With sorted indices and the same pattern as its transpose (every mesh
    Laplacian), the two CSR structures are compared array to array, in
    place, without forming ``A - A.T``; patterns that differ (an explicit
    zero on one side) go through ``A - A.T``.
    """
    if A.format == "csr" and A.has_canonical_format:
        T = A.tocsc()  # its arrays: the transpose in CSR (new arrays), indices sorted
        if np.array_equal(A.indptr, T.indptr) and np.array_equal(A.indices, T.indices):
            if not A.nnz:
                return True
            if np.array_equal(A.data, T.data):  # exactly (the package's Laplacians)
                return True
            bound = np.maximum(np.abs(A.data), np.abs(T.data))
            bound *= rtol
            d = np.subtract(T.data, A.data, out=T.data)
            np.abs(d, out=d)
            return bool(np.all(d <= bound))
    D = A - A.T
    if D.nnz == 0:
        return True
    bound = abs(A).maximum(abs(A.T)) * rtol
    return float((abs(D) - bound).max()) <= 0.0


def _permuted(A, order):
    """``A[order][:, order]`` of a CSR matrix with a symmetric pattern, as CSR."""
    inv = np.empty_like(order)
    inv[order] = np.arange(len(order))
    P = A[order]
    P.indices = inv[P.indices].astype(P.indices.dtype)
    P.has_sorted_indices = False
    P.sort_indices()
    return P


def _reordered(solve, order):
    """``solve`` for ``A[order][:, order]``, turned into a solve for ``A``."""
    def unpermuted(rhs):
        x = np.asarray(solve(np.asfortranarray(rhs[order])))  # of the factor's dtype
        out = np.empty(rhs.shape, dtype=x.dtype)
        out[order] = x.reshape(rhs.shape)
        return out

    return unpermuted


def _splu_spd(C, dtype=None):
    """SuperLU of a symmetric (Hermitian) positive definite CSC block, in
    its given order (in ``dtype`` when given)."""
    if dtype is not None:
        C = C.astype(dtype, copy=False)
    return spla.splu(C, permc_spec="NATURAL",
                     diag_pivot_thresh=0.0, options={"SymmetricMode": True})


class _MixedPrecision:
    """Solve with a float32 LU, refined to float64 accuracy.

    Each step solves for the float64 residual with the float32 factors; the
    error shrinks by about cond(A) * 6e-8 per step. The solve stops when the normwise backward error
    ``|b - A x| / (|A| |x| + |b|)`` (max norms) is below 1e-14, as a float64
    factorization's would be. If the steps stop gaining first (too
    ill-conditioned for float32), the block is factored again in float64
    and that factorization serves from then on.
    """

    steps = 10

    def __init__(self, C):
        self.C = C
        self.norm = float(abs(C).sum(axis=0).max()) if C.nnz else 0.0  # symmetric: = inf-norm
        # float32 holds magnitudes from 1e-38 to 3e38 only: the factored
        # block (when its entries are far from 1) and each right-hand side
        # are scaled by powers of two (exact) to a largest entry in [0.5, 1).
        top = max(float(C.data.max()), -float(C.data.min())) if C.nnz else 1.0
        self.scale = 0 if 2.0**-64 < top < 2.0**64 else int(np.frexp(top)[1])
        if self.scale:
            C = sp.csc_matrix((np.ldexp(C.data, -self.scale), C.indices, C.indptr), shape=C.shape)
        self.lu32 = _splu_spd(C, np.float32)
        self.lu64 = None
        # solves from several threads take turns: the switch to float64
        # replaces the factors one of them may be using
        self._lock = threading.Lock()

    def __call__(self, rhs):
        with self._lock:
            return self._call(rhs)

    def _call(self, rhs):
        if rhs.size == 0:
            return np.zeros(rhs.shape)
        if self.lu64 is not None:
            return self._solve64(rhs)
        x = self._solve32(rhs)
        last = np.inf
        for _ in range(self.steps):
            r = rhs - self.C @ x
            # the worst column's backward error (a small column is not
            # judged by the scale of a large one)
            err = float(np.max(np.abs(r).max(axis=0) / np.maximum(
                self.norm * np.abs(x).max(axis=0) + np.abs(rhs).max(axis=0), 1e-300)))
            if err <= 1e-14 or not np.isfinite(err):
                break
            if err > 0.5 * last:  # no longer converging
                self.lu32 = None
                return self._solve64(rhs)
            last = err
            x += self._solve32(r)
        return x

    def _solve32(self, rhs):
        """``C^-1 rhs`` with the float32 factors of ``C / 2**scale``, each
        column scaled to a largest entry in [0.5, 1) (NaN and inf pass
        through, for the caller's check)."""
        e = np.frexp(np.abs(rhs).max(axis=0, initial=0.0))[1]
        y = self.lu32.solve(np.ldexp(rhs, -e).astype(np.float32))
        return np.ldexp(y.astype(np.float64), e - self.scale)

    def _solve64(self, rhs):
        if self.lu64 is None:
            self.lu64 = _splu_spd(self.C)
        return self.lu64.solve(rhs)


def _transposed_csc(A):
    """The CSC matrix whose arrays are those of the CSR ``A``: ``A^T``, which
    is ``A`` when symmetric; for a Hermitian ``A``, ``conj(A)``, hence the
    conjugated values (a copy of the values only)."""
    data = A.data.conj() if A.dtype.kind == "c" else A.data
    return sp.csc_matrix((data, A.indices, A.indptr), shape=A.shape)


def _factor_superlu(A, spd, order=None, single=False):
    """SuperLU: with ``order``, a symmetric-mode LU in that order (in float32
    and refined when ``single``); without, its own order (minimum degree or
    COLAMD, see :data:`SUPERLU_MMD_MAX`; COLAMD for the pivoting LU)."""
    try:
        if spd and order is not None:
            C = _transposed_csc(_permuted(A, order))
            if single:
                try:
                    return _reordered(_MixedPrecision(C), order)
                except RuntimeError:  # a zero pivot in float32: try float64
                    pass
            return _reordered(_splu_spd(C).solve, order)
        if spd:
            lu = spla.splu(
                _transposed_csc(A),
                permc_spec="MMD_AT_PLUS_A" if A.shape[0] < SUPERLU_MMD_MAX else "COLAMD",
                diag_pivot_thresh=0.0,
                options={"SymmetricMode": True},
            )
        else:
            lu = spla.splu(A.tocsc(), permc_spec="COLAMD")
    except RuntimeError as exc:  # "Factor is exactly singular"
        raise Singular(str(exc)) from None
    return lu.solve


def _factor_cholmod(A, order=None):
    cholmod = module("cholmod")
    # (scikit-sparse factors complex Hermitian matrices as they are, and
    # returns a complex D, real in exact arithmetic)
    if order is not None:
        P = _transposed_csc(_permuted(A, order))
        try:
            factor = cholmod.cholesky(P, ordering_method="natural")
        except cholmod.CholmodNotPositiveDefiniteError:
            raise NotPositiveDefinite from None
        if not (np.real(factor.D()).min() > 0):
            raise NotPositiveDefinite
        return _reordered(factor, order)
    A = A.tocsc()
    try:
        try:
            # METIS nested dissection: less fill than CHOLMOD's default on meshes
            factor = cholmod.cholesky(A, ordering_method="metis")
        except cholmod.CholmodError as exc:  # SuiteSparse built without METIS
            if isinstance(exc, cholmod.CholmodNotPositiveDefiniteError):
                raise
            factor = cholmod.cholesky(A)
    except cholmod.CholmodNotPositiveDefiniteError:
        raise NotPositiveDefinite from None
    if not (np.real(factor.D()).min() > 0):
        raise NotPositiveDefinite
    return factor


# cvxopt's CHOLMOD keeps one static ``cholmod_common`` for the process and
# reads the dictionary ``cvxopt.cholmod.options`` into it at every call:
# each call goes through :func:`_cvxopt_call`, under this lock, so that
# threads neither see nor change one another's settings.
_CVXOPT_LOCK = threading.Lock()


def _cvxopt_call(options, f, *args, **kwargs):
    """``f(*args, **kwargs)`` with ``cvxopt.cholmod.options`` set to
    ``options``, the caller's own options put back after."""
    current = module("cvxopt").options
    with _CVXOPT_LOCK:
        saved = dict(current)
        current.clear()
        current.update(options)
        try:
            return f(*args, **kwargs)
        finally:
            current.clear()
            current.update(saved)


def _cvxopt_sparse_of_triplets(values, rows, colptr, n):
    """The (n, n) ``cvxopt.spmatrix`` of these compressed columns (see
    :func:`factor_lower`), through its public constructor from triplets
    ``(values, rows, columns)``: the plain reference of
    :func:`_cvxopt_sparse`. The constructor looks for a repeat of each entry
    in its column, and sorts each column (the columns given have neither to
    do)."""
    from cvxopt import matrix, spmatrix

    cols = np.repeat(np.arange(n, dtype=np.int64), np.diff(colptr))
    # The triplets go in as cvxopt matrices (each one copy, through the
    # buffer protocol): NumPy arrays passed as they are take spmatrix's
    # slower generic sequence path.
    return spmatrix(matrix(values), matrix(rows), matrix(cols), (n, n),
                    "z" if values.dtype.kind == "c" else "d")


class _CCS(ctypes.Structure):
    """cvxopt.h's ``ccs``, the compressed columns of an ``spmatrix`` (which
    is ``PyObject_HEAD`` and a pointer to them)."""

    _fields_ = [("values", ctypes.c_void_p), ("colptr", ctypes.c_void_p),
                ("rowind", ctypes.c_void_p), ("nrows", ctypes.c_ssize_t),
                ("ncols", ctypes.c_ssize_t), ("id", ctypes.c_int)]


_SPMATRIX_NEW = []  # cvxopt's C function SpMatrix_New, or None: see _cvxopt_sparse


def _ccs_of(M):
    """The ``ccs`` of a ``cvxopt.spmatrix`` ``M``: an object of
    ``PyObject_HEAD`` and a pointer to its ``ccs``, at ``id(M)`` (CPython)."""
    return _CCS.from_address(ctypes.c_void_p.from_address(id(M) + object.__basicsize__).value)


def _filled(new, values, rows, colptr, shape, id_):
    """A new ``spmatrix`` from ``SpMatrix_New`` (``new``), its arrays
    ``colptr``, ``rowind`` and ``values`` copied from these (intp, intp, and
    float64 for ``id_`` 1, complex128 for 2: cvxopt.h's DOUBLE, COMPLEX)."""
    M = new(shape[0], shape[1], len(rows), id_)
    ccs = _ccs_of(M)
    ctypes.memmove(ccs.colptr, colptr.ctypes.data, colptr.nbytes)
    ctypes.memmove(ccs.rowind, rows.ctypes.data, rows.nbytes)
    ctypes.memmove(ccs.values, values.ctypes.data, values.nbytes)
    return M


def _spmatrix_new():
    """cvxopt's ``SpMatrix_New(nrows, ncols, nnz, id)`` from its C API (the
    capsule ``cvxopt.base._C_API`` of cvxopt.h), once; None when there is
    no such capsule, or when an ``spmatrix`` does not have cvxopt.h's layout:
    one made by the public constructor is read first (through pointers to
    arrays of four entries each, safe to read whichever the pointers are),
    then one made and filled here must read back as that one. The table of
    the C API is cvxopt.h's of the 1.x releases (unchanged since 1.1):
    another major version takes the public constructor, since a function
    called at the wrong place in a changed table could not be caught."""
    if not _SPMATRIX_NEW:
        _SPMATRIX_NEW.append(None)
        try:
            import cvxopt
            from cvxopt import matrix, spmatrix

            if str(cvxopt.__version__).split(".")[0] != "1":
                return None

            capsule = importlib.import_module("cvxopt.base")._C_API
            pointer = ctypes.PYFUNCTYPE(ctypes.c_void_p, ctypes.py_object, ctypes.c_char_p)(
                ("PyCapsule_GetPointer", ctypes.pythonapi))(capsule, b"base_API")
            new = ctypes.PYFUNCTYPE(ctypes.py_object, ctypes.c_ssize_t, ctypes.c_ssize_t,
                                    ctypes.c_ssize_t, ctypes.c_int)(
                (ctypes.c_void_p * 8).from_address(pointer)[4])
        except (AttributeError, ValueError, TypeError, ImportError):  # not this C API
            return None
        if spmatrix.__basicsize__ != object.__basicsize__ + ctypes.sizeof(ctypes.c_void_p):
            return None
        # a (4, 3) matrix of 4 entries: every array has 4 entries
        colptr, rows = np.array([0, 2, 3, 4]), np.array([0, 2, 1, 3])
        values = np.array([4.0, -1, 3, 2])
        made = spmatrix(matrix(values), matrix(rows), matrix(np.array([0, 0, 1, 2])), (4, 3))
        ccs = _ccs_of(made)
        if (ccs.nrows, ccs.ncols, ccs.id) != (4, 3, 1):
            return None
        for address, want in ((ccs.colptr, colptr), (ccs.rowind, rows), (ccs.values, values)):
            got = (ctypes.c_double if want.dtype.kind == "f" else ctypes.c_ssize_t) * 4
            if not np.array_equal(np.ctypeslib.as_array(got.from_address(address)), want):
                return None
        ours = _filled(new, values, rows.astype(np.intp), colptr.astype(np.intp), (4, 3), 1)
        if ours.size != made.size or ours.typecode != made.typecode or not all(
                np.array_equal(np.array(a), np.array(b)) for a, b in zip(ours.CCS, made.CCS)):
            return None
        _SPMATRIX_NEW[0] = new
    return _SPMATRIX_NEW[0]


def _checked_columns(values, rows, colptr, n):
    """``(values, rows, colptr)`` as :func:`._cholmod.compressed_columns`
    checks and converts them (what CHOLMOD or cvxopt would read past the
    ends of the arrays or out of range), and with rows ascending in each
    column (cvxopt.h says rows out of order may crash it)."""
    values, rows, colptr = _cholmod.compressed_columns(values, rows, colptr, n)
    nnz = len(rows)
    ascending = rows[1:] > rows[:-1]
    starts = colptr[1:-1]
    ascending[starts[(starts > 0) & (starts < nnz)] - 1] = True  # a column's first row
    if not ascending.all():
        raise ValueError(f"not the compressed columns of an ({n}, {n}) matrix: rows "
                         "must ascend in each column")
    return values, rows, colptr


def _cvxopt_sparse(values, rows, colptr, n):
    """The (n, n) ``cvxopt.spmatrix`` of these compressed columns (see
    :func:`lower_matrix`), allocated by cvxopt's C API and the three arrays
    copied in, as a C extension built on cvxopt.h makes one: the columns are
    already what cvxopt's constructor would sort and merge them into (see
    :func:`_cvxopt_sparse_of_triplets`, the reference, which serves where
    the C API is not found, see :func:`_spmatrix_new`, and for no
    entries)."""
    new = _spmatrix_new()
    if new is None or len(rows) == 0:
        return _cvxopt_sparse_of_triplets(values, rows, colptr, n)
    values, rows, colptr = _checked_columns(values, rows, colptr, n)
    return _filled(new, values, rows.astype(np.intp, copy=False),
                   colptr.astype(np.intp, copy=False), (n, n),
                   2 if values.dtype.kind == "c" else 1)


def _lower_arrays(A):
    """The compressed columns ``(values, rows, colptr)`` of the lower
    triangle of a symmetric (or Hermitian) CSR ``A`` (see
    :func:`lower_matrix`).

    A symmetric canonical CSR's upper triangle, (row i, column j >= i), is
    its lower one with the indices swapped: column i, rows j >= i (and the
    values conjugated when Hermitian: a_ji = conj(a_ij)), ascending.
    """
    n = A.shape[0]
    if not A.has_canonical_format:  # (a product A^H A has unsorted rows)
        A = sp.csr_array(A, copy=True)
        A.sum_duplicates()  # sorts them too
    rows = np.repeat(np.arange(n, dtype=A.indices.dtype), np.diff(A.indptr))
    keep = np.flatnonzero(A.indices >= rows)
    values = A.data.take(keep)
    if A.dtype.kind == "c":
        np.conjugate(values, out=values)
    colptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(np.bincount(rows.take(keep), minlength=n), out=colptr[1:])
    return values, A.indices.take(keep).astype(np.int64), colptr


def _lower_of_csr(A):
    """cvxopt's matrix of the lower triangle of a symmetric (or Hermitian)
    CSR ``A``, its temporaries gone on return, before the factorization."""
    return _cvxopt_sparse(*_lower_arrays(A), A.shape[0])


class _CvxoptCholesky:
    """A CHOLMOD factorization through ``cvxopt.cholmod``: ``P A P^T = L L^T``
    (the reference of :class:`._cholmod.Cholesky`, and the path where that
    one's checks fail).

    Supernodal LL^T (``options['supernodal'] = 2``), which stops at a
    non-positive pivot (ArithmeticError): the simplicial LDL^T that CHOLMOD
    picks for blocks of a few hundred unknowns accepts a negative ``D``.
    ``P``: the given ``order`` alone (``nmethods = 1``: by default CHOLMOD
    also runs AMD and keeps the order of less fill, which costs more than
    it saves) or AMD's. CHOLMOD reads one triangle: the lower one is passed,
    in compressed columns (:func:`_cvxopt_sparse`). A complex Hermitian ``A`` is
    factored as it is (typecode ``'z'``, ``P A P^T = L L^H``).
    """

    def __init__(self, A, order=None):
        self._factor_matrix(_lower_of_csr(A), order)

    @classmethod
    def of_matrix(cls, M, order=None):
        """The factorization of the lower triangle ``M`` of a symmetric real
        or Hermitian matrix, a ``cvxopt.spmatrix`` (:func:`lower_matrix`),
        in ``order`` or AMD's."""
        self = cls.__new__(cls)
        self._factor_matrix(M, order)
        return self

    def _factor_matrix(self, M, order):
        cholmod = module("cvxopt")
        from cvxopt import matrix

        self.n = M.size[0]
        self.dtype = np.complex128 if M.typecode == "z" else np.float64
        self._solve, self._matrix = cholmod.solve, matrix
        options, given = {"supernodal": 2}, {}
        if order is not None:
            options["nmethods"] = 1
            given["p"] = matrix(np.asarray(order, dtype=np.int64))
        try:
            self._factor = _cvxopt_call(options, cholmod.symbolic, M, uplo="L", **given)
            _cvxopt_call(options, cholmod.numeric, M, self._factor)
        except ArithmeticError:  # a non-positive pivot (its column is the argument)
            raise NotPositiveDefinite from None

    def __call__(self, rhs):
        """``A^-1 rhs`` for an (n, k) array, all columns in one call."""
        rhs = np.asarray(rhs, dtype=self.dtype)
        if rhs.ndim != 2 or rhs.shape[0] != self.n:
            raise ValueError(f"rhs must have shape ({self.n}, k); got {rhs.shape}")
        if rhs.shape[1] == 0:
            return np.empty(rhs.shape, dtype=self.dtype)
        X = self._matrix(rhs)  # a copy, in column order, which CHOLMOD overwrites
        _cvxopt_call({}, self._solve, self._factor, X)
        return np.array(X)


_MKL_RT = []  # path of MKL's runtime library, once pypardiso has found it


def _upper(A):
    """The upper triangle of a CSR matrix (diagonal included), as CSR.

    One mask over the entries of a canonical ``A`` (``sp.triu`` goes
    through COO); the same arrays as ``sp.triu``.
    """
    if A.format != "csr" or not A.has_canonical_format:
        return sp.csr_array(sp.triu(A, format="csr"))
    n = A.shape[0]
    rows = np.repeat(np.arange(n, dtype=A.indices.dtype), np.diff(A.indptr))
    keep = A.indices >= rows
    indptr = np.zeros(n + 1, dtype=A.indptr.dtype)
    np.cumsum(np.bincount(rows[keep], minlength=n), out=indptr[1:])
    M = sp.csr_array((A.data[keep], A.indices[keep], indptr), shape=A.shape)
    M.has_sorted_indices = True
    return M


def _pardiso_solver(mtype):
    """A new ``PyPardisoSolver``, without its search for MKL after the first.

    Without ``PYPARDISO_MKL_RT``, every ``PyPardisoSolver()`` walks the whole
    of ``sys.prefix`` for ``libmkl_rt`` (tenths of a second): the path found
    first is reused through that documented variable, set only while
    constructing.
    """
    pypardiso = module("pardiso")
    if not _MKL_RT:  # where pip's mkl wheel puts it, before pypardiso's deep search
        import glob
        import sys

        _MKL_RT[:] = sorted(glob.glob(os.path.join(sys.prefix, "lib", "libmkl_rt.so*")))[:1]
    if not _MKL_RT or "PYPARDISO_MKL_RT" in os.environ:
        ps = pypardiso.PyPardisoSolver(mtype=mtype)
        name = getattr(ps.libmkl, "_name", None)
        if name and os.path.exists(name):
            _MKL_RT[:] = [name]
        return ps
    os.environ["PYPARDISO_MKL_RT"] = _MKL_RT[0]
    try:
        return pypardiso.PyPardisoSolver(mtype=mtype)
    finally:
        del os.environ["PYPARDISO_MKL_RT"]


def _pardiso_function():
    """MKL's ``pardiso`` C function, from the library pypardiso loads."""
    if not _PARDISO_FN:
        fn = _pardiso_solver(11).libmkl.pardiso
        i32 = ctypes.POINTER(ctypes.c_int32)
        fn.argtypes = [ctypes.POINTER(ctypes.c_int64)] + [i32] * 5 + [ctypes.c_void_p] \
            + [i32] * 6 + [ctypes.c_void_p] * 2 + [i32]
        fn.restype = None
        _PARDISO_FN.append(fn)
    return _PARDISO_FN[0]


_PARDISO_FN = []


def _pardiso_release(fn, pt, mtype, iparm, keep):
    """PARDISO's phase -1: free all the memory of the factorization ``pt``."""
    _pardiso_call(fn, pt, mtype, -1, iparm, *keep)


def _pardiso_call(fn, pt, mtype, phase, iparm, data, ia, ja, perm, b, x):
    i32 = ctypes.c_int32
    error = i32(0)
    nrhs = 1 if b.ndim == 1 else b.shape[1]
    fn(pt.ctypes.data_as(ctypes.POINTER(ctypes.c_int64)), ctypes.byref(i32(1)),
       ctypes.byref(i32(1)), ctypes.byref(i32(mtype)), ctypes.byref(i32(phase)),
       ctypes.byref(i32(len(ia) - 1)), data.ctypes.data, ia.ctypes.data_as(ctypes.POINTER(i32)),
       ja.ctypes.data_as(ctypes.POINTER(i32)), perm.ctypes.data_as(ctypes.POINTER(i32)),
       ctypes.byref(i32(nrhs)), iparm.ctypes.data_as(ctypes.POINTER(i32)),
       ctypes.byref(i32(0)), b.ctypes.data, x.ctypes.data, ctypes.byref(error))
    return error.value


class _Pardiso:
    """A PARDISO factorization, called through MKL's C interface.

    pypardiso finds and loads MKL, but its public ``solve(A, b)`` hashes and
    compares the matrix with the one it factored and converts both index
    arrays to 1-based int32 on every call, which makes a re-solve (the
    tour's slider) 2 to 6 times slower at 72k vertices
    (benchmarks/bench_pardiso.py). Here the 1-based arrays are made once
    (the factorization keeps them) and every solve is phase 33 alone. The
    memory of the factorization is freed with the object. Solves from
    several threads take turns: PARDISO's handle is not safe to share.
    A factorization cannot be copied or pickled.

    ``M``: the upper triangle (``mtype`` 2, real symmetric positive
    definite; 4, complex Hermitian positive definite) or the whole matrix
    (11, real general LU; 13, complex general LU), canonical CSR.
    """

    def __init__(self, M, mtype, order=None):
        fn = _pardiso_function()
        # PARDISO's handle, 64 pointers (MKL's wheels are 64-bit): zeros
        # before the first phase
        pt = np.zeros(64, dtype=np.int64)
        iparm = np.zeros(64, dtype=np.int32)
        # User-set parameters (iparm(1) = 1): MKL's defaults for the matrix
        # type, except iparm(8) = 0: no iterative refinement on every solve
        # (needed only when pivots are perturbed, which MKL then still does).
        # iparm(24) stays 0: its two-level factorization crashes once
        # SuiteSparse's CHOLMOD is loaded in the process.
        spd = mtype in (2, 4)
        settings = {1: 1, 2: 2, 8: 0, 10: 8 if spd else 13, 11: 0 if spd else 1,
                    13: 0 if spd else 1}
        perm = np.zeros(0, dtype=np.int32)
        if order is not None:  # iparm(5) = 1: use this fill-reducing order
            settings[5] = 1
            perm = (order + 1).astype(np.int32)
        for key, value in settings.items():
            iparm[key - 1] = value
        self.dtype = np.complex128 if mtype in (4, 13) else np.float64
        data = np.ascontiguousarray(M.data, dtype=self.dtype)
        ia = (M.indptr + 1).astype(np.int32)
        ja = (M.indices + 1).astype(np.int32)
        self.n = M.shape[0]
        self._args = (fn, pt, mtype, iparm, (data, ia, ja, perm))
        self._lock = threading.Lock()
        b = np.zeros(1)  # no right-hand side in phase 12
        error = _pardiso_call(fn, pt, mtype, 12, iparm, data, ia, ja, perm, b, np.zeros(1))
        self._release = weakref.finalize(self, _pardiso_release, fn, pt, mtype, iparm,
                                         (data, ia, ja, perm, b, b))
        if error == -4 and spd:  # zero or negative pivot
            raise NotPositiveDefinite
        if error:
            raise Singular(f"PARDISO error {error}")

    def solve(self, rhs):
        """``A^-1 rhs`` for an (n, k) array (any k, 0 included)."""
        rhs = np.asarray(rhs, dtype=self.dtype)
        if rhs.ndim != 2 or rhs.shape[0] != self.n:  # MKL would read past the end
            raise ValueError(
                f"rhs must have shape ({self.n}, k); got {rhs.shape}"
            )
        if rhs.shape[1] == 0:
            return np.empty(rhs.shape, dtype=self.dtype)
        if rhs.shape[1] > 2:
            return self._solve(np.asfortranarray(rhs))
        # one or two columns: one at a time, PARDISO's multi-column solve is
        # slower for so few (benchmarks/README.md)
        out = np.empty(rhs.shape, dtype=self.dtype, order="F")
        for c in range(rhs.shape[1]):
            out[:, c] = self._solve(np.ascontiguousarray(rhs[:, c]))
        return out

    def __reduce__(self):
        raise TypeError(
            "a PARDISO factorization cannot be copied or pickled (it lives in "
            "MKL's memory): make a new HarmonicSolver"
        )

    def _solve(self, b):
        fn, pt, mtype, iparm, (data, ia, ja, perm) = self._args
        x = np.empty_like(b, order="F")
        with self._lock:
            error = _pardiso_call(fn, pt, mtype, 33, iparm, data, ia, ja, perm, b, x)
        if error:
            raise ValueError(f"PARDISO's solve failed (error {error})")
        return x


def _factor_pardiso(A, spd, order=None):
    M = _upper(A) if spd else sp.csr_matrix(A)
    M.sort_indices()
    if A.dtype.kind == "c":
        return _Pardiso(M, 4 if spd else 13, order)
    return _Pardiso(M, 2 if spd else 11, order)


def _factor_amg(A, tol, maxiter):
    pyamg = module("amg")
    A = sp.csr_matrix(A)
    ml = pyamg.smoothed_aggregation_solver(A, symmetry="symmetric")
    M = ml.aspreconditioner(cycle="V")

    def solve(rhs):
        out = np.empty_like(rhs)
        for c in range(rhs.shape[1]):
            b = rhs[:, c]
            top = float(np.abs(b).max())
            if not top > 0:
                out[:, c] = 0.0 if top == 0 else np.nan
                continue
            # CG's inner products square the residual: b is scaled to a
            # largest entry in [0.5, 1) (exact) so that they neither
            # underflow nor overflow, and the solution scaled back.
            e = int(np.frexp(top)[1])
            x, info = spla.cg(A, np.ldexp(b, -e), rtol=tol, atol=0.0, maxiter=maxiter, M=M)
            x = np.ldexp(x, e)
            if info != 0:
                raise ValueError(
                    f"solver='amg': conjugate gradients did not reach tol={tol:g} "
                    f"in {maxiter} iterations; the interior block may be singular "
                    "or badly conditioned: use a direct solver"
                )
            out[:, c] = x
        return out

    return solve

