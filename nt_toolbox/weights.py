"""Edge weights beyond the cotangent: Tutte, mean value, intrinsic Delaunay.

Every function returns a sparse ``(n, n)`` weight matrix ``W`` with zero
diagonal, nonzero only on mesh edges (for the intrinsic Delaunay weights,
the edges of the intrinsic triangulation: ``return_triangulation=True``
gives them), to be turned into a Laplacian by
:func:`nt_toolbox.laplacian` (``L = D - W`` with row sums, so non-symmetric
weights work too) and solved by :func:`nt_toolbox.harmonic_map`.

With the boundary placed on a strictly convex curve (the circle), or on a
convex polygon (the square) where no interior edge joins two boundary
vertices of one side, positive weights give a bijective map (Tutte 1963;
Floater 2003): this holds for :func:`uniform_weights` and
:func:`mean_value_weights` on every mesh, for the cotangent weights only when
every weight is positive, and for :func:`intrinsic_delaunay_cotangent_weights`
only in part: its interior weights are non-negative by construction, so the
theorem applies to the *intrinsic* triangulation (when no weight is exactly
zero), but the mesh's own triangles, drawn with straight edges, may still
flip.
"""

import math
import warnings
from collections import deque

import numpy as np
import scipy.sparse as sp

from ._geometry import DegenerateFaceWarning, corner_cotangents_from_lengths, double_areas, edge_vectors, to_unit
from ._validate import _user_stacklevel, as_faces, as_vertices, check_bool, check_int
from .topology import _half_edge_table

__all__ = ["uniform_weights", "mean_value_weights", "intrinsic_delaunay_cotangent_weights"]


def _edge_matrix(i, j, w, n):
    """Sum the entries ``w`` at ``(i, j)`` into an (n, n) canonical csr_array
    (32-bit indices when they fit).

    What this optimizes: memory. SciPy's COO-to-CSR conversion groups the
    entries by row (one counting sort), sorts each short row in place and
    adds the repeated entries: the (6m,) index and value arrays are written
    into fresh memory once, not twice as by two counting sorts (by column,
    then by row), whose new pages cost more than the per-row sorts save. A
    repeated entry's terms are added in the order of the row's sort: two
    terms, as on a manifold mesh, give the same sum either way, so that
    ``W[i, j] == W[j, i]`` exactly for symmetric ``w``.
    """
    idx = np.int32 if max(n, len(w)) < 2**31 else np.int64
    W = sp.coo_array((w, (i.astype(idx, copy=False), j.astype(idx, copy=False))),
                     shape=(n, n)).tocsr()
    if not W.has_canonical_format:  # (tocsr sums the repeated entries itself)
        W.sum_duplicates()
    return W


def uniform_weights(F, *, n=None):
    """Uniform ("Tutte", "combinatorial") weights: 1 on every edge.

    Parameters
    ----------
    F : (m, 3) int array
    n : int, optional
        Number of vertices; ``F.max() + 1`` by default.

    Returns
    -------
    W : (n, n) scipy.sparse.csr_array
        Symmetric, ``W[i, j] = 1`` when ``(i, j)`` is an edge, else 0.

    Notes
    -----
    The harmonic map with these weights puts every interior vertex at the
    barycentre of its neighbours: Tutte's barycentric embedding. With the
    boundary on a strictly convex curve, or a convex polygon where no
    interior edge joins two boundary vertices of one side, it is a bijection
    whatever the geometry (Tutte 1963 for planar graphs; Floater 2003 for
    triangulated disks), but
    it ignores the geometry: triangles are neither conformal nor of
    proportional area.

    References
    ----------
    W. T. Tutte, How to draw a graph, Proc. London Math. Soc. 13:743-768, 1963.
    M. S. Floater, One-to-one piecewise linear mappings over triangulations,
    Math. Comp. 72(242):685-696, 2003.

    Examples
    --------
    >>> import numpy as np
    >>> import nt_toolbox as nt
    >>> nt.uniform_weights(np.array([[0, 1, 2]])).toarray()
    array([[0., 1., 1.],
           [1., 0., 1.],
           [1., 1., 0.]])
    """
    F = as_faces(F)
    n = check_int(n, "n", allow_none=True)
    if n is None:
        n = int(F.max()) + 1
    elif n <= F.max():
        raise ValueError(f"n must exceed the largest index in F ({F.max()}); got {n}")
    return _uniform_weights(F, n)


