"""Free-boundary parameterizations: least-squares conformal maps and ARAP.

Unlike the harmonic map, these methods do not fix the whole boundary: LSCM
pins two vertices (the least a conformal map needs to remove its similarity
freedom), ARAP pins one. The boundary takes the shape that the surface
"wants", so the distortion is lower, but neither method guarantees a
bijection: triangles may flip, and the boundary may even overlap itself
(count flips with ``distortion(V, F, UV).flipped``; ``parameterize`` does).
"""

import numbers

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ._validate import as_faces, as_index_array, as_vertices
from .operators import _exponent, cotangent_weights, laplacian
from .topology import boundary_loop

__all__ = ["lscm", "arap", "arap_energy"]


def _local_frames(V, F):
    """Isometric 2D coordinates of each triangle, and its area.

    Returns ``X`` of shape (m, 3, 2), ``X[f, k]`` the position of corner
    ``k`` of face ``f`` in a frame of the face's plane (corner 0 at the
    origin, corner 1 on the positive x axis, corner 2 above it), and the
    areas (m,).
    """
    P = V[F]
    e1 = P[:, 1] - P[:, 0]
    e2 = P[:, 2] - P[:, 0]
    l1 = np.linalg.norm(e1, axis=1)
    cross = np.linalg.norm(np.cross(e1, e2), axis=1)
    safe = np.where(l1 > 0, l1, 1.0)
    X = np.zeros((len(F), 3, 2))
    X[:, 1, 0] = l1
    X[:, 2, 0] = np.einsum("ij,ij->i", e1, e2) / safe
    X[:, 2, 1] = cross / safe
    return X, cross / 2


def _check_degenerate(area, V, F):
    longest = np.max(np.linalg.norm(V[F] - V[np.roll(F, 1, axis=1)], axis=2), axis=1)
    bad = area <= 1e-12 * longest**2
    if bad.any():
        raise ValueError(
            f"F holds {int(bad.sum())} faces of zero area (e.g. face "
            f"{int(np.argmax(bad))}); remove them before a free-boundary "
            "parameterization"
        )


def _farthest_boundary_pair(V, F):
    B = boundary_loop(F)
    P = V[B]
    D = np.sum((P[:, None, :] - P[None, :, :]) ** 2, axis=2)
    i, j = np.unravel_index(np.argmax(D), D.shape)
    return np.array([B[i], B[j]]), float(np.sqrt(D[i, j]))


def _lscm_matrix(V, F):
    """Real (2m, 2n) matrix A with ||A [u; v]||^2 the LSCM energy.

    Per face, the complex residual ``sum_k (u_k + i v_k) E_k / (2 sqrt(A))``
    (``E_k`` the complex edge opposite corner ``k`` in the face's frame) is
    the Cauchy-Riemann defect ``grad v - R90 grad u`` scaled by the square
    root of the area: its squared norm summed over faces is the LSCM energy.
    """
    n, m = len(V), len(F)
    X, area = _local_frames(V, F)
    _check_degenerate(area, V, F)
    E = X[:, [2, 0, 1]] - X[:, [1, 2, 0]]  # edge opposite corner k: x_{k+2} - x_{k+1}
    s = 1.0 / (2.0 * np.sqrt(area))[:, None]
    Er, Ei = E[..., 0] * s, E[..., 1] * s  # (m, 3)
    f = np.repeat(np.arange(m), 3)
    cols = F.ravel()
    # Re = sum u Er - v Ei ; Im = sum u Ei + v Er
    rows = np.concatenate([f, f, f + m, f + m])
    cc = np.concatenate([cols, cols + n, cols, cols + n])
    vals = np.concatenate([Er.ravel(), -Ei.ravel(), Ei.ravel(), Er.ravel()])
    return sp.coo_array((vals, (rows, cc)), shape=(2 * m, 2 * n)).tocsr()


