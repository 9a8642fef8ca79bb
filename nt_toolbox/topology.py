"""Mesh topology: edges, boundary loops, Euler characteristic."""

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import breadth_first_order, connected_components

from ._validate import as_faces

__all__ = ["edges", "boundary_loops", "boundary_loop", "euler_characteristic"]


def _unique(a, *, return_counts=False):
    """np.unique of a 1-D int array through one sort.

    Same result as ``np.unique``, whose hash-based path in NumPy 2.3+ is
    two orders of magnitude slower on millions of int64 keys.
    """
    a = np.sort(a)
    first = np.empty(len(a), dtype=bool)
    first[:1] = True
    np.not_equal(a[1:], a[:-1], out=first[1:])
    u = a[first]
    if not return_counts:
        return u
    starts = np.flatnonzero(first)
    return u, np.diff(np.append(starts, len(a)))


def _half_edges(F):
    """Tail and head of every half-edge, shape (3m, 2): row ``3 f + k`` is
    ``(F[f, k], F[f, k+1])``, half-edge ``3 f + k`` of :func:`_half_edge_table`."""
    return np.column_stack([F.reshape(-1), F[:, [1, 2, 0]].reshape(-1)])


def edges(F):
    """Undirected edges of a triangle mesh.

    Parameters
    ----------
    F : (m, 3) int array

    Returns
    -------
    E : (e, 2) int64 array
        Each edge once, with ``E[:, 0] < E[:, 1]``, sorted lexicographically.
    """
    return _edges(as_faces(F))


def _edges(F):
    """:func:`edges` of validated faces (no checks): one half-edge of each
    group of :func:`_edge_groups`, which come sorted by (min, max)."""
    h, first = _edge_groups(F, int(F.max()) + 1)
    h = h[first[:-1]]
    tail = F.reshape(-1)
    a, b = tail[h], tail[_next_in_face(h)]
    keep = a != b  # a face that repeats a vertex has no edge (v, v)
    return np.column_stack([np.minimum(a, b)[keep], np.maximum(a, b)[keep]])


def euler_characteristic(F):
    """Euler characteristic V - E + F, counting only vertices used by faces.

    A disk has 1, a sphere 2; each extra boundary loop or handle lowers it.

    Parameters
    ----------
    F : (m, 3) int array

    Returns
    -------
    int
    """
    F = as_faces(F)
    used = len(_unique(F.ravel()))
    return int(used - len(_edges(F)) + len(F))


def _repeated_vertex_faces(F):
    """Indices of faces that use a vertex twice (zero area by construction)."""
    return np.flatnonzero(
        (F[:, 0] == F[:, 1]) | (F[:, 1] == F[:, 2]) | (F[:, 2] == F[:, 0])
    )


def _duplicate_faces(F):
    """Pairs (first, later) of faces on the same three vertices in any order,
    shape (k, 2), sorted by the later face."""
    S = np.sort(F, axis=1)
    n = int(F.max()) + 1
    if n < 2_000_000:  # n**3 fits in int64: one key per face
        key = (S[:, 0] * n + S[:, 1]) * n + S[:, 2]
        order = np.argsort(key, kind="stable")
        k = key[order]
        new_group = np.empty(len(k), dtype=bool)
        new_group[:1] = True
        np.not_equal(k[1:], k[:-1], out=new_group[1:])
    else:
        order = np.lexsort((S[:, 2], S[:, 1], S[:, 0]))
        k = S[order]
        new_group = np.empty(len(k), dtype=bool)
        new_group[:1] = True
        np.any(k[1:] != k[:-1], axis=1, out=new_group[1:])
    first_of = order[np.flatnonzero(new_group)][np.cumsum(new_group) - 1]
    later = np.flatnonzero(~new_group)
    pairs = np.column_stack([first_of[later], order[later]])
    return pairs[np.argsort(pairs[:, 1])]