def _uniform_weights(F, n):
    """:func:`uniform_weights` of a validated ``F`` and ``n > F.max()`` (no checks)."""
    i = np.concatenate([F[:, 0], F[:, 1], F[:, 2]])
    j = np.concatenate([F[:, 1], F[:, 2], F[:, 0]])
    keep = i != j  # a face repeating a vertex has no edge from it to itself
    i, j = i[keep], j[keep]
    W = _edge_matrix(np.concatenate([i, j]), np.concatenate([j, i]), np.ones(2 * len(i)), n)
    W.data[:] = 1.0  # an edge shared by two faces was counted twice
    return W


def mean_value_weights(V, F):
    """Mean-value weights (Floater 2003): positive and *not* symmetric.

    For the edge from vertex ``i`` to its neighbour ``j``,

        W[i, j] = (tan(a / 2) + tan(b / 2)) / |x_i - x_j|,

    where ``a`` and ``b`` are the angles *at* ``i`` of the two triangles
    sharing the edge (one angle on a boundary edge).

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array

    Returns
    -------
    W : (n, n) scipy.sparse.csr_array
        Positive on every edge, ``W[i, j] != W[j, i]`` in general; rows are
        the (unnormalised) mean value coordinates of ``x_i`` in its 1-ring.

    Warns
    -----
    DegenerateFaceWarning
        Faces of zero area contribute no weight.

    Notes
    -----
    The half-angle tangents are computed without trigonometry, as
    ``tan(a / 2) = |u x v| / (|u| |v| + u . v)`` for the two edges ``u, v``
    leaving the corner when the angle is acute, ``(|u| |v| - u . v) / |u x
    v|`` when it is obtuse (no cancellation near pi), vectorised over faces,
    on a copy of ``V`` brought to unit size by a power of two (the weights
    scale as ``1 / |V|``, at any scale). Every angle of a triangle lies
    in (0, pi), so every weight is positive: with a strictly convex boundary
    (or a convex polygon where no interior edge joins two boundary vertices
    of one side) the harmonic map is a bijection (no flipped triangle) on
    every mesh. The
    weights have linear precision: a planar mesh whose boundary is placed at
    its own positions is reproduced exactly. The Laplacian ``D - W`` is not
    symmetric; :class:`nt_toolbox.HarmonicSolver` factors it with a general
    sparse LU.

    References
    ----------
    M. S. Floater, Mean value coordinates, Computer Aided Geometric Design
    20(1):19-27, 2003.

    Examples
    --------
    >>> import numpy as np
    >>> import nt_toolbox as nt
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> W = nt.mean_value_weights(V, np.array([[0, 1, 2]]))
    >>> round(float(W[0, 1]), 12)   # tan(pi/4) / 1
    1.0
    >>> round(float(W[1, 0]), 12)   # tan(pi/8) / 1
    0.414213562373
    """
    V = as_vertices(V)
    F = as_faces(F, len(V))
    return _mean_value_weights(V, F)


