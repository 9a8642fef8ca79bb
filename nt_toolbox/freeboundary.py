"""Free-boundary parameterizations: least-squares conformal maps and ARAP.

Unlike the harmonic map, these methods do not fix the whole boundary: LSCM
pins two vertices (the least a conformal map needs to remove its similarity
freedom), ARAP pins one. The boundary takes the shape that the surface
"wants", so the distortion is lower, but neither method guarantees a
bijection: triangles may flip, and the boundary may even overlap itself
(count flips with ``distortion(V, F, UV).flipped``; ``parameterize`` does).
"""

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from . import _backends
from ._conditioning import check_probe, probe_error
from ._geometry import ZERO_AREA_RTOL, _cross_norm, corner_cotangents, face_frames
from ._geometry import exponent as _exponent
from ._geometry import to_unit as _to_unit
from ._geometry import used_rows as _used_rows
from ._ordering import geometric_ordering
from ._validate import (as_faces, as_index_array, as_vertices, check_bool, check_choice, check_int,
                        check_real)
from .operators import _cotangent_weights, _laplacian
from .topology import _boundary_loop, _half_edge_table, _half_edges, _loops_and_euler, _pieces

__all__ = ["lscm", "arap", "arap_energy"]


def _local_frames(V, F):
    """Isometric 2D coordinates of each triangle, and its area.

    Returns ``X`` of shape (m, 3, 2), ``X[f, k]`` the position of corner
    ``k`` of face ``f`` in a frame of the face's plane (corner 0 at the
    origin, corner 1 on the positive x axis, corner 2 above it), and the
    areas (m,). Raises ValueError for faces of zero area.
    """
    X, double_area, degenerate = face_frames(V[F])
    _check_degenerate(degenerate)
    return X, double_area / 2


def _check_degenerate(bad):
    """Raise for the faces of zero area, ``bad`` the mask of
    :func:`nt_toolbox._geometry.double_areas` (2 area <= 1e-12 longest**2,
    as everywhere)."""
    if bad.any():
        raise ValueError(
            f"F holds {int(bad.sum())} faces of zero area (e.g. face "
            f"{int(np.argmax(bad))}); remove them first (see check_mesh)"
        )