def _fans(F, n=None, groups=None):
    """Number of fans of faces around each vertex, shape (n,).

    Two faces at a vertex are in the same fan when a chain of faces joins
    them, each sharing with the next an edge through that vertex. A manifold
    vertex has one fan (zero if no face uses it); a vertex where two cones of
    faces meet only at their tip (a "bowtie") has two or more. Faces that
    repeat a vertex must have been removed. ``groups``: the
    :func:`_edge_groups` of F, if already sorted.

    Corner ``3 f + k`` sits at vertex ``F[f, k]``, where half-edge
    ``3 f + k`` leaves, and half-edge ``h`` arrives at the corner
    ``_next_in_face(h)``. Two half-edges on one edge join the corners of
    their faces at each end of it; the fans are the connected pieces of
    corners.
    """
    m = len(F)
    n = int(F.max()) + 1 if n is None else n
    h, first = _edge_groups(F, n) if groups is None else groups
    tail = F.reshape(-1)
    same = ~first[1:-1]  # sorted positions p and p + 1 on one edge
    h1, h2 = h[:-1][same], h[1:][same]
    n1, n2 = _next_in_face(h1), _next_in_face(h2)
    aligned = tail[h1] == tail[h2]
    rows = np.concatenate([h1, n1])
    cols = np.concatenate([np.where(aligned, h2, n2), np.where(aligned, n2, h2)])
    G = sp.coo_array((np.ones(len(rows), dtype=np.int8), (rows, cols)), shape=(3 * m, 3 * m))
    ncomp, labels = connected_components(G, directed=False)
    vertex_of_fan = np.empty(ncomp, dtype=np.int64)
    vertex_of_fan[labels] = tail
    return np.bincount(vertex_of_fan, minlength=n)


def _edge_faults(F, h, first):
    """The edges that rule out an oriented edge-manifold, from the sorted
    half-edges ``h, first`` of :func:`_edge_groups`.

    Returns ``many`` ((k, 2), ``(min, max)`` in lexicographic order), the
    edges of three or more half-edges, with ``count`` (k,), the number of
    faces on each (a face that repeats no vertex has each edge once); and
    ``same_way`` ((j, 2), ``(a, b)`` in lexicographic order), the edges of
    two half-edges that both run ``a -> b``.
    """
    tail = F.reshape(-1)
    start = np.flatnonzero(first)
    size = np.diff(start)
    start = start[:-1]
    big = h[start[size > 2]]
    a, b = tail[big], tail[_next_in_face(big)]
    many = np.column_stack([np.minimum(a, b), np.maximum(a, b)])
    two = start[size == 2]
    h1, h2 = h[two], h[two + 1]
    h1 = h1[tail[h1] == tail[h2]]
    a, b = tail[h1], tail[_next_in_face(h1)]
    order = np.lexsort((b, a))
    return many, size[size > 2], np.column_stack([a[order], b[order]])


def _raise_not_oriented_manifold(F):
    """Raise the error of the first reason F (which repeats no vertex in a
    face) is not an oriented edge-manifold: a face repeated with the same
    orientation, then an edge of three or more faces, then an edge that two
    faces traverse the same way."""
    dup = _duplicate_faces(F)
    if len(dup):  # a face and its reverse are valid: only same-orientation repeats
        f, g = F[dup[:, 0]], F[dup[:, 1]]
        same = np.zeros(len(dup), dtype=bool)
        for r in range(3):
            same |= np.all(np.roll(f, r, axis=1) == g, axis=1)
        dup = dup[same]
    if len(dup):
        f, g = (int(x) for x in dup[0])
        raise ValueError(
            f"F has {len(dup)} duplicate face{'' if len(dup) == 1 else 's'}: "
            f"faces {f} and {g} use the same vertices {sorted(F[f].tolist())}"
        )
    many, count, same_way = _edge_faults(F, *_edge_groups(F, int(F.max()) + 1))
    if len(many):
        c, d = many[0].tolist()
        raise ValueError(f"F has a non-manifold edge ({c}, {d}) shared by {int(count[0])} faces")
    if len(same_way):
        a, b = same_way[0].tolist()
        raise ValueError(
            f"F is not consistently oriented: edge ({a}, {b}) is traversed in "
            "the same direction by two faces"
        )
    # not reached when called on a fault that _half_edge_table found
    raise ValueError("F is not an edge-manifold, consistently oriented mesh")


def _raise_non_manifold_vertex(F):
    """Raise the error of the first vertex with two or more fans."""
    fans = _fans(F)
    v = int(np.argmax(fans > 1))
    raise ValueError(
        f"F has a non-manifold vertex {v}: {int(fans[v])} fans of faces meet "
        "there, joined by no edge (a 'bowtie')"
    )