def _mean_value_weights(V, F):
    """:func:`mean_value_weights` of validated ``V``, ``F`` (no checks)."""
    # On a unit-size copy (a power of two, exact): W(2**e X) = W(X) / 2**e.
    Vs, ev = to_unit(V, F)
    P = Vs[F]  # (m, 3, 3)
    E = edge_vectors(P)  # E[:, k] opposite corner k
    length = np.linalg.norm(E, axis=2)
    cr, bad = double_areas(P)  # |u x v|, the same at the three corners; degenerate faces
    rows, cols, vals = [], [], []
    half_tan = np.empty(F.shape)
    for k in range(3):
        u, v = E[:, (k + 2) % 3], -E[:, (k + 1) % 3]  # P[k+1] - P[k], P[k+2] - P[k]
        nu, nv = length[:, (k + 2) % 3], length[:, (k + 1) % 3]
        dot = np.einsum("ij,ij->i", u, v)
        # tan(a/2) = sin a / (1 + cos a) = (1 - cos a) / sin a: the first
        # for acute corners, the second for obtuse ones (the first cancels
        # as a nears pi, where 1 + cos a vanishes)
        with np.errstate(divide="ignore", invalid="ignore"):
            half_tan[:, k] = np.where(dot >= 0, cr / (nu * nv + dot), (nu * nv - dot) / cr)
    if bad.any():
        warnings.warn(
            f"{int(bad.sum())} of {len(F)} faces have zero area; they "
            "contribute no mean-value weight",
            DegenerateFaceWarning,
            stacklevel=_user_stacklevel(),
        )
        half_tan[bad] = 0.0
    for k in range(3):
        for s in (1, 2):
            j = (k + s) % 3
            l_kj = length[:, (k + 2 * s) % 3]  # |P[j] - P[k]|: the edge opposite the third corner
            rows.append(F[:, k])
            cols.append(F[:, j])
            vals.append(half_tan[:, k] / np.where(l_kj > 0, l_kj, 1.0))
    W = _edge_matrix(np.concatenate(rows), np.concatenate(cols), np.concatenate(vals), len(V))
    W.eliminate_zeros()
    if ev:
        W.data = np.ldexp(W.data, -ev)
    return W


def _layout_apex(l_base, l_left, l_right):
    """Apex of a triangle on the base (0,0)-(l_base,0), above the base.

    ``l_left`` is the distance from (0, 0), ``l_right`` from (l_base, 0).
    """
    x = (l_base**2 + l_left**2 - l_right**2) / (2 * l_base)
    y = np.sqrt(max(l_left**2 - x**2, 0.0))
    return x, y


