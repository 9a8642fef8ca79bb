"""CHOLMOD called directly, in the library that cvxopt's extension links.

``cvxopt.cholmod`` (the reference path of ``_backends._CvxoptCholesky``)
copies the lower triangle into an ``spmatrix``, and again into CHOLMOD's
own matrix at each of ``symbolic`` and ``numeric``, solves one column per
CHOLMOD call, and holds the GIL throughout. The same functions called
through ``ctypes`` read our arrays where they are, solve all the columns in
one call (CHOLMOD's supernodal solve then works on blocks of columns), and
let other threads run meanwhile (``ctypes`` releases the GIL).

What this needs from the library, and checks before any use
(:func:`library`):

- the functions ``cholmod_l_*`` (64-bit indices, as cvxopt's 64-bit builds
  call them), found through the extension module's own handle, of CHOLMOD
  3 (``cholmod_l_version``: cvxopt 1.3's wheels bundle 3.0.6; another
  release could lay its structs out otherwise, and a call through a wrong
  layout could crash where no check could catch it);
- the layout of the start of ``cholmod_common`` (the parameters up to
  ``postorder``, as CHOLMOD 3's ``cholmod_core.h`` declares them), checked
  against CHOLMOD's documented defaults, read back after
  ``cholmod_l_start``;
- the structs ``cholmod_sparse``, ``cholmod_dense`` and the first fields of
  ``cholmod_factor`` (as CHOLMOD 3 declares them), checked by factorizations
  and solves of small real and complex systems against NumPy's dense solve
  (the factor of a dense block read back as one supernode of n x n values),
  and by a refused indefinite matrix.

Where any of this fails, :func:`library` returns None and the backend keeps
``cvxopt.cholmod``.
"""

import ctypes
import functools
import threading
import weakref

import numpy as np

__all__ = ["library", "Cholesky"]

# cholmod.h's constants
_A = 0  # cholmod_solve's sys: A x = b
_LONG = 2  # itype: SuiteSparse_long (int64) indices
_REAL, _COMPLEX = 1, 2  # xtype (complex: interleaved, as complex128)
_DOUBLE = 0  # dtype
_GIVEN, _AMD = 1, 2  # method[i].ordering
_COMMON_BYTES = 1 << 16  # many times any release's cholmod_common (a few kB)


class _Sparse(ctypes.Structure):
    _fields_ = [("nrow", ctypes.c_size_t), ("ncol", ctypes.c_size_t), ("nzmax", ctypes.c_size_t),
                ("p", ctypes.c_void_p), ("i", ctypes.c_void_p), ("nz", ctypes.c_void_p),
                ("x", ctypes.c_void_p), ("z", ctypes.c_void_p), ("stype", ctypes.c_int),
                ("itype", ctypes.c_int), ("xtype", ctypes.c_int), ("dtype", ctypes.c_int),
                ("sorted", ctypes.c_int), ("packed", ctypes.c_int)]


class _Dense(ctypes.Structure):
    _fields_ = [("nrow", ctypes.c_size_t), ("ncol", ctypes.c_size_t), ("nzmax", ctypes.c_size_t),
                ("d", ctypes.c_size_t), ("x", ctypes.c_void_p), ("z", ctypes.c_void_p),
                ("xtype", ctypes.c_int), ("dtype", ctypes.c_int)]


class _FactorHead(ctypes.Structure):
    """``cholmod_factor``'s first fields: its order, the column at which a
    Cholesky stopped (``minor < n``: not positive definite), and a
    supernodal factor's count of supernodes and of stored values (``xsize``,
    the zeros of its dense supernodes included)."""

    _fields_ = [("n", ctypes.c_size_t), ("minor", ctypes.c_size_t),
                ("Perm", ctypes.c_void_p), ("ColCount", ctypes.c_void_p),
                ("IPerm", ctypes.c_void_p), ("nzmax", ctypes.c_size_t),
                ("p", ctypes.c_void_p), ("i", ctypes.c_void_p), ("x", ctypes.c_void_p),
                ("z", ctypes.c_void_p), ("nz", ctypes.c_void_p), ("next", ctypes.c_void_p),
                ("prev", ctypes.c_void_p), ("nsuper", ctypes.c_size_t),
                ("ssize", ctypes.c_size_t), ("xsize", ctypes.c_size_t)]