# Entries per block of the passes that need a temporary array (it stays in
# the cache instead of being fresh memory, which costs more than the
# arithmetic on this kind of machine).
_BLOCK = 1 << 16


def _edge_groups(F, n):
    """Half-edges sorted by undirected edge, from one sort.

    Half-edge ``3 f + k`` runs ``F[f, k] -> F[f, k+1]``. Returns ``h`` (the
    half-edge indices, those of one edge adjacent) and ``first`` ((3m + 1,)
    bool: ``first[p]`` when sorted position ``p`` starts an edge, and
    ``first[3m]``). The index rides in the low bits of the sorted key
    (``(min * n + max) << b | h`` as uint64, ``2**b >= 3m``) when that fits,
    because a plain sort is 5x faster than an argsort of millions of int64
    keys. The key is built one column of ``F`` at a time into its one
    buffer, which is sorted in place: fresh memory costs more than the
    arithmetic here. Otherwise an argsort of ``min * n + max``, or, past
    n = 3,037,000,499 where that overflows int64, a lexsort of the pairs.
    The edges come in lexicographic order of ``(min, max)``.
    """
    m = len(F)
    H = 3 * m
    first = np.empty(H + 1, dtype=bool)
    first[0] = first[H] = True
    b = max(H - 1, 1).bit_length()
    if n * n << b <= 2**64:
        # Row k of the buffer: the keys of half-edges 3 f + k (the order
        # before the sort does not matter), built in place.
        s = np.empty((3, m), dtype=np.uint64)
        hi = np.empty(m, dtype=np.int64)
        corner = np.arange(0, H, 3, dtype=np.uint64)
        shift = np.uint64(b)
        for k in range(3):
            x, y = F[:, k], F[:, (k + 1) % 3]
            key = s[k]
            lo = key.view(np.int64)  # min * n + max < 2**63, then shifted unsigned
            np.minimum(x, y, out=lo)
            np.maximum(x, y, out=hi)
            lo *= n
            lo += hi
            key <<= shift
            key |= corner
            corner += np.uint64(1)
        del hi, corner, key, lo
        s = s.reshape(-1)
        s.sort()
        # An edge starts where the bits above the index change: where the xor
        # of neighbours reaches 2**b; in blocks that stay in the cache.
        step = _BLOCK
        xor = np.empty(min(step, H), dtype=np.uint64)
        top = np.uint64(1) << shift
        for p in range(0, H - 1, step):
            q = min(p + step, H - 1)
            x = xor[: q - p]
            np.bitwise_xor(s[p + 1 : q + 1], s[p:q], out=x)
            np.greater_equal(x, top, out=first[p + 1 : q + 1])
        s &= top - np.uint64(1)  # the half-edge indices, in place
        return s.view(np.int64), first  # below 2**63
    b = np.empty_like(F)
    b[:, :2], b[:, 2] = F[:, 1:], F[:, 0]
    a, b = F.reshape(-1), b.reshape(-1)
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    if n > 3_037_000_499:  # n * n would overflow int64: sort the pairs themselves
        h = np.lexsort((hi, lo))
        lo, hi = lo[h], hi[h]
        np.logical_or(lo[1:] != lo[:-1], hi[1:] != hi[:-1], out=first[1:H])
        return h, first
    key = lo * n + hi
    h = np.argsort(key)
    key = key[h]
    np.not_equal(key[1:], key[:-1], out=first[1:H])
    return h, first


def _next_in_face(h):
    """Half-edge after ``h`` in its face: 3 f + (k + 1) % 3."""
    return h + 1 - 3 * (h % 3 == 2)