def intrinsic_delaunay_cotangent_weights(V, F, *, return_triangulation=False):
    """Cotangent weights of the intrinsic Delaunay triangulation.

    The mesh is kept as a metric (its edge lengths) and interior edges that
    are not Delaunay (opposite angles summing to more than pi, i.e. a
    negative cotangent weight) are flipped *intrinsically*, along the
    surface, until every interior edge is Delaunay (Bobenko & Springborn
    2007; Fisher et al. 2007). The cotangent weights of that triangulation
    are then summed per pair of vertices, as libigl's
    ``intrinsic_delaunay_cotmatrix`` does. The vertices, and so the unknowns
    of the harmonic map, are unchanged; only the edges between them change.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
        An oriented manifold mesh (each edge shared by at most two faces,
        consistently oriented).
    return_triangulation : bool, optional
        Also return the intrinsic faces and their edge lengths.

    Returns
    -------
    W : (n, n) scipy.sparse.csr_array
        Symmetric, ``cot a + cot b`` per edge of the intrinsic triangulation
        (the tour's convention, no 1/2); non-negative on every interior edge
        up to rounding (a flip is made below -1e-12 times the edge's largest
        cotangent). Zero weights store no entry.
        A boundary edge has one angle, which may be obtuse.
    F_intrinsic : (m, 3) int array
        Only with ``return_triangulation``.
    lengths : (m, 3) float array
        Only with ``return_triangulation``: ``lengths[f, k]`` is the length
        of the intrinsic edge opposite corner ``k`` of ``F_intrinsic[f]``.

    Raises
    ------
    ValueError
        An edge shared by more than two faces, or by two faces with the same
        orientation; a face that repeats a vertex.

    Warns
    -----
    DegenerateFaceWarning
        Faces of zero area contribute no weight.

    Notes
    -----
    Flips are processed with a queue (a Python loop over the flips only;
    the initial test and the final weights are vectorised). Intrinsic flips
    always succeed on a non-Delaunay edge, and the procedure terminates.
    The interior weights are non-negative, so with a strictly convex
    boundary the harmonic map embeds the *intrinsic* triangulation (Tutte-Floater, when no
    weight is exactly zero); drawn with the original faces ``F`` a triangle
    can still fold, though it is rarer than with the exact cotangent weights.
    It can also collapse: the flips can leave a vertex with only two
    neighbours (inside two intrinsic triangles that share both its edges,
    between two parallel edges joining the same pair of vertices), and the
    harmonic map then puts it on the segment between them; or, when one of
    those edges is not Delaunay either, flip it into a self-folded triangle
    (a face that repeats a vertex, as in libigl's
    ``intrinsic_delaunay_cotmatrix``), which leaves the vertex one
    neighbour, and the map puts it there. ``parameterize`` counts such
    triangles as flips. The Delaunay test of each edge is relative to its
    own two cotangents (``cot a + cot b < -1e-12 max(1, |cot a|, |cot b|)``).

    References
    ----------
    A. I. Bobenko and B. A. Springborn, A discrete Laplace-Beltrami operator
    for simplicial surfaces, Discrete Comput. Geom. 38:740-756, 2007.
    M. Fisher, B. Springborn, P. Schröder and A. I. Bobenko, An algorithm for
    the construction of intrinsic Delaunay triangulations with applications
    to digital geometry processing, Computing 81:199-213, 2007.

    Examples
    --------
    >>> import numpy as np
    >>> import nt_toolbox as nt
    >>> V = np.array([[-1., 0, 0], [0, -0.2, 0], [1, 0, 0], [0, 0.2, 0]])
    >>> F = np.array([[0, 1, 2], [0, 2, 3]])   # long diagonal 0-2: not Delaunay
    >>> W = nt.intrinsic_delaunay_cotangent_weights(V, F)
    >>> float(W[0, 2]), bool(W[1, 3] > 0)       # flipped to the diagonal 1-3
    (0.0, True)
    """
    return_triangulation = check_bool(return_triangulation, "return_triangulation")
    V = as_vertices(V)
    F = as_faces(F, len(V))
    W, F_int, lengths = _intrinsic_delaunay(V, F)
    if return_triangulation:
        return W, F_int, lengths
    return W


def _intrinsic_delaunay(V, F):
    """``(W, F_intrinsic, lengths)`` of :func:`intrinsic_delaunay_cotangent_weights`
    on validated ``V``, ``F`` (no checks): lengths and twins, the edges that
    are not Delaunay, the flips, the weights."""
    n = len(V)
    _refuse_repeated_vertices(F)
    # Lengths of a unit-size copy (a power of two, exact): Heron's formula
    # squares them twice; the cotangents do not depend on the scale, the
    # lengths are scaled back.
    Vs, ev = to_unit(V, F)
    Fr = F.ravel().copy()  # the flips rewrite the faces
    L, twin = _half_edge_lengths_and_twins(Vs, F)
    _flip_to_delaunay(Fr, L, twin, _non_delaunay_edges(L.reshape(-1, 3), twin))
    F_int, lengths = Fr.reshape(-1, 3), L.reshape(-1, 3)
    return _weights_from_lengths(F_int, lengths, n), F_int, np.ldexp(lengths, ev)


def _refuse_repeated_vertices(F):
    repeated = (F[:, 0] == F[:, 1]) | (F[:, 1] == F[:, 2]) | (F[:, 2] == F[:, 0])
    if repeated.any():  # (its directed edges would look like a wrong orientation)
        f = int(np.argmax(repeated))
        raise ValueError(
            f"F has {int(repeated.sum())} faces that repeat a vertex, e.g. face {f} = "
            f"{F[f].tolist()}: the intrinsic flips need a manifold mesh; remove them "
            "(see check_mesh)"
        )


