"""Dirichlet problems for mesh Laplacians: the fixed-boundary harmonic map.

The harmonic map solves ``(L y)_i = 0`` at every free vertex ``i`` with
``y_j = z_j`` fixed at the vertices ``B``. Splitting ``L`` into its free
rows and columns ``I`` and fixed columns ``B`` leaves one sparse system

    ``L_II y_I = -L_IB z``

whose matrix does not depend on ``z``: :class:`HarmonicSolver` factors it
once and reuses it for both coordinates and for every new boundary
placement (the tour's slider). :func:`_reference_harmonic_map` is the same
map with ``scipy.sparse.linalg.spsolve``, in four lines.

The factorization is one of five sparse backends (``nt_toolbox._backends``:
PARDISO, CHOLMOD through scikit-sparse or through cvxopt,
AMG-preconditioned CG, SciPy's SuperLU; PARDISO, cvxopt and pyamg come
with ``pip install nt_toolbox[fast]``, scikit-sparse with ``[cholmod]``,
cvxopt and pyamg with the tours' requirements.txt), in a
fill-reducing order of the free vertices (``nt_toolbox._ordering``); its
accuracy is checked by one probe solve (``nt_toolbox._conditioning``).
"""

import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.sparse import csgraph

from . import _backends
from ._backends import SOLVERS, available_solvers
from ._conditioning import (PROBE_TOL, IllConditionedWarning, check_probe, probe_error,
                            probe_pair, recovery_error)
from ._ordering import geometric_ordering
from ._validate import (as_index_array, as_square_sparse, as_vertices, check_choice, check_real,
                        read_only)

__all__ = ["HarmonicSolver", "harmonic_map", "available_solvers", "SOLVERS", "IllConditionedWarning"]

_ORDERINGS = ("auto", "geometric", "solver")
# "auto" orders by geometric nested dissection from this many free vertices
# on (when V is given): below, the backends' own orders fill less.
_GEOMETRIC_MIN = 50_000

# What makes a Laplacian's interior block ill-conditioned, for the messages.
_CAUSES = ("near-degenerate faces (see check_mesh), weights spanning many orders of "
           "magnitude (cotangent_weights(clamp=...), or uniform weights) or negative "
           "weights that cancel")


def _reference_harmonic_map(L, B, Z):
    """The harmonic map by ``spsolve``: the plain reference of :class:`HarmonicSolver`."""
    L, I = sp.csr_array(L), np.setdiff1d(np.arange(L.shape[0]), B)
    Y = np.zeros((L.shape[0], Z.shape[1]))
    Y[B] = Z
    Y[I] = spla.spsolve(L[I][:, I].tocsc(), -(L[I][:, B] @ Z)).reshape(len(I), -1)
    return Y


def _split(L, free, B):
    """``(L[I][:, I], L[I][:, B])`` of a CSR ``L`` with sorted indices, ``I``
    the free rows, in one pass over its entries (the first block sorted)."""
    n = L.shape[0]
    rows = np.repeat(np.arange(n), np.diff(L.indptr))
    in_I = free[rows]
    to_I = np.cumsum(free) - 1  # a free vertex's index among the free ones
    to_B = np.empty(n, dtype=np.int64)
    to_B[B] = np.arange(len(B))
    blocks = []
    for keep, index, width in ((in_I & free[L.indices], to_I, len(to_I) and int(to_I[-1]) + 1),
                               (in_I & ~free[L.indices], to_B, len(B))):
        indptr = np.zeros(int(to_I[-1]) + 2 if n else 1, dtype=np.int64)
        np.cumsum(np.bincount(to_I[rows[keep]], minlength=len(indptr) - 1), out=indptr[1:])
        blocks.append(sp.csr_array((L.data[keep], index[L.indices[keep]], indptr),
                                   shape=(len(indptr) - 1, width)))
    blocks[0].has_sorted_indices = True
    return blocks