def _factor_spd(A):
    """Factor a sparse symmetric positive definite matrix; return its solver."""
    try:
        lu = spla.splu(
            A.tocsc(),
            permc_spec="MMD_AT_PLUS_A",
            diag_pivot_thresh=0.0,
            options={"SymmetricMode": True},
        )
    except RuntimeError as exc:
        raise ValueError(
            f"the system is singular ({exc}); is the mesh connected, with "
            "the pinned vertices distinct?"
        ) from None
    diag = np.abs(lu.U.diagonal())
    if diag.size and diag.min() <= 1e-13 * diag.max():
        raise ValueError(
            "the system is numerically singular; is the mesh connected, with "
            "the pinned vertices distinct and not coincident?"
        )
    return lu.solve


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
        Vertex ids to fix, ``k >= 2``. Default: the two vertices of the
        boundary loop farthest apart in 3D.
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
        Bad pins or pin positions (fewer than 2, repeated, shapes that do not
        match), zero-area faces, or a singular system (a disconnected mesh).

    Notes
    -----
    One sparse solve: the energy is ``||A x||^2`` with a real ``(2m, 2n)``
    matrix ``A``; the pinned columns go to the right-hand side and the normal
    equations ``A_f^T A_f x_f = -A_f^T A_p x_p`` (symmetric positive definite
    when the mesh is connected) are factored once.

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
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> F = np.array([[0, 1, 2], [0, 2, 3]])
    >>> lscm(V, F, pins=[0, 1], pin_uv=[[0, 0], [2, 0]]).round(12) + 0.0
    array([[0., 0.],
           [2., 0.],
           [2., 2.],
           [0., 2.]])
    """
    V = as_vertices(V)
    F = as_faces(F, len(V))
    n = len(V)
    # The map does not depend on the scale of V, and is linear in pin_uv:
    # both are brought to unit size by powers of two (exact), so that areas
    # of meshes of size 1e-200 or 1e200 neither underflow nor overflow, and
    # the result is scaled back.
    ev = _exponent(V)
    V = np.ldexp(V, -ev)
    out = 0  # the result is 2**out times the solve's
    if pins is None:
        if pin_uv is not None:
            raise ValueError("pin_uv needs pins: pass the vertex ids it positions")
        pins, d = _farthest_boundary_pair(V, F)
        pin_uv = np.array([[0.0, 0.0], [d, 0.0]])
        out = ev
    else:
        pins = as_index_array(pins, n, "pins")
        if len(pins) < 2:
            raise ValueError(f"pins must hold at least 2 vertices; got {len(pins)}")
        if pin_uv is None:
            if len(pins) != 2:
                raise ValueError(f"pin_uv is required with {len(pins)} pins")
            d = float(np.linalg.norm(V[pins[0]] - V[pins[1]]))
            pin_uv = np.array([[0.0, 0.0], [d, 0.0]])
            out = ev
    pin_uv = as_vertices(pin_uv, "pin_uv", dim=2)
    if len(pin_uv) != len(pins):
        raise ValueError(
            f"pin_uv must have one row per pin, shape ({len(pins)}, 2); got {pin_uv.shape}"
        )
    if len(pins) == 2 and np.array_equal(pin_uv[0], pin_uv[1]):
        # (exactly: a tolerance would reject a mesh of size 1e-9 and its pins)
        raise ValueError("the two rows of pin_uv must differ")
    ep = _exponent(pin_uv)
    pin_uv = np.ldexp(pin_uv, -ep)
    out += ep
    A = _lscm_matrix(V, F)
    fixed = np.concatenate([pins, pins + n])
    free_mask = np.ones(2 * n, dtype=bool)
    free_mask[fixed] = False
    free = np.flatnonzero(free_mask)
    x = np.empty(2 * n)
    x[fixed] = np.concatenate([pin_uv[:, 0], pin_uv[:, 1]])
    A = A.tocsc()
    Af, Ap = A[:, free], A[:, fixed]
    N = (Af.T @ Af).tocsc()
    rhs = -(Af.T @ (Ap @ x[fixed]))
    x[free] = _factor_spd(N)(rhs)
    return np.ldexp(np.column_stack([x[:n], x[n:]]), out)


def _edge_data(V, F):
    """Per-face corner cotangents and isometric edge vectors.

    Returns ``cot`` (m, 3), the cotangent at corner ``k`` (weight of the
    edge opposite ``k``), and ``DX`` (m, 3, 2), the edge vector
    ``x_{k+1} - x_{k+2}`` of that edge in the face's frame.
    """
    X, area = _local_frames(V, F)
    _check_degenerate(area, V, F)
    u = X[:, [1, 2, 0]] - X  # x_{k+1} - x_k
    w = X[:, [2, 0, 1]] - X  # x_{k+2} - x_k
    dot = np.einsum("mkd,mkd->mk", u, w)
    cot = dot / (2 * area)[:, None]
    DX = X[:, [1, 2, 0]] - X[:, [2, 0, 1]]
    return cot, DX


def _best_rotations(cot, DX, DU):
    """Closest rotations to the per-face cross-covariances (vectorised SVD)."""
    S = np.einsum("mk,mki,mkj->mij", cot, DU, DX)  # sum_k w_k du_k dx_k^T
    U, _, Vt = np.linalg.svd(S)
    R = U @ Vt
    neg = np.linalg.det(R) < 0
    if neg.any():
        U[neg, :, 1] *= -1
        R[neg] = U[neg] @ Vt[neg]
    return R


def _energy(cot, DX, DU, R):
    res = DU - np.einsum("mij,mkj->mki", R, DX)
    return float(np.sum(cot * np.einsum("mki,mki->mk", res, res)))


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
        Zero exactly when every triangle is mapped by a rigid motion.

    Examples
    --------
    >>> import numpy as np
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> round(arap_energy(V, np.array([[0, 1, 2]]), V[:, [1, 0]] * [1, -1]), 12)
    0.0
    """
    V = as_vertices(V)
    F = as_faces(F, len(V))
    UV = as_vertices(UV, "UV", dim=2)
    if len(UV) != len(V):
        raise ValueError(f"UV must have one row per vertex, shape ({len(V)}, 2); got {UV.shape}")
    cot, DX = _edge_data(V, F)
    DU = UV[F[:, [1, 2, 0]]] - UV[F[:, [2, 0, 1]]]
    return _energy(cot, DX, DU, _best_rotations(cot, DX, DU))


