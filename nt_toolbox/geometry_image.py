"""Geometry images: a surface resampled on a regular grid of its square parameterization.

A geometry image (Gu, Gortler & Hoppe 2002) stores a surface as a
``(size, size, 3)`` array of positions: the mesh is mapped onto the unit
square (here by :func:`nt_toolbox.map_to_square` and a harmonic map), and the
square is sampled on a regular grid. The grid is an image, so it can be
compressed, filtered and drawn by image tools; the surface is rebuilt by
joining neighbouring samples into two triangles per grid cell. This is why
the tour maps the boundary onto a square.

Sampling convention
-------------------
Sample ``(r, c)`` of a geometry image of side ``s`` is the point of the
parameter domain

    u = c / (s - 1),    v = 1 - r / (s - 1),

so that the first and last rows and columns lie *on* the sides of the square
and the rebuilt mesh has its boundary on the input's boundary. The
orientation is the image convention of :func:`nt_toolbox.uv_to_pixel`
(``u`` along the columns, ``v`` up, row 0 at the top, hence ``G`` displays
upright with ``imshow``); unlike a texture's pixels, whose centres sit half a
pixel inside the square, the samples are the nodes of the grid. Equivalently,
``G`` is the texture of shape ``(s, s)`` that covers the square
``[-h, 1 + h]^2`` with ``h = 1 / (2 (s - 1))``.
"""

import numbers

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

from ._validate import as_faces, as_vertices, check_bool
from .operators import _double_areas, _exponent, _unit_scale, _used_rows
from .render import interpolate, rasterize

__all__ = [
    "geometry_image",
    "mesh_from_geometry_image",
    "surface_distance",
    "geometry_image_error",
    "grid_faces",
    "vertex_normals",
]

_FILLS = {"nearest", "nan"}


def _check_size(size, name="size"):
    if isinstance(size, bool) or not isinstance(size, numbers.Integral):
        raise TypeError(f"{name} must be an integer; got {type(size).__name__}")
    if size < 2:
        raise ValueError(f"{name} must be at least 2; got {size}")
    return int(size)


def vertex_normals(V, F):
    """Area-weighted unit vertex normals.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array

    Returns
    -------
    N : (n, 3) float array
        The sum of the normals of a vertex's faces, weighted by their areas,
        normalized; zero for a vertex in no face or only in faces of zero
        area. Oriented by the faces' winding (counter-clockwise seen from
        the side the normal points to). At any scale of ``V``.
    """
    V = as_vertices(V)
    F = as_faces(F, len(V))
    V = _unit_scale(V, F)  # a power of two: the cross products neither overflow nor underflow
    N = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    VN = np.zeros_like(V)
    for k in range(3):
        VN += np.stack(
            [np.bincount(F[:, k], weights=N[:, d], minlength=len(V)) for d in range(3)], axis=1
        )
    norm = np.linalg.norm(VN, axis=1, keepdims=True)
    return VN / np.where(norm == 0, 1, norm)


def _grid_pixels(UV, size):
    """(col, row) positions of UV on the sample grid of side ``size``."""
    s = size - 1
    return np.column_stack([UV[:, 0] * s, (1.0 - UV[:, 1]) * s])


# A map narrower than one spacing of this grid has collapsed (or needs a
# rescale): no geometry image of a sensible size samples it.
_COLLAPSED_SIZE = 1 << 16