def _half_edge_table(F):
    """The twin of every half-edge: the package's one half-edge table.

    Half-edge ``3 f + k`` runs ``F[f, k] -> F[f, k+1]``; its twin runs the
    other way along the same edge, in the neighbouring face. F has been
    validated by ``as_faces`` and repeats no vertex in a face. Returns
    ``(twin, boundary, n_edges, tail)``: ``twin`` (3m,) with -1 on the
    boundary, ``boundary`` the boundary half-edges, the number of undirected
    edges, and ``tail[h]``, the vertex half-edge ``h`` leaves. Indices are
    32-bit when they fit.

    Raises ValueError for an edge of three or more half-edges or two running
    the same way (the messages of :func:`_raise_not_oriented_manifold`):
    the mesh is not an oriented edge-manifold.

    What it optimizes: one sort of the half-edges by undirected edge
    (:func:`_edge_groups`) gives the twins, the edge count and the boundary,
    without (3m,) temporaries that are not needed.
    """
    m = len(F)
    H = 3 * m
    n = int(F.max()) + 1
    h, first = _edge_groups(F, n)
    # position p starts an edge of one half-edge (boundary), of two (p and
    # p + 1), or of three or more (p + 1 and p + 2 both continue it)
    cont = ~first
    if np.any(cont[1:-1] & cont[2:]):
        _raise_not_oriented_manifold(F)  # a duplicate face or a non-manifold edge
    n_edges = int(np.count_nonzero(first[:H]))
    boundary = h[first[:H] & first[1:]]  # (a mask: few of them, a fast one)
    # p and p + 1: one edge (never p = 3m - 1). Taken at their positions:
    # a mask true at about every other entry, as this one, runs 6x slower
    # than one pass for the positions and two takes (its branches mispredict).
    pair = np.flatnonzero(first[: H - 1] & cont[1:H])
    del cont, first
    h1 = h.take(pair)
    pair += 1
    h2 = h.take(pair)
    del h, pair
    tail = F.reshape(-1).astype(np.int32 if n < 2**31 else np.int64)
    if np.any(tail[h1] == tail[h2]):
        _raise_not_oriented_manifold(F)  # a duplicate face or an edge traversed twice
    twin = np.full(H, -1, dtype=np.int32 if H < 2**31 else np.int64)
    twin[h1] = h2
    twin[h2] = h1
    return twin, boundary, n_edges, tail


def _loops_and_euler(F, *, pieces=False, trace=True):
    """Boundary loops and Euler characteristic of F, checked as in boundary_loops.

    F has been validated by ``as_faces``. The half-edge table
    (:func:`_half_edge_table`) gives the edge count, the twins and the
    boundary half-edges. Then each vertex walks its fan of corners once,
    corner to next corner across the twin edges: a vertex whose walk misses
    some of its corners has two or more fans (a bowtie).

    ``pieces=True``: also the number of connected pieces of the faces
    (:func:`_pieces`), from the same twins (:func:`_face_pieces`), as a
    third value. ``trace=False``: the boundary half-edges (empty for a
    closed surface) in place of the loops, for a caller that needs to know
    only whether there is a boundary: the checks are the same, the
    half-edges are not chained into loops.
    """
    bad = _repeated_vertex_faces(F)
    if bad.size:
        f = int(bad[0])
        raise ValueError(
            f"F has {bad.size} degenerate face{'' if bad.size == 1 else 's'} "
            f"(a vertex used twice), e.g. face {f} = {F[f].tolist()}; remove them "
            "(see check_mesh)"
        )
    m = len(F)
    H = 3 * m
    n = int(F.max()) + 1
    twin, boundary, n_edges, a = _half_edge_table(F)  # a[h]: the vertex at corner h
    count = _face_pieces(twin) if pieces else None  # (before the twins are rolled below)
    idx = twin.dtype
    # Corner c's next corner around its vertex: across the half-edge that
    # arrives at c (3 f + k - 1), to the corner its twin leaves; -1 at the
    # end of an open fan. Roll each face's three twins.
    t3 = twin.reshape(m, 3)  # rolled in place to columns 2, 0, 1 (a fancy index is 5x slower)
    last = t3[:, 2].copy()
    t3[:, 2] = t3[:, 1]
    t3[:, 1] = t3[:, 0]
    t3[:, 0] = last
    nxt = twin
    del t3, last
    src = a[boundary]
    if len(src) and np.bincount(src, minlength=n).max() > 1:
        _raise_non_manifold_vertex(F)  # two open fans at one vertex
    # Walks start where an open fan starts (a boundary half-edge leaves the
    # corner), else at any corner; -1 marks the vertices no face uses.
    start = np.full(n, -1, dtype=idx)
    corner = np.arange(0, H, 3, dtype=idx)
    corner_vertex = a.reshape(m, 3)
    for k in range(3):
        start[corner_vertex[:, k]] = corner
        corner += 1
    del corner
    start[src] = boundary
    s = start[start >= 0]
    del start
    n_used = len(s)
    # nxt is one-to-one, so a walk visits distinct corners of its vertex
    # until it is back at its start or at the end of an open fan (hence the
    # loop ends): no walk takes more steps than its vertex has corners, and
    # every walk covers its vertex's corners exactly when the steps add up
    # to all 3m corners.
    steps = n_used
    cur = nxt[s]
    while True:
        going = cur != -1
        going &= cur != s
        s, cur = s[going], cur[going]
        if not len(cur):
            break
        steps += len(cur)
        cur = nxt[cur]
    if steps != H:
        _raise_non_manifold_vertex(F)
    if trace:
        loops = _trace_loops(np.column_stack([src, a[_next_in_face(boundary)]]))
    else:
        loops = boundary
    if pieces:
        return loops, int(n_used - n_edges + m), count
    return loops, int(n_used - n_edges + m)