def _split_lower(L, free, B):
    """The Dirichlet split of a symmetric CSR ``L`` with sorted indices as
    cvxopt's CHOLMOD takes it, in one pass over its entries: the lower
    triangle of ``L[I][:, I]`` in compressed columns ``(values, rows,
    colptr)`` (int64, rows ascending in each column and ``>=`` it, in the
    numbering of the free vertices ``I``; see
    :func:`nt_toolbox._backends.factor_lower`), and ``L[I][:, B]`` as CSR.
    Row ``i`` of ``L`` from its diagonal on is column ``i`` of the lower
    triangle (``L`` is symmetric); no CSR block of ``L[I][:, I]`` is made.

    Each entry ``(i, j)`` of ``L`` gets the row number ``r`` (``i`` among
    the free vertices, or ``k``, their count, for a fixed ``i``) and the
    column number ``c`` (``j`` among the free vertices, or ``-1 - t`` for
    ``j = B[t]``): ``c >= r`` holds exactly on the free-free entries on or
    above the diagonal, ``c < 0 <= r < k`` on those of ``L[I][:, B]``. The
    numbers are in ``L.indices``' dtype (int32 unless ``L`` is huge), and
    the kept entries are gathered by position (``take``), cheaper than
    boolean masks on every array.
    """
    k = len(free) - len(B)
    index = L.indices.dtype
    row_of = np.cumsum(free, dtype=index)
    row_of -= 1  # a free vertex's index among the free ones
    col_of = row_of.copy()
    col_of[B] = -1 - np.arange(len(B), dtype=index)
    row_of[B] = k
    c = np.take(col_of, L.indices)
    r = np.repeat(row_of, np.diff(L.indptr))
    upper = np.flatnonzero(c >= r)
    colptr = np.zeros(k + 1, dtype=np.int64)
    np.cumsum(np.bincount(r.take(upper), minlength=k), out=colptr[1:])
    lower = (L.data.take(upper), c.take(upper).astype(np.int64), colptr)
    fixed = np.flatnonzero((c < 0) & (r < k))
    indptr = np.zeros(k + 1, dtype=np.int64)
    np.cumsum(np.bincount(r.take(fixed), minlength=k), out=indptr[1:])
    L_IB = sp.csr_array((L.data.take(fixed), -1 - c.take(fixed).astype(np.int64), indptr),
                        shape=(k, len(B)))
    return lower, L_IB


def _interior_order(L, V, free):
    """The geometric nested-dissection order of the free vertices, from
    ``L``'s own structure (no CSR block of ``L[I][:, I]``): the order of all
    vertices by :func:`nt_toolbox._ordering.geometric_ordering`, the fixed
    ones taken out (a separator loses its fixed vertices, which fill
    nothing), in the numbering of the free ones. None when the positions do
    not separate the graph (the backend's own order then)."""
    k = int(np.count_nonzero(free))
    order = geometric_ordering(L.indptr, L.indices, V, max_separator=8 * int(np.sqrt(k)) + 64)
    if order is None:
        return None
    index = np.cumsum(free) - 1  # a free vertex's index among the free ones
    return index[order[free[order]]]


class _Interior:
    """``L[I][:, I] @ x`` from ``L`` itself, for the probe of a block that
    was factored from its lower triangle (:func:`_split_lower`)."""

    def __init__(self, L, I):
        self.L, self.I = L, I
        self.shape = (len(I), len(I))
        self.dtype = L.dtype

    def __matmul__(self, x):
        X = np.zeros((self.L.shape[0],) + x.shape[1:])
        X[self.I] = x
        return (self.L @ X)[self.I]


def _singular(detail):
    return ValueError(
        f"the interior block of L is singular or numerically singular ({detail}); "
        "is every connected component attached to a fixed vertex?"
    )


def _floating_components(A, L_IB):
    """Interior components that touch no fixed vertex and have zero row sums
    (each row's sum small against its own entries: the rounding of a sum
    grows with the size of a group)."""
    if not A.data.all():  # a stored 0.0 is no edge (copies: the arrays are the caller's)
        A = A.copy()
        A.eliminate_zeros()
    if not L_IB.data.all():
        L_IB = L_IB.copy()
        L_IB.eliminate_zeros()
    ncomp, label = csgraph.connected_components(A, directed=False)
    touches = np.zeros(ncomp, dtype=bool)
    touches[label[np.diff(L_IB.indptr) > 0]] = True
    rowsum = np.abs(A @ np.ones(A.shape[0]))
    scale = abs(A) @ np.ones(A.shape[0])
    worst = np.zeros(ncomp)
    np.maximum.at(worst, label, rowsum / np.where(scale > 0, scale, 1.0))
    return np.flatnonzero(~touches & (worst <= 1e-10)), label