def geometry_image(V, F, UV, size, *, normals=False, fill="nearest"):
    """Resample a surface on a regular grid of its square parameterization.

    Parameters
    ----------
    V : (n, 3) float array
        Vertex positions.
    F : (m, 3) int array
        0-based triangles.
    UV : (n, 2) float array
        Parameterization onto the unit square ``[0, 1]^2``, e.g. a harmonic
        map with the boundary on :func:`nt_toolbox.map_to_square`.
    size : int
        Side of the image, at least 2.
    normals : bool, optional
        Also return the normal image: the area-weighted vertex normals,
        interpolated linearly and renormalized.
    fill : {'nearest', 'nan'}, optional
        Value of the samples that no triangle covers: those of the square's
        border that rounding leaves just outside the mesh, or whole regions
        when ``UV`` does not fill the square (a disk parameterization).
        ``'nearest'`` copies the nearest covered sample, ``'nan'`` leaves NaN.

    Returns
    -------
    G : (size, size, 3) float64 array
        ``G[r, c]`` is the surface point with parameter
        ``(c / (size - 1), 1 - r / (size - 1))`` (see the module notes).
    N : (size, size, 3) float64 array
        Unit normals, only with ``normals=True``.

    Raises
    ------
    ValueError
        Bad arrays, ``size < 2``, an unknown ``fill``, a ``UV`` outside the
        unit square (beyond rounding; rescale a disk map first), or one that
        covers no sample at all.
    TypeError
        ``size`` not an integer.

    See Also
    --------
    mesh_from_geometry_image : the regular mesh of a geometry image.
    geometry_image_error : distance of the rebuilt surface to the input.

    Notes
    -----
    The triangles of ``UV`` are rasterized (:func:`nt_toolbox.render.rasterize`)
    at the sample points and the positions interpolated with the barycentric
    coordinates (:func:`nt_toolbox.render.interpolate`), vectorized over
    faces. Where triangles of ``UV`` overlap (a shared edge, a fold-over),
    the best-shaped one wins (largest area over longest edge squared; the
    lowest index among equals): a sliver's barycentric coordinates are
    mostly rounding.

    References
    ----------
    X. Gu, S. J. Gortler and H. Hoppe, Geometry images, ACM Transactions on
    Graphics 21(3) (SIGGRAPH 2002), 355-361.

    Examples
    --------
    >>> import numpy as np
    >>> import nt_toolbox as nt
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    >>> F = np.array([[0, 1, 2], [0, 2, 3]])
    >>> G = nt.geometry_image(V, F, V[:, :2], 3)
    >>> G[0, :, 1]      # row 0 is the top of the square: v = 1
    array([1., 1., 1.])
    >>> G[:, 0, 0]      # column 0 is its left side: u = 0
    array([0., 0., 0.])
    """
    normals = check_bool(normals, "normals")
    V = as_vertices(V)
    F = as_faces(F, len(V))
    UV = as_vertices(UV, "UV", dim=2)
    if len(UV) != len(V):
        raise ValueError(f"UV must have one row per vertex ({len(V)}); got {len(UV)} rows")
    size = _check_size(size)
    if not isinstance(fill, str) or fill not in _FILLS:
        raise ValueError(f"fill must be one of {sorted(_FILLS)}; got {fill!r}")
    used = np.unique(F)
    lo, hi = UV[used].min(0), UV[used].max(0)
    if lo.min() < -1e-9 or hi.max() > 1 + 1e-9:
        # a disk map in [-1, 1]^2 gave a quarter of the surface, silently
        raise ValueError(
            "UV must lie in the unit square [0, 1]^2 (rescale it first, e.g. "
            f"(UV + 1) / 2 for a disk map); got UV in [{lo[0]:.17g}, {hi[0]:.17g}] x "
            f"[{lo[1]:.17g}, {hi[1]:.17g}]"
        )
    # All at depth 0: where triangles overlap (a shared edge, a fold), the
    # rasterizer keeps the lowest index; the faces go in order of their
    # shape, fattest first, so that a UV sliver (whose barycentric
    # coordinates are rounding) never wins a sample that a well-shaped face
    # also covers (it put samples 0.84 away from their parameter point).
    P = np.column_stack([_grid_pixels(UV, size), np.zeros(len(V))])
    T = P[F, :2]
    e1, e2 = T[:, 1] - T[:, 0], T[:, 2] - T[:, 0]
    double_area = np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    longest2 = np.max([np.einsum("ij,ij->i", e, e) for e in (e1, e2, T[:, 2] - T[:, 1])], axis=0)
    shape = double_area / np.where(longest2 > 0, longest2, 1.0)
    order = np.argsort(-shape, kind="stable")
    face, bary = rasterize(P, F[order], (size, size))
    face = np.where(face >= 0, order[np.maximum(face, 0)], -1)
    hit = face >= 0
    if not hit.any():
        extent = float((hi - lo).max())
        where = f"UV in [{lo[0]:g}, {hi[0]:g}] x [{lo[1]:g}, {hi[1]:g}]"
        if extent * (_COLLAPSED_SIZE - 1) < 1:  # no sensible grid reaches it
            raise ValueError(
                f"UV covers no sample of the {size} x {size} grid because the map has "
                f"collapsed to a point: it spans {extent:.3g} of the unit square ({where}), "
                f"less than a grid of {_COLLAPSED_SIZE} samples a side resolves. A larger "
                "size cannot help: check the map (distortion(V, F, UV).degenerate; "
                "parameterize refuses a collapsed map and says why), or, if it is right "
                "but small, rescale it to fill [0, 1]^2"
            )
        raise ValueError(
            f"UV covers no sample of the {size} x {size} grid: its triangles fall "
            f"between the samples ({where}); take a larger size"
        )
    values = V if not normals else np.hstack([V, vertex_normals(V, F)])
    out = interpolate(face, bary, F, values)
    if not hit.all():
        if fill == "nearest":
            _, (ri, ci) = ndimage.distance_transform_edt(~hit, return_indices=True)
            out = out[ri, ci]
        # 'nan': interpolate already left NaN
    G = out[..., :3]
    if not normals:
        return G
    N = out[..., 3:]
    norm = np.linalg.norm(N, axis=-1, keepdims=True)
    N = N / np.where((norm == 0) | np.isnan(norm), 1, norm)
    return G, N