class _Method(ctypes.Structure):
    _fields_ = [("lnz", ctypes.c_double), ("fl", ctypes.c_double),
                ("prune_dense", ctypes.c_double), ("prune_dense2", ctypes.c_double),
                ("nd_oksep", ctypes.c_double), ("other_1", ctypes.c_double * 4),
                ("nd_small", ctypes.c_size_t), ("other_2", ctypes.c_size_t * 4),
                ("aggressive", ctypes.c_int), ("order_for_lu", ctypes.c_int),
                ("nd_compress", ctypes.c_int), ("nd_camd", ctypes.c_int),
                ("nd_components", ctypes.c_int), ("ordering", ctypes.c_int),
                ("other_3", ctypes.c_size_t * 4)]


class _CommonHead(ctypes.Structure):
    """``cholmod_common`` up to ``postorder``: the parameters set here."""

    _fields_ = [("dbound", ctypes.c_double), ("grow0", ctypes.c_double),
                ("grow1", ctypes.c_double), ("grow2", ctypes.c_size_t),
                ("maxrank", ctypes.c_size_t), ("supernodal_switch", ctypes.c_double),
                ("supernodal", ctypes.c_int), ("final_asis", ctypes.c_int),
                ("final_super", ctypes.c_int), ("final_ll", ctypes.c_int),
                ("final_pack", ctypes.c_int), ("final_monotonic", ctypes.c_int),
                ("final_resymbol", ctypes.c_int), ("zrelax", ctypes.c_double * 3),
                ("nrelax", ctypes.c_size_t * 3), ("prefer_zomplex", ctypes.c_int),
                ("prefer_upper", ctypes.c_int), ("quick_return_if_not_posdef", ctypes.c_int),
                ("prefer_binary", ctypes.c_int), ("print", ctypes.c_int),
                ("precise", ctypes.c_int), ("try_catch", ctypes.c_int),
                ("error_handler", ctypes.c_void_p), ("nmethods", ctypes.c_int),
                ("current", ctypes.c_int), ("selected", ctypes.c_int),
                ("method", _Method * 10), ("postorder", ctypes.c_int)]


def _defaults_read_back(h):
    """Whether a started ``cholmod_common`` reads as CHOLMOD's defaults
    (cholmod_defaults: its documented values) through :class:`_CommonHead`:
    the layout is then the one this module writes to."""
    m = h.method
    return ((h.dbound, h.grow0, h.grow1, h.grow2, h.maxrank, h.supernodal_switch)
            == (0.0, 1.2, 1.2, 5, 8, 40.0)
            and (h.supernodal, h.final_asis, h.final_super, h.final_ll) == (1, 1, 1, 0)
            and tuple(h.zrelax) == (0.8, 0.1, 0.05) and tuple(h.nrelax) == (4, 16, 48)
            and (h.print, h.nmethods, h.postorder) == (3, 0, 1)
            and all((x.lnz, x.prune_dense, x.prune_dense2, x.nd_oksep, x.nd_small, x.aggressive,
                     x.order_for_lu, x.nd_compress, x.nd_camd)
                    == (-1.0, 10.0, -1.0, 1.0, 200, 1, 0, 1, 1) for x in m[:5])
            and [x.ordering for x in m[:5]] == [_GIVEN, _AMD, 3, 4, 0])


class _Library:
    """The typed functions of libcholmod (64-bit-index versions)."""

    def __init__(self, cdll):
        def f(name, restype, *argtypes):
            fn = getattr(cdll, "cholmod_l_" + name)
            fn.restype, fn.argtypes = restype, list(argtypes)
            return fn

        p = ctypes.c_void_p
        self.start = f("start", ctypes.c_int, p)
        self.finish = f("finish", ctypes.c_int, p)
        self.analyze_p = f("analyze_p", p, ctypes.POINTER(_Sparse), p, p, ctypes.c_size_t, p)
        self.factorize = f("factorize", ctypes.c_int, ctypes.POINTER(_Sparse), p, p)
        self.solve = f("solve", ctypes.POINTER(_Dense), ctypes.c_int, p, ctypes.POINTER(_Dense), p)
        self.free_dense = f("free_dense", ctypes.c_int, ctypes.POINTER(ctypes.POINTER(_Dense)), p)
        self.free_factor = f("free_factor", ctypes.c_int, ctypes.POINTER(p), p)
        self.version = f("version", ctypes.c_int, ctypes.POINTER(ctypes.c_int * 3))

    def major(self):
        """CHOLMOD's major version (``cholmod_l_version``)."""
        version = (ctypes.c_int * 3)()
        self.version(ctypes.byref(version))
        return version[0]

    def common(self):
        """A started ``cholmod_common`` set for :class:`Cholesky` (silent,
        supernodal LL^T, one ordering), or None when it does not read back
        as CHOLMOD's defaults."""
        buffer = ctypes.create_string_buffer(_COMMON_BYTES)
        if not self.start(buffer):
            return None
        h = _CommonHead.from_buffer(buffer)
        if not _defaults_read_back(h):
            self.finish(buffer)
            return None
        h.print = 0  # no messages on stdout (a non-positive pivot is one)
        h.supernodal = 2  # LL^T: stops at a non-positive pivot
        h.nmethods = 1  # only method[0]: the given order, or AMD
        return buffer