def _face_pieces(twin):
    """Number of pieces of faces joined across their edges: face ``f`` and
    the face of the twin of each of its half-edges (itself on the boundary),
    three entries per row of a CSR graph that needs no sort.

    Once every vertex has one fan of faces (as :func:`_loops_and_euler`
    checks), two faces that share a vertex are joined through that fan, so
    these are the connected pieces of :func:`_pieces`.
    """
    m = len(twin) // 3
    nb = twin // 3
    at_boundary = np.flatnonzero(twin < 0)
    nb[at_boundary] = at_boundary // 3
    G = sp.csr_matrix((np.ones(3 * m), nb, np.arange(0, 3 * m + 1, 3, dtype=twin.dtype)),
                      shape=(m, m))
    # One piece, the callers' case, when a breadth-first search from face 0
    # reaches every face (a third of the time of the count). Otherwise the
    # count: the graph is symmetric (twins come in pairs), so its strongly
    # connected components are its connected ones, found without its
    # transpose.
    if m and len(breadth_first_order(G, 0, return_predecessors=False)) == m:
        return 1
    return int(connected_components(G, directed=True, connection="strong")[0])


def _pieces(F):
    """Number of connected pieces of the faces (vertices in no face ignored)."""
    n = int(F.max()) + 1
    # the edges (F[f, 0], F[f, 1]) and (F[f, 1], F[f, 2]) of each face, as a
    # float64 CSR graph: the kind connected_components works on, unconverted
    G = sp.csr_matrix((np.ones(2 * len(F)), (F[:, :2].T.ravel(), F[:, 1:].T.ravel())), shape=(n, n))
    ncomp, labels = connected_components(G, directed=False)
    return int(len(np.unique(labels[F[:, 0]])))


def boundary_loops(F):
    """All boundary loops of a triangle mesh.

    Parameters
    ----------
    F : (m, 3) int array
        Consistently oriented triangles (0-based).

    Returns
    -------
    loops : list of (p,) int64 arrays
        One array per boundary loop. Consecutive vertices ``B[k] -> B[k+1]``
        (and ``B[-1] -> B[0]``) follow the orientation of the faces: each is a
        directed edge of the face it bounds. Each loop starts at its smallest
        vertex index; loops are sorted by their first vertex. A closed mesh
        gives an empty list.

    Raises
    ------
    ValueError
        Faces that repeat a vertex, a face repeated with the same
        orientation (in any rotation), non-manifold edges (shared by more
        than two faces), inconsistent orientation, or a non-manifold vertex
        (two or more fans of faces meeting only at that vertex, whether on
        the boundary or not). :func:`check_mesh` lists all such problems at
        once. A face and its reverse, ``[a, b, c]`` and ``[a, c, b]``, are a
        valid closed surface (a sphere of two faces, no boundary), as far as
        the topology goes; :func:`check_mesh` reports them as duplicates.

    See Also
    --------
    boundary_loop : the single loop of a disk.
    """
    return _loops_and_euler(as_faces(F))[0]


def _trace_loops(Hb):
    """Chain boundary half-edges (each vertex starting at most one) into loops."""
    if len(Hb) == 0:
        return []
    nxt = dict(zip(Hb[:, 0].tolist(), Hb[:, 1].tolist()))
    loops = []
    remaining = set(nxt)
    for start in sorted(remaining):
        if start not in remaining:
            continue
        loop = [start]
        remaining.discard(start)
        v = nxt[start]
        while v != start:
            loop.append(v)
            remaining.discard(v)
            v = nxt[v]
        loops.append(np.array(loop, dtype=np.int64))
    return loops


