"""The geometry of triangles, shared by every module that measures a mesh.

One place for each idea: the edge vectors of a face, twice its area with the
zero-area test, the cotangent and the angle at each corner, the isometric
frame of a face, and the power-of-two rescaling that keeps all of them in
floating-point range. ``operators``, ``weights``, ``distortion``,
``freeboundary``, ``geometry_image`` and ``checks`` use these helpers and no
other face area or cross product of their own. Inputs are trusted: the public
functions have validated them (``_validate``).

Conventions
-----------
Corner ``k`` of face ``f`` is at ``P[f, k]`` (``P = V[F]``, shape (m, 3, d));
the edge opposite corner ``k`` is ``E[f, k] = P[f, k+2] - P[f, k+1]``
(indices mod 3), and ``u = P[k+1] - P[k]``, ``v = P[k+2] - P[k]`` are the two
edges leaving corner ``k``.

A face is degenerate (zero area) when twice its area is at most
``ZERO_AREA_RTOL = 1e-12`` times its longest squared edge: collinear or
coincident corners up to the rounding of the edges. The test does not depend
on the scale of the mesh.

Supported coordinates
---------------------
Any finite float64 coordinates. Before products of coordinates are formed
(areas, dot and cross products), the vertices are multiplied by the power of
two that brings their largest coordinate into [0.5, 1) (:func:`to_unit`).
That is exact, so the ratios (cotangents, angles, distortion) are unchanged,
and meshes from 1e-300 to 1e300 in size give the same answers as meshes of
size 1, at the cost of one multiplication per coordinate. What rounding
limits is the *relative* size of the faces: a face of size ``s`` at distance
``D`` from the origin has its corners rounded to about ``1e-16 D``, so its
angles, areas and cotangents keep about ``1e-16 D / s`` of relative accuracy
(8 digits for edges of 1 at 1e8 from the origin), and a face of a few
``1e-16 D`` can be found degenerate by the zero-area test. Translate such meshes towards the
origin first.
"""

import numpy as np

__all__ = []

class DegenerateFaceWarning(UserWarning):
    """Some faces have zero area, so their angles (and cotangents) are undefined."""


DegenerateFaceWarning.__module__ = "nt_toolbox.operators"  # where the package exports it

#: A face is degenerate when ``2 area <= ZERO_AREA_RTOL * longest_edge**2``.
ZERO_AREA_RTOL = 1e-12


# -- scale --------------------------------------------------------------------

def used_rows(n, F):
    """(n,) bool mask of the vertices that some face of ``F`` uses."""
    used = np.zeros(n, dtype=bool)
    used[F.ravel()] = True
    return used


def exponent(X, F=None):
    """The integer e with ``max|X| * 2**-e`` in [0.5, 1) (0 for zeros);
    over the rows that the faces ``F`` use, when given."""
    if F is not None:
        X = X[used_rows(len(X), F)]
    top = float(np.max(np.abs(X))) if X.size else 0.0
    return int(np.frexp(top)[1]) if top != 0.0 else 0


def to_unit(V, F=None):
    """``(Vs, e)``: V times the power of two ``2**-e`` that brings its largest
    coordinate into [0.5, 1), ``V == ldexp(Vs, e)``.

    Multiplying by a power of two is exact, so ratios of products of
    coordinates (cotangents, angles) are unchanged, while squares of
    coordinates of 1e200 or 1e-200 no longer overflow or underflow. With the
    faces ``F``, only the rows they use count, and the others are 0 in
    ``Vs`` (a vertex in no face, far away, would push every face towards
    subnormal numbers).
    """
    if F is None:
        e = exponent(V)
        return (np.ldexp(V, -e) if e else V), e
    used = used_rows(len(V), F)
    if used.all():
        return to_unit(V)
    e = exponent(V[used])
    Vs = np.zeros_like(V, dtype=np.float64)
    Vs[used] = np.ldexp(V[used], -e)
    return Vs, e


def unit_scale(V, F=None):
    """``ldexp(V, -e)`` of :func:`to_unit` (rows in no face of F set to 0)."""
    return to_unit(V, F)[0]


# -- faces --------------------------------------------------------------------

def edge_vectors(P):
    """(m, 3, d) edges: ``E[:, k] = P[:, k+2] - P[:, k+1]``, opposite corner k."""
    return P[:, [2, 0, 1]] - P[:, [1, 2, 0]]