def grid_faces(rows, cols):
    """Two triangles per cell of a ``rows x cols`` grid of samples, indexed ``r * cols + c``.

    The cell with top-left sample ``(r, c)`` gets ``(a, c', d)`` and
    ``(a, d, b)`` with ``a = (r, c)``, ``b = (r, c + 1)``, ``c' = (r + 1, c)``,
    ``d = (r + 1, c + 1)``: counter-clockwise in the ``(u, v)`` plane of the
    geometry image (``v`` up the rows), with the diagonal from top-left to
    bottom-right.

    Parameters
    ----------
    rows, cols : int
        At least 2 each.

    Returns
    -------
    F : (2 (rows - 1) (cols - 1), 3) int64 array
    """
    rows, cols = _check_size(rows, "rows"), _check_size(cols, "cols")
    r, c = np.meshgrid(np.arange(rows - 1), np.arange(cols - 1), indexing="ij")
    a = (r * cols + c).ravel()
    b = a + 1
    cc = a + cols
    d = cc + 1
    return np.concatenate([np.stack([a, cc, d], 1), np.stack([a, d, b], 1)]).astype(np.int64)


def mesh_from_geometry_image(G):
    """The regular triangle mesh of a geometry image.

    Parameters
    ----------
    G : (h, w, 3) float array
        Positions on a grid, e.g. from :func:`geometry_image` (``h = w =
        size``); at least 2 x 2 and finite.

    Returns
    -------
    V : (h * w, 3) float64 array
        ``V[r * w + c] = G[r, c]``.
    F : (2 (h - 1) (w - 1), 3) int64 array
        Two triangles per grid cell, all with the orientation of the
        positive ``(u, v)`` plane: when the input parameterization preserves
        orientation (no flipped triangle), the rebuilt surface has the
        input's orientation (same normals).

    Raises
    ------
    ValueError
        ``G`` of the wrong shape, smaller than 2 x 2, or holding NaN (use
        ``fill='nearest'`` in :func:`geometry_image`).

    Examples
    --------
    >>> import numpy as np
    >>> import nt_toolbox as nt
    >>> G = np.zeros((3, 3, 3))
    >>> V, F = nt.mesh_from_geometry_image(G)
    >>> V.shape, F.shape
    ((9, 3), (8, 3))
    """
    A = np.asarray(G)
    if A.dtype == object or not (np.issubdtype(A.dtype, np.floating) or np.issubdtype(A.dtype, np.integer)):
        raise TypeError(f"G must hold real numbers; got dtype {A.dtype}")
    if A.ndim != 3 or A.shape[2] != 3 or A.shape[0] < 2 or A.shape[1] < 2:
        raise ValueError(f"G must have shape (h, w, 3) with h, w >= 2; got {A.shape}")
    if not np.all(np.isfinite(A)):
        raise ValueError(
            f"G must be finite; {int((~np.isfinite(A)).any(axis=2).sum())} samples hold "
            "NaN or inf (use geometry_image(..., fill='nearest'))"
        )
    h, w = A.shape[:2]
    V = np.array(A.reshape(-1, 3), dtype=np.float64)  # a copy, never a view of G
    return V, grid_faces(h, w)


def _sample_surface(V, F, count, rng, name):
    """Area-uniform random points on a triangle mesh (``name``: its arguments, for the error)."""
    T = V[F]
    area = 0.5 * np.linalg.norm(np.cross(T[:, 1] - T[:, 0], T[:, 2] - T[:, 0]), axis=1)
    total = area.sum()
    if total <= 0:
        raise ValueError(f"the surface {name} has zero area: nothing to sample")
    f = rng.choice(len(F), size=count, p=area / total)
    r1, r2 = rng.random(count), rng.random(count)
    s = np.sqrt(r1)
    w = np.column_stack([1 - s, s * (1 - r2), s * r2])
    return np.einsum("ij,ijk->ik", w, T[f])


