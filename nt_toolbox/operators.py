"""Edge weights and Laplacians of triangle meshes (sparse, vectorized)."""

import warnings

import numpy as np
import scipy.sparse as sp

from ._geometry import DegenerateFaceWarning, corner_cotangents
from ._validate import _user_stacklevel, as_faces, as_square_sparse, as_vertices, check_bool, check_real
from .weights import _intrinsic_delaunay

__all__ = ["cotangent_weights", "laplacian", "DegenerateFaceWarning"]


def _cotangent_weights_reference(V, F, clamp=None):
    """The cotangent weights in the Numerical Tours' few lines (a reference).

    For each corner ``i`` of each face, with ``u, v`` the two edges leaving
    it, ``cot = <u, v> / |u x v|`` (at least ``clamp``, when given) is added
    to the weight of the opposite edge ``(j, l)``, both ways.
    :func:`cotangent_weights` computes the same sums (the tests hold them
    together), faster and with degenerate faces skipped; this one has no
    such care: use it to read the formula.
    """
    n = len(V)
    W = sp.csr_array((n, n))
    for k in range(3):
        i, j, l = F[:, k], F[:, (k + 1) % 3], F[:, (k + 2) % 3]
        u, v = V[j] - V[i], V[l] - V[i]
        cot = np.sum(u * v, axis=1) / np.linalg.norm(np.cross(u, v), axis=1)
        if clamp is not None:
            cot = np.maximum(cot, clamp)  # the tour's clamp
        W += sp.csr_array((cot, (j, l)), shape=(n, n))
        W += sp.csr_array((cot, (l, j)), shape=(n, n))
    return W


def cotangent_weights(V, F, *, clamp=None, intrinsic_delaunay=False):
    """Cotangent ("conformal") edge weights of a triangle mesh.

    For an interior edge (i, j) with opposite angles alpha_ij and beta_ij,

        W[i, j] = cot(alpha_ij) + cot(beta_ij),

    exactly as the Numerical Tours write it (no factor 1/2); a boundary edge
    has a single term. This is the weight of the linear finite-element
    discretisation of the Laplace-Beltrami operator (Pinkall & Polthier 1993),
    up to that factor 2, which cancels in the harmonic map.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    clamp : float, optional
        Lower bound applied to each angle's contribution, as the tour's
        ``alpha = np.maximum(alpha, 1e-2)``: ``clamp=1e-2`` makes every weight
        positive (obtuse angles have negative cotangents), at the price of
        conformality. None (the default) gives the exact weights.
    intrinsic_delaunay : bool, optional
        Weights of the intrinsic Delaunay triangulation of the mesh (edges
        flipped along the surface until every interior weight is
        non-negative), as libigl's ``intrinsic_delaunay_cotmatrix``; see
        :func:`nt_toolbox.intrinsic_delaunay_cotangent_weights`. Not
        combinable with ``clamp``.

    Returns
    -------
    W : (n, n) scipy.sparse.csr_array
        Symmetric, zero diagonal, nonzero only on edges (with
        ``intrinsic_delaunay=True``, the edges of the intrinsic
        triangulation, some of which are not edges of ``F``); an edge whose
        weight is exactly zero (its opposite angles sum to pi, as two right
        angles do, or it lies only in zero-area faces) stores no entry, so
        use :func:`edges` for the edge list.

    Warns
    -----
    DegenerateFaceWarning
        Faces of zero area (collinear or coincident corners) contribute no
        weight instead of infinite cotangents; the count is given.

    See Also
    --------
    laplacian
    nt_toolbox.intrinsic_delaunay_cotangent_weights

    Notes
    -----
    Cotangents are computed as ``dot(u, v) / |u x v|`` for the two edges
    ``u, v`` leaving the corner, vectorised over faces; no ``arccos``.
    The weights are invariant to the scale of the mesh: ``V`` is first
    multiplied by a power of two (exact) that brings it to unit size, so
    coordinates of 1e-200 or 1e200 give the same weights as coordinates
    of 1. A face is degenerate when ``|u x v| <= 1e-12 * (longest edge)**2``;
    nearly flat faces above that threshold keep their large but finite
    cotangents (at most about 1e12).

    Unreferenced vertices (in no face) get an empty row and column; faces
    that repeat a vertex have zero area and are skipped like any other
    degenerate face (with ``intrinsic_delaunay=True`` they are an error: the
    flips need a manifold mesh). See :func:`check_mesh`.

    References
    ----------
    U. Pinkall and K. Polthier, Computing discrete minimal surfaces and their
    conjugates, Experimental Mathematics 2(1):15-36, 1993.

    Examples
    --------
    >>> import numpy as np
    >>> import nt_toolbox as nt
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> W = nt.cotangent_weights(V, np.array([[0, 1, 2]]))
    >>> round(float(W[1, 2]), 12)   # opposite the right angle: cot(pi/2) = 0
    0.0
    >>> round(float(W[0, 1]), 12)   # opposite a 45 degree angle
    1.0
    """
    V = as_vertices(V)
    F = as_faces(F, len(V))
    clamp = check_real(clamp, "clamp", allow_none=True)
    intrinsic_delaunay = check_bool(intrinsic_delaunay, "intrinsic_delaunay")
    if intrinsic_delaunay:
        if clamp is not None:
            raise ValueError("clamp cannot be combined with intrinsic_delaunay=True")
        return _intrinsic_delaunay(V, F)[0]
    return _cotangent_weights(V, F, clamp=clamp)