def _check_options(solver, tol, ordering):
    check_choice(solver, "solver", ("auto",) + SOLVERS)
    check_real(tol, "tol", above=0, below=1)
    if solver != "auto" and _backends.module(solver) is None:
        raise ValueError(
            f"solver={solver!r} needs the package {_backends.PACKAGES[solver]!r}, which is "
            f"not installed (installed: {', '.join(available_solvers())}); "
            "see `pip install nt_toolbox[fast]`"
        )
    check_choice(ordering, "ordering", _ORDERINGS)


def _check_positions(V, n, ordering):
    """``V`` as (n, 3) or (n, 2) float64, or None."""
    if V is None:
        if ordering == "geometric":
            raise ValueError("ordering='geometric' needs the vertex positions: pass V")
        return None
    try:
        shape = np.shape(V)
    except ValueError:  # ragged: as_vertices says so, naming V
        shape = ()
    if shape and (len(shape) != 2 or shape[1] not in (2, 3)):
        raise ValueError(
            f"V must have shape (n, 3) or (n, 2), the vertex positions; got "
            f"{tuple(int(k) for k in shape)}"
        )
    return as_vertices(V, "V", dim=2 if len(shape) == 2 and shape[1] == 2 else 3, rows=n,
                       per="vertex of L")


def _solver_arguments(L, B, solver, tol, V, ordering):
    """The checks of :class:`HarmonicSolver`: the options, and ``L``, ``B``,
    ``V`` as :meth:`HarmonicSolver._of_valid` takes them."""
    _check_options(solver, tol, ordering)
    L = as_square_sparse(L, "L")
    n = L.shape[0]
    V = _check_positions(V, n, ordering)
    return L, as_index_array(B, n, at_least=1), V