def _point_triangle_distance(P, A, B, C):
    """Distance from each point P[i] to the triangle (A[i], B[i], C[i]), vectorized."""
    e1, e2 = B - A, C - A
    n = np.cross(e1, e2)
    nn = np.einsum("ij,ij->i", n, n)
    ok = nn > 0
    safe = np.where(ok, nn, 1.0)
    w = P - A
    # barycentric coordinates of the projection onto the triangle's plane
    b1 = np.einsum("ij,ij->i", np.cross(w, e2), n) / safe
    b2 = np.einsum("ij,ij->i", np.cross(e1, w), n) / safe
    inside = ok & (b1 >= 0) & (b2 >= 0) & (b1 + b2 <= 1)
    plane = np.abs(np.einsum("ij,ij->i", w, n)) / np.sqrt(safe)

    def segment(X, Y):
        d = Y - X
        dd = np.einsum("ij,ij->i", d, d)
        t = np.clip(np.einsum("ij,ij->i", P - X, d) / np.where(dd > 0, dd, 1.0), 0, 1)
        return np.linalg.norm(P - X - t[:, None] * d, axis=1)

    edge = np.minimum(np.minimum(segment(A, B), segment(B, C)), segment(C, A))
    return np.where(inside, plane, edge)


def _distance_to_mesh(P, V, F, surface_points):
    """Exact distance from points P to the triangle mesh (V, F).

    ``surface_points`` lie on the mesh: the nearest one bounds the distance
    from above, which limits the triangles to examine to those whose
    bounding sphere reaches within that bound. The faces are searched in
    classes of radius within a factor of 2 (smallest first, each with its
    own largest radius, and the bound tightened as it goes): with one
    search radius for all, one large face made every face a candidate for
    every point (13 s instead of 0.1 s for 7,000 faces).
    """
    T = V[F]
    centre = T.mean(axis=1)
    radius = np.linalg.norm(T - centre[:, None], axis=2).max(axis=1)
    upper, _ = cKDTree(surface_points).query(P)
    best = upper.copy()
    _, size_class = np.frexp(radius)
    for cls in np.unique(size_class):
        faces = np.flatnonzero(size_class == cls)
        tree, rmax = cKDTree(centre[faces]), radius[faces].max()
        # in chunks, so that the candidate lists stay small
        for start in range(0, len(P), 2048):
            sl = slice(start, start + 2048)
            cand = tree.query_ball_point(P[sl], best[sl] + rmax)
            counts = np.fromiter((len(c) for c in cand), dtype=np.int64, count=len(cand))
            if counts.sum() == 0:
                continue
            i = np.repeat(np.arange(start, start + len(cand)), counts)
            f = faces[np.concatenate([np.asarray(c, dtype=np.int64) for c in cand if len(c)])]
            near = np.linalg.norm(P[i] - centre[f], axis=1) <= best[i] + radius[f]
            i, f = i[near], f[near]
            np.minimum.at(best, i, _point_triangle_distance(P[i], T[f, 0], T[f, 1], T[f, 2]))
    return best


def _check_seed(seed):
    """The result is documented as deterministic: an integer seed only."""
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral):
        raise TypeError(f"seed must be a non-negative integer; got {seed!r}")
    if seed < 0:
        raise ValueError(f"seed must be a non-negative integer; got {seed}")