def _half_edge_lengths_and_twins(V, F):
    """Length and twin of each half-edge, in this module's numbering.

    Half-edge ``h = 3 f + k`` is the edge of face ``f`` opposite its corner
    ``k``, running ``F[f, k+1] -> F[f, k+2]``: topology's half-edge
    ``3 f + (k + 1) % 3``, whose twin comes from the shared table
    (:func:`nt_toolbox.topology._half_edge_table`, which raises for a mesh
    that is not an oriented edge-manifold). Returns ``L`` (3m,) and ``twin``
    (3m,), -1 on the boundary.
    """
    m = len(F)
    tail = F[:, [1, 2, 0]].ravel()
    head = F[:, [2, 0, 1]].ravel()
    L = np.linalg.norm(V[tail] - V[head], axis=1)
    h = np.arange(3 * m)
    twin_t = _half_edge_table(F)[0].astype(np.int64)[h - h % 3 + (h % 3 + 1) % 3]
    twin = np.where(twin_t < 0, -1, twin_t - twin_t % 3 + (twin_t % 3 + 2) % 3)
    return L, twin


def _non_delaunay_edges(lengths, twin):
    """Interior half-edges (one per edge) whose two opposite cotangents sum
    below ``-1e-12 max(1, |cot a|, |cot b|)``: the first flips to make."""
    m = len(lengths)
    cot, flat = corner_cotangents_from_lengths(lengths)
    # A face flat to rounding (lengths alone cannot tell a height of 1e-9
    # over a base of 0.25 from none) has an angle of pi opposite its longest
    # edge, cotangent -inf: that edge is flipped first (as _cot_at says).
    # (Only with three edges of nonzero length: a face with coincident
    # corners keeps weight 0, as its flip would need a base of length 0.)
    flat &= lengths.min(axis=1) > 0
    if flat.any():
        rows = np.flatnonzero(flat)
        cot[rows] = np.inf
        cot[rows, np.argmax(lengths[rows], axis=1)] = -np.inf  # one edge, the first longest
    cotf = cot.ravel()
    interior = np.flatnonzero((twin > np.arange(3 * m)))
    # Relative to the edge's own two cotangents, so that one needle face
    # does not excuse a negative weight elsewhere; infinite cotangents (flat
    # faces) count as 0 in the scale, so that their -inf still flips.
    ca, cb = cotf[interior], cotf[twin[interior]]
    big = np.maximum(np.abs(np.where(np.isfinite(ca), ca, 0.0)),
                     np.abs(np.where(np.isfinite(cb), cb, 0.0)))
    with np.errstate(invalid="ignore"):  # inf - inf on two flat faces: not flipped
        return interior[ca + cb < -1e-12 * np.maximum(1.0, big)]


def _cot_at(L, h):
    """Cotangent of the corner opposite half-edge ``h``, from its face's
    lengths: ``(b^2 + c^2 - a^2) / (4 area)``, Kahan's Heron for the area."""
    f, k = divmod(h, 3)
    a, b, c = L[3 * f + k], L[3 * f + (k + 1) % 3], L[3 * f + (k + 2) % 3]
    z, y, x = sorted((a, b, c))  # x >= y >= z
    s2 = (x + (y + z)) * (z - (x - y)) * (z + (x - y)) * (x + (y - z))
    if s2 <= 4e-24 * x**4:  # flat: pi opposite the (first) longest edge, 0 at the others
        if z > 0 and int(np.argmax(L[3 * f:3 * f + 3])) == k:
            return -np.inf
        return np.inf
    return (b * b + c * c - a * a) / np.sqrt(s2)


def _flip_to_delaunay(Fr, L, twin, bad):
    """Flip intrinsically, in place in ``Fr`` (faces, raveled), ``L`` and
    ``twin``, every interior edge that is not Delaunay, starting from the
    half-edges ``bad``; a queue of the edges next to each flip."""
    m = len(L) // 3
    queue = deque(int(h) for h in bad)
    flips = 0
    max_flips = 50 * (3 * m) + 1000
    while queue:
        h0 = queue.popleft()
        h1 = int(twin[h0])
        if h1 < 0:
            continue
        c0, c1 = _cot_at(L, h0), _cot_at(L, h1)
        total = c0 + c1
        if not total < -1e-12:  # the threshold is never above -1e-12: most pops stop here
            continue
        big = max(abs(c0) if math.isfinite(c0) else 0.0, abs(c1) if math.isfinite(c1) else 0.0)
        if not total < -1e-12 * max(1.0, big):
            continue
        queue.extend(_flip(Fr, L, twin, h0, h1))
        flips += 1
        if flips > max_flips:  # pragma: no cover - guards against round-off cycling
            break