def double_areas(P):
    """Twice the area of each face, and the (m,) mask of degenerate faces.

    ``P`` is (m, 3, 3) or (m, 3, 2), the corner positions. Twice the area is
    ``|e1 x e2|`` with ``e1 = p1 - p0``, ``e2 = p2 - p0``; in 2D it is the
    signed ``e1_x e2_y - e1_y e2_x`` (positive for counter-clockwise faces).
    A face is degenerate when ``|2 area| <= ZERO_AREA_RTOL * longest edge**2``.
    Pass unit-size corners (:func:`to_unit`): the products of coordinates
    of 1e-200 would underflow.
    """
    return _double_areas(P, P[:, 1] - P[:, 0], P[:, 2] - P[:, 0])


def _double_areas(P, e1, e2):
    """:func:`double_areas` given ``e1 = p1 - p0`` and ``e2 = p2 - p0``."""
    if P.shape[2] == 3:
        double_area = np.linalg.norm(np.cross(e1, e2), axis=1)  # |face_normals(P)|
    else:
        double_area = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
    return double_area, np.abs(double_area) <= ZERO_AREA_RTOL * longest_squared_edges(P, e1, e2)


def longest_squared_edges(P, e1=None, e2=None):
    """(m,) squared length of the longest edge of each face of ``P`` (m, 3, d)
    (``e1 = p1 - p0`` and ``e2 = p2 - p0`` when the caller has them)."""
    if e1 is None:
        e1 = P[:, 1] - P[:, 0]
        e2 = P[:, 2] - P[:, 0]
    return np.max([np.einsum("ij,ij->i", e, e) for e in (e1, e2, P[:, 2] - P[:, 1])], axis=0)


def face_normals(P):
    """(m, 3) normals ``(p1 - p0) x (p2 - p0)`` of the faces ``P`` (m, 3, 3):
    of length twice the area, pointing to the side the corners turn
    counter-clockwise around."""
    return np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0])


def face_frames(P):
    """Each face in an isometric frame of its plane.

    Returns ``X`` (m, 3, 2), ``X[f, k]`` the position of corner ``k`` of face
    ``f`` with corner 0 at the origin, corner 1 on the positive x axis and
    corner 2 above it: ``q1 = (|e1|, 0)``, ``q2 = (<e1, e2> / |e1|, |e1 x e2| /
    |e1|)``; and :func:`double_areas`'s ``(double_area, degenerate)``.
    """
    e1 = P[:, 1] - P[:, 0]
    e2 = P[:, 2] - P[:, 0]
    double_area, degenerate = _double_areas(P, e1, e2)
    l1 = np.linalg.norm(e1, axis=1)
    safe = np.where(l1 > 0, l1, 1.0)
    X = np.zeros((len(P), 3, 2))
    X[:, 1, 0] = l1
    X[:, 2, 0] = np.einsum("ij,ij->i", e1, e2) / safe
    X[:, 2, 1] = double_area / safe
    return X, double_area, degenerate


def corner_angles(P):
    """Unsigned angle at each corner, (m, 3): ``atan2(|u x v|, <u, v>)``.

    ``P`` is (m, 3, d), d = 2 or 3. No ``arccos``: accurate near 0 and pi.
    """
    out = np.empty(P.shape[:2])
    for k in range(3):
        u = P[:, (k + 1) % 3] - P[:, k]
        v = P[:, (k + 2) % 3] - P[:, k]
        dot = np.einsum("ij,ij->i", u, v)
        if P.shape[2] == 3:
            cross = np.linalg.norm(np.cross(u, v), axis=1)
        else:
            cross = np.abs(u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0])
        out[:, k] = np.arctan2(cross, dot)
    return out


# Faces per block of corner_cotangents: its temporaries stay in the caches,
# and no (3, 3, m) array is allocated (fresh memory costs more than the
# arithmetic on it).
_BLOCK = 1 << 14


def _cross_norm(u, v, out, t, s):
    """``|u x v|`` of (3, b) rows into ``out``, with ``t``, ``s`` as scratch:
    ``(u_y v_z - u_z v_y)^2 + (u_z v_x - u_x v_z)^2 + (u_x v_y - u_y v_x)^2``."""
    out[:] = 0.0
    for a, b in ((1, 2), (2, 0), (0, 1)):
        np.multiply(u[a], v[b], out=t)
        np.multiply(u[b], v[a], out=s)
        t -= s
        t *= t
        out += t
    return np.sqrt(out, out=out)