def surface_distance(VA, FA, VB, FB, *, samples=20_000, seed=0):
    """Hausdorff and RMS distances between two triangle meshes.

    Points are drawn uniformly by area on each surface (plus its vertices)
    and their exact distance to the other surface is computed (point to
    triangle, with candidate triangles found by ``scipy.spatial.cKDTree``).

    Parameters
    ----------
    VA, VB : (n, 3) float arrays
    FA, FB : (m, 3) int arrays
    samples : int, optional
        Random points per surface.
    seed : int, optional
        Seed of the random points (the result is deterministic).

    Returns
    -------
    dict
        ``"hausdorff"``: symmetric Hausdorff distance, the largest distance
        from a sample of one surface to the other (a lower bound that
        converges as ``samples`` grows; exact at vertices);
        ``"rms"``: root mean square of the distances of the area samples of
        both surfaces; ``"a_to_b"`` and ``"b_to_a"``: the one-sided maxima.

    Examples
    --------
    >>> import numpy as np
    >>> import nt_toolbox as nt
    >>> V = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0]])
    >>> F = np.array([[0, 1, 2]])
    >>> d = nt.surface_distance(V, F, V + [0, 0, 0.5], F, samples=100)
    >>> round(d["hausdorff"], 12), round(d["rms"], 12)
    (0.5, 0.5)
    """
    VA, VB = as_vertices(VA, "VA"), as_vertices(VB, "VB")
    FA, FB = as_faces(FA, len(VA), "FA"), as_faces(FB, len(VB), "FB")
    if isinstance(samples, bool) or not isinstance(samples, numbers.Integral):
        raise TypeError(f"samples must be a positive integer; got {type(samples).__name__}")
    if samples < 1:
        raise ValueError(f"samples must be a positive integer; got {samples!r}")
    _check_seed(seed)
    # Both meshes times one power of two (exact): areas and squared distances
    # then neither underflow (zero area below 1e-154) nor overflow (NaN
    # probabilities above 1e154); the distances are scaled back exactly.
    e = max(_exponent(VA, FA), _exponent(VB, FB))
    VA, VB = np.ldexp(VA, -e), np.ldexp(VB, -e)
    rng = np.random.default_rng(seed)
    SA = _sample_surface(VA, FA, int(samples), rng, "VA, FA")
    SB = _sample_surface(VB, FB, int(samples), rng, "VB, FB")
    used_a = np.flatnonzero(np.bincount(FA.ravel(), minlength=len(VA)))
    used_b = np.flatnonzero(np.bincount(FB.ravel(), minlength=len(VB)))
    PA = np.vstack([SA, VA[used_a]])
    PB = np.vstack([SB, VB[used_b]])
    dA = _distance_to_mesh(PA, VB, FB, PB)
    dB = _distance_to_mesh(PB, VA, FA, PA)
    area = np.concatenate([dA[: len(SA)], dB[: len(SB)]])
    return {
        "hausdorff": float(np.ldexp(max(dA.max(), dB.max()), e)),
        "rms": float(np.ldexp(np.sqrt(np.mean(area**2)), e)),
        "a_to_b": float(np.ldexp(dA.max(), e)),
        "b_to_a": float(np.ldexp(dB.max(), e)),
    }


def geometry_image_error(V, F, UV, sizes, *, samples=20_000, seed=0):
    """Reconstruction error of geometry images as a function of their size.

    For each size, the surface is resampled by :func:`geometry_image`, rebuilt
    by :func:`mesh_from_geometry_image` and compared with the input by
    :func:`surface_distance`.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    UV : (n, 2) float array
        Parameterization onto the unit square.
    sizes : sequence of int
        Image sides to try, each at least 2.
    samples, seed : int, optional
        Passed to :func:`surface_distance`.

    Returns
    -------
    dict of (k,) arrays
        ``"size"``, ``"hausdorff"``, ``"rms"``, and ``"diagonal"``, the length
        of the bounding-box diagonal of the input's vertices in faces (a
        scalar), by which the errors are often divided.

    Examples
    --------
    >>> import nt_toolbox as nt
    >>> V, F = nt.load_mesh("nefertiti")                       # doctest: +SKIP
    >>> B = nt.boundary_loop(F)                                 # doctest: +SKIP
    >>> UV = nt.harmonic_map(nt.laplacian(nt.cotangent_weights(V, F)), B,
    ...                      nt.map_to_square(V, B))            # doctest: +SKIP
    >>> err = nt.geometry_image_error(V, F, UV, [16, 32, 64])      # doctest: +SKIP
    """
    _check_seed(seed)
    V = as_vertices(V)
    F = as_faces(F, len(V))
    sizes = [_check_size(s, "sizes") for s in np.atleast_1d(np.asarray(sizes, dtype=object)).tolist()]
    if not sizes:
        raise ValueError("sizes must hold at least one size; got an empty sequence")
    if not _double_areas(_unit_scale(V, F)[F])[0].sum() > 0:
        raise ValueError("the surface V, F has zero area: nothing to sample")
    haus, rms = [], []
    for s in sizes:
        Vg, Fg = mesh_from_geometry_image(geometry_image(V, F, UV, s))
        d = surface_distance(V, F, Vg, Fg, samples=samples, seed=seed)
        haus.append(d["hausdorff"])
        rms.append(d["rms"])
    return {
        "size": np.array(sizes, dtype=np.int64),
        "hausdorff": np.array(haus),
        "rms": np.array(rms),
        "diagonal": _diagonal(V, F),
    }


def _diagonal(V, F):
    """Bounding-box diagonal of the vertices in faces (those the errors
    measure), times a power of two first: no overflow at 1e200, no
    underflow at 1e-200."""
    U = V[_used_rows(len(V), F)]
    e = _exponent(U)
    U = np.ldexp(U, -e)
    return float(np.ldexp(np.linalg.norm(U.max(axis=0) - U.min(axis=0)), e))