class HarmonicSolver:
    """Factor the interior block of a Laplacian once, solve for any boundary.

    Parameters
    ----------
    L : (n, n) sparse matrix
        Laplacian, e.g. ``laplacian(cotangent_weights(V, F))``.
    B : (p,) int array
        Indices of the vertices whose positions are fixed.
    solver : {'auto', 'pardiso', 'cholmod', 'cvxopt', 'amg', 'superlu'}, optional
        Sparse backend (see ``nt_toolbox._backends``; ``'cvxopt'`` is
        CHOLMOD as bundled in cvxopt's wheels). ``'auto'`` (default) takes
        the first installed of the table ``_backends.AUTO``. For a
        symmetric positive definite block: cvxopt's CHOLMOD, except from
        1,200,000 free vertices with the geometric order (from ``V``),
        where PARDISO comes first, then cvxopt; without cvxopt,
        CHOLMOD (scikit-sparse), SuperLU, PARDISO below 10,000
        free vertices (50,000 with the geometric order); CHOLMOD, PARDISO,
        SuperLU below 100,000 without that order; PARDISO, CHOLMOD, SuperLU above
        (and AMG before SuperLU above 250,000 free vertices, or 1,200,000
        with the geometric order, where SuperLU is slower and needs
        gigabytes). A non-symmetric or
        non-positive-definite block (mean-value weights, or the opposite sign
        convention) goes to an LU: SuperLU's, or PARDISO's above 100,000.
    tol : float, optional
        Relative residual ``|A y - b| / |b|`` at which ``solver='amg'``
        stops (default 1e-10); the error of the map can be the condition
        number of the block times that (see Notes). The direct solvers
        ignore it.
    V : (n, 3) or (n, 2) float array, optional
        Vertex positions. They let the direct solvers order the unknowns by
        a geometric nested dissection instead of the backend's graph
        partitioner (see ``ordering``).
    ordering : {'auto', 'geometric', 'solver'}, optional
        Fill-reducing order of the free vertices for the direct solvers.
        ``'geometric'`` cuts the mesh by planes through its boxes (needs
        ``V``; 0.36 s at 1.15M vertices, where PARDISO's METIS takes
        3.4 s, for about 25% more fill); ``'solver'`` leaves it to the
        backend (METIS for PARDISO and CHOLMOD, AMD for cvxopt's CHOLMOD,
        COLAMD for SuperLU).
        ``'auto'`` (default) is ``'geometric'`` when ``V`` is given and there
        are at least 50,000 free vertices, else ``'solver'``. ``'amg'``, and
        SuperLU on a non-symmetric block, ignore it.

    Attributes
    ----------
    n : int
        Number of vertices.
    B, interior : int arrays
        Fixed and free vertices.
    symmetric : bool
        Whether the interior block is symmetric.
    solver : str
        The backend used (never ``'auto'``).
    ordering : str
        The fill-reducing order used: ``'geometric'`` or ``'solver'``.
    factor_seconds : float
        Wall time of the factorization (with the ordering and the
        singularity probe).
    ordering_seconds : float
        Of which the geometric ordering (0 for ``ordering='solver'``).
    tol : float
        The relative residual of ``solver='amg'`` (unused by the others).

    All but the timings are read-only: what was factored cannot change
    under the factorization.

    Raises
    ------
    ValueError
        Unknown or not installed ``solver``; unknown ``ordering``, or
        ``'geometric'`` without ``V``; ``V`` of the wrong shape;
        ``'cholmod'``, ``'cvxopt'`` or ``'amg'`` asked for a non-symmetric or
        non-positive-definite block; a free vertex
        with no edge (unreferenced by the faces, so its row of ``L`` is
        empty); ``tol`` outside (0, 1); a singular or numerically singular
        interior block.
    TypeError
        ``solver`` or ``ordering`` not a string or ``tol`` not a number.

    Warns
    -----
    IllConditionedWarning
        The block is ill-conditioned but not singular (see Notes).

    See Also
    --------
    harmonic_map : the one-shot version.
    available_solvers : the backends installed.

    Notes
    -----
    The object holds the factorization (in the backend's memory: hundreds
    of megabytes at a million vertices) until it is garbage-collected; it
    cannot be copied or pickled.

    Singularity is checked cheaply: after factoring, a random vector ``x``
    is recovered from ``A x`` with the factorization (one extra solve).
    Within 1e-6 (relative), the block is accepted. Otherwise a group of
    free vertices with no edge to ``B`` (and zero row sums) makes it
    singular (ValueError); without one, the block is ill-conditioned
    (near-degenerate faces, weights spanning many orders of magnitude): up
    to 1e-2 it is solved with an :class:`IllConditionedWarning` (the map,
    smooth, is usually far more accurate than the random ``x``), beyond
    that it is numerically singular (ValueError).
    For ``'amg'``, which has no factorization, a connected component of free
    vertices with no edge to ``B`` and zero row sums is rejected instead,
    and so is a conjugate-gradient run that does not converge. CG stops on
    the relative residual ``tol``: the error of the map can be up to the
    condition number of the block times ``tol`` (badly shaped faces, such as
    needles, raise it), so prefer a direct solver on such meshes.

    Examples
    --------
    >>> import nt_toolbox as nt
    >>> V, F = nt.load_mesh("nefertiti")            # doctest: +SKIP
    >>> B = nt.boundary_loop(F)                     # doctest: +SKIP
    >>> L = nt.laplacian(nt.cotangent_weights(V, F))  # doctest: +SKIP
    >>> solver = nt.HarmonicSolver(L, B)            # doctest: +SKIP
    >>> UV = solver.solve(nt.map_to_square(V, B, shift=3))  # doctest: +SKIP
    >>> UV2 = solver.solve(nt.map_to_square(V, B, shift=5))  # no refactoring  # doctest: +SKIP
    """

    def __init__(self, L, B, *, solver="auto", tol=1e-10, V=None, ordering="auto"):
        L, B, V = _solver_arguments(L, B, solver, tol, V, ordering)
        self._setup(L, B, solver=solver, tol=float(tol), V=V, ordering=ordering)

    @classmethod
    def _of_valid(cls, L, B, *, solver="auto", tol=1e-10, V=None, ordering="auto",
                  defer_probe=False):
        """A solver of validated arguments (no checks): ``L`` a square
        canonical CSR float64, ``B`` distinct int64 indices (at least one),
        ``V`` None or (n, 2 or 3) float64, the options as
        :func:`_check_options` accepts them.

        ``defer_probe=True`` (for one solve, as :func:`harmonic_map` makes):
        where :meth:`_factor_of_L` factors, its probe is left to the first
        solve, whose columns it joins (one solve of three columns instead of
        one and two: 0.5 against 0.66 ms at 4.5k vertices, 3.9 against 4.8
        ms at 18k, 22 against 31 ms at 72k). That solve raises
        :class:`_ProbeFailed` when the probe is off by more than
        ``PROBE_TOL``; the caller then makes the solver again without
        deferring, whose checks say why (a warning or a ValueError)."""
        self = cls.__new__(cls)
        self._setup(L, B, solver=solver, tol=float(tol), V=V, ordering=ordering,
                    defer_probe=defer_probe)
        return self

    def _setup(self, L, B, *, solver, tol, V, ordering, defer_probe=False):
        """The Dirichlet split of ``L`` and the factorization of its interior
        block, from validated arguments."""
        n = L.shape[0]
        free = np.ones(n, dtype=bool)
        free[B] = False
        I = np.flatnonzero(free)
        # Private, behind read-only properties: B changed after the
        # factorization would put Z on other rows than the ones solved for.
        self._n, self._B, self._interior, self._tol = n, B.copy(), I, tol
        self._solver, self._ordering, self._solve = solver, "solver", None
        self._probe = None  # (x, A x) of a probe deferred to the first solve
        self.ordering_seconds = self.factor_seconds = 0.0
        if not L.has_sorted_indices:
            L = L.sorted_indices()
        if len(I) and self._factor_of_L(L, free, B, solver, V, ordering, defer_probe):
            return
        # The Dirichlet split: L_II y_I = -L_IB z.
        A, self._L_IB = _split(L, free, B)
        self._symmetric = _backends.is_symmetric(A)
        # The free rows' sums (0 up to rounding for any Laplacian D - W), for
        # the shift of Z towards the origin in solve().
        self._row_sums = A @ np.ones(A.shape[0]) + self._L_IB @ np.ones(len(B))
        if not len(I):
            self._solver = "superlu" if solver == "auto" else solver
            return
        empty = np.flatnonzero(np.diff(A.indptr) == 0)
        if empty.size:
            raise ValueError(
                f"{empty.size} free vertices have no edges of nonzero weight "
                f"(e.g. vertex {int(I[empty[0]])}): they are in no face "
                "(remove unreferenced vertices first: remove_unreferenced) or only "
                "in faces of zero area (see check_mesh), or the weights give their "
                "rows no entry"
            )
        start = time.perf_counter()
        geometric = ordering == "geometric" or (
            ordering == "auto" and V is not None and len(I) >= _GEOMETRIC_MIN)
        self._solve = self._factor(A, solver, V[I] if geometric else None)
        self.factor_seconds = time.perf_counter() - start

    def _factor_of_L(self, L, free, B, solver, V, ordering, defer_probe=False):
        """The split and the factorization in one pass, when they are
        cvxopt's CHOLMOD of a symmetric ``L`` whose free rows have positive
        diagonals (the cotangent Laplacian's, which ``solver="auto"`` sends
        there): the lower triangle of the interior block goes from ``L``
        straight to CHOLMOD's compressed columns (:func:`_split_lower`), one
        copy of it only during the factorization and none after, and no CSR
        block of ``L[I][:, I]`` (at 1.15M vertices the peak memory is that
        of the factor and ``L``). The order is AMD's, or the geometric one as in
        :meth:`_setup` (:func:`_interior_order`). Returns False, having
        changed nothing that :meth:`_setup` does not set again, in every
        other case, and when the block is not positive definite or the probe
        finds it ill-conditioned: :meth:`_setup`'s general path then factors
        (or refuses) it and says why. ``defer_probe``: the probe's ``x`` and
        ``A x`` are kept for the first solve instead (see :meth:`_of_valid`)."""
        I = self._interior
        k = len(I)
        geometric = ordering == "geometric" or (
            ordering == "auto" and V is not None and k >= _GEOMETRIC_MIN)
        if solver == "auto":
            first = next(s for s in _backends.auto_candidates(k, True, geometric)
                         if _backends.module(s) is not None)
            if first != "cvxopt":
                return False
        elif solver != "cvxopt":
            return False
        if not (np.all(L.diagonal()[I] > 0) and _backends.is_symmetric(L)):
            return False
        start = time.perf_counter()
        order, ordering_seconds = None, 0.0
        if geometric:
            order = _interior_order(L, V, free)
            ordering_seconds = time.perf_counter() - start
        lower, L_IB = _split_lower(L, free, B)
        # CHOLMOD called directly reads these arrays in place (M holds them
        # until the factor is made); cvxopt's module copies them into M, and
        # they go before the factorization.
        M = _backends.lower_matrix(*lower, k)
        del lower
        try:
            solve = _backends.factor_lower(M, order)
        except _backends.NotPositiveDefinite:
            return False
        del M
        if defer_probe:
            self._probe = probe_pair(_Interior(L, I))
        elif not probe_error(_Interior(L, I), solve) <= PROBE_TOL:
            return False
        self._L_IB, self._symmetric, self._solver, self._solve = L_IB, True, "cvxopt", solve
        if order is not None:
            self._ordering, self.ordering_seconds = "geometric", ordering_seconds
        # the free rows' sums, as in _setup (L's own: L_II 1 + L_IB 1)
        self._row_sums = (L @ np.ones(L.shape[0]))[I]
        self.factor_seconds = time.perf_counter() - start
        return True

    # -- what was factored (read-only) ----------------------------------

    @property
    def n(self):
        return self._n

    @property
    def B(self):
        return read_only(self._B)

    @property
    def interior(self):
        return read_only(self._interior)

    @property
    def symmetric(self):
        return self._symmetric

    @property
    def solver(self):
        return self._solver

    @property
    def ordering(self):
        return self._ordering

    @property
    def tol(self):
        return self._tol

    def __repr__(self):
        return (
            f"HarmonicSolver(n={self._n}, fixed={len(self._B)}, free={len(self._interior)}, "
            f"solver={self._solver!r}, ordering={self._ordering!r}, "
            f"symmetric={self._symmetric})"
        )

    def __reduce__(self):
        raise TypeError(
            "a HarmonicSolver cannot be copied or pickled (it holds a factorization, "
            "in the backend's memory): make a new one from L and B"
        )

    # -- factorization ---------------------------------------------------

    def _factor(self, A, solver, X, spd=None):
        """Factor ``A`` with ``solver`` (or the first installed of
        :data:`_backends.AUTO`), ordered by the positions ``X`` of its rows
        when given; probe the factorization. ``spd=False``: CHOLMOD found
        the block indefinite, "auto" takes an LU."""
        if spd is None:
            spd = self._symmetric and bool(np.all(A.diagonal() > 0))
        self._ordering, self.ordering_seconds = "solver", 0.0
        self._check_kind(solver, spd)
        if solver == "auto":
            candidates = _backends.auto_candidates(A.shape[0], spd, X is not None)
            solver = next(s for s in candidates if _backends.module(s) is not None)
        self._solver = solver
        if solver == "amg":  # CG: no factorization to probe, no ordering
            self._reject_detached(A)
            return _backends.factor(A, "amg", spd=True, tol=self._tol)
        order = None
        if X is not None and (spd or solver == "pardiso"):  # SuperLU's pivoting LU keeps COLAMD
            start = time.perf_counter()
            order = geometric_ordering(A.indptr, A.indices, X,
                                       max_separator=8 * int(np.sqrt(A.shape[0])) + 64)
            if order is not None:  # (None: the positions do not separate the graph)
                self._ordering, self.ordering_seconds = "geometric", time.perf_counter() - start
        try:
            solve = _backends.factor(A, solver, spd=spd, order=order)
        except _backends.Singular as exc:
            raise _singular(str(exc)) from None
        except _backends.NotPositiveDefinite:
            if self._auto:  # symmetric but indefinite: an LU, as for mean-value weights
                return self._factor(A, "auto", X, spd=False)
            raise ValueError(
                f"solver={solver!r}: the interior block of L is not positive definite "
                "(singular, or indefinite weights); use solver='superlu' or 'pardiso'"
            ) from None
        err = probe_error(A, solve)
        if not err <= PROBE_TOL:
            self._reject_detached(A)
        check_probe(err, "interior block of L", _CAUSES, A=A, solve=solve)
        return solve

    def _check_kind(self, solver, spd):
        """The Cholesky-type backends refuse blocks they cannot factor."""
        self._auto = solver == "auto"
        if solver in ("cholmod", "cvxopt", "amg") and not self._symmetric:
            raise ValueError(
                f"solver={solver!r} needs a symmetric interior block; this L is not "
                "symmetric (e.g. mean-value weights): use solver='auto', 'pardiso' "
                "or 'superlu'"
            )
        if solver in ("cholmod", "cvxopt", "amg") and not spd:
            raise ValueError(
                f"solver={solver!r} needs a positive definite interior block; this one "
                "has non-positive diagonal entries: use solver='pardiso' or 'superlu'"
            )

    def _reject_detached(self, A):
        """A group of free vertices with no edge to a fixed one: singular."""
        floating, label = _floating_components(A, self._L_IB)
        if floating.size:
            v = int(self._interior[np.argmax(label == floating[0])])
            raise _singular(
                f"{floating.size} group(s) of free vertices, e.g. the one of vertex {v}, "
                "have no edge to a fixed vertex"
            )

    # -- solve -------------------------------------------------------------

    def solve(self, Z):
        """Positions of all vertices for the boundary positions ``Z``.

        Reuses the factorization: two triangular solves per column with the
        direct backends (a few more when SuperLU works in float32 and
        refines), a run of conjugate gradients per column with ``amg``.

        Parameters
        ----------
        Z : (p, d) float array
            Row ``k`` is the position of ``B[k]`` (any number of columns).

        Returns
        -------
        Y : (n, d) float array
            ``Y[B] == Z`` exactly; ``(L Y)[i] = 0`` at every free vertex, up
            to the rounding of the direct backends (``tol`` relative to the
            right-hand side with ``amg``).

        Raises
        ------
        TypeError
            ``Z`` sparse, ragged, or not of real numbers.
        ValueError
            ``Z`` of the wrong shape or not finite; a solve that produced
            non-finite values.
        """
        return self._solve_valid(as_vertices(Z, "Z", dim=None, rows=len(self._B), per="fixed vertex"))

    def _solve_valid(self, Z):
        """:meth:`solve` of a validated ``Z``, (p, d) finite float64 (no checks)."""
        Y = np.empty((self._n, Z.shape[1]))
        Y[self._B] = Z
        if self._solve is not None:
            # The map is linear in each column of Z and commutes with
            # translations (the rows of a Laplacian sum to 0): with
            # Y = Y' + c, A Y'_I = -L_IB (Z - c) - c (L_I 1). Z is moved by its
            # centre c when that is far from the origin relative to its
            # extent, and each column scaled by a power of two 2**e_j (exact)
            # to a largest entry in [0.5, 1), so that the right-hand side
            # keeps its digits and neither underflows nor overflows.
            c = np.zeros(Z.shape[1])
            if len(Z):
                lo, hi = Z.min(axis=0), Z.max(axis=0)
                mid = lo / 2 + hi / 2
                with np.errstate(over="ignore"):  # a span past 1.8e308: left as it is
                    c = np.where(np.abs(mid) > hi - lo, mid, 0.0)
            shifted = bool(c.any())
            Zc = Z - c if shifted else Z
            e = np.frexp(np.abs(Zc).max(axis=0, initial=0.0))[1]  # 0 for a zero column
            rhs = -(self._L_IB @ np.ldexp(Zc, -e))
            if shifted:
                rhs -= np.outer(self._row_sums, np.ldexp(c, -e))
            Y_I = self._solve_probed(rhs)
            Y_I = np.ldexp(np.asarray(Y_I).reshape(rhs.shape), e)
            if shifted:
                Y_I += c
            if not np.all(np.isfinite(Y_I)):
                raise ValueError("the solve produced non-finite values: L is ill-conditioned")
            if Y.shape[1] <= 4:  # NumPy scatters rows of 2 to 4 entries slower
                for j in range(Y.shape[1]):  # than as many columns (4x for 2)
                    Y[self._interior, j] = Y_I[:, j]
            else:
                Y[self._interior] = Y_I
        return Y

    def _solve_probed(self, rhs):
        """``A^-1 rhs``; with a deferred probe, its ``A x`` solved as one more
        column of the same call, and checked (:class:`_ProbeFailed`)."""
        if self._probe is None:
            return self._solve(np.asfortranarray(rhs))
        x, b = self._probe
        columns = np.empty((rhs.shape[0], rhs.shape[1] + 1), order="F")
        columns[:, :-1] = rhs
        columns[:, -1] = b[:, 0]
        out = self._solve(columns)
        if not recovery_error(out[:, -1], x) <= PROBE_TOL:
            raise _ProbeFailed
        self._probe = None
        return out[:, :-1]


