"""Fill-reducing orderings of mesh matrices from vertex positions.

A sparse Cholesky or LU factorization of a mesh Laplacian spends most of its
analysis phase in the graph partitioner that orders the unknowns (METIS
nested dissection: 1.0 of PARDISO's 1.6 s at 288k vertices, 3.4 of 5.7 s at
1.15M, benchmarks/README.md). A mesh carries its own geometry, and planes cut
it into pieces with small separators, so a geometric nested dissection
(George 1973; Miller, Teng, Thurston and Vavasis 1998) needs no partitioner:

0. the top cut, whose separator is the largest and costs the most, is the
   plane across one coordinate axis with the smallest separator among those
   leaving 40 to 60% of the vertices on each side (one pass over the matrix
   entries per axis);
1. below it, quantize the positions on a grid of cubic cells and interleave the bits
   of the cell coordinates into one Morton code per vertex, taking the bits
   of the longest axis first while it is longer than the others, so that
   every prefix of the code is a box split at its midpoint across its
   longest side (a k-d tree, built by one pass over the bits);
2. an edge whose endpoints' codes first differ at bit ``h`` crosses the
   splitting plane of the box of their common prefix; its endpoint on the
   upper side of the plane goes into that box's separator, or into a larger
   box's when another of its edges crosses a larger box's plane (one pass
   over the matrix entries);
3. sort the vertices so that each box lists its two halves first, then its
   separator: the nested-dissection order, with the separators of the
   largest boxes last.

On the subdivided Nefertiti meshes it takes 0.09 s at 288k vertices and
0.36 s at 1.15M (METIS inside PARDISO: 1.0 s and 3.4 s) and fills 22% more
than METIS (17.7M against 14.5M entries in the Cholesky factor at 288k) with
1.7 times its flops; PARDISO's analysis with the given order takes 0.2 s
instead of 1.2 s, so factor + solve goes from 1.34 to 0.82 s at 288k and
from 7.15 to 3.34 s at 1.15M (benchmarks/README.md, measured before the top
cut). The top cut saves 16% of the flops (6.5 to 5.5 GFlop at 288k, 51.7 to
43.4 at 1.15M) for 0.05 s (288k) to 0.2 s (1.15M) more ordering: SuperLU's
float32 factorization goes from 1.68 to 1.24 s at 288k and from 9.4 to 8.5 s
at 1.15M. Choosing the best plane again for the next levels, with the
Morton boxes below them, gained less than it cost (4.97 to 5.64 GFlop at
288k for 2 to 4 such levels), and Morton codes of each side of the top cut
in its own box (5.34) or in the PCA tangent plane only (5.69) changed the
flops by 3% or less.
"""

import numpy as np

__all__ = ["geometric_ordering"]

_BITS = 16  # cells per axis: 2**16, far finer than any mesh's edge lengths


def _morton_codes(Xt, bits=_BITS):
    """Morton code of each column of ``Xt`` (d, n), longest axis first; int64."""
    d, n = Xt.shape
    lo = Xt.min(axis=1)
    ext = Xt.max(axis=1) - lo
    cell = ext.max() / 2**bits
    q = np.minimum(((Xt - lo[:, None]) / cell).astype(np.int64), 2**bits - 1)
    # Axis a gets as many bits as halvings of its extent down to one cell;
    # bit b of every axis that has it is taken together, longest axes first.
    nbits = [int(np.ceil(np.log2(max(e / cell, 1.0)))) for e in ext]
    slots = [(a, b) for b in range(max(nbits)) for a in range(d) if b < nbits[a]]
    # Spread each axis's bits to their slots through per-byte lookup tables.
    code = np.zeros(n, dtype=np.int64)
    byte = np.arange(256, dtype=np.int64)
    for a in range(d):
        where = {b: p for p, (axis, b) in enumerate(slots) if axis == a}
        for k in range(0, nbits[a], 8):
            table = np.zeros(256, dtype=np.int64)
            for i in range(8):
                if k + i in where:
                    table |= ((byte >> i) & 1) << where[k + i]
            code |= table[(q[a] >> k) & 255]
    return code


def _high_bit(x):
    """Index of the highest set bit of each positive int64 in ``x``."""
    h = np.frexp(x.astype(np.float64))[1] - 1  # exact below 2**53 up to rounding
    h -= (x >> h) == 0  # x rounded up to the next power of two
    return h


# Rows per block of the passes over the matrix entries: their temporaries
# (about 7 entries per row) stay in the caches instead of being fresh
# (8M,) arrays at 1.15M vertices (a first call 0.53 s instead of 0.72 s there,
# later calls 0.51 instead of 0.55 s).
_ROWS = 1 << 16


def _row_blocks(indptr, full):
    """``(rows, entries, first)`` per block of ``_ROWS`` rows of a CSR
    structure: the two slices, and where each non-empty row of the block
    starts among the block's entries (for ``reduceat``)."""
    n, size = len(indptr) - 1, _ROWS
    for r0 in range(0, n, size):
        r1 = min(r0 + size, n)
        e0, e1 = int(indptr[r0]), int(indptr[r1])
        if e1 == e0:
            continue
        first = indptr[r0:r1][full[r0:r1]] - e0
        yield slice(r0, r1), slice(e0, e1), first