def boundary_loop(F):
    """The boundary loop of a disk-topology mesh.

    Parameters
    ----------
    F : (m, 3) int array
        Consistently oriented triangles (0-based) of a mesh with the topology
        of a disk: connected, one boundary loop, Euler characteristic 1.

    Returns
    -------
    B : (p,) int64 array
        Boundary vertices in order, starting at the smallest index, with
        ``B[k] -> B[k+1]`` a directed edge of a face. Hence if the faces are
        counter-clockwise when seen from outside, so is ``B``, and placing
        ``B`` counter-clockwise on a convex curve (as :func:`map_to_circle`
        does) gives positively oriented triangles.

    Raises
    ------
    ValueError
        The mesh has more than one boundary loop, or none, or an Euler
        characteristic other than 1 (handles); the message gives both, and
        the problems of :func:`boundary_loops`. Connectivity is not checked
        (it would cost half as much as the rest): a disk together with a
        separate closed piece of characteristic 0 (a torus) passes, and its
        disk's loop is returned. :func:`check_mesh` reports the pieces, and
        the solvers refuse the pieces that the boundary does not reach
        (``parameterize`` then says the mesh is not a disk).

    Examples
    --------
    >>> import numpy as np
    >>> import nt_toolbox as nt
    >>> F = np.array([[0, 1, 2], [0, 2, 3]])
    >>> nt.boundary_loop(F)
    array([0, 1, 2, 3])
    """
    return _boundary_loop(as_faces(F))


def _boundary_loop(F):
    """:func:`boundary_loop` of a validated ``F`` (no checks of the array)."""
    loops, chi = _loops_and_euler(F)
    if len(loops) != 1 or chi != 1:
        raise ValueError(f"the mesh is not a disk: {_topology_description(len(loops), chi, _pieces(F))}")
    return loops[0]


def _genus(n_loops, chi, components):
    """For an oriented surface of ``c`` components, ``chi = 2 c - 2 g - b``,
    so the genus (summed over the components) is ``g = (2 c - b - chi) / 2``."""
    return (2 * components - n_loops - chi) // 2


def _next_step(n_loops, components):
    """What to do with a mesh that is not a disk."""
    if components > 1:
        return "parameterize each piece on its own, or split the mesh into charts with nt.atlas"
    if n_loops == 0:
        return "cut it open with nt.cut_to_disk, or split it into charts with nt.atlas"
    return "cut it to a disk with nt.cut_to_disk, or split it into charts with nt.atlas"


def _topology_description(n_loops, chi, components, *, kind=""):
    """What a mesh that is not a disk is, and what to do with it.

    ``"it has 2 boundary loops and Euler characteristic 0, genus 0, 1
    component; a disk has ...: "`` and the next step (``kind``, e.g. "a
    closed surface", is put in brackets after the characteristic).
    """
    return (
        f"it has {n_loops} boundary loop{'' if n_loops == 1 else 's'} and Euler characteristic {chi}"
        f"{f' ({kind})' if kind else ''}, genus {_genus(n_loops, chi, components)}, {components} "
        f"component{'' if components == 1 else 's'}; a disk has 1 loop, characteristic 1, genus 0 "
        f"and 1 component: {_next_step(n_loops, components)}"
    )


def _boundary_loop_reference(F):
    """The boundary loop of a disk by a dictionary walk (a reference).

    A directed edge ``(a, b)`` of a face is on the boundary when no face has
    ``(b, a)``; each boundary vertex starts exactly one such edge, so
    ``next[a] = b`` chains them into the loop, started at its smallest
    vertex. :func:`boundary_loop` gives the same loop, vectorised and with
    every topological check (the tests hold them together).
    """
    directed = {(int(f[k]), int(f[(k + 1) % 3])) for f in F for k in range(3)}
    nxt = {a: b for a, b in directed if (b, a) not in directed}
    start = min(nxt)
    loop = [start]
    while nxt[loop[-1]] != start:
        loop.append(nxt[loop[-1]])
    return np.array(loop, dtype=np.int64)
