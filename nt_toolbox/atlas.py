"""Texture atlases: any surface cut into charts, each flattened and packed.

A mesh that is not a disk (closed, with holes, of any genus, in several
pieces) has no single map to the plane without cuts. :func:`atlas` cuts it
into *charts*, each a topological disk, flattens each chart with the
least-squares conformal map (then relaxes it by ARAP), splits a
chart rather than let a triangle fold, merges neighbouring charts while the
merged chart flattens well, and packs the charts into the unit square
without overlap, leaving a gap of ``padding`` texels between them at the
texture's ``resolution``. The result is what OBJ's ``f v/vt`` stores: texture
coordinates ``UV`` and, per face corner, an index ``FUV`` into them (a vertex
on a seam has one texture coordinate per chart).

The steps, in order::

    grow charts on normals, each a disk -> flatten (LSCM) -> split what
    folds or stretches -> merge neighbours -> cut long strips -> relax
    (ARAP) -> scale (Sander et al.) -> rotate to the smallest bounding box
    -> pack (bottom-left on a grid)
"""

import dataclasses
import heapq

import numpy as np
import scipy.sparse as sp
from scipy.spatial import ConvexHull

from . import _backends
from ._geometry import double_areas, face_frames, to_unit
from ._validate import as_faces, as_vertices, read_only
from .freeboundary import _adjoint, _best_rotations, _edge_data, _energy, _lscm_system, _rotated
from .topology import boundary_loops

__all__ = ["Atlas", "atlas"]


@dataclasses.dataclass(frozen=True, eq=False, repr=False)
class Atlas:
    """A texture atlas of a triangle mesh (see :func:`atlas`).

    Attributes
    ----------
    UV : (k, 2) float array
        Texture coordinates, in ``[0, 1]^2`` (OBJ convention, ``(0, 0)`` at
        the bottom-left of the image).
    FUV : (m, 3) int array
        Per-corner indices into ``UV``: corner ``j`` of face ``f`` (vertex
        ``F[f, j]``) has texture coordinate ``UV[FUV[f, j]]``.
    chart : (m,) int array
        The chart of each face, ``0 .. charts - 1``.
    vertex : (k,) int array
        The mesh vertex of each texture coordinate: ``vertex[FUV] == F``, so
        ``(V[vertex], FUV)`` is the mesh cut along the seams, and ``UV`` its
        per-vertex map.
    resolution, padding : int
        The texture size in texels and the gap between charts the packing
        was made for.
    charts : int
        Number of charts.
    stretch : float
        L2 texture stretch of Sander et al. (2001) over the whole atlas,
        area-weighted and normalised by the global scale: 1 for an
        isometry up to scale, more otherwise.
    packing_efficiency : float
        UV area of the faces over the area of the bounding square of ``UV``.
    folds : int
        Faces of non-zero 3D area whose UV triangle is flipped or of zero
        area (0 by construction). Faces of zero 3D area have zero UV area
        and are not counted.
    overlaps : int
        Pairs of seam edges (boundary edges of the cut mesh) that cross or
        touch in UV, within or between charts (0 by construction).
    """

    UV: np.ndarray
    FUV: np.ndarray
    chart: np.ndarray
    vertex: np.ndarray
    resolution: int
    padding: int
    charts: int
    stretch: float
    packing_efficiency: float
    folds: int
    overlaps: int

    def __post_init__(self):
        for name in ("UV", "FUV", "chart", "vertex"):
            object.__setattr__(self, name, read_only(getattr(self, name)))

    def summary(self):
        """The figures of the atlas as a dict: ``charts``, ``stretch``,
        ``packing_efficiency``, ``folds``, ``overlaps``."""
        return {
            "charts": self.charts,
            "stretch": self.stretch,
            "packing_efficiency": self.packing_efficiency,
            "folds": self.folds,
            "overlaps": self.overlaps,
        }

    def __repr__(self):
        return (
            f"Atlas({len(self.FUV)} faces, {self.charts} charts, {len(self.UV)} texture "
            f"coordinates, stretch {self.stretch:.4f}, packing {self.packing_efficiency:.3f}, "
            f"folds {self.folds}, overlaps {self.overlaps})"
        )


# ---------------------------------------------------------------------------
# measures, used by the construction and by the summary


def _signed_areas(UV, F):
    """Signed area of each UV triangle, positive when counter-clockwise."""
    P = UV[F]
    a, b = P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]
    return 0.5 * (a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0])


def _stretch_terms(X, UV, F, A=None):
    """Per face: 3D area ``A``, UV area ``a`` and ``A * L2(T)**2``.

    ``L2(T)**2 = (|S_s|**2 + |S_t|**2) / 2`` with ``S_s, S_t`` the partial
    derivatives of the map from texture to surface (Sander et al. 2001,
    eq. 2-3); faces of zero UV area give inf. ``A``, when given, is the
    faces' 3D area as computed here (:attr:`_Surface.A` for the surface's
    faces: the maps of a chart change, its faces' areas do not).
    """
    q1, q2, q3 = X[F[:, 0]], X[F[:, 1]], X[F[:, 2]]
    s1, s2, s3 = UV[F[:, 0], 0], UV[F[:, 1], 0], UV[F[:, 2], 0]
    t1, t2, t3 = UV[F[:, 0], 1], UV[F[:, 1], 1], UV[F[:, 2], 1]
    a = ((s2 - s1) * (t3 - t1) - (s3 - s1) * (t2 - t1)) / 2  # Sander et al. 2001, A(p1, p2, p3)
    with np.errstate(divide="ignore", invalid="ignore"):
        Ss = (q1 * (t2 - t3)[:, None] + q2 * (t3 - t1)[:, None] + q3 * (t1 - t2)[:, None]) / (2 * a)[:, None]
        St = (q1 * (s3 - s2)[:, None] + q2 * (s1 - s3)[:, None] + q3 * (s2 - s1)[:, None]) / (2 * a)[:, None]
        L2sq = (np.einsum("ij,ij->i", Ss, Ss) + np.einsum("ij,ij->i", St, St)) / 2
    if A is None:
        A = _areas_3d(q1, q2, q3)
    return A, a, np.where(a > 0, A * L2sq, np.inf)


def _areas_3d(q1, q2, q3):
    """The areas of the triangles of corners ``q1, q2, q3`` (k, 3)."""
    return np.linalg.norm(np.cross(q2 - q1, q3 - q1), axis=1) / 2


def _normalised_stretch(A, a, AL2):
    """L2 stretch of a set of faces, normalised so that 1 means isometric up
    to scale: ``sqrt(sum A L2^2 / sum A) * sqrt(sum a / sum A)`` (Sander et
    al. 2001, Section 3)."""
    return float(np.sqrt(AL2.sum() / A.sum()) * np.sqrt(a.sum() / A.sum()))