def _flip(Fr, L, twin, h0, h1):
    """Flip the edge b-c of faces f0 = (a, b, c) and f1 = (d, c, b) (h0, h1
    its two half-edges) to a-d, in place; returns the four outer half-edges."""
    f0, k0 = divmod(h0, 3)
    f1, k1 = divmod(h1, 3)
    a = Fr[3 * f0 + k0]
    b = Fr[3 * f0 + (k0 + 1) % 3]
    c = Fr[3 * f0 + (k0 + 2) % 3]
    d = Fr[3 * f1 + k1]
    h_ab, h_ca = 3 * f0 + (k0 + 2) % 3, 3 * f0 + (k0 + 1) % 3
    h_bd, h_dc = 3 * f1 + (k1 + 1) % 3, 3 * f1 + (k1 + 2) % 3
    outer = (h_bd, h_ab, h_ca, h_dc)
    new = (3 * f0 + 0, 3 * f0 + 2, 3 * f1 + 0, 3 * f1 + 2)  # bd, ab, ca, dc
    # An outer edge whose twin is another outer edge (the two faces share
    # a second edge: a vertex of degree 2 between them) keeps that twin
    # in its new slot: the flip gives a self-folded triangle, as in a
    # Delta-complex (Fisher et al. 2007).
    moved = dict(zip(outer, new))
    t = [moved.get(int(twin[h]), int(twin[h])) for h in outer]
    l_bc, l_ab, l_ca = L[h0], L[h_ab], L[h_ca]
    l_bd, l_dc = L[h_bd], L[h_dc]
    # Lay the quad a, b, d, c out in the plane: b at 0, c on the x axis,
    # a above (face f0) and d below (face f1).
    ax, ay = _layout_apex(l_bc, l_ab, l_ca)
    dx, dy = _layout_apex(l_bc, l_bd, l_dc)
    l_ad = float(np.hypot(ax - dx, ay + dy))
    # New faces f0 = (a, b, d), f1 = (d, c, a); slots k hold the edge
    # opposite corner k.
    Fr[3 * f0 : 3 * f0 + 3] = (a, b, d)
    Fr[3 * f1 : 3 * f1 + 3] = (d, c, a)
    for hn, ln, tw in zip(new, (l_bd, l_ab, l_ca, l_dc), t):
        L[hn] = ln
        twin[hn] = tw
        if tw >= 0:
            twin[tw] = hn
    L[3 * f0 + 1] = L[3 * f1 + 1] = l_ad
    twin[3 * f0 + 1], twin[3 * f1 + 1] = 3 * f1 + 1, 3 * f0 + 1
    return new


def _weights_from_lengths(F_int, lengths, n):
    """``W[i, j]`` = the sum of the cotangents opposite the intrinsic edges
    between ``i`` and ``j`` (law of cosines on the edge lengths)."""
    m = len(F_int)
    cot, degenerate = corner_cotangents_from_lengths(lengths)
    if degenerate.any():
        warnings.warn(
            f"{int(degenerate.sum())} of {m} faces have zero area; they "
            "contribute no cotangent weight",
            DegenerateFaceWarning,
            stacklevel=_user_stacklevel(),  # (also through cotangent_weights)
        )
    i = F_int[:, [1, 2, 0]].T.ravel()
    j = F_int[:, [2, 0, 1]].T.ravel()
    w = cot.T.ravel()
    keep = i != j  # a self-loop edge contributes nothing to L = D - W
    i, j, w = i[keep], j[keep], w[keep]
    W = _edge_matrix(np.concatenate([i, j]), np.concatenate([j, i]), np.concatenate([w, w]), n)
    W.eliminate_zeros()  # (a collinear face's right angle), as cotangent_weights
    return W