class _ProbeFailed(Exception):
    """A probe deferred to the first solve (``defer_probe``) was off by more
    than ``PROBE_TOL``."""


def harmonic_map(L, B, Z, *, solver="auto", tol=1e-10, V=None, ordering="auto"):
    """Fixed-boundary harmonic map: ``(L Y)_i = 0`` inside, ``Y[B] = Z``.

    Parameters
    ----------
    L : (n, n) sparse matrix
        Laplacian ``D - W`` (see :func:`laplacian`). Symmetric weights (cotan)
        use a symmetric positive definite factorization; others (mean value)
        a general LU.
    B : (p,) int array
        Boundary loop.
    Z : (p, 2) float array
        Positions of ``B`` (see :func:`map_to_circle`, :func:`map_to_square`).
    solver : {'auto', 'pardiso', 'cholmod', 'cvxopt', 'amg', 'superlu'}, optional
        Sparse backend; see :class:`HarmonicSolver` and
        :func:`available_solvers`.
    tol : float, optional
        Relative residual for ``solver='amg'`` (default 1e-10).
    V : (n, 3) or (n, 2) float array, optional
        Vertex positions, for a geometric fill-reducing order on large
        meshes (see :class:`HarmonicSolver`).
    ordering : {'auto', 'geometric', 'solver'}, optional
        See :class:`HarmonicSolver`.

    Returns
    -------
    UV : (n, 2) float array
        Parameter-domain position of every vertex.

    Raises
    ------
    ValueError
        ``Z`` not of shape (p, 2), and every case of :class:`HarmonicSolver`.

    See Also
    --------
    HarmonicSolver : factor once, re-solve for new boundary positions.

    Notes
    -----
    Sparse all the way: the boundary columns are moved to the right-hand
    side, the interior block ``L_II`` is factored once and both coordinates
    are solved with that factorization, in the same call as the probe of
    its accuracy (see :class:`HarmonicSolver`, Notes). To re-solve for new
    boundary positions without refactoring, use :class:`HarmonicSolver`. With
    positive weights and ``Z`` on a strictly convex curve, or on a convex
    polygon where no interior edge joins two vertices placed on one side,
    the map is a bijection onto the region inside (Tutte 1963; Floater
    2003); negative cotan weights (obtuse triangles) can fold triangles.

    References
    ----------
    W. T. Tutte, How to draw a graph, Proc. London Math. Soc. 13:743-768, 1963.
    M. S. Floater, One-to-one piecewise linear mappings over triangulations,
    Math. Comp. 72(242):685-696, 2003.
    M. S. Floater and K. Hormann, Surface parameterization: a tutorial and
    survey, Advances in Multiresolution for Geometric Modelling, 2005.

    Examples
    --------
    >>> import numpy as np
    >>> import nt_toolbox as nt
    >>> V = np.array([[0., 0, 0], [2, 0, 0], [2, 2, 0], [0, 2, 0], [1, 1, 0]])
    >>> F = np.array([[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]])
    >>> L = nt.laplacian(nt.cotangent_weights(V, F))
    >>> nt.harmonic_map(L, np.arange(4), V[:4, :2])[4]
    array([1., 1.])
    """
    L, B, V = _solver_arguments(L, B, solver, tol, V, ordering)
    Z = as_vertices(Z, "Z", dim=2, rows=len(B), per="fixed vertex")
    return _harmonic_map(L, B, Z, solver=solver, tol=tol, V=V, ordering=ordering)


def _harmonic_map(L, B, Z, *, solver="auto", tol=1e-10, V=None, ordering="auto"):
    """:func:`harmonic_map` of validated arguments (no checks; see
    :meth:`HarmonicSolver._of_valid`, and ``Z`` (p, 2) finite float64).

    One solve: the probe of the factorization joins it (``defer_probe``).
    A probe that fails there is rare (an ill-conditioned or numerically
    singular block); the block is then factored again with the checks of
    :class:`HarmonicSolver`, which warn or raise as it would."""
    options = dict(solver=solver, tol=tol, V=V, ordering=ordering)
    try:
        return HarmonicSolver._of_valid(L, B, defer_probe=True, **options)._solve_valid(Z)
    except _ProbeFailed:
        return HarmonicSolver._of_valid(L, B, **options)._solve_valid(Z)