@functools.lru_cache(maxsize=None)
def library():
    """libcholmod as cvxopt's extension module links it, its layouts
    checked (see the module's docstring); None where any check fails or
    cvxopt is missing."""
    if ctypes.sizeof(ctypes.c_void_p) != 8:  # SuiteSparse_long, our int64, is 64-bit there
        return None
    try:
        import cvxopt.cholmod

        lib = _Library(ctypes.CDLL(cvxopt.cholmod.__file__))
    except (ImportError, OSError, AttributeError):
        return None
    if lib.major() != 3:  # the release whose declarations these are (cvxopt 1.3's wheels)
        return None
    common = lib.common()
    if common is None:
        return None
    lib.finish(common)
    try:
        if not _self_test(lib):
            return None
    except (ValueError, MemoryError, NotPositiveDefinite, ctypes.ArgumentError):
        return None
    return lib


def _self_test(lib):
    """Small real and complex Hermitian systems solve as NumPy's dense
    solve does, in AMD's and a given order; an indefinite one is refused."""
    rng = np.random.default_rng(0)
    n = 9
    G = rng.standard_normal((n, n)) + 1j * rng.standard_normal((n, n))
    for A in (G.real @ G.real.T + np.eye(n), G @ G.conj().T + np.eye(n)):
        b = rng.standard_normal((n, 3)).astype(A.dtype)
        want = np.linalg.solve(A, b)
        for order in (None, rng.permutation(n)):
            factor = Cholesky(*_lower_columns(A), n, order, lib=lib)
            # a dense matrix: one supernode of n columns, stored n x n
            head = _FactorHead.from_address(factor._factor)
            if (head.n, head.nsuper, head.xsize) != (n, 1, n * n):
                return False
            if not np.allclose(factor(b), want, rtol=0, atol=1e-12 * np.abs(want).max()):
                return False
    try:
        Cholesky(*_lower_columns(np.diag([1.0, -1.0, 1.0])), 3, lib=lib)
    except NotPositiveDefinite:
        return True
    return False


def _lower_columns(A):
    """The compressed columns ``(values, rows, colptr)`` of a dense
    matrix's lower triangle (for the self-test)."""
    n = len(A)
    rows, cols = np.tril_indices(n)
    order = np.lexsort((rows, cols))
    colptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(np.bincount(cols, minlength=n), out=colptr[1:])
    return A[rows, cols][order], rows[order].astype(np.int64), colptr


def compressed_columns(values, rows, colptr, n):
    """``(values, rows, colptr)`` as contiguous float64 (or complex128),
    int64 and int64 arrays, once checked for what CHOLMOD would read past
    their ends or out of range (it checks none of it): ``n + 1`` column
    pointers from 0 to ``len(rows) == len(values)``, never going back, rows
    in ``[0, n)``. Raises ValueError otherwise."""
    values = np.ascontiguousarray(
        values, dtype=np.complex128 if values.dtype.kind == "c" else np.float64)
    rows = np.ascontiguousarray(rows, dtype=np.int64)
    colptr = np.ascontiguousarray(colptr, dtype=np.int64)
    nnz = len(rows)
    if len(values) != nnz or colptr.shape != (n + 1,) or colptr[0] != 0 or colptr[n] != nnz \
            or np.any(colptr[1:] < colptr[:-1]) or nnz and (rows.min() < 0 or rows.max() >= n):
        raise ValueError(f"not the compressed columns of an ({n}, {n}) matrix")
    return values, rows, colptr


class NotPositiveDefinite(Exception):
    """A Cholesky-type backend met a non-positive pivot."""


def _release(lib, factor, common):
    """Free a factor and its ``cholmod_common`` (a ``weakref.finalize``
    callback: it holds neither the object nor its arrays)."""
    handle = ctypes.c_void_p(factor)
    lib.free_factor(ctypes.byref(handle), common)
    lib.finish(common)