def _top_cut(indptr, indices, full, Xt, bins=1024, balance=(0.4, 0.6)):
    """The smallest vertex separator among planes across the coordinate axes.

    For each axis, the positions are binned; a vertex is in the separator of
    the plane between bins ``k - 1`` and ``k`` when it lies at or above it and
    one of its neighbours below, so it counts for every ``k`` from its
    lowest neighbour's bin + 1 up to its own bin: one difference array per
    axis gives every plane's separator size. Among the planes leaving 40 to
    60% of the vertices below, the smallest separator wins.

    Returns ``(side, separator)`` (bool arrays: above the plane; in its
    separator) or None when no plane is balanced.
    """
    n = Xt.shape[1]
    best = None
    for c in Xt:  # the positions along each axis, contiguous
        lo, hi = float(c.min()), float(c.max())
        if not hi > lo:
            continue
        # 16-bit bins: the gather over the matrix entries moves 4x less memory
        b = np.minimum(((c - lo) * (bins / (hi - lo))).astype(np.int16), bins - 1)
        low = np.full(n, bins, dtype=np.int16)
        for rows, entries, first in _row_blocks(indptr, full):
            low[rows][full[rows]] = np.minimum.reduceat(b[indices[entries]], first)
        m = low < b
        size = np.cumsum(np.bincount(low[m] + 1, minlength=bins + 2)
                         - np.bincount(b[m] + 1, minlength=bins + 2))[:bins + 1]
        below = np.concatenate([[0], np.cumsum(np.bincount(b, minlength=bins))])
        ok = (below >= balance[0] * n) & (below <= balance[1] * n)
        if not ok.any():
            continue
        k = int(np.flatnonzero(ok)[np.argmin(size[ok])])
        if best is None or size[k] < best[0]:
            best = (size[k], b >= k, (b >= k) & (low < k))
    return None if best is None else best[1:]


def geometric_ordering(indptr, indices, X, *, max_separator=None):
    """Nested-dissection order of a structurally symmetric sparse matrix.

    Parameters
    ----------
    indptr, indices : int arrays
        CSR (or CSC) structure of an (n, n) matrix whose pattern is
        symmetric; the diagonal is ignored.
    X : (n, d) float array
        A position for every row, e.g. the vertices of a mesh.
    max_separator : int, optional
        Return None instead of an order when the positions do not separate
        the graph: all at one point, or no plane across an axis leaving 40 to
        60% of the rows on each side with at most this many in its
        separator. Positions on a line or at a few points, unrelated to the
        graph, give separators of half the rows and a factorization that
        fills like a dense one (13.8 s instead of 0.3 s for PARDISO at 18k
        vertices, minutes for SuperLU and CHOLMOD); a surface mesh's best
        plane cuts about ``sqrt(n)`` rows (548 at 288k vertices).

    Returns
    -------
    order : (n,) int64 array, or None
        A permutation: ``order[k]`` is the row eliminated ``k``-th
        (``A[order][:, order]`` is the reordered matrix). None only with
        ``max_separator``, as above.
    """
    n = len(X)
    X = np.asarray(X, dtype=np.float64)
    if len(indptr) != n + 1:
        raise ValueError(
            f"X must have one row per row of the matrix, {len(indptr) - 1}; got {n} rows"
        )
    # One contiguous row per axis: reductions and passes along a column of a
    # C-ordered (n, 3) array are strided, 5 to 10x slower (0.1 s at 1.15M).
    Xt = np.ascontiguousarray(X.T)
    if n < 2 or not np.all(np.isfinite(Xt)):
        return np.arange(n, dtype=np.int64) if max_separator is None or n < 2 else None
    top = float(np.abs(Xt).max())
    if not 2.0**-500 < top < 2.0**500:
        # Extents could overflow (a span past 1.8e308) or their cells
        # underflow: a power of two brings the positions to unit size,
        # exactly, and leaves the order unchanged.
        Xt = np.ldexp(Xt, -int(np.frexp(top)[1]))
    if not (Xt.max(axis=1) - Xt.min(axis=1)).max() > 0:
        return np.arange(n, dtype=np.int64) if max_separator is None else None
    indptr = np.asarray(indptr)
    indices = np.asarray(indices)
    counts = np.diff(indptr)
    full = counts > 0
    code = _morton_codes(Xt)
    bits = int(code.max()).bit_length()
    cut = _top_cut(indptr, indices, full, Xt)
    if max_separator is not None and (cut is None or np.count_nonzero(cut[1]) > max_separator):
        return None
    if cut is not None:
        # One more bit above the Morton code, the side of the cut; the cut's
        # separator gets the largest code, so that no edge to it counts below.
        side, top_sep = cut
        code |= side.astype(np.int64) << bits
        code[top_sep] = (np.int64(1) << (bits + 1)) - 1
    # An edge whose codes first differ at bit h crosses the splitting plane
    # of the box at level h; its endpoint on the upper side of the plane
    # (the larger code) joins that box's separator, or a larger box's when
    # another of its edges crosses a larger box's plane. The highest
    # differing bit is increasing in the xor of the codes: the largest xor
    # per row, then one bit length per vertex.
    top = np.zeros(n, dtype=np.int64)
    for rows, entries, first in _row_blocks(indptr, full):
        mine = np.repeat(code[rows], counts[rows])  # the code of each entry's row
        other = code[indices[entries]]
        x = np.bitwise_xor(mine, other)
        x *= mine > other  # a multiply: 4x faster than a masked store
        top[rows][full[rows]] = np.maximum.reduceat(x, first)
    level = np.where(top > 0, _high_bit(np.maximum(top, 1)), -1)
    if cut is not None:
        level[top_sep] = bits
    # Sort key: a separator of the box at level h takes the largest code of
    # the box (its prefix then all ones) and comes after the box's
    # descendants, deeper separators first; vertices in no separator keep
    # their code. The two tie-breaks fit in the 7 low bits.
    sep = level >= 0
    shift = np.where(sep, level + 1, 0)
    key = np.where(sep, code | ((np.int64(1) << shift) - 1), code)
    key = (key << 7) | np.where(sep, 64 + level, 0)
    return np.argsort(key, kind="stable")