def arap(V, F, *, init="lscm", iterations=100, tol=1e-6, return_energies=False):
    """As-rigid-as-possible parameterization (Liu et al. 2008), local/global.

    Alternates a *local* step, the rotation closest to each triangle's map
    (one SVD per triangle, vectorised over ``(m, 2, 2)`` arrays), and a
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
        al.), the Tutte embedding on the unit circle, or a given map.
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
        Zero-area faces, a disconnected mesh, a bad ``init``.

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
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> F = np.array([[0, 1, 2], [0, 2, 3]])
    >>> UV = arap(V, F, init=2 * V[:, :2])
    >>> round(arap_energy(V, F, UV), 10)
    0.0
    """
    V = as_vertices(V)
    F = as_faces(F, len(V))
    n = len(V)
    if isinstance(iterations, bool) or not isinstance(iterations, numbers.Integral):
        raise TypeError(f"iterations must be an integer; got {type(iterations).__name__}")
    if iterations < 0:
        raise ValueError(f"iterations must be >= 0; got {iterations}")
    if not isinstance(tol, numbers.Real) or isinstance(tol, bool) or not tol >= 0:
        raise ValueError(f"tol must be a non-negative number; got {tol!r}")
    # V and the initial map are brought to unit size by one power of two
    # (exact): the iterations are the same, without areas that underflow or
    # overflow; the map is scaled back, and the energies by its square.
    ev = _exponent(V)
    V = np.ldexp(V, -ev)
    cot, DX = _edge_data(V, F)
    if isinstance(init, str):
        if init == "lscm":
            UV = lscm(V, F)
        elif init == "tutte":
            from .boundary import map_to_circle
            from .solve import harmonic_map
            from .weights import uniform_weights

            B = boundary_loop(F)
            UV = harmonic_map(laplacian(uniform_weights(F, n=n)), B, map_to_circle(V, B), V=V)
            UV = np.ldexp(UV, -ev)  # the unit circle, relative to the unscaled V
        else:
            raise ValueError(f"init must be 'lscm', 'tutte' or an (n, 2) array; got {init!r}")
    else:
        UV = as_vertices(init, "init", dim=2)
        if len(UV) != n:
            raise ValueError(f"init must have shape ({n}, 2); got {UV.shape}")
        UV = np.ldexp(UV, -ev)
    # Global step: L UV = b, with vertex 0 pinned. L is the cotangent
    # Laplacian (the tour's weights, cot a + cot b), positive semi-definite.
    L = laplacian(cotangent_weights(V, F)).tocsr()
    free = np.arange(1, n)
    solve = _factor_spd(L[free][:, free])
    L_f0 = L[free][:, [0]]
    i = F[:, [1, 2, 0]].ravel()
    j = F[:, [2, 0, 1]].ravel()
    DU = UV[F[:, [1, 2, 0]]] - UV[F[:, [2, 0, 1]]]
    R = _best_rotations(cot, DX, DU)
    energies = [_energy(cot, DX, DU, R)]
    for _ in range(iterations):
        # b_i = sum over edges (i, j) of w_ij R_t (x_i - x_j): the gradient of
        # the energy with the rotations fixed is 2 (L u - b).
        r = cot[..., None] * np.einsum("mij,mkj->mki", R, DX)  # (m, 3, 2)
        b = np.zeros((n, 2))
        np.add.at(b, i, r.reshape(-1, 2))
        np.add.at(b, j, -r.reshape(-1, 2))
        rhs = b[free] - L_f0 @ UV[[0]]
        UV[free] = solve(np.asfortranarray(rhs))
        DU = UV[F[:, [1, 2, 0]]] - UV[F[:, [2, 0, 1]]]
        R = _best_rotations(cot, DX, DU)
        energies.append(_energy(cot, DX, DU, R))
        if energies[-2] - energies[-1] <= tol * energies[-2]:
            break
    UV = np.ldexp(UV, ev)
    if return_energies:
        return UV, [float(np.ldexp(E, 2 * ev)) for E in energies]
    return UV