class Cholesky:
    """``P A P^T = L L^T`` (``L L^H`` for a complex Hermitian ``A``) by
    CHOLMOD's supernodal Cholesky, from the compressed columns of ``A``'s
    lower triangle (as ``_backends.lower_matrix`` takes them: int64 rows
    ascending in each column, all on or below its diagonal), read in place.

    ``order``: a permutation of the unknowns for ``P``, or None for AMD's.
    Raises :class:`NotPositiveDefinite` at a non-positive pivot, and
    MemoryError when CHOLMOD fails otherwise (out of memory is its only
    failure on valid input); ValueError for arrays that are not compressed
    columns (CHOLMOD would read past their ends) or an order that is not a
    permutation. The arrays may be dropped once it returns: the factor holds
    no reference to them. Calls on one factor from several threads take
    turns (its ``cholmod_common`` is its workspace). CHOLMOD's factor goes
    with the object, and is left to the system at the interpreter's exit.
    """

    def __init__(self, values, rows, colptr, n, order=None, *, lib=None):
        lib = lib or library()
        if lib is None:
            raise RuntimeError("CHOLMOD cannot be called directly here (see library())")
        values, rows, colptr = compressed_columns(values, rows, colptr, n)
        complex_ = values.dtype.kind == "c"
        self.n, self.dtype = n, values.dtype.type
        self._lib, self._lock = lib, threading.Lock()
        perm = None
        if order is not None:
            perm = np.asarray(order)
            if perm.dtype.kind not in "iu" or perm.shape != (n,) or n and (
                    perm.min() < 0 or perm.max() >= n
                    or np.bincount(perm, minlength=n).max() != 1):
                raise ValueError(f"order must be a permutation of {n} unknowns")
            perm = np.ascontiguousarray(perm, dtype=np.int64)
        common = lib.common()
        if common is None:
            raise MemoryError("could not start CHOLMOD")
        _CommonHead.from_buffer(common).method[0].ordering = _AMD if perm is None else _GIVEN
        A = _Sparse(n, n, len(rows), colptr.ctypes.data, rows.ctypes.data, None,
                    values.ctypes.data, None, -1, _LONG, _COMPLEX if complex_ else _REAL,
                    _DOUBLE, 1, 1)
        factor = lib.analyze_p(ctypes.byref(A), None if perm is None else perm.ctypes.data,
                               None, 0, common)
        if not factor:
            lib.finish(common)
            raise MemoryError(f"CHOLMOD's analysis of {n} unknowns failed")
        self._factor, self._common = factor, common
        self._finalizer = weakref.finalize(self, _release, lib, factor, common)
        # Not at exit: a daemon thread may still be solving with it then (the
        # process's memory goes back to the system anyway).
        self._finalizer.atexit = False
        if not lib.factorize(ctypes.byref(A), factor, common):
            raise MemoryError(f"CHOLMOD's factorization of {n} unknowns failed")
        if _FactorHead.from_address(factor).minor < n:
            raise NotPositiveDefinite

    @property
    def entries(self):
        """The values stored in the factor ``L`` (with the zeros that make
        its supernodes dense)."""
        return _FactorHead.from_address(self._factor).xsize

    def __call__(self, rhs):
        """``A^-1 rhs`` for an (n, k) array, all columns in one call (the
        result in column-major order, as CHOLMOD writes it)."""
        rhs = np.asarray(rhs)
        if rhs.dtype.kind == "c" and self.dtype != np.complex128:
            raise TypeError("rhs is complex and the factor real")
        rhs = rhs.astype(self.dtype, copy=False)
        if rhs.ndim != 2 or rhs.shape[0] != self.n:
            raise ValueError(f"rhs must have shape ({self.n}, k); got {rhs.shape}")
        n, k = rhs.shape
        if k == 0 or n == 0:
            return np.zeros(rhs.shape, dtype=self.dtype)
        b = np.asfortranarray(rhs)  # CHOLMOD's dense matrices are column-major
        B = _Dense(n, k, n * k, n, b.ctypes.data, None,
                   _COMPLEX if self.dtype == np.complex128 else _REAL, _DOUBLE)
        lib = self._lib
        with self._lock:
            X = lib.solve(_A, self._factor, ctypes.byref(B), self._common)
            if not X:
                raise MemoryError(f"CHOLMOD's solve of {k} columns failed")
            try:
                got = X.contents
                if (got.nrow, got.ncol, got.d, got.xtype) != (n, k, n, B.xtype):
                    raise MemoryError(f"CHOLMOD's solve of {k} columns gave another shape")
                # column j of X is row j of out (a copy; np.ctypeslib.as_array
                # on the pointer costs 0.1 ms a call)
                out = np.empty((k, n), dtype=self.dtype)
                ctypes.memmove(out.ctypes.data, got.x, out.nbytes)
            finally:
                lib.free_dense(ctypes.byref(X), self._common)
        return out.T