def _cotangent_weights(V, F, *, clamp=None):
    """:func:`cotangent_weights` on validated ``V``, ``F`` (no checks)."""
    n = len(V)
    cot, degenerate = corner_cotangents(V, F)  # cot = <u, v> / |u x v| per corner
    if degenerate.any():
        warnings.warn(
            f"{int(degenerate.sum())} of {len(F)} faces have zero area; they "
            "contribute no cotangent weight",
            DegenerateFaceWarning,
            stacklevel=_user_stacklevel(),
        )
    if clamp is not None:
        cot = np.where(degenerate, 0.0, np.maximum(cot, clamp))
    # Corner k is opposite the half-edge (i, j) = F[:, k+1] -> F[:, k+2]:
    # W[i, j] = W[j, i] sums the cotangents of the half-edges (i, j) and
    # (j, i), cot(alpha_ij) + cot(beta_ij), one term on a boundary edge.
    # Each half-edge's cotangent goes to the upper triangle U, at
    # (min(i, j), max(i, j)), where the two of an edge meet and are added;
    # then W = U + U^T. What this optimizes: half the entries to group and
    # sort, (3m,) instead of (6m,) for every half-edge put in both ways (5
    # to 36% less time from 18k vertices up, 3 to 6% more at 4.5k:
    # benchmarks/bench_weights.py; on a manifold mesh the same matrix, bit
    # for bit). Each edge's terms are added once, so that W[i, j] == W[j, i]
    # exactly on an edge of three or more faces too, where each row adding
    # them in its own order could differ.
    Ft = F.T.astype(np.int32 if n < 2**31 else np.int64)
    i = Ft[[1, 2, 0]].reshape(-1)  # the half-edges (F[:, k+1], F[:, k+2]), k = 0, 1, 2
    j = Ft[[2, 0, 1]].reshape(-1)
    lo = np.minimum(i, j)
    hi = np.maximum(i, j, out=i)
    U = sp.coo_array((cot.reshape(-1), (lo, hi)), shape=(n, n)).tocsr()
    # (the sum of two canonical CSR matrices is canonical, with no stored
    # zero: an edge whose two opposite angles sum to pi gets no entry)
    return U + U.T.tocsr()


def laplacian(W):
    """Graph Laplacian L = D - W of a weight matrix.

    Parameters
    ----------
    W : (n, n) sparse matrix
        Edge weights, symmetric or not; the diagonal is ignored.

    Returns
    -------
    L : (n, n) scipy.sparse.csr_array
        ``D - W`` with ``D = diag(sum_j W[i, j])`` (row sums), so every row
        of ``L`` sums to zero and ``L`` is symmetric whenever ``W`` is. With
        non-negative symmetric weights L is positive semi-definite; with
        non-symmetric ones (mean value) its eigenvalues have non-negative
        real parts, but ``x^T L x`` can be negative. libigl's ``cotmatrix``
        is ``-L / 2`` for the cotangent weights (the opposite sign, and
        ``(cot a + cot b) / 2`` per edge).

    Examples
    --------
    >>> import numpy as np, scipy.sparse as sp
    >>> import nt_toolbox as nt
    >>> L = nt.laplacian(sp.csr_array(np.array([[0., 2], [2, 0]])))
    >>> L.toarray()
    array([[ 2., -2.],
           [-2.,  2.]])
    """
    return _laplacian(as_square_sparse(W, "W"))


def _laplacian(W):
    """:func:`laplacian` of a canonical CSR float64 ``W`` (no checks).

    ``L = D - W`` with ``d_i = sum_j W[i, j]`` over the off-diagonal
    entries. What this optimizes: ``D`` is written as a CSR matrix, and the
    row sums are one product ``W 1`` (each row summed in its order; the
    whole function took 0.38 ms instead of 0.54 ms at 18k vertices against
    a ``reduceat`` over the rows, which sums rows of eight or more entries
    pairwise: the two can differ in the last bit), instead of ``diags(d)``
    converted inside the difference.
    """
    n = W.shape[0]
    diagonal = W.diagonal()
    if np.any(diagonal):  # (the weights of this package have none)
        W = W - _diagonal_matrix(diagonal)
    d = W @ np.ones(n)
    # The difference of two canonical CSR matrices is canonical and stores
    # no zero (rows without weights get no diagonal entry).
    L = _diagonal_matrix(d) - W
    L.has_canonical_format = True
    return L


def _diagonal_matrix(d):
    """``diag(d)`` as a canonical CSR array."""
    k = np.arange(len(d) + 1, dtype=np.int32 if len(d) < 2**31 else np.int64)
    D = sp.csr_array((d, k[:-1], k), shape=(len(d), len(d)))
    D.has_canonical_format = True
    return D