def corner_cotangents(V, F):
    """Cotangent of the angle at each corner, and the mask of degenerate faces.

    ``cot[k, f]`` (shape (3, m)) is the cotangent at vertex ``F[f, k]``,

        cot = <u, v> / |u x v|,   u = P[k+1] - P[k] = e[k+2],  v = P[k+2] - P[k] = -e[k+1],

    with ``e[k]`` the edge opposite corner ``k``; ``|u x v|`` is twice the
    face's area, the same at its three corners. Degenerate faces
    (:data:`ZERO_AREA_RTOL`) get 0. :func:`double_areas` and the plain
    loop of ``operators._cotangent_weights_reference`` give the same numbers.

    What the kernel optimizes: memory traffic. ``V`` is rescaled by a power
    of two (:func:`to_unit`), then each block of faces gathers its corners
    one coordinate at a time into contiguous rows (``V.T`` taken at ``F.T``),
    forms each edge vector once, and computes in place in buffers that stay
    in the cache.
    """
    Vt = np.ascontiguousarray(unit_scale(V, F).T)
    Ft = np.ascontiguousarray(F.T)
    m = F.shape[0]
    cot = np.empty((3, m))
    degenerate = np.empty(m, dtype=bool)
    size = min(_BLOCK, m)
    P = np.empty((3, 3, size))  # (xyz, corner, face)
    E = np.empty((3, 3, size))  # (xyz, edge opposite corner k, face)
    A2, T, S = np.empty(size), np.empty(size), np.empty(size)
    Q = np.empty((3, size))
    for lo in range(0, m, size):
        b = min(size, m - lo)
        p, e, t, s, edge2 = P[..., :b], E[..., :b], T[:b], S[:b], Q[:, :b]
        for c in range(3):  # one 1-D take per coordinate
            np.take(Vt[c], Ft[:, lo:lo + b], out=p[c])
        for k in range(3):
            np.subtract(p[:, (k + 2) % 3], p[:, (k + 1) % 3], out=e[:, k])
        # |u x v| at corner 0 (u = e[2], v = -e[1]): twice the area
        double_area = _cross_norm(e[:, 2], e[:, 1], A2[:b], t, s)
        np.einsum("ckm,ckm->km", e, e, out=edge2)  # squared edge lengths
        deg = degenerate[lo:lo + b]
        np.less_equal(double_area, ZERO_AREA_RTOL * edge2.max(axis=0), out=deg)
        double_area[deg] = 1.0
        minus_inv = np.divide(-1.0, double_area, out=double_area)  # v = -e[k+1]
        for k in range(3):
            out = cot[k, lo:lo + b]
            np.einsum("cm,cm->m", e[:, (k + 2) % 3], e[:, (k + 1) % 3], out=out)  # <u, -v>
            out *= minus_inv
    cot[:, degenerate] = 0.0
    return cot, degenerate


# -- from edge lengths (intrinsic triangulations) ------------------------------

def sixteen_area_squared(lengths):
    """(4 area)^2 of triangles from their edge lengths, rows (m, 3).

    Kahan's arrangement of Heron's formula, on the lengths sorted
    ``a >= b >= c``: ``(a + (b + c)) (c - (a - b)) (c + (a - b)) (a + (b - c))``;
    Heron's own product cancels for thin triangles. Negative when the
    lengths break the triangle inequality.
    """
    S = np.sort(lengths, axis=1)
    c, b, a = S[:, 0], S[:, 1], S[:, 2]
    return (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c))


def corner_cotangents_from_lengths(lengths):
    """Cotangents of the corners of triangles given by their edge lengths.

    ``lengths[f, k]`` is the length of the edge opposite corner ``k``; by the
    law of cosines, ``cot_k = (l_{k+1}^2 + l_{k+2}^2 - l_k^2) / (4 area)``.
    Returns ``cot`` (m, 3) and the mask of degenerate faces (the zero-area
    test of :func:`double_areas`, ``(4 area)^2 <= 4 RTOL^2 longest^4``).
    """
    s2 = sixteen_area_squared(lengths)  # (4 area)^2
    longest = lengths.max(axis=1)
    degenerate = s2 <= 4 * ZERO_AREA_RTOL**2 * longest**4
    four_area = np.sqrt(np.where(degenerate, 1.0, s2))
    sq = lengths**2
    cot = np.empty_like(lengths)
    for k in range(3):
        cot[:, k] = (sq[:, (k + 1) % 3] + sq[:, (k + 2) % 3] - sq[:, k]) / four_area
    cot[degenerate] = 0.0
    return cot, degenerate