def _segment_crossings(P, S, group=None):
    """Pairs of segments ``S`` (s, 2) of points ``P`` that cross or touch,
    among pairs that share no endpoint index (and, given ``group`` (s,),
    are of one group): an (r, 2) int array.

    Candidates are pairs that share a cell of a uniform grid as fine as the
    median segment; each is then tested with exact orientation signs.
    """
    if len(S) < 2:
        return np.zeros((0, 2), dtype=np.int64)
    a, b = P[S[:, 0]], P[S[:, 1]]
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    h = max(float(np.median(np.linalg.norm(b - a, axis=1))), 1e-300)
    origin = lo.min(axis=0)
    c0 = np.floor((lo - origin) / h).astype(np.int64)
    c1 = np.floor((hi - origin) / h).astype(np.int64)
    nx, ny = c1[:, 0] - c0[:, 0] + 1, c1[:, 1] - c0[:, 1] + 1
    count = nx * ny
    seg = np.repeat(np.arange(len(S)), count)
    k = np.arange(len(seg)) - np.repeat(np.cumsum(count) - count, count)
    cx = c0[seg, 0] + k % nx[seg]
    cy = c0[seg, 1] + k // nx[seg]
    width = int(c1[:, 0].max()) + 2
    cell = cy * width + cx
    if group is not None:  # a grid of its own for each group
        cell += group[seg] * (width * (int(c1[:, 1].max()) + 2))
    order = np.argsort(cell, kind="stable")
    cell, seg = cell[order], seg[order]
    pairs = []
    for d in range(1, len(cell)):
        same = cell[d:] == cell[:-d]
        if not same.any():
            break
        pairs.append(np.column_stack([seg[:-d][same], seg[d:][same]]))
    if not pairs:
        return np.zeros((0, 2), dtype=np.int64)
    I = np.sort(np.concatenate(pairs), axis=1)
    I = np.unique(I[:, 0] * len(S) + I[:, 1])  # (one key a pair: sorted as the pairs)
    I = np.column_stack([I // len(S), I % len(S)])
    I = I[I[:, 0] != I[:, 1]]
    s, t = S[I[:, 0]], S[I[:, 1]]
    shared = (s[:, :1] == t).any(axis=1) | (s[:, 1:] == t).any(axis=1)
    I, s, t = I[~shared], s[~shared], t[~shared]

    def orient(p, q, r):
        return np.sign((q[:, 0] - p[:, 0]) * (r[:, 1] - p[:, 1]) - (q[:, 1] - p[:, 1]) * (r[:, 0] - p[:, 0]))

    p1, p2, p3, p4 = P[s[:, 0]], P[s[:, 1]], P[t[:, 0]], P[t[:, 1]]
    d1, d2 = orient(p3, p4, p1), orient(p3, p4, p2)
    d3, d4 = orient(p1, p2, p3), orient(p1, p2, p4)
    boxes = np.all(np.maximum(np.minimum(p1, p2), np.minimum(p3, p4))
                   <= np.minimum(np.maximum(p1, p2), np.maximum(p3, p4)), axis=1)
    hit = (d1 * d2 <= 0) & (d3 * d4 <= 0) & boxes
    return I[hit]


def _member(x, keys):
    """Whether each of the integers ``x`` is one of ``keys``: ``np.isin``, by
    one sort of ``keys`` and a binary search for each of ``x`` (``np.isin``
    sorts both together, three times slower on a mesh's half-edges)."""
    if not len(keys):
        return np.zeros(len(x), dtype=bool)
    sorted_keys = np.sort(keys)
    pos = np.searchsorted(sorted_keys, x)
    pos[pos == len(keys)] = 0
    return sorted_keys[pos] == x


def _boundary_edges(F):
    """Directed boundary edges of a set of faces, (b, 2): the half-edges
    whose twin is not in ``F``."""
    H = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    n = int(F.max()) + 1
    key = H[:, 0] * n + H[:, 1]
    twin = H[:, 1] * n + H[:, 0]
    return H[~_member(twin, key)]


def _count_overlaps(UV, FUV):
    """Crossing pairs of seam edges of the cut mesh ``(UV, FUV)``."""
    return len(_segment_crossings(UV, _boundary_edges(FUV)))


# ---------------------------------------------------------------------------
# topology of a set of faces


def _face_adjacency(F):
    """``adj[f, k]``: the face across edge ``(F[f, k], F[f, k+1])``, -1 on the
    boundary (F manifold and consistently oriented)."""
    m = len(F)
    H = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    n = int(F.max()) + 1
    key = H[:, 0] * n + H[:, 1]
    twin = H[:, 1] * n + H[:, 0]
    order = np.argsort(key)
    pos = np.searchsorted(key[order], twin)
    pos = np.minimum(pos, len(key) - 1)
    found = key[order][pos] == twin
    he = np.where(found, order[pos], -1)
    face = np.where(he >= 0, he % m, -1)
    return face.reshape(3, m).T


def _is_disk(F):
    """Whether a connected set of faces (of a manifold, oriented mesh) is a
    topological disk: Euler characteristic 1, one boundary loop, and every
    vertex on 0 or 2 boundary edges (no two fans meeting at one vertex)."""
    n = int(F.max()) + 1
    H = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    key = H[:, 0] * n + H[:, 1]
    twin = H[:, 1] * n + H[:, 0]
    boundary = ~_member(twin, key)
    # interior edges are two half-edges, boundary edges one
    n_edges = (len(H) + np.count_nonzero(boundary)) // 2
    n_verts = np.count_nonzero(np.bincount(F.ravel(), minlength=n))
    if n_verts - n_edges + len(F) != 1:
        return False
    B = H[boundary]
    if len(B) == 0 or np.any(np.bincount(B[:, 0]) > 1):
        return False
    return _one_loop(B)


def _one_loop(B):
    nxt = dict(zip(B[:, 0].tolist(), B[:, 1].tolist()))
    start = int(B[0, 0])
    v, steps = nxt[start], 1
    while v != start and steps <= len(B):
        v, steps = nxt[v], steps + 1
    return steps == len(B)


# ---------------------------------------------------------------------------
# charts


class _Grower:
    """Grows charts over subsets of the faces of non-zero area.

    One chart at a time from a seed, adding the face nearest to the seed
    among the faces across its boundary whose normal is within the cone,
    and only if the chart stays a disk: a triangle glued to a disk along
    one edge (its third vertex new) or along two consecutive boundary edges
    keeps it a disk (Euler characteristic 1, no pinched vertex); any other
    contact would make a hole or a pinch. The next seed is a face rejected
    at the border of the previous charts, so that the charts tile the
    surface from one side to the other.

    The loop runs on Python lists: one face at a time, small numpy
    operations would cost more than the arithmetic.
    """

    def __init__(self, F, adj, normal, area, centroid, n):
        # flat lists, three entries a face (a list of lists costs four times
        # as much to make)
        self.F = F.ravel().tolist()
        self.adj = adj.ravel().tolist()
        self.normal = normal.ravel().tolist()
        self.area = area.tolist()
        self.cx, self.cy, self.cz = centroid.T.tolist()
        # the stamps of the chart being grown (stamp == tag: in it), one more
        # face than there are, never stamped, for the missing neighbour -1
        self.vstamp = [-1] * n
        self.fstamp = [-1] * (len(F) + 1)
        self.queued = [-1] * len(F)  # in the chart's heap
        self.pool = [False] * (len(F) + 1)  # faces still to be given a chart
        self.tag = 0

    def grow(self, faces, cos_max):
        """Charts covering ``faces`` (int array), as a list of int arrays."""
        F, adj, normal, area, cx, cy, cz = self.F, self.adj, self.normal, self.area, self.cx, self.cy, self.cz
        vstamp, fstamp, queued, pool = self.vstamp, self.fstamp, self.queued, self.pool
        faces = faces.tolist()
        for f in faces:
            pool[f] = True
        charts = []
        frontier = faces[:1]
        fi = ri = 0
        push, pop = heapq.heappush, heapq.heappop
        while True:
            seed = -1
            while fi < len(frontier):
                f = frontier[fi]
                fi += 1
                if pool[f]:
                    seed = f
                    break
            while seed < 0 and ri < len(faces):
                if pool[faces[ri]]:
                    seed = faces[ri]
                ri += 1
            if seed < 0:
                break
            self.tag += 1
            tag = self.tag
            members = []
            nx = ny = nz = bound = 0.0  # the chart's normal, times the area; cos_max |N|
            ox, oy, oz = cx[seed], cy[seed], cz[seed]
            heap = [(0.0, seed)]
            queued[seed] = tag
            while heap:
                f = pop(heap)[1]
                queued[f] = -1
                if not pool[f]:
                    continue
                k = 3 * f
                a, b, c = F[k], F[k + 1], F[k + 2]
                g0, g1, g2 = adj[k], adj[k + 1], adj[k + 2]
                mx, my, mz = normal[k], normal[k + 1], normal[k + 2]
                if members:  # (the seed joins without a test)
                    if mx * nx + my * ny + mz * nz < bound:
                        frontier.append(f)
                        continue
                    es = (fstamp[g0] == tag) + (fstamp[g1] == tag) + (fstamp[g2] == tag)
                    vs = (vstamp[a] == tag) + (vstamp[b] == tag) + (vstamp[c] == tag)
                    if not ((es == 1 and vs == 2) or (es == 2 and vs == 3)):
                        frontier.append(f)
                        continue
                pool[f] = False
                fstamp[f] = tag
                vstamp[a] = vstamp[b] = vstamp[c] = tag
                members.append(f)
                w = area[f]
                nx, ny, nz = nx + mx * w, ny + my * w, nz + mz * w
                bound = cos_max * (nx * nx + ny * ny + nz * nz) ** 0.5
                for g in (g0, g1, g2):
                    # (a face waiting in the heap has its place: the distance
                    # to the seed does not change)
                    if pool[g] and queued[g] != tag:
                        queued[g] = tag
                        push(heap, ((cx[g] - ox) ** 2 + (cy[g] - oy) ** 2 + (cz[g] - oz) ** 2, g))
            charts.append(np.array(members, dtype=np.int64))
        return charts


class _Surface:
    """The faces of non-zero area and what every chart's maps are assembled
    from, computed once: each chart's LSCM and ARAP systems are sums of
    per-face terms, and a face's terms depend on that face alone.

    ``V`` (n, 3), ``F`` (k, 3): the vertices (at unit scale) and the faces of
    non-zero area; ``adj`` (k, 3) the face across each edge
    (:func:`_face_adjacency`). Per face: ``X`` (k, 3, 2) its corners in its
    own isometric frame, ``area``, and ``A``, the area as :func:`_stretch_terms`
    computes it; ``w`` (k, 3) complex, the LSCM weights
    ``w_j = e_j / (2 sqrt(A))``, ``e_j`` the edge opposite corner ``j`` in the
    face's own isometric frame as a complex number and ``A`` the area
    (:func:`nt_toolbox.freeboundary._lscm_matrix`'s entries); ``cot`` (k, 3)
    and ``DX`` (k, 3, 2), ARAP's corner cotangents and frame edges
    (:func:`nt_toolbox.freeboundary._edge_data`).
    """

    def __init__(self, V, F, adj):
        self.V, self.F, self.adj = V, F, adj
        self.X, double_area, _ = face_frames(V[F])  # each face in its own isometric frame
        self.area = double_area / 2
        E = self.X[:, [2, 0, 1]] - self.X[:, [1, 2, 0]]  # e_j = x_{j+2} - x_{j+1}
        self.w = (E[..., 0] + 1j * E[..., 1]) / np.sqrt(2 * double_area)[:, None]
        self.cot, self.DX = _edge_data(V, F)
        self.A = _areas_3d(V[F[:, 0]], V[F[:, 1]], V[F[:, 2]])  # as _stretch_terms computes them
        # the faces at each vertex: incident[first[v]:first[v + 1]]
        order = np.argsort(F.ravel(), kind="stable")
        self.incident = order // 3
        self.first = np.searchsorted(F.ravel()[order], np.arange(len(V) + 1))
        self.mark = np.zeros(len(F), dtype=bool)  # scratch: a set of faces
        self.place = np.zeros(len(F), dtype=np.int64)  # scratch: a face's place in a list
        self.owner = np.zeros(len(F), dtype=np.int64)  # scratch: a face's chart


def _factor(Q):
    """A solve of the sparse Hermitian (or real symmetric) positive definite
    ``Q`` (canonical CSR) by the first installed direct backend that
    ``solver="auto"`` tries for its size, as the harmonic map and
    :func:`lscm` choose theirs; None when the factorization finds it
    singular or not positive definite."""
    candidates = _backends.auto_candidates(Q.shape[0], True)
    solver = next(s for s in candidates if s != "amg" and _backends.module(s) is not None)
    try:
        return _backends.factor(Q, solver, spd=True)
    except (_backends.Singular, _backends.NotPositiveDefinite):
        return None


def _lscm_solve(w, Fc, n, pins, pin_uv):
    """The least-squares conformal map of a chart with the vertices ``pins``
    at ``pin_uv`` (as :func:`lscm` with the same pins), or None when the
    system is singular or its solution not finite.

    ``w`` (k, 3) the faces' LSCM weights (:class:`_Surface`), ``Fc`` (k, 3)
    the faces on the chart's vertices ``0 .. n-1``. The energy is
    ``sum_f |sum_j z_j w_fj|^2`` with ``z = u + i v`` (Lévy et al. 2002, eq. 5:
    the Cauchy-Riemann residual of each face), the Hermitian form
    ``z^H H z`` with ``H = A^H A`` (``A[f, Fc[f, j]] = w_fj``, the system of
    :func:`nt_toolbox.freeboundary._lscm_system`). Its minimum with ``z_p``
    pinned solves ``H_ff z_f = A_f^H b``, ``b = -A_p z_p``, Hermitian
    positive definite, by one complex Cholesky (:func:`lscm` refines
    that solution against long thin meshes; a chart whose map is off is
    rejected by the fold, crossing and stretch tests that follow).
    """
    z = np.zeros(n, dtype=complex)
    z[pins] = pin_uv[:, 0] + 1j * pin_uv[:, 1]
    A, b, free = _lscm_system(w, Fc, n, pins, z[pins])
    if len(free):
        AH = _adjoint(A)
        H = AH @ A  # H_ff
        H.sort_indices()
        solve = _factor(H)
        if solve is None:
            return None
        z[free] = np.asarray(solve((AH @ b)[:, None])).ravel()
        if not np.all(np.isfinite(z)):
            return None
    return np.column_stack([z.real, z.imag])


def _far_pair(X, B):
    """Two vertices of the boundary edges ``B`` far apart in ``X``: the one
    farthest from the first, and the one farthest from it (at least half the
    largest distance); and their distance."""
    b = np.unique(B)
    p = b[int(np.argmax(np.sum((X[b] - X[b[0]]) ** 2, axis=1)))]
    d = np.sum((X[b] - X[p]) ** 2, axis=1)
    k = int(np.argmax(d))
    return np.array([p, b[k]]), float(np.sqrt(d[k]))


@dataclasses.dataclass
class _Chart:
    faces: np.ndarray  # face ids
    verts: np.ndarray  # mesh vertex ids, sorted
    UV: np.ndarray  # (len(verts), 2), roughly of the 3D scale
    a: float  # sum of A * L2^2 (Sander's numerator)
    b: float  # UV area
    A: float  # 3D area
    boundary: np.ndarray  # (e, 2) directed boundary edges, mesh vertex ids

    @property
    def stretch(self):
        """Normalised L2 stretch of the chart (Sander et al. 2001)."""
        return float(np.sqrt(self.a * self.b) / self.A)

    def local_faces(self, F):
        return np.searchsorted(self.verts, F[self.faces])


def _chart(S, faces, verts, Fc, UV, B, *, max_stretch):
    """A :class:`_Chart` of the map ``UV`` of ``faces`` (on ``verts``, local
    faces ``Fc``, local boundary edges ``B``), or None when it folds a
    triangle, stretches more than ``max_stretch`` or its boundary crosses
    itself; and the map's stretch terms per face ``(A, a, A L2^2)``
    (:func:`_stretch_terms`), None when it folds or there is no map."""
    if UV is None:
        return None, None
    terms = _stretch_terms(S.V[verts], UV, Fc, S.A[faces])
    A, a, AL2 = terms
    if not np.all(a > 0):
        return None, None
    if _normalised_stretch(A, a, AL2) > max_stretch or len(_segment_crossings(UV, B)):
        return None, terms
    return _Chart(faces, verts, UV, float(AL2.sum()), float(a.sum()), float(A.sum()), verts[B]), terms


def _chart_boundary(S, faces, Fc):
    """The boundary edges of a chart, ``(F[f, k], F[f, k + 1])`` in the
    chart's vertex ids ``Fc`` where the face across is not in the chart
    (as :func:`_boundary_edges`, from the adjacency, without a sort)."""
    S.mark[faces] = True
    across = S.adj[faces]
    f, k = np.nonzero(~np.where(across >= 0, S.mark[across], False))
    S.mark[faces] = False
    return np.column_stack([Fc[f, k], Fc[f, (k + 1) % 3]])


def _flatten(S, faces, *, max_stretch):
    """Flatten a disk chart by LSCM, pinned at two boundary vertices far
    apart. Returns a :class:`_Chart`, or None when the map folds a
    triangle, its boundary crosses itself, the system is singular, or the
    stretch exceeds ``max_stretch``; and the map's stretch terms per face,
    as :func:`_chart`."""
    verts, local = np.unique(S.F[faces], return_inverse=True)
    Fc = local.reshape(-1, 3)
    if len(faces) == 1:  # a triangle's LSCM is its own isometric frame, up to a similarity
        UV = np.empty((3, 2))
        UV[Fc[0]] = S.X[faces[0]]
        A = S.area[faces]
        return _Chart(faces, verts, UV, float(A[0]), float(A[0]), float(A[0]), verts[Fc[0][_TRIANGLE]]), (A, A, A)
    B = _chart_boundary(S, faces, Fc)
    pins, d = _far_pair(S.V[verts], B)
    if not d > 0:
        return None, None
    UV = _lscm_solve(S.w[faces], Fc, len(verts), pins, np.array([[0.0, 0.0], [d, 0.0]]))
    return _chart(S, faces, verts, Fc, UV, B, max_stretch=max_stretch)


_TRIANGLE = np.array([[0, 1], [1, 2], [2, 0]])  # a triangle's edges


def _flatten_all(S, parts, *, max_stretch):
    """:func:`_flatten` of each of several disjoint charts, solved together:
    their LSCM systems are the blocks of one block-diagonal system, solved
    by one factorization, and their tests run on all faces at once (a
    crossing only within a chart). Returns one ``(chart, terms)`` per part,
    as :func:`_flatten`.
    """
    single = [i for i, part in enumerate(parts) if len(part) == 1]
    if single:  # a triangle has its own frame (:func:`_flatten`), the others are solved together
        several = [i for i, part in enumerate(parts) if len(part) > 1]
        out = [None] * len(parts)
        for i in single:
            out[i] = _flatten(S, parts[i], max_stretch=max_stretch)
        for i, r in zip(several, _flatten_all(S, [parts[i] for i in several], max_stretch=max_stretch)):
            out[i] = r
        return out
    k = len(parts)
    if k <= 1:
        return [_flatten(S, part, max_stretch=max_stretch) for part in parts]
    n = len(S.V)
    size = np.array([len(p) for p in parts])
    faces = np.concatenate(parts)
    label = np.repeat(np.arange(k), size)
    # the charts' vertices, numbered chart after chart (each in order)
    key, local = np.unique(label[:, None] * n + S.F[faces], return_inverse=True)
    Fc = local.reshape(-1, 3)
    vert, owner = key % n, key // n
    start = np.searchsorted(owner, np.arange(k + 1))
    # the boundary edges: the face across is not in the same chart
    S.owner[faces] = label
    S.mark[faces] = True
    across = S.adj[faces]
    inner = np.where(across >= 0, S.mark[across] & (S.owner[across] == label[:, None]), False)
    S.mark[faces] = False
    f, e = np.nonzero(~inner)
    B = np.column_stack([Fc[f, e], Fc[f, (e + 1) % 3]])
    Bowner = label[f]
    # the pins: the boundary vertex farthest from the chart's first, and the
    # one farthest from it
    b = np.unique(B)
    bo = owner[b]
    X = S.V[vert]

    def farthest(origin):
        d = np.sum((X[b] - X[origin[bo]]) ** 2, axis=1)
        order = np.lexsort((d, bo))
        last = order[np.searchsorted(bo[order], np.arange(k), side="right") - 1]
        return b[last], np.sqrt(d[last])

    p, _ = farthest(b[np.searchsorted(bo, np.arange(k))])
    q, d = farthest(p)
    if not np.all(d > 0):
        return [_flatten(S, part, max_stretch=max_stretch) for part in parts]
    pins = np.concatenate([p, q])
    pin_uv = np.concatenate([np.zeros((k, 2)), np.column_stack([d, np.zeros(k)])])
    UV = _lscm_solve(S.w[faces], Fc, len(vert), pins, pin_uv)
    if UV is None:  # a block is singular: each on its own
        return [_flatten(S, part, max_stretch=max_stretch) for part in parts]
    A, a, AL2 = _stretch_terms(X, UV, Fc, S.A[faces])
    folded = np.bincount(label, ~(a > 0), minlength=k) > 0
    sA, sa, sAL2 = (np.bincount(label, t, minlength=k) for t in (A, np.where(a > 0, a, 0), AL2))
    with np.errstate(invalid="ignore"):
        flat = ~folded & (np.sqrt(sAL2 * sa) / sA <= max_stretch)
    crossed = np.zeros(k, dtype=bool)
    test = flat[Bowner]
    crossed[Bowner[test][_segment_crossings(UV, B[test], Bowner[test])[:, 0]]] = True
    first = np.concatenate([[0], np.cumsum(size)])
    out = []
    for c in range(k):
        fs = slice(first[c], first[c + 1])
        terms = None if folded[c] else (A[fs], a[fs], AL2[fs])
        if not flat[c] or crossed[c]:
            out.append((None, terms))
            continue
        vs = slice(start[c], start[c + 1])
        out.append((_Chart(parts[c], vert[vs], UV[vs], float(sAL2[c]), float(sa[c]), float(sA[c]),
                           vert[B[Bowner == c]]), terms))
    return out


def _incident(S, verts):
    """The faces at each of the vertices ``verts``, one after the other,
    and how many at each."""
    start, count = S.first[verts], S.first[verts + 1] - S.first[verts]
    k = np.repeat(start - np.cumsum(count) + count, count) + np.arange(int(count.sum()))
    return S.incident[k], count


def _band(S, keep, seeds, size):
    """Faces of the chart ``keep`` around the vertices ``seeds``: the faces
    at those vertices, then ring after ring of faces at their vertices,
    until there are at least ``size`` (or no more)."""
    S.mark[keep.faces] = True
    band = np.zeros(0, dtype=np.int64)
    verts = seeds
    while True:
        new = np.unique(_incident(S, verts)[0])
        new = new[S.mark[new]]
        if not len(new):
            break
        S.mark[new] = False
        band = np.concatenate([band, new])
        if len(band) >= size:
            break
        verts = np.unique(S.F[new])
    S.mark[keep.faces] = False
    return band


def _glue(S, keep, other, *, max_stretch):
    """The union of two charts that meet along one path of edges, mapped
    without solving it whole: ``keep``'s map as it is but on a band of its
    faces along the path, and ``other`` and the band solved again by LSCM,
    the band's vertices on the rest of ``keep`` pinned where ``keep`` maps
    them (a solve of about twice ``other``'s size; the band lets the scale
    of one map turn into the other's). None when that folds a triangle,
    stretches more than ``max_stretch``, or the union's boundary crosses
    itself.
    """
    shared = np.intersect1d(other.verts, keep.verts, assume_unique=True)
    band = _band(S, keep, shared, len(other.faces))
    faces = np.concatenate([other.faces, band])
    if len(band) == len(keep.faces):  # the band is all of keep: the union solved whole
        return _flatten(S, np.concatenate([keep.faces, other.faces]), max_stretch=max_stretch)[0]
    verts, local = np.unique(S.F[faces], return_inverse=True)
    Fc = local.reshape(-1, 3)
    # the vertices of the band on the rest of keep: those of keep's faces
    # outside the band
    S.mark[keep.faces] = True
    S.mark[band] = False
    at, count = _incident(S, verts)
    pinned = np.bincount(np.repeat(np.arange(len(verts)), count), S.mark[at], minlength=len(verts)) > 0
    S.mark[keep.faces] = False
    pins = np.flatnonzero(pinned)
    if len(pins) < 2:
        return None
    UV = _lscm_solve(S.w[faces], Fc, len(verts), pins, keep.UV[np.searchsorted(keep.verts, verts[pins])])
    if UV is None:
        return None
    A, a, AL2 = _stretch_terms(S.V[verts], UV, Fc, S.A[faces])
    if not np.all(a > 0):
        return None
    A0, a0, AL20 = _stretch_terms(S.V[keep.verts], keep.UV, np.searchsorted(keep.verts, S.F[band]), S.A[band])
    a_u = keep.a - float(AL20.sum()) + float(AL2.sum())
    b_u = keep.b - float(a0.sum()) + float(a.sum())
    A_u = keep.A + float(A[:len(other.faces)].sum())
    if np.sqrt(a_u * b_u) / A_u > max_stretch:
        return None
    union = np.union1d(keep.verts, other.verts)
    UVu = np.empty((len(union), 2))
    UVu[np.searchsorted(union, keep.verts)] = keep.UV
    UVu[np.searchsorted(union, verts)] = UV  # (the pins as keep has them, exactly)
    # the union's boundary: both boundaries but the edges they share (each
    # there once in each direction)
    n = len(S.V)
    E = np.concatenate([keep.boundary, other.boundary])
    key, twin = E[:, 0] * n + E[:, 1], E[:, 1] * n + E[:, 0]
    outer = ~_member(twin, key)
    E = E[outer]
    # only a new or moved edge can cross: keep's boundary crossed nowhere,
    # and its edges off the solved vertices are where they were
    El = np.searchsorted(union, E)
    moved = np.zeros(len(union), dtype=bool)
    moved[np.searchsorted(union, verts[~pinned])] = True
    new = (np.arange(len(outer)) >= len(keep.boundary))[outer] | moved[El].any(axis=1)
    if len(_segment_crossings(UVu, El[_near(UVu, El, new)])):
        return None
    return _Chart(np.concatenate([keep.faces, other.faces]), union, UVu, a_u, b_u, A_u, E)


def _near(P, S, moving):
    """The segments ``S`` of points ``P`` that are ``moving`` (mask) or whose
    bounding box meets that of all the moving ones: every segment that can
    cross or touch a moving one (:func:`_segment_crossings` tests the boxes
    of a pair first)."""
    if not moving.any():
        return moving
    a, b = P[S[:, 0]], P[S[:, 1]]
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    box_lo, box_hi = lo[moving].min(axis=0), hi[moving].max(axis=0)
    return moving | np.all((lo <= box_hi) & (hi >= box_lo), axis=1)


def _relax(S, ch, *, iterations):
    """The chart's map improved by ARAP from its map: the last of the
    iterates after 1, 2, 4, ... and at most ``iterations`` steps that lowers
    its stretch without a fold or a crossing of its boundary (the iterations
    lower the ARAP energy, not the stretch, and the boundary moves freely:
    a later iterate can cross where an earlier one did not).

    The steps stop when the energy falls by less than 5%: the first step
    takes off some 98% of an LSCM map's energy, the next ones 3 to 8% each
    (local/global iterations converge slowly), and the stretch by then
    changes in the fourth decimal (torus 1.00103 against 1.00087 after all
    10 steps)."""
    Fc = ch.local_faces(S.F)
    B = np.searchsorted(ch.verts, ch.boundary)
    for UV in _arap(S.cot[ch.faces], S.DX[ch.faces], Fc, ch.UV, iterations=iterations, tol=0.05)[::-1]:
        A, a, AL2 = _stretch_terms(S.V[ch.verts], UV, Fc, S.A[ch.faces])
        if not np.all(a > 0) or np.sqrt(AL2.sum() * a.sum()) >= np.sqrt(ch.a * ch.b):
            continue
        if len(_segment_crossings(UV, B)):
            continue
        return dataclasses.replace(ch, UV=UV, a=float(AL2.sum()), b=float(a.sum()))
    return ch


def _arap(cot, DX, Fc, UV, *, iterations, tol):
    """:func:`arap`'s local/global iterations from the map ``UV`` of the
    faces ``Fc`` (their cotangents ``cot`` and frame edges ``DX``,
    :class:`_Surface`), vertex 0 fixed; stopped when the energy falls by
    less than ``tol`` times its value. Returns the iterates after 1, 2, 4,
    ... steps and the last (none when the Laplacian's factorization fails
    or the iterates are not finite)."""
    n = len(UV)
    F1, F2 = Fc[:, [1, 2, 0]], Fc[:, [2, 0, 1]]  # the edge opposite each corner
    i, j, c = F1.ravel(), F2.ravel(), cot.ravel()
    # cotangent Laplacian, cot a + cot b per edge (as arap's), vertex 0 left out
    L = sp.csr_array((np.concatenate([-c, -c, c, c]), (np.concatenate([i, j, i, j]),
                      np.concatenate([j, i, i, j]))), shape=(n, n))[1:][:, 1:]
    L.sum_duplicates()
    solve = _factor(L) if n > 1 else None
    if solve is None:
        return []
    ij = np.concatenate([i, j])
    U = UV - UV[0]
    DU = U[F1] - U[F2]
    R = _best_rotations(cot, DX, DU)
    energy = _energy(cot, DX, DU, R)
    out = []
    for step in range(1, iterations + 1):
        # b_i = sum over edges (i, j) of w_ij R_t (x_i - x_j) (Liu et al. 2008, eq. 7)
        r = (cot[..., None] * _rotated(R, DX)).reshape(-1, 2)
        b = np.column_stack([np.bincount(ij, np.concatenate([r[:, d], -r[:, d]]), minlength=n)
                             for d in range(2)])
        U[1:] = np.asarray(solve(np.asfortranarray(b[1:]))).reshape(n - 1, 2)
        if not np.all(np.isfinite(U)):
            break
        DU = U[F1] - U[F2]
        R = _best_rotations(cot, DX, DU)
        last, energy = energy, _energy(cot, DX, DU, R)
        done = step == iterations or last - energy <= tol * last
        if done or step & (step - 1) == 0:
            out.append(U + UV[0])
        if done:
            break
    return out


#: Unions of at most this many faces are flattened whole when merging, as are
#: unions of two charts whose larger is at most ``_GLUE_RATIO`` times the
#: smaller; a small chart joining a large one is glued (:func:`_glue`), and
#: so is a chart of at most ``_TINY`` faces (the grower's leftovers) joining
#: any chart over ``_GLUE_RATIO`` times larger. Gluing more (500 faces, or a
#: ratio of 1) solved 10 to 20% fewer unknowns on the bunny but raised the
#: pig's stretch from 1.0019 to 1.0036; gluing the tiny charts, 9% fewer
#: (15% on the genus-2 surface) for the same stretch.
_SOLVE_WHOLE = 2000
_GLUE_RATIO = 3
_TINY = 16
#: A part of a chart whose map stretches more than ``1 + HOPELESS *
#: (max_stretch - 1)`` is split again without a map of its own
#: (:func:`_split`). Of the bunny's, the torus's and the genus-2 surface's
#: halves of charts of over 2,000 faces, those stretched more than 1.2 by
#: their chart's map (2.6, 1.5, 1.3, 1.25) all failed on their own, and
#: those less stretched (1.14 and below) mostly flattened.
HOPELESS = 10


def _split(S, parts, grower, centroid, *, max_stretch):
    """Charts of the disjoint ``parts`` (face arrays) that flatten: a chart
    that does not is cut in two across its main axis (:func:`_halves`),
    until each flattens; a single triangle always does. The charts of one
    round of cuts are flattened together (:func:`_flatten_all`).

    The map of a chart that did not flatten is a map of each of its parts:
    a part of several faces that it stretches far more than ``max_stretch``
    (see :data:`HOPELESS`) is cut again without being solved, since its own
    map would most likely fail too (the first charts of a curved surface,
    cut down in several steps, each a solve).
    """
    hopeless = 1 + HOPELESS * (max_stretch - 1)
    out = []
    todo = [(part, None) for part in parts]  # a part and its stretch terms under its chart's map
    while todo:
        solve = [i for i, (fs, terms) in enumerate(todo)
                 if terms is None or len(fs) == 1 or _normalised_stretch(*terms) <= hopeless]
        results = dict(zip(solve, _flatten_all(S, [todo[i][0] for i in solve], max_stretch=max_stretch)))
        cut = []
        for i, (fs, terms) in enumerate(todo):
            if i in results:
                ch, terms = results[i]
                if ch is not None:
                    out.append(ch)
                    continue
            halves = _halves(S, fs, grower, centroid)
            if terms is None or len(halves) == 1:  # (a part not cut smaller is solved next)
                cut += [(half, None) for half in halves]
                continue
            S.place[fs] = np.arange(len(fs))
            cut += [(half, tuple(t[S.place[half]] for t in terms)) for half in halves]
        todo = cut
    return out


def _halves(S, faces, grower, centroid):
    """A chart cut in two across its main axis (the plane through its
    centroid normal to its faces' principal direction): each connected
    piece of each half as it is when it is a disk (a part of a disk with
    one boundary loop and Euler characteristic 1 is one), else grown again
    as disks."""
    d = centroid[faces] - centroid[faces].mean(axis=0)
    t = d @ np.linalg.svd(d, full_matrices=False)[2][0]
    half = t <= np.median(t)
    out = []
    for fs in (faces[half], faces[~half]):
        if not len(fs):
            continue
        if _is_disk(S.F[fs]):
            out.append(fs)
            continue
        for piece in _pieces(S, fs):
            out += [piece] if _is_disk(S.F[piece]) else grower.grow(piece, -2.0)
    return out


def _pieces(S, faces):
    """The connected pieces of a set of faces (across edges), as arrays."""
    from scipy.sparse.csgraph import connected_components

    S.place[faces] = np.arange(len(faces))
    S.mark[faces] = True
    across = S.adj[faces]
    inside = np.where(across >= 0, S.mark[across], False)
    S.mark[faces] = False
    f, k = np.nonzero(inside)
    G = sp.csr_array((np.ones(len(f)), (f, S.place[across[f, k]])), shape=(len(faces), len(faces)))
    count, label = connected_components(G, directed=False)
    order = np.argsort(label, kind="stable")
    return np.split(faces[order], np.cumsum(np.bincount(label, minlength=count))[:-1])


def _one_path(verts_a, verts_b, contact):
    """Whether two disk charts (sorted vertex ids) with ``contact`` edges in
    common meet along one path of edges, that is, whether their union is a
    disk: its Euler characteristic is ``1 + 1 - chi(C)`` with ``C`` the
    vertices and edges they share, which lie on the boundary loop of each;
    a part of a simple loop made of ``p`` paths (single vertices included)
    has ``chi(C) = p``, and one path of ``k >= 1`` edges has ``k + 1``
    vertices."""
    shared = len(np.intersect1d(verts_a, verts_b, assume_unique=True))
    return contact >= 1 and shared == contact + 1




def _merge(S, charts, chart_of, adj, normal, area, *, max_stretch, cos_merge, min_gain):
    """Merge neighbouring charts, smallest first, while the union is a disk
    that flattens with stretch at most ``max_stretch`` and the whole atlas's
    stretch grows by at most a factor ``1 + min_gain``; only charts smaller
    than the mean start a merge, trying their three longest contacts.

    A union of two charts of comparable size (:data:`_GLUE_RATIO`), or of
    at most :data:`_SOLVE_WHOLE` faces but for a tiny chart's, is flattened
    whole; a small chart joining a large one is glued to it (:func:`_glue`). Two charts whose union failed
    are not tried again when either has grown: the union would only be
    larger (on the bunny, 10% fewer unknowns solved, 34 charts against 32).
    """
    alive = {i: ch for i, ch in enumerate(charts)}
    failed = set()
    changed = True
    while changed:
        changed = False
        # the charts smaller than the mean look for a neighbour to join:
        # merging two large charts rarely flattens, and costs the most to try
        mean = sum(ch.A for ch in alive.values()) / len(alive)
        for i in sorted(alive, key=lambda j: alive[j].A):
            if i not in alive:
                continue
            ch = alive[i]
            if ch.A >= mean:
                break
            nb = adj[ch.faces].ravel()
            nb = chart_of[nb[nb >= 0]]
            nb = nb[nb != i]
            if not len(nb):
                continue
            ids, counts = np.unique(nb, return_counts=True)
            for k in np.argsort(-counts, kind="stable")[:3]:
                j, edges = int(ids[k]), int(counts[k])
                key = (min(i, j), max(i, j))
                if key in failed:
                    continue
                other = alive[j]
                faces = np.concatenate([ch.faces, other.faces])
                N = normal[faces].T @ area[faces]
                if not _one_path(ch.verts, other.verts, edges) or (
                        (normal[faces] @ N).min() < cos_merge * np.linalg.norm(N)):
                    failed.add(key)
                    continue
                keep, moved = (other, ch) if len(other.faces) >= len(ch.faces) else (ch, other)
                if (len(faces) <= _SOLVE_WHOLE and len(moved.faces) > _TINY) or len(keep.faces) <= _GLUE_RATIO * len(moved.faces):
                    merged = _flatten(S, faces, max_stretch=max_stretch)[0]
                else:
                    merged = _glue(S, keep, moved, max_stretch=max_stretch)
                if merged is None:
                    failed.add(key)
                    continue
                # Sander's optimal scaling gives sum_c sqrt(a_c b_c) as the
                # atlas's stretch numerator: the merge costs the difference
                before = np.sqrt(ch.a * ch.b) + np.sqrt(other.a * other.b)
                after = np.sqrt(merged.a * merged.b)
                if after > before * (1 + min_gain):
                    failed.add(key)
                    continue
                del alive[j]
                alive[i] = merged
                chart_of[other.faces] = i
                changed = True
                break
    return list(alive.values())


def _cut_long(S, charts, grower, centroid, **flat):
    """Charts cut in two across their length while they are longer than
    half the side of the square they will be packed in (estimated at 60%
    efficiency) and more than three times longer than wide: one long strip
    would set the scale of the whole packing."""
    out = []
    todo = list(charts)
    side = np.sqrt(sum(np.sqrt(ch.a * ch.b) for ch in charts) / 0.6)
    while todo:
        ch = todo.pop()
        Q = _min_area_rotation(ch.UV * (ch.a / ch.b) ** 0.25)
        w, h = np.ptp(Q[:, 0]), np.ptp(Q[:, 1])
        if len(ch.faces) < 2 or w <= 0.5 * side or w <= 3 * h:
            out.append(ch)
            continue
        todo += _split(S, _halves(S, ch.faces, grower, centroid), grower, centroid, **flat)
    return out


# ---------------------------------------------------------------------------
# packing


def _min_area_rotation(P):
    """Rotate points so that their bounding box has the least area (one of
    the convex hull's edges lies on it), wider than tall; then move them to
    the positive quadrant's corner."""
    try:
        H = P[ConvexHull(P).vertices]
    except Exception:  # (fewer than 3 points not on a line: nothing to rotate)
        H = P
    E = np.roll(H, -1, axis=0) - H
    ang = np.arctan2(E[:, 1], E[:, 0])
    c, s = np.cos(ang), np.sin(ang)
    X = H[:, 0][None] * c[:, None] + H[:, 1][None] * s[:, None]
    Y = -H[:, 0][None] * s[:, None] + H[:, 1][None] * c[:, None]
    w, h = np.ptp(X, axis=1), np.ptp(Y, axis=1)
    k = int(np.argmin(w * h))
    c, s = c[k], s[k]
    Q = np.column_stack([P[:, 0] * c + P[:, 1] * s, -P[:, 0] * s + P[:, 1] * c])
    if np.ptp(Q[:, 1]) > np.ptp(Q[:, 0]):
        Q = np.column_stack([-Q[:, 1], Q[:, 0]])
    return Q - Q.min(axis=0)


def _raster(P, B, d):
    """The cells of a grid of unit squares that a chart dilated by ``d`` (in
    the max norm) meets: an (h, w) bool array, ``[y, x]`` the cell
    ``[x, x + 1] x [y, y + 1]``, with the chart's points ``P`` (k, 2) moved
    to ``P - P.min(axis=0) + d``; ``B`` (e, 2) its boundary edges (a simple
    closed polygon).

    Exact, and conservative, from the boundary alone: a point ``p`` of the
    chart in the strip of columns ``[c - d, c + 1 + d]`` either sees the
    column's centre line, at its own height, inside the chart (between
    two of the line's crossings of the boundary, taken in pairs from the
    bottom), or the boundary crosses the level segment between them,
    within the strip. The cells of column ``c`` within ``d`` of those
    stretches of the centre line, and of the boundary edges clipped to the
    strip, are marked (a cell touching the dilated chart counts as met).
    """
    P = P - P.min(axis=0) + d
    w = int(np.floor(P[:, 0].max() + d)) + 1
    h = int(np.floor(P[:, 1].max() + d)) + 1
    a, b = P[B[:, 0]], P[B[:, 1]]
    swap = a[:, 0] > b[:, 0]
    a, b = np.where(swap[:, None], b, a), np.where(swap[:, None], a, b)
    dx = b[:, 0] - a[:, 0]
    slope = np.divide(b[:, 1] - a[:, 1], dx, out=np.zeros(len(B)), where=dx > 0)
    # the boundary edges, each clipped to the strips it meets
    c0 = np.ceil(a[:, 0] - 1 - d).astype(np.int64).clip(0)
    c1 = np.floor(b[:, 0] + d).astype(np.int64).clip(max=w - 1)
    count = c1 - c0 + 1
    e = np.repeat(np.arange(len(B)), count)
    col = c0[e] + np.arange(len(e)) - np.repeat(np.cumsum(count) - count, count)
    xa, xb = np.maximum(a[e, 0], col - d), np.minimum(b[e, 0], col + 1 + d)
    ya, yb = a[e, 1] + slope[e] * (xa - a[e, 0]), a[e, 1] + slope[e] * (xb - a[e, 0])
    vertical = dx[e] == 0  # (slope 0 above): a vertical edge spans its own two heights
    ya, yb = np.where(vertical, a[e, 1], ya), np.where(vertical, b[e, 1], yb)
    lo, hi = np.minimum(ya, yb), np.maximum(ya, yb)
    # the centre lines x = c + 1/2 inside the chart: the edges crossing it
    # (half-open in x, so that a vertex on the line counts once or twice as
    # the boundary crosses or touches it), sorted up each line, in pairs
    k0 = np.ceil(a[:, 0] - 0.5).astype(np.int64)
    k1 = np.ceil(b[:, 0] - 0.5).astype(np.int64)  # lines k0 .. k1 - 1
    count = k1 - k0
    e = np.repeat(np.arange(len(B)), count)
    line = k0[e] + np.arange(len(e)) - np.repeat(np.cumsum(count) - count, count)
    y = a[e, 1] + slope[e] * (line + 0.5 - a[e, 0])
    order = np.lexsort((y, line))
    line, y = line[order].reshape(-1, 2)[:, 0], y[order].reshape(-1, 2)
    col = np.concatenate([col, line])
    lo = np.concatenate([lo, y[:, 0]])
    hi = np.concatenate([hi, y[:, 1]])
    r0 = np.ceil(lo - d - 1).astype(np.int64).clip(0)
    r1 = np.floor(hi + d).astype(np.int64).clip(max=h - 1)
    # each (piece, column) marks rows r0 .. r1: +1 at r0, -1 after r1
    D = np.bincount(r0 * w + col, minlength=(h + 1) * w) - np.bincount((r1 + 1) * w + col, minlength=(h + 1) * w)
    return np.cumsum(D.reshape(h + 1, w), axis=0)[:h] > 0


def _quarter_turns(M):
    """A chart's cells and their three quarter turns counter-clockwise (the
    chart turned about its box's corner, see :func:`_turned`)."""
    return [M, M.T[:, ::-1], M[::-1, ::-1], M.T[::-1, :]]


def _turned(P, r, h, w):
    """Points of a box of ``h`` rows and ``w`` columns (cells ``[0, w] x [0,
    h]``) turned by ``r`` quarter turns counter-clockwise into the box of the
    turned cells (:func:`_quarter_turns`)."""
    x, y = P[:, 0], P[:, 1]
    return [P, np.column_stack([h - y, x]), np.column_stack([w - x, h - y]),
            np.column_stack([y, w - x])][r]


def _pack_grid(cells, G, rows):
    """Bottom-left packing on a strip of ``G`` columns and ``rows`` rows of
    cells: each chart, largest box first, goes to the lowest (then leftmost)
    place where its cells meet none already taken, in whichever of its
    turns ``cells[i]`` ends lowest (the flattest of those); all places of a
    turn are tested at once, by one FFT correlation of the taken cells
    with the chart's.

    Returns ``(height, placements)``: the rows used, and per chart
    ``(turn, x, y)``, its turned cells moved by ``(x, y)``; or
    ``(inf, None)`` when a chart does not fit the strip.
    """
    from scipy import fft

    taken = np.zeros((rows, G), dtype=np.float32)
    top = 0
    place = [None] * len(cells)
    Gf = fft.next_fast_len(G, real=True)
    for i in sorted(range(len(cells)), key=lambda i: -cells[i][0].size):
        # every place above ``top`` is free: rows up to ``top`` + the chart's
        # height hold every place worth testing (no wrap-around in the
        # correlation within them)
        R = min(rows, top + max(M.shape[0] for M in cells[i]))
        Rf = fft.next_fast_len(-(-R // 64) * 64, real=True)  # few lengths: their FFT plans are kept
        spectrum = fft.rfft2(taken[:R], s=(Rf, Gf)) if top else None  # (nothing taken yet: no test)
        best = None
        charts = {}  # the spectra of the turns computed, by turn
        # the flattest turns first: a turn at least as tall as the lowest top
        # found cannot end lower
        for r in sorted(range(len(cells[i])), key=lambda r: cells[i][r].shape[0]):
            M = cells[i][r]
            h, w = M.shape
            if best is not None and h >= best[0]:
                break
            ny, nx = min(top, rows - h) + 1, G - w + 1
            if ny <= 0 or nx <= 0:
                continue
            if spectrum is None:
                y = x = 0
            else:
                # the half turn of a turn q (r = q + 2, see _quarter_turns)
                # is M[y, x] = Q[h-1-y, w-1-x]: the correlation with M is the
                # convolution with Q moved by (h-1, w-1), from Q's spectrum
                q = r - 2 if r % 4 >= 2 else r
                half = q != r and q in charts
                if not half and r not in charts:
                    # rfft2 and irfft2, a pass at a time: the chart's h rows
                    # alone along x, and only the ny rows of places back along x
                    charts[r] = fft.fft(fft.rfft(M.astype(np.float32), n=Gf, axis=1), n=Rf, axis=0)
                if half:
                    hits = fft.irfft(fft.ifft(spectrum * charts[q], axis=0)[h - 1:h - 1 + ny], n=Gf,
                                     axis=1)[:, w - 1:w - 1 + nx]
                else:
                    hits = fft.irfft(fft.ifft(spectrum * np.conj(charts[r]), axis=0)[:ny], n=Gf, axis=1)[:, :nx]
                k = int(np.argmax(hits.ravel() < 0.5))
                y, x = divmod(k, nx)
                if hits[y, x] >= 0.5:
                    continue
            if best is None or y + h < best[0]:
                best = (y + h, r, x, y)
        if best is None:
            return np.inf, None
        end, r, x, y = best
        M = cells[i][r]
        taken[y:y + M.shape[0], x:x + M.shape[1]] += M
        top = max(top, end)
        place[i] = (r, x, y)
    return top, place


#: The turns of each chart (degrees) that the packing tries, each with its
#: quarter turns. With 45 degrees besides the smallest box's, the worst
#: packing ratio to xatlas's on three sets of charts went from 0.78 to 0.80
#: (the torus's from 0.91 to 1.04) for 1.3 times the packing's time; four
#: turns (every 22.5 degrees) did no better on the six meshes.
_TURNS = (0.0, 45.0)


def _pack(shapes, boundaries, W, padding, *, G=256, slack=0.1, attempts=3, tol=0.02):
    """The charts packed in the ``W`` x ``W`` square, ``padding`` texels
    apart and half of it from the square's edges, at the largest scale of a
    few packings: each chart's points in texels, or None when they fit at
    no scale.

    ``shapes``: each chart's points at unit scale, ``boundaries`` its
    boundary edges, counter-clockwise.
    Each chart may be placed turned by any of :data:`_TURNS`, and each of
    those by quarter turns. A packing at scale ``t`` (texels per unit) is
    :func:`_pack_grid` on a strip ``G`` cells wide, each chart's cells those
    of the chart dilated by half the padding times ``1 + slack``
    (:func:`_raster`): the charts are at least ``(1 + slack) * padding``
    apart. The packed layout is then scaled by ``s`` to fill the square
    (its larger side ``W - padding``), which keeps them ``padding`` apart
    as long as ``s >= 1 / (1 + slack)``: a packing a little taller than the
    square counts, at ``t * s``. The packing's height grows about as ``t **
    2`` but jumps as charts no longer fit where they did: the next scale
    tried is ``t * sqrt(G / height) * (1 - tol / 2)``, and the best ``t *
    s`` of at most ``attempts`` packings is kept, the search ending at one
    that fits the square with less than ``tol`` of its height to spare.
    """
    G = min(W, G)
    cell = W / G
    d = padding / 2 / cell * (1 + slack)
    turns = [np.array([[np.cos(a), np.sin(a)], [-np.sin(a), np.cos(a)]]) for a in np.radians(_TURNS)]
    turned = [[(P @ R) - (P @ R).min(axis=0) for R in turns] for P in shapes]  # (x, y) turned on by a
    total = 0.0  # the charts' area, from their boundaries (the shoelace formula)
    for P, B in zip(shapes, boundaries):
        total += 0.5 * float(np.sum(P[B[:, 0], 0] * P[B[:, 1], 1] - P[B[:, 1], 0] * P[B[:, 0], 1]))

    def packing(t):
        """The packed height (cells) and, when the layout can be scaled to
        the square, ``(t * s, points in texels)``."""
        cells = [[M for Q in Qs for M in _quarter_turns(_raster(Q * (t / cell), B, d))]
                 for Qs, B in zip(turned, boundaries)]
        h, place = _pack_grid(cells, G, 2 * G)
        if place is None:
            return h, None
        out = []
        for Qs, C, (k, x, y) in zip(turned, cells, place):
            o, r = divmod(k, 4)
            rows, cols = C[4 * o].shape
            out.append(_turned(Qs[o] * (t / cell) + d, r, rows, cols) + [x, y])  # as packed, in cells
        lo = np.min([P.min(axis=0) for P in out], axis=0)
        side = max(np.max([P.max(axis=0) for P in out], axis=0) - lo)
        s = (W - padding) / (cell * side) if side > 0 else 1.0
        if s * (1 + slack) < 1 and padding > 0:
            return h, None
        return h, (t * s, [(P - lo) * (s * cell) + padding / 2 for P in out])

    t = W * np.sqrt(0.6 / total)
    best = None
    for _ in range(attempts):
        h, packed = packing(t)
        if packed is not None and (best is None or packed[0] > best[0]):
            best = packed
        if abs(h - G) <= tol * G:
            break
        t = t * np.sqrt(G / h) * (1 - tol / 2) if np.isfinite(h) else t / 2
    while best is None and t > 1e-9 * W:  # a tiny texture: shrink until the charts fit
        t /= 2
        best = packing(t)[1]
    return None if best is None else best[1]


# ---------------------------------------------------------------------------


def atlas(V, F, *, resolution=1024, padding=2, max_angle=75.0, max_stretch=1.02, merge_cost=0.02,
          arap_iterations=10):
    """A texture atlas of any triangle mesh: charts, flattened and packed.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
        A manifold, consistently oriented mesh: closed or with holes, of any
        genus, in any number of connected pieces. Faces of zero area are
        allowed.
    resolution : int, optional
        Width and height of the texture, in texels, that the packing
        leaves ``padding`` texels for.
    padding : float, optional
        The least gap between two charts, in texels (half of it to the
        edges of the square).
    max_angle : float, optional
        Largest angle, in degrees, between a face's normal and its chart's
        mean normal while the charts grow (the charts are then split where
        they fold or stretch, and merged where they do not).
    max_stretch : float, optional
        Largest normalised L2 stretch of a single chart's conformal map;
        above it the chart is split (and two charts are not merged).
    merge_cost : float, optional
        Two neighbouring charts are merged when the merged chart's stretch
        numerator is at most ``1 + merge_cost`` times the two charts'
        (fewer charts for a little more stretch).
    arap_iterations : int, optional
        Most ARAP iterations run on each chart at the end (fewer once a
        step lowers the energy by less than 5%; 0 for LSCM alone).

    Returns
    -------
    Atlas
        ``UV`` (k, 2) in [0, 1]², ``FUV`` (m, 3), ``chart`` (m,), ``vertex``
        (k,), and the summary (``charts``, ``stretch``,
        ``packing_efficiency``, ``folds``, ``overlaps``).

    Raises
    ------
    ValueError
        Non-manifold edges or vertices, inconsistent orientation (the
        message of :func:`boundary_loops` names them), bad options.
    TypeError
        Arrays or options of the wrong type.

    Notes
    -----
    Every chart is a topological disk: a face joins a growing chart only if
    it shares one edge with it (its third vertex new) or two consecutive
    boundary edges, which keeps the Euler characteristic 1 and creates no
    pinched vertex. Each chart is flattened by the least-squares conformal
    map (as :func:`lscm`, assembled from per-face terms computed once); a
    chart whose map folds a triangle, whose boundary crosses itself, whose
    system is singular or whose stretch is above ``max_stretch`` is cut in
    two across its main axis, until every chart flattens (a part that the
    failed map already stretches far too much is cut again unsolved; the
    charts of one round of cuts are solved as one block-diagonal system).
    Neighbouring
    charts are then merged, smallest first, while the union is a disk (the
    two meet along one path of edges) that flattens at a small cost in
    stretch: a union of two charts of comparable size, or a small one, is
    flattened whole; a small chart joining a large one is *glued*, its map
    and a band of the large chart's along their contact solved again with
    the rest of the large chart's map fixed (a solve of the small chart's
    size, not of the union's; the relaxation below smooths the glued map
    as well as a whole solve would). Charts longer than half the square are
    cut across; last, each chart's map is relaxed by up to
    ``arap_iterations`` ARAP steps (Liu et al. 2008), the last iterate
    kept that lowers the stretch without a fold or a crossing.

    Each chart is scaled by ``(a_c / b_c) ** (1/4)`` (``a_c`` the sum of
    ``A L2^2`` over its faces, ``b_c`` its UV area), the scaling that
    minimises the atlas's L2 stretch (Sander et al. 2001, Section 4.3), and
    rotated to its smallest bounding box. The charts are packed bottom-left
    on a grid of at most 256 x 256 cells, largest box first, each in the
    turn (by quarter turns, from that box or 45 degrees off it) that ends
    lowest, where charts nest in each other's hollows: each chart's cells are those its shape dilated by half the
    padding meets (exactly, conservatively), so that the charts never
    overlap and never come closer than ``padding`` texels. The layout is
    packed 10% further apart than that and then scaled to fill the square
    (by at least 1 / 1.1, so a packing a little taller than the square
    still keeps the padding); of a few packings at scales predicted from
    the last one's height (which grows about as the square of the scale),
    the one that ends largest is kept.

    Faces of zero area (collinear or repeated corners) belong to no chart's
    map: each is given the chart of a neighbour and its three corners one
    texture coordinate of that chart, so its UV area is exactly zero.

    References
    ----------
    B. Lévy, S. Petitjean, N. Ray and J. Maillot, Least squares conformal
    maps for automatic texture atlas generation, SIGGRAPH 2002.
    P. V. Sander, J. Snyder, S. J. Gortler and H. Hoppe, Texture mapping
    progressive meshes, SIGGRAPH 2001.
    L. Liu, L. Zhang, Y. Xu, C. Gotsman and S. J. Gortler, A local/global
    approach to mesh parameterization, SGP 2008.

    Examples
    --------
    >>> import numpy as np
    >>> import nt_toolbox as nt
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])  # a tetrahedron
    >>> A = nt.atlas(V, F)
    >>> A.folds, A.overlaps, bool(A.UV.min() >= 0 and A.UV.max() <= 1)
    (0, 0, True)
    >>> bool(np.all(A.vertex[A.FUV] == F))
    True
    """
    V = as_vertices(V)
    F = as_faces(F, len(V))
    resolution = _positive_int(resolution, "resolution")
    padding = _number(padding, "padding", lo=0)
    max_angle = _number(max_angle, "max_angle", lo=0, hi=180, open_lo=True)
    max_stretch = _number(max_stretch, "max_stretch", lo=1)
    merge_cost = _number(merge_cost, "merge_cost", lo=0)
    arap_iterations = _positive_int(arap_iterations, "arap_iterations", lo=0)
    m = len(F)
    repeated = (F[:, 0] == F[:, 1]) | (F[:, 1] == F[:, 2]) | (F[:, 2] == F[:, 0])
    if np.all(repeated):
        raise ValueError("F has only faces that repeat a vertex: nothing to map")
    try:
        boundary_loops(F[~repeated])
    except ValueError as exc:
        raise ValueError(f"atlas needs a manifold, consistently oriented mesh: {exc}") from None
    double_area, zero = double_areas(V[F])
    zero |= repeated
    good = np.flatnonzero(~zero)
    if not len(good):
        raise ValueError("F has only faces of zero area: nothing to map")

    # grow on the faces of non-zero area only (the zero-area faces would be
    # flattened by nothing), in the mesh's own adjacency; the maps are made
    # at unit scale (a power of two: exact)
    Fg = F[good]
    adj_g = _face_adjacency(Fg)
    S = _Surface(to_unit(V, F)[0], Fg, adj_g)
    normal = np.cross(V[Fg[:, 1]] - V[Fg[:, 0]], V[Fg[:, 2]] - V[Fg[:, 0]])
    area = double_area[good] / 2
    normal = normal / (2 * area)[:, None]
    centroid = V[Fg].mean(axis=1)
    grower = _Grower(Fg, adj_g, normal, area, centroid, len(V))
    cos_max = float(np.cos(np.radians(max_angle)))
    grown = grower.grow(np.arange(len(Fg)), cos_max)
    flat = dict(max_stretch=max_stretch)
    charts = _split(S, grown, grower, centroid, **flat)
    chart_of = np.empty(len(Fg), dtype=np.int64)
    for i, ch in enumerate(charts):
        chart_of[ch.faces] = i
    charts = _merge(S, charts, chart_of, adj_g, normal, area, min_gain=merge_cost,
                    cos_merge=float(np.cos(np.radians(min(2 * max_angle, 180.0)))), **flat)
    charts = _cut_long(S, charts, grower, centroid, **flat)
    charts = [_relax(S, ch, iterations=arap_iterations) for ch in charts]

    # Sander et al. 2001, Section 4.3: chart scales minimising the atlas's
    # L2 stretch are lambda_c ~ (a_c / b_c) ** (1/4)
    shapes = [_min_area_rotation(ch.UV * (ch.a / ch.b) ** 0.25) for ch in charts]
    boundaries = [np.searchsorted(ch.verts, ch.boundary) for ch in charts]
    W = resolution
    packed = _pack(shapes, boundaries, W, padding)
    if packed is None:
        raise ValueError(
            f"the {len(charts)} charts do not fit in a texture of {W} x {W} texels "
            f"with padding {padding}: raise resolution or lower padding"
        )

    # assemble: one texture coordinate per (chart, vertex)
    UV_parts, vert_parts = [], []
    FUV = np.empty((m, 3), dtype=np.int64)
    chart = np.empty(m, dtype=np.int64)
    offset = 0
    for i, ch in enumerate(charts):
        UV_parts.append(packed[i] / W)
        vert_parts.append(ch.verts)
        FUV[good[ch.faces]] = np.searchsorted(ch.verts, Fg[ch.faces]) + offset
        chart[good[ch.faces]] = i
        offset += len(ch.verts)
    UV = np.clip(np.concatenate(UV_parts), 0.0, 1.0)
    vertex = np.concatenate(vert_parts)
    bad = np.flatnonzero(zero)
    if len(bad):
        UV, vertex = _attach_zero_area(F, bad, chart, FUV, UV, vertex)
    A3, a, AL2 = _stretch_terms(V[vertex], UV, FUV[good])
    stretch = _normalised_stretch(A3, a, AL2)
    areas = _signed_areas(UV, FUV)
    folds = int(np.count_nonzero(areas[good] <= 0))
    side = max(np.ptp(UV[:, 0]), np.ptp(UV[:, 1]))
    efficiency = float(areas[good].clip(0).sum() / side**2)
    overlaps = _count_overlaps(UV, FUV[good])
    return Atlas(UV, FUV, chart, vertex, W, padding, len(charts), stretch, efficiency, folds, overlaps)


def _attach_zero_area(F, bad, chart, FUV, UV, vertex):
    """Faces of zero area: each gets the chart of a face that shares a vertex
    with it and three texture coordinates of its own (so that ``vertex[FUV]
    == F`` holds), all at the point of that shared vertex: zero UV area.

    Returns the new ``UV`` and ``vertex``.
    """
    owner = np.full(int(F.max()) + 1, -1, dtype=np.int64)  # a texture coordinate of each vertex
    mapped = np.setdiff1d(np.arange(len(F)), bad)
    owner[F[mapped].ravel()] = FUV[mapped].ravel()
    owner_chart = np.full(len(owner), -1, dtype=np.int64)
    owner_chart[F[mapped].ravel()] = np.repeat(chart[mapped], 3)
    extra_uv, extra_v = [], []
    k = len(UV)
    todo = [int(f) for f in bad]
    while todo:
        left = []
        for f in todo:
            known = [v for v in F[f] if owner[v] >= 0]
            if not known:
                left.append(f)
                continue
            v = known[0]
            chart[f] = owner_chart[v]
            u = owner[v]
            point = UV[u] if u < len(UV) else extra_uv[(u - len(UV)) // 3][0]
            extra_uv.append(np.repeat(point[None], 3, axis=0))
            extra_v.append(F[f])
            FUV[f] = [k, k + 1, k + 2]
            for j, w in enumerate(F[f]):
                if owner[w] < 0:
                    owner[w] = k + j
                    owner_chart[w] = chart[f]
            k += 3
        if len(left) == len(todo):
            raise ValueError(
                f"F has a connected piece of {len(left)} faces, all of zero area (e.g. face "
                f"{left[0]}): remove it first (see check_mesh)"
            )
        todo = left
    return np.concatenate([UV, *extra_uv]), np.concatenate([vertex, *extra_v])


def _positive_int(value, name, lo=1):
    import numbers

    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer; got {type(value).__name__}")
    if value < lo:
        raise ValueError(f"{name} must be {'a positive integer' if lo == 1 else f'an integer >= {lo}'}; got {value}")
    return int(value)


def _number(value, name, *, lo=None, hi=None, open_lo=False):
    import numbers

    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a number; got {type(value).__name__}")
    value = float(value)
    if not np.isfinite(value) or (lo is not None and (value < lo or (open_lo and value == lo))) or (
        hi is not None and value > hi
    ):
        rng = f"{'(' if open_lo else '['}{lo}, {hi if hi is not None else 'inf'}{']' if hi is not None else ')'}"
        raise ValueError(f"{name} must be a finite number in {rng}; got {value!r}")
    return value