def _farthest_pair(P):
    """Indices ``(i, j)``, ``i < j``, of two rows of ``P`` farthest apart, and
    their distance; the first such pair in row-major order.

    Both ends of a farthest pair are vertices of the convex hull, so only
    those are compared, a block of rows at a time: memory stays linear in
    the number of points (a (p, p, 3) array was 0.5 GB for 4,000 boundary
    vertices). See :func:`_hull_candidates` for flat and straight sets.
    """
    idx = np.arange(len(P))
    if len(P) > 64:
        # the hull's vertices, and every point at the same place as one (a
        # tie is then broken as the full table would break it)
        _, group = np.unique(P, axis=0, return_inverse=True)
        group = group.reshape(-1)
        idx = np.flatnonzero(np.isin(group, group[_hull_candidates(P)]))
    Q = P[idx]
    best, pair = -1.0, (0, min(1, len(P) - 1))
    rows = max(1, (1 << 20) // max(len(Q), 1))
    for r0 in range(0, len(Q), rows):
        D = np.sum((Q[r0:r0 + rows, None, :] - Q[None, :, :]) ** 2, axis=2)
        k = int(np.argmax(D))
        if D.flat[k] > best:
            best = float(D.flat[k])
            a, b = divmod(k, len(Q))
            pair = (int(idx[r0 + a]), int(idx[b]))
    i, j = sorted(pair)
    return i, j, float(np.sqrt(max(best, 0.0)))


def _hull_candidates(P):
    """Sorted indices of the points of ``P`` that can end a farthest pair:
    the vertices of its convex hull.

    Qhull cannot build a 3D hull of coplanar points (a planar mesh), and of
    nearly coplanar ones (1e-14 thick) it can silently drop true hull
    vertices (it merges facets thinner than its rounding). So the 3D hull is
    taken only when the points' third singular value is above 1e-8 of the
    first; otherwise the hull in their plane (the two principal directions),
    and for (nearly) collinear points the two ends along their line, with
    every point at either end. All the points were compared before: 44 s for
    the 40,002 boundary vertices of a planar strip.
    """
    from scipy.spatial import ConvexHull, QhullError

    X = P - P.mean(axis=0)
    _, s, Vt = np.linalg.svd(X, full_matrices=False)
    if not s[0] > 0:
        return np.arange(len(P))
    # Qhull merges facets thinner than its roundoff, and can then drop true
    # hull vertices of a nearly flat set (1e-14 thick): trust its 3D hull
    # only well above that, else take the hull in the principal plane.
    if s[2] > 1e-8 * s[0]:
        try:
            return np.sort(ConvexHull(X).vertices)
        except (QhullError, ValueError):
            pass
    Y = X @ Vt[:2].T
    if s[1] > 1e-8 * s[0]:
        try:
            return np.sort(ConvexHull(Y).vertices)
        except (QhullError, ValueError):
            pass
    t = Y[:, 0]
    return np.flatnonzero((t == t.min()) | (t == t.max()))


def _farthest_boundary_pair(V, F):
    """The two boundary vertices farthest apart in 3D, over all the loops
    (an annulus, a mesh with holes), and their distance."""
    loops = _loops_and_euler(F)[0]  # (the checks of _require_boundary, computed once)
    if not loops:
        _require_boundary(F, loops)  # raises: a closed surface
    B = np.concatenate(loops)
    i, j, d = _farthest_pair(V[B])
    return np.array([B[i], B[j]]), d


def _require_connected_with_boundary(F):
    """:func:`_require_connected` and :func:`_require_boundary` from one
    half-edge table (the boundary half-edges, not chained into loops)."""
    boundary, _, pieces = _loops_and_euler(F, pieces=True, trace=False)
    _require_connected(F, pieces)
    _require_boundary(F, boundary)


def _require_boundary(F, loops=None):
    """Check F as boundary_loops does (orientation, manifold edges and
    vertices) and that it has a boundary: pins or an initial map given by
    the caller skip :func:`boundary_loop`, which checks this otherwise.
    ``loops``: F's boundary loops (or its boundary half-edges), when F has
    been checked already."""
    if loops is None:
        loops = _loops_and_euler(F)[0]
    if not len(loops):
        raise ValueError(
            "F is a closed surface (no boundary loop): cut it open before a "
            "free-boundary parameterization, with nt.cut_to_disk, or split it into "
            "charts with nt.atlas"
        )


def _lscm_weights(V, F):
    """The (m, 3) complex weights of the LSCM energy, per face ``f`` and corner ``k``:

    ``w_fk = e_k / (2 sqrt(A_f))``

    with ``e_k = x_{k+2} - x_{k+1}`` the edge opposite corner ``k`` in the
    face's isometric frame (:func:`_local_frames`) as a complex number and
    ``A_f`` the face's area. With ``z = u + i v``, the face's residual
    ``sum_k z_{F[f, k]} w_fk`` is its Cauchy-Riemann defect
    ``grad v - R90 grad u`` scaled by the square root of its area, and the
    LSCM energy is ``sum_f |sum_k z_{F[f, k]} w_fk|^2`` (Lévy et al. 2002:
    their matrix ``M``, ``W_j / sqrt(d_T)`` with ``d_T`` twice the area,
    divided by sqrt 2; the conformal energy of Desbrun et al. 2002, eq. 7).
    Raises ValueError for faces of zero area.

    With ``e1 = p1 - p0``, ``e2 = p2 - p0`` in 3D, the frame's corners are
    ``x1 = |e1|`` and ``x2 = (<e1, e2> + i |e1 x e2|) / |e1|``, and
    ``1 / (2 sqrt(A_f)) = 1 / sqrt(2 |e1 x e2|)``. What the kernel
    optimizes: memory traffic. The corners are gathered one coordinate at
    a time into contiguous rows (``V.T`` taken at ``F.T``), with no
    (m, 3, 3) array of corners or (m, 3, 2) array of frames;
    :func:`_lscm_weights_reference` is the same weights from
    :func:`_local_frames` in the plain formulas (the tests hold the two
    together).
    """
    m = len(F)
    Vt = np.ascontiguousarray(V.T)
    Ft = np.ascontiguousarray(F.T)
    e1, e2, e3 = np.empty((3, 3, m))
    for c in range(3):
        p0 = Vt[c][Ft[0]]
        np.subtract(Vt[c][Ft[1]], p0, out=e1[c])
        np.subtract(Vt[c][Ft[2]], p0, out=e2[c])
    np.subtract(e2, e1, out=e3)
    q = np.einsum("cm,cm->m", e1, e1)  # |e1|^2
    dot = np.einsum("cm,cm->m", e1, e2)  # <e1, e2>
    double_area = _cross_norm(e1, e2, np.empty(m), np.empty(m), np.empty(m))  # |e1 x e2|
    longest = np.maximum(np.maximum(q, np.einsum("cm,cm->m", e2, e2)),
                         np.einsum("cm,cm->m", e3, e3))
    _check_degenerate(double_area <= ZERO_AREA_RTOL * longest)  # as double_areas
    # the frame's x1 = |e1| and x2 = (<e1, e2> + i |e1 x e2|) / |e1|, and
    # 1 / (2 sqrt(A_f)), each rounded as _lscm_weights_reference rounds it:
    # on a planar mesh of axis-aligned faces the weights are then exact,
    # which the normal equations of a long strip need
    l1 = np.sqrt(q)
    s = 0.5 / np.sqrt(double_area / 2)
    # w_f0 = (x2 - x1) s, w_f1 = -x2 s, w_f2 = x1 s, as (re, im) column pairs
    w = np.empty((m, 3), dtype=complex)
    parts = w.view(np.float64)
    x2r = np.divide(dot, l1, out=dot)
    np.multiply(np.subtract(x2r, l1, out=parts[:, 0]), s, out=parts[:, 0])
    np.multiply(np.divide(double_area, l1, out=double_area), s, out=parts[:, 1])
    np.multiply(x2r, s, out=parts[:, 2])
    np.negative(parts[:, 2], out=parts[:, 2])
    np.negative(parts[:, 1], out=parts[:, 3])
    np.multiply(l1, s, out=parts[:, 4])
    parts[:, 5] = 0.0
    return w


def _lscm_weights_reference(V, F):
    """:func:`_lscm_weights` in the plain formulas: each face in its
    isometric frame (:func:`_local_frames`), its edges as complex numbers,
    divided by twice the square root of its area."""
    X, area = _local_frames(V, F)
    # corner 0 at the origin, corner 1 at x1 (real), corner 2 at x2: the
    # edges x2 - x1, 0 - x2, x1 - 0
    x1 = X[:, 1, 0]
    x2 = X[:, 2, 0] + 1j * X[:, 2, 1]
    w = np.column_stack([x2 - x1, -x2, x1 + 0j])
    return w * (0.5 / np.sqrt(area))[:, None]


def _lscm_system(w, F, n, pins, z_pins):
    """The LSCM energy with the vertices ``pins`` at ``z_pins`` as the complex
    least-squares problem ``min |A_f z_f - b|^2`` in the free vertices' ``z_f``.

    ``A`` is the complex (m, n) matrix of the energy ``|A z|^2``,
    ``A[f, F[f, k]] = w_fk`` (:func:`_lscm_weights`, ``w`` (m, 3)); ``A_f``
    its columns of the free vertices and ``b = -A_p z_p``, the pinned
    columns times their positions. Returns ``A_f`` ((m, k) CSR), ``b``
    (m,) and ``free`` (k,), the vertex of each unknown.
    """
    free_mask = np.ones(n, dtype=bool)
    free_mask[pins] = False
    free = np.flatnonzero(free_mask)
    index = np.full(n, -1, dtype=np.int64)  # the unknown of each free vertex
    index[free] = np.arange(len(free))
    col = index[F]
    # Row f has 3 - p_f entries, p_f its pinned corners, so indptr[f] =
    # 3 f - sum_{g < f} p_g: the p_g counted at the faces at a pin only (few),
    # found column by column (reductions along rows of three run slower).
    touched = np.flatnonzero(np.minimum(np.minimum(col[:, 0], col[:, 1]), col[:, 2]) < 0)
    pinned = np.zeros(len(F) + 1, dtype=np.int64)
    pinned[touched + 1] = np.count_nonzero(col[touched] < 0, axis=1)
    indptr = np.arange(0, 3 * len(F) + 1, 3, dtype=np.int64)
    indptr -= np.cumsum(pinned, out=pinned)
    keep = col >= 0
    A = sp.csr_array((w[keep], col[keep], indptr), shape=(len(F), len(free)))
    z = np.zeros(n, dtype=complex)  # the pins' positions, 0 at the free vertices
    z[pins] = z_pins
    b = np.zeros(len(F), dtype=complex)
    b[touched] = -np.sum(w[touched] * z[F[touched]], axis=1)
    return A, b, free


def _adjoint(A):
    """``A^H`` of a complex CSR matrix, as CSR (for fast products): the
    transpose's new arrays, conjugated in place."""
    AH = A.T.tocsr()
    np.conjugate(AH.data, out=AH.data)
    return AH


def _lscm_matrix(V, F):
    """Real (2m, 2n) matrix A with ||A [u; v]||^2 the LSCM energy: the real
    form of the complex matrix of :func:`_lscm_system`, row ``f`` the real
    part of face ``f``'s residual ``sum_k (u_k + i v_k) w_fk``
    (:func:`_lscm_weights`), row ``m + f`` its imaginary part.
    """
    n, m = len(V), len(F)
    w = _lscm_weights(V, F)
    Er, Ei = w.real, w.imag  # (m, 3)
    f = np.repeat(np.arange(m), 3)
    cols = F.ravel()
    # Re = sum u Er - v Ei ; Im = sum u Ei + v Er
    rows = np.concatenate([f, f, f + m, f + m])
    cc = np.concatenate([cols, cols + n, cols, cols + n])
    vals = np.concatenate([Er.ravel(), -Ei.ravel(), Ei.ravel(), Er.ravel()])
    return sp.coo_array((vals, (rows, cc)), shape=(2 * m, 2 * n)).tocsr()


def _lscm_hessian(V, F):
    """The (2n, 2n) matrix ``Q = A^T A`` of the LSCM energy ``[u; v]^T Q [u; v]``,
    from existing operators (libigl's ``lscm_hessian``, there ``-L - 2 M``
    with libigl's negative Laplacian):

    ``Q = [[L, 0], [0, L]] / 2 - 2 M``

    with ``L`` the cotangent Laplacian and ``[u; v]^T M [u; v]`` the signed
    area of the image, ``1/2 sum (u_i v_j - u_j v_i)`` over the boundary
    edges ``(i, j)`` oriented as their faces (Desbrun et al. 2002, eq. 7:
    conformal energy = Dirichlet energy - area).
    """
    n = len(V)
    L = _laplacian(_cotangent_weights(V, F))
    # the boundary half-edges (i, j), those without a twin, run as their faces
    i, j = _half_edges(F)[_half_edge_table(F)[1]].T
    q = np.full(len(i), 0.25)
    rows = np.concatenate([i, n + j, j, n + i])
    cols = np.concatenate([n + j, i, n + i, j])
    M = sp.csr_array((np.concatenate([q, q, -q, -q]), (rows, cols)), shape=(2 * n, 2 * n))
    return (sp.block_diag([L, L], format="csr") * 0.5 - 2.0 * M).tocsr()


def _require_connected(F, pieces=None):
    """A piece of the mesh without a pinned vertex would make the system
    singular: say so, rather than let the factorization fail. ``pieces``:
    their number, when already counted."""
    if pieces is None:
        pieces = _pieces(F)
    if pieces > 1:
        raise ValueError(
            f"F has {pieces} connected pieces; a free-boundary map needs a connected "
            "mesh: map each piece on its own (see check_mesh)"
        )


#: From this many unknowns, LSCM's and ARAP's systems are factored in the
#: geometric nested-dissection order; below, in the backend's own, whose
#: analysis costs less there than the geometric order and the analysis with
#: it (measured on both sides of the bound: benchmarks/README.md).
_GEOMETRIC_MIN = 8_000


def _factor_spd(A, X):
    """Factor a sparse symmetric (or complex Hermitian) positive definite
    matrix: its solver (the caller probes it with
    :func:`nt_toolbox._conditioning.probe_error` where it needs to know how
    many digits are left).

    ``X``: a position for each unknown, for the geometric nested-dissection
    order (:func:`nt_toolbox._ordering.geometric_ordering`) from
    :data:`_GEOMETRIC_MIN` unknowns (below, the backend's own order, AMD for
    cvxopt's CHOLMOD, costs less than the geometric one and its shorter
    analysis together); the backend is
    the first installed direct one of :data:`nt_toolbox._backends.AUTO`, as
    for the harmonic map. The mesh has been checked (connected, no
    zero-area face, distinct pins), so the system is positive definite in
    exact arithmetic: a Cholesky that meets a non-positive pivot met
    rounding, and the next backend (SuperLU at the latest, whose
    symmetric-mode LU does not stop there) is tried, for the probe to tell
    how many digits are left.
    """
    A = sp.csr_array(A)
    A.sort_indices()
    order = None
    if A.shape[0] >= _GEOMETRIC_MIN:
        order = geometric_ordering(A.indptr, A.indices, X,
                                   max_separator=8 * int(np.sqrt(A.shape[0])) + 64)
    candidates = _backends.auto_candidates(A.shape[0], True, order is not None)
    for solver in (s for s in candidates if s != "amg" and _backends.module(s) is not None):
        try:
            return _backends.factor(A, solver, spd=True, order=order)
        except _backends.NotPositiveDefinite:
            continue
        except _backends.Singular as exc:
            raise ValueError(
                f"the system is singular ({exc}); are the pinned vertices distinct?"
            ) from None
    raise AssertionError("SuperLU is always a candidate")  # pragma: no cover


# What makes the free-boundary systems ill-conditioned, for the messages.
_CAUSES = "faces of nearly zero area, pins nearly at one position, or a very long and thin mesh"


def _check_referenced(n, F):
    """A vertex in no face has an empty row: the system would be singular,
    and the error would blame the pins or the connectivity."""
    unused = np.flatnonzero(~_used_rows(n, F))
    if unused.size:
        raise ValueError(
            f"{unused.size} vertices are in no face (e.g. vertex {int(unused[0])}): "
            "remove them first (remove_unreferenced)"
        )


def lscm(V, F, *, pins=None, pin_uv=None):
    """Least-squares conformal map (LSCM) with pinned vertices.

    Minimises the conformal energy, the squared defect of the Cauchy-Riemann
    equations ``grad v = R90 grad u`` integrated over the triangles, with the
    vertices ``pins`` fixed at ``pin_uv``. With two pins this is the
    least-squares conformal map of Lévy et al. (2002), equal to the discrete
    natural conformal parameterization of Desbrun et al. (2002).

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
        A connected mesh with a boundary, no zero-area faces.
    pins : (k,) int array, optional
        Vertex ids to fix, ``k >= 2``. Default: the two boundary vertices
        farthest apart in 3D, over all the boundary loops (a disk, an
        annulus, a mesh with holes).
    pin_uv : (k, 2) float array, optional
        Their positions. Default, for two pins: ``(0, 0)`` and ``(d, 0)``
        with ``d`` their 3D distance, so that the result has roughly the
        scale of the surface. Required with more than two pins.

    Returns
    -------
    UV : (n, 2) float array
        ``UV[pins] == pin_uv``.

    Raises
    ------
    ValueError
        Bad pins or pin positions (fewer than 2, repeated, all at one place,
        shapes that do not match), zero-area faces, vertices in no face, a
        mesh in several connected pieces or without a boundary, or a system
        too ill-conditioned for double precision (see Notes).
    TypeError
        Pins that are not integers, arrays of the wrong type.

    Warns
    -----
    IllConditionedWarning
        The normal equations are ill-conditioned and their refinement did not
        reach 8 digits: the map may be less accurate than usual.

    Notes
    -----
    One sparse factorization: with ``z = u + i v`` the energy is
    ``||A z||^2`` with a complex ``(m, n)`` matrix ``A``, one row per face
    (``A[f, F[f, k]] = e_k / (2 sqrt(area_f))``, ``e_k`` the edge opposite
    corner ``k`` in the face's plane as a complex number). The pinned
    columns go to the right-hand side and the normal equations
    ``H_ff z_f = -H_fp z_p``, ``H = A^H A`` (Hermitian positive definite
    when the mesh is connected; its real form is libigl's ``lscm_hessian``
    ``[[L, 0], [0, L]] / 2 - 2 M``, the cotangent Laplacian and the
    signed-area form of the boundary) are factored once, as a complex
    Cholesky of ``n - k`` unknowns, in the geometric nested-dissection
    order from 8,000 unknowns (below, the backend's own: AMD for CHOLMOD),
    by the harmonic map's backends (CHOLMOD through cvxopt when
    installed, PARDISO first from 1,200,000 unknowns, else SuperLU). The
    normal equations square the condition number of ``A_f``, so their
    solution is refined (up to twelve steps while the corrections shrink,
    until one is below 1e-10 of the map, each one more solve; one on
    ordinary meshes) on the
    least-squares residual ``A_f^H (b - A_f z_f)``: a planar strip of
    10,001 x 3 vertices is then reproduced to 1e-11 of its size, instead of
    5e-4. Beyond that reach (40,001 x 2; 20,001 x 2 already with PARDISO)
    the error says so. The map is
    computed with the pins moved to put the first at the origin (the energy
    does not change under translations), and moved back: pins far from the
    origin cost no accuracy.

    Guarantee: a planar mesh (or any mesh admitting an exact similarity to
    the plane) is reproduced up to a similarity; in general the map is only
    approximately conformal, the boundary is free, and **bijectivity is not
    guaranteed**: triangles can flip and the boundary can self-overlap.
    The result depends on the pins unless the surface is developable.

    References
    ----------
    B. Lévy, S. Petitjean, N. Ray and J. Maillot, Least squares conformal
    maps for automatic texture atlas generation, ACM SIGGRAPH 2002.
    M. Desbrun, M. Meyer and P. Alliez, Intrinsic parameterizations of
    surface meshes, Eurographics 2002.

    Examples
    --------
    >>> import numpy as np
    >>> import nt_toolbox as nt
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> F = np.array([[0, 1, 2], [0, 2, 3]])
    >>> nt.lscm(V, F, pins=[0, 1], pin_uv=[[0, 0], [2, 0]]).round(12) + 0.0
    array([[0., 0.],
           [2., 0.],
           [2., 2.],
           [0., 2.]])
    """
    V = as_vertices(V)
    F = as_faces(F, len(V))
    return _lscm(V, F, **_lscm_arguments(V, F, pins=pins, pin_uv=pin_uv))


def _lscm_arguments(V, F, *, pins=None, pin_uv=None):
    """The checks of :func:`lscm` beyond ``V``, ``F`` (validated): every
    vertex in a face, one connected piece; given pins, a boundary, at least
    two distinct vertex ids, and ``pin_uv`` (k, 2), finite, not all equal
    (required unless there are two pins). Returns the keywords of
    :func:`_lscm`: ``pins``, ``pin_uv`` as arrays, or None where not given."""
    n = len(V)
    _check_referenced(n, F)
    if pins is None:
        _require_connected(F)
        if pin_uv is not None:
            raise ValueError("pin_uv needs pins: pass the vertex ids it positions")
        return {"pins": None, "pin_uv": None}
    _require_connected_with_boundary(F)
    pins = as_index_array(pins, n, "pins", at_least=2)
    if pin_uv is None:
        if len(pins) != 2:
            raise ValueError(f"pin_uv is required with {len(pins)} pins")
        return {"pins": pins, "pin_uv": None}
    pin_uv = as_vertices(pin_uv, "pin_uv", dim=2, rows=len(pins), per="pin")
    if np.all(pin_uv == pin_uv[0]):
        # (exactly: a tolerance would reject a mesh of size 1e-9 and its pins)
        raise ValueError(
            f"the {len(pins)} rows of pin_uv are all equal, {pin_uv[0].tolist()}: "
            "that would collapse the map to a point"
        )
    return {"pins": pins, "pin_uv": pin_uv}


def _lscm(V, F, *, pins=None, pin_uv=None):
    """:func:`lscm` of arguments checked by :func:`_lscm_arguments` (no checks)."""
    n = len(V)
    # The map does not depend on the scale of V, and is linear in pin_uv:
    # both are brought to unit size by powers of two (exact), so that areas
    # of meshes of size 1e-200 or 1e200 neither underflow nor overflow, and
    # the result is scaled back.
    V, ev = _to_unit(V, F)
    out = 0  # the result is 2**out times the solve's
    d = None  # the distance of two pins placed at (0, 0) and (d, 0)
    if pins is None:
        pins, d = _farthest_boundary_pair(V, F)
    elif pin_uv is None:
        d = float(np.linalg.norm(V[pins[0]] - V[pins[1]]))
    if d is not None:
        if not d > 0:
            raise ValueError(
                f"the pins {int(pins[0])} and {int(pins[1])} are at the same 3D position: "
                "pass two distinct vertices (or pin_uv)"
            )
        pin_uv = np.array([[0.0, 0.0], [d, 0.0]])
        out = ev
    ep = _exponent(pin_uv)
    pin_uv = np.ldexp(pin_uv, -ep)
    out += ep
    # The energy does not change under translations (a face's edges sum to
    # zero): the pins are moved to put the first at the origin, and the map
    # moved back. Solved at 1e6 from the origin, a map 5e-3 across lost
    # 3.4e-5 of its size (a thousand ulps of the offset).
    c = pin_uv[0].copy()
    # With z = u + i v the energy is |A z|^2 (Lévy et al. 2002), A complex
    # (m, n); the pinned columns go to the right-hand side, and the normal
    # equations H_ff z_f = -H_fp z_p, H = A^H A, are Hermitian positive
    # definite on a connected mesh: one complex Cholesky of n - k unknowns
    # (half the flops of the real system of 2 (n - k), whose matrix is
    # libigl's lscm_hessian, see _lscm_reference).
    z_pins = (pin_uv[:, 0] - c[0]) + 1j * (pin_uv[:, 1] - c[1])
    A, b, free = _lscm_system(_lscm_weights(V, F), F, n, pins, z_pins)
    AH = _adjoint(A)
    H = AH @ A  # H_ff
    solve = _factor_spd(H, V[free])
    z, estimate = _refined_least_squares(A, AH, b, solve)
    if not estimate <= 1e-8:  # the refinement did not reach 8 digits: the probe says why
        check_probe(max(probe_error(H, solve), estimate), "least-squares system", _CAUSES)
    UV = np.empty((n, 2))
    UV[free, 0] = z.real + c[0]
    UV[free, 1] = z.imag + c[1]
    UV[pins] = pin_uv  # exactly, not (p - c) + c
    return np.ldexp(UV, out)


def _lscm_reference(V, F, pins, pin_uv):
    """:func:`lscm` with the given pins in the plain real formulas, the
    reference of :func:`_lscm` (the tests hold the two together): ``[u; v]``
    minimises ``[u; v]^T Q [u; v]`` with the pins fixed, ``Q`` libigl's
    ``lscm_hessian`` (:func:`_lscm_hessian`), from the normal equations
    ``Q_ff x_f = -Q_fp x_p`` solved by SciPy's ``spsolve`` (no scaling, no
    refinement: for well-conditioned meshes)."""
    n = len(V)
    Q = _lscm_hessian(V, F)
    fixed = np.concatenate([pins, pins + n])
    free = np.setdiff1d(np.arange(2 * n), fixed)
    x = np.zeros(2 * n)
    x[fixed] = np.concatenate([pin_uv[:, 0], pin_uv[:, 1]])
    x[free] = spla.spsolve(sp.csc_array(Q[free][:, free]), -(Q[free][:, fixed] @ x[fixed]))
    return np.column_stack([x[:n], x[n:]])


def _refined_least_squares(A, AH, b, solve, steps=12, tol=1e-10):
    """``argmin |A x - b|`` (real or complex; ``AH`` is ``A^H``) from the
    normal equations ``A^H A x = A^H b``, whose factorization ``solve`` is,
    refined on the least-squares residual ``A^H (b - A x)``.

    The normal equations square the condition number: one solve reproduces
    a long planar strip (10,001 x 3 vertices) to 5e-4 of its size, three
    refinement steps to 7e-12. A step is kept only while the corrections
    shrink (beyond the normal equations' reach, 40,001 x 2, they grow), and
    one below ``tol`` of ``x`` ends the refinement: the error it leaves is
    that correction times the steps' contraction factor (below 1/2, and
    about the first solve's relative error, 1e-11, on ordinary meshes).
    Returns ``x`` and the size of the last correction relative to ``x``, an
    estimate of its error.
    """
    def correction(r):  # (A^H A)^-1 A^H r
        return solve((AH @ r)[:, None])[:, 0]

    x = correction(b)
    last = np.inf
    estimate = 0.0
    for _ in range(steps):
        dx = correction(b - A @ x)
        size = float(np.abs(dx).max()) if dx.size else 0.0
        top = float(np.abs(x).max()) if x.size else 0.0
        estimate = size / top if top > 0 else (0.0 if size == 0 else np.inf)
        if not size < 0.5 * last:
            break
        x += dx
        if size <= tol * top:
            break
        last = size
    return x, estimate


def _edge_vectors(V, F):
    """(m, 3, 2) edge vectors ``x_{k+1} - x_{k+2}`` of each face in its frame
    (:func:`_local_frames`: counter-clockwise), the edge opposite corner ``k``."""
    X, _ = _local_frames(V, F)  # raises for faces of zero area
    return X[:, [1, 2, 0]] - X[:, [2, 0, 1]]


def _edge_data(V, F):
    """Per-face corner cotangents and isometric edge vectors.

    Returns ``cot`` (m, 3), the cotangent at corner ``k`` (weight of the
    edge opposite ``k``, :func:`nt_toolbox._geometry.corner_cotangents`),
    and ``DX`` (m, 3, 2), :func:`_edge_vectors`.
    """
    DX = _edge_vectors(V, F)
    return np.ascontiguousarray(corner_cotangents(V, F)[0].T), DX


def _best_rotations(cot, DX, DU):
    """The rotation closest to each face's map, as ``(c, s)`` (m,) each: the
    rotation ``R_t = [[c, -s], [s, c]]``.

    ``R_t`` maximises ``<S_t, R>`` over the rotations of the plane, with the
    cross-covariance ``S_t = sum_k w_k du_k dx_k^T`` (Liu et al. 2008, eq. 5;
    the rotation of the polar decomposition of ``S_t``). As
    ``<S, R> = c (S_00 + S_11) + s (S_10 - S_01)``, ``(c, s)`` is that vector
    normalised; the identity when it is zero.
    """
    a = np.sum(cot * (DU[..., 0] * DX[..., 0] + DU[..., 1] * DX[..., 1]), axis=1)  # S_00 + S_11
    b = np.sum(cot * (DU[..., 1] * DX[..., 0] - DU[..., 0] * DX[..., 1]), axis=1)  # S_10 - S_01
    r = np.hypot(a, b)
    zero = r == 0
    r[zero] = 1.0
    return np.where(zero, 1.0, a / r), b / r


def _rotated(R, DX):
    """``R_t dx_k`` for every face ``t`` and edge ``k``, (m, 3, 2)."""
    c, s = R[0][:, None], R[1][:, None]
    out = np.empty(DX.shape)
    out[..., 0] = c * DX[..., 0] - s * DX[..., 1]
    out[..., 1] = s * DX[..., 0] + c * DX[..., 1]
    return out


def _energy(cot, DX, DU, R):
    """``sum_t sum_k w_k |du_k - R_t dx_k|^2``, the energy of :func:`arap_energy`."""
    res = DU - _rotated(R, DX)
    return float(np.sum(cot * (res[..., 0] ** 2 + res[..., 1] ** 2)))


def _arap_step_reference(V, F, UV):
    """One local/global step of :func:`arap` in the plain formulas, vertex 0
    kept where it is: the reference of :class:`_LocalGlobal` (the tests
    hold the two together).

    Local step: each face's closest rotation ``R_t``
    (:func:`_best_rotations`). Global step: the map of least energy with the
    ``R_t`` fixed, where the gradient ``2 (L UV - b)`` vanishes, with

    ``b_i = sum over the half-edges (i, j) of w_ij R_t (x_i - x_j)``

    (``t`` the face of the half-edge, ``w_ij`` the cotangent of the corner
    opposite it; Liu et al. 2008, the global phase).
    """
    n = len(V)
    cot, DX = _edge_data(V, F)
    F1, F2 = F[:, [1, 2, 0]], F[:, [2, 0, 1]]  # the edge opposite corner k, F1 -> F2
    R = _best_rotations(cot, DX, UV[F1] - UV[F2])
    r = (cot[..., None] * _rotated(R, DX)).reshape(-1, 2)
    # each half-edge's term added at its first vertex, subtracted at its second
    ij = np.concatenate([F1.ravel(), F2.ravel()])
    b = np.column_stack([np.bincount(ij, np.concatenate([r[:, d], -r[:, d]]), minlength=n)
                         for d in range(2)])
    L = _laplacian(_cotangent_weights(V, F))
    out = UV.copy()
    out[1:] = spla.spsolve(sp.csc_array(L[1:, 1:]), b[1:] - L[1:, :1] @ UV[:1])
    return out


class _LocalGlobal:
    """The local and global steps of :func:`arap` in closed form per face,
    the operator of the global step built once; the tests hold them to the
    cotangent formulas (:func:`_best_rotations`, :func:`_energy`,
    :func:`_arap_step_reference`).

    In complex numbers (a vector ``(u, v)`` of the plane is ``u + iv``, the
    map ``uv`` is (n,) complex, a rotation the product by ``rho``,
    ``|rho| = 1``): face ``t``'s edges ``dx_k = x_{k+1} - x_{k+2}`` in its
    frame go to ``du_k = uv_{k+1} - uv_{k+2}`` by the linear map
    ``J zeta = alpha zeta + beta conj(zeta)`` (its conformal and
    anti-conformal parts), and, ``A`` the face's area,

    - ``alpha = i (du_1 conj(dx_2) - du_2 conj(dx_1)) / 4A``,
      ``beta = -i (du_1 dx_2 - du_2 dx_1) / 4A`` (two edges determine ``J``);
    - local step: the cross-covariance ``S_t = sum_k w_k du_k dx_k^T`` of
      Liu et al. (2008, eq. 5) is ``2A J`` (``sum_k w_k dx_k dx_k^T = 2A I``,
      ``w_k`` the cotangent at corner ``k``), so the rotation closest to
      ``J`` is ``rho = alpha / |alpha|`` (1 where ``alpha = 0``);
    - energy: ``sum_k w_k |du_k - rho dx_k|^2 = 2A |J - R|_F^2 =
      4A ((|alpha| - 1)^2 + |beta|^2)``, Liu et al.'s ``A |J - R|_F^2`` (their
      factor 1/2 left out, as in :func:`arap_energy`);
    - global step: ``L uv = b = H rho``, with ``H[F[t, j], t] = -i dx_j``, the
      edge opposite corner ``j`` turned by -90 degrees (the cotangent sum
      ``w_{j-1} dx_{j-1} - w_{j+1} dx_{j+1}`` of :func:`_arap_step_reference`'s
      ``b``).

    No cotangent appears but in ``L``: on a sliver (cotangents of 4.5e11 in
    the tests) the cotangent sums cancel, to a rotation of rounding errors
    and an energy off by a percent; these formulas keep their digits.
    """

    def __init__(self, F, DX, n):
        m = len(F)
        dx = DX[..., 0] + 1j * DX[..., 1]
        self.F0, self.F1, self.F2 = (np.ascontiguousarray(F[:, k]) for k in range(3))
        self.dx1, self.dx2 = dx[:, 1].copy(), dx[:, 2].copy()
        self.dx1_conj, self.dx2_conj = self.dx1.conj(), self.dx2.conj()
        self.four_area = self._four_alpha(self.dx1, self.dx2).real  # 4A: alpha = 1 at uv = x
        # H^T: three entries per row, at F[t] in row t
        self.H = sp.csr_array(((-1j * dx).ravel(), F.ravel(), np.arange(0, 3 * m + 1, 3)),
                              shape=(m, n)).T

    def _four_alpha(self, du1, du2):
        return 1j * (du1 * self.dx2_conj - du2 * self.dx1_conj)

    def local(self, uv):
        """The rotations ``rho`` (m,) of the map ``uv`` (n,) and its energy."""
        p0 = uv[self.F0]
        du1, du2 = uv[self.F2] - p0, p0 - uv[self.F1]
        z = self._four_alpha(du1, du2)  # 4A alpha
        four_beta = np.abs(du1 * self.dx2 - du2 * self.dx1)  # 4A |beta|
        r = np.abs(z)
        zero = r == 0
        q = self.four_area
        energy = float(np.sum(((r - q) ** 2 + four_beta**2) / q))
        r[zero] = 1.0
        rho = np.empty_like(z)
        np.divide(z.real, r, out=rho.real)  # real / real: the complex division
        np.divide(z.imag, r, out=rho.imag)  # overflows for subnormal z
        rho[zero] = 1.0
        return rho, energy

    def rhs(self, rho):
        """``b = H rho`` (n,)."""
        return self.H @ rho


def arap_energy(V, F, UV):
    """As-rigid-as-possible energy of a parameterization.

    ``E = sum_t sum_(i,j) in t cot(theta_ij) |(u_i - u_j) - R_t (x_i - x_j)|^2``
    with, per triangle, the rotation ``R_t`` closest to the map (Liu et al.
    2008, without their factor 1/2).

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    UV : (n, 2) float array

    Returns
    -------
    energy : float
        Zero exactly when every triangle is mapped by a rigid motion; inf
        when it exceeds the float range (coordinates beyond about 1e154), 0
        when it is below it (coordinates below about 1e-162).

    Raises
    ------
    ValueError
        Zero-area faces, ``UV`` without one row per vertex, non-finite
        values.

    Examples
    --------
    >>> import numpy as np
    >>> import nt_toolbox as nt
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> round(nt.arap_energy(V, np.array([[0, 1, 2]]), V[:, [1, 0]] * [1, -1]), 12)
    0.0
    """
    V = as_vertices(V)
    F = as_faces(F, len(V))
    UV = as_vertices(UV, "UV", dim=2, rows=len(V))
    # At any scale of V and UV: the cotangents and rotations do not depend
    # on it, and E = 4**e * E(2**(ev - e) X, 2**(eu - e) U) with the larger
    # exponent e, so that no term overflows (the smaller one may underflow,
    # where it is negligible anyway).
    Vs, ev = _to_unit(V, F)
    eu = _exponent(UV, F)
    e = max(ev, eu)
    cot, DX = _edge_data(Vs, F)
    U = np.ldexp(UV[F], -e)  # (m, 3, 2): the rows of the faces only
    DU = U[:, [1, 2, 0]] - U[:, [2, 0, 1]]
    R = _best_rotations(cot, DX, DU)
    with np.errstate(over="ignore"):  # inf beyond the float range, as documented
        return float(np.ldexp(_energy(cot, np.ldexp(DX, ev - e), DU, R), 2 * e))


def arap(V, F, *, init="lscm", iterations=100, tol=1e-6, return_energies=False):
    """As-rigid-as-possible parameterization (Liu et al. 2008), local/global.

    Alternates a *local* step, the rotation closest to each triangle's map
    (in closed form: the phase of the map's conformal part), and a
    *global* step, the Poisson problem ``L UV = b`` with the cotangent
    Laplacian ``L``, whose factorization is computed once. Each step lowers
    the energy of :func:`arap_energy`.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
        A connected mesh, no zero-area faces.
    init : {'lscm', 'tutte'} or (n, 2) float array, optional
        Starting map: the least-squares conformal map (default, as Liu et
        al.), the Tutte embedding on a circle as long as the boundary (a
        disk only), or a given map.
    iterations : int, optional
        Maximum number of local/global iterations.
    tol : float, optional
        Stop when the energy decreases by less than ``tol`` times its value.
    return_energies : bool, optional
        Also return the energy of the initial map and after each iteration.

    Returns
    -------
    UV : (n, 2) float array
        Vertex 0 keeps its initial position (the energy is invariant to
        translations and rotations of the plane).
    energies : list of float
        Only with ``return_energies``.

    Raises
    ------
    ValueError
        Zero-area faces, vertices in no face, a mesh in several connected
        pieces or without a boundary, a bad ``init``, a negative
        ``iterations`` or ``tol``.
    TypeError
        ``iterations`` not an integer, ``tol`` not a number, ``init`` of the
        wrong type.

    Warns
    -----
    IllConditionedWarning
        The Laplacian of the global step is ill-conditioned (faces of nearly
        zero area).

    Notes
    -----
    Guarantee: isometric up to the least-squares residual. A developable
    surface (a rolled-up plane) is unrolled with stretch 1; otherwise areas
    and angles are both balanced. The boundary is free and **bijectivity is
    not guaranteed**, though flips are rare from a flip-free initial map.

    References
    ----------
    L. Liu, L. Zhang, Y. Xu, C. Gotsman and S. J. Gortler, A local/global
    approach to mesh parameterization, Computer Graphics Forum (SGP)
    27(5):1495-1504, 2008.

    Examples
    --------
    >>> import numpy as np
    >>> import nt_toolbox as nt
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> F = np.array([[0, 1, 2], [0, 2, 3]])
    >>> UV = nt.arap(V, F, init=2 * V[:, :2])
    >>> round(nt.arap_energy(V, F, UV), 10)
    0.0
    """
    return_energies = check_bool(return_energies, "return_energies")
    V = as_vertices(V)
    F = as_faces(F, len(V))
    return _arap(V, F, **_arap_arguments(V, F, init=init, iterations=iterations, tol=tol),
                 return_energies=return_energies)


def _arap_arguments(V, F, *, init="lscm", iterations=100, tol=1e-6):
    """The checks of :func:`arap` beyond ``V``, ``F`` (validated) and
    ``return_energies``: every vertex in a face, one connected piece,
    ``iterations``, ``tol`` and ``init`` (an array needs a boundary).
    Returns the keywords of :func:`_arap`: ``init`` (``'lscm'``, ``'tutte'``
    or an (n, 2) float64 array), ``iterations``, ``tol``."""
    n = len(V)
    _check_referenced(n, F)
    iterations = check_int(iterations, "iterations", at_least=0)
    tol = check_real(tol, "tol", at_least=0)
    if isinstance(init, str):
        _require_connected(F)
        check_choice(init, "init", ("lscm", "tutte"), alternative="an (n, 2) array")
    else:
        init = as_vertices(init, "init", dim=2, rows=n)
        _require_connected_with_boundary(F)
    return {"init": init, "iterations": iterations, "tol": tol}


def _arap(V, F, *, init="lscm", iterations=100, tol=1e-6, return_energies=False):
    """:func:`arap` of arguments checked by :func:`_arap_arguments` (no checks)."""
    n = len(V)
    # V and the initial map are brought to unit size by one power of two
    # (exact): the iterations are the same, without areas that underflow or
    # overflow; the map is scaled back, and the energies by its square.
    V, ev = _to_unit(V, F)
    DX = _edge_vectors(V, F)
    if isinstance(init, str):
        if init == "lscm":
            UV = _lscm(V, F)
        else:  # 'tutte'
            from .boundary import _map_to_circle
            from .solve import _harmonic_map
            from .weights import _uniform_weights

            B = _boundary_loop(F)
            UV = _harmonic_map(_laplacian(_uniform_weights(F, n)), B, _map_to_circle(V, B), V=V)
            # on the circle as long as the boundary, the size of the surface
            # (a unit circle would leave a tiny or huge mesh's map to the
            # rounding of vertex 0's position)
            UV *= np.linalg.norm(V[B] - V[np.roll(B, -1)], axis=1).sum() / (2 * np.pi)
    else:
        given = init.copy()  # returned as it is when no global step runs
        UV = np.ldexp(init, -ev)
    # Global step: L UV = b, with vertex 0 pinned. L is the cotangent
    # Laplacian (the tour's weights, cot a + cot b), positive semi-definite.
    L = _laplacian(_cotangent_weights(V, F))
    L = L[1:, 1:]
    solve = _factor_spd(L, V[1:])
    check_probe(probe_error(L, solve), "Laplacian of the global step", _CAUSES)
    # The energy does not change under translations: the map is moved to put
    # vertex 0 at the origin and moved back (an initial map at 1e6 from the
    # origin lost a thousand ulps of the offset in the right-hand side).
    c = UV[0].copy()
    UV0, UV = UV, UV - c
    step = _LocalGlobal(F, DX, n)
    uv = UV.view(np.complex128)[:, 0]  # u + iv, the same memory as UV
    rho, E = step.local(uv)
    energies = [E]
    for _ in range(iterations):
        # the global step with the rotations rho fixed, then the local step
        UV[1:] = solve(step.rhs(rho)[1:].view(np.float64).reshape(-1, 2))  # (UV[0] = 0)
        rho, E = step.local(uv)
        energies.append(E)
        if energies[-2] - energies[-1] <= tol * energies[-2]:
            break
    if len(energies) == 1:  # no global step: the initial map as it is (exactly:
        # (init - c) + c, or its scaling into subnormal numbers, may round)
        UV = np.ldexp(UV0, ev) if isinstance(init, str) else given
    else:
        UV = np.ldexp(UV + c, ev)
    if return_energies:
        with np.errstate(over="ignore"):  # inf beyond the float range, as documented
            return UV, [float(np.ldexp(E, 2 * ev)) for E in energies]
    return UV
