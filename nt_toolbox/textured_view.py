"""A mesh rasterized once from a camera, then textured through any UV
(:class:`TexturedView`): the still textured pictures of the tour and the
slider's re-texturing. NumPy only; :func:`nt_toolbox.plot_textured_mesh` and
:func:`nt_toolbox.render_textured_mesh` draw with it."""

import types

import numpy as np

from ._validate import as_faces, as_vertices, check_bool, check_int, check_real
from .geometry_image import _vertex_normals
from ._geometry import unit_scale as _unit_scale
from .render import _edge_functions, _nearest_faces, view_matrix
from .texture import _BLOCK, _as_float_image, _bilinear_block, _pad_edges, _uv_to_pixel

__all__ = ["TOUR_VIEW", "TexturedView"]

#: View of Nefertiti's face used throughout the tour: (elev, azim, roll) in degrees.
# Read-only: the functions take it as their default view at import, so a
# change would reach some of them and not others.
TOUR_VIEW = types.MappingProxyType({"elev": 90.0, "azim": -90.0, "roll": 0.0})

_LIGHT = np.array([0.35, 0.45, 1.0])


def _background(background):
    """RGB floats from a grey level in [0, 1] or any matplotlib colour; None
    stays None (a transparent background)."""
    from matplotlib.colors import to_rgb

    if background is None:
        return None
    if isinstance(background, str) and background.lower() == "none":
        return None  # matplotlib's word for no colour: transparent, as None
    if isinstance(background, (int, float, np.integer, np.floating)) and not isinstance(
            background, bool):
        if not 0 <= background <= 1:
            raise ValueError(f"background must be None, a grey level in [0, 1] or a colour; got {background!r}")
        return np.full(3, float(background))
    try:
        return np.array(to_rgb(background), dtype=np.float64)  # alpha, if any, is dropped
    except (ValueError, TypeError):
        raise ValueError(
            f"background must be None, a grey level in [0, 1] or a matplotlib colour "
            f"('white', '#ff0000', (1, 0, 0)); got {background!r}"
        ) from None


def _prepare_texture(texture):
    """A texture as :class:`TexturedView` samples it: ``(pad, shape)``, its
    first three channels (or its grey one) clipped to [0, 1] as float32
    planes with the last row and column repeated (``texture._pad_edges``),
    and the (h, w, c) shape they came from.

    Raises
    ------
    ValueError
        A shape other than (h, w), (h, w, 1) or (h, w, c >= 3), or NaN.
    """
    tex = _as_float_image(texture)  # integers are 0..255 (uint8: skimage's astronaut)
    if tex.ndim == 2:
        tex = tex[..., None]
    if tex.ndim != 3 or tex.shape[0] < 1 or tex.shape[1] < 1 or tex.shape[2] in (0, 2):
        raise ValueError(f"texture must have shape (h, w), (h, w, 1) or (h, w, c >= 3); "
                         f"got {np.shape(texture)}")
    tex = tex[..., : min(tex.shape[2], 3)]
    pad = _pad_edges(tex)
    # clipped as documented, before the interpolation: on the float32 copy, in place
    np.clip(pad, 0, 1, out=pad)
    if np.isnan(pad.sum()):
        raise ValueError("texture must not hold NaN")
    return pad, tex.shape


class TexturedView:
    """A mesh rasterized once from a camera, to be textured through any UV.

    The depth buffer, which face covers each pixel and the shading depend on
    the mesh and the camera only; texturing through new texture coordinates
    (the slider's new shift) then costs an interpolation and a bilinear
    texture lookup per covered pixel.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    elev, azim, roll : float
        Camera direction in degrees, as matplotlib's ``view_init``.
    size : int
        Side of the square image, in pixels.
    shading : bool
        Smooth Lambertian shading with a light fixed to the camera.
    background : None, float or colour
        None (default): transparent where no face is seen. Alpha is then
        the fraction of each pixel that the mesh covers, and the colours are
        not premultiplied by it (as PNG files and matplotlib's ``imshow``
        read them; where alpha is 0 they are white). A grey level in [0, 1]
        or any matplotlib colour (``"white"``, ``"#ff0000"``, an RGB or RGBA
        tuple, whose alpha is ignored): the picture composited onto it,
        opaque (alpha 1).
    zoom : float
        > 1 enlarges the mesh in the frame.
    supersample : int
        Rasterize at ``supersample`` times the resolution and average down
        (anti-aliasing).

    Notes
    -----
    Every attribute interpolated over a face (texture coordinates, normals)
    is an affine function of the pixel, ``a0 + ax * dx + ay * dy`` with
    ``(dx, dy)`` the offset of the pixel centre from the face's first
    corner. The view keeps, for each covered pixel of the supersampled
    raster, its face and that offset (float32, small numbers), and per face
    the gradients of the barycentric coordinates; the work per pixel is done
    by blocks that stay in the processor's cache. The sub-pixels are kept
    face by face, so a face's coefficients are repeated over its run of
    sub-pixels rather than gathered one by one; and the output pixels seen
    whole through one face come first, their ``supersample**2`` sub-pixels
    together, so that most of the averaging is a sum of columns
    (``np.bincount`` sums the rest: face edges and the silhouette).
    """

    def __init__(self, V, F, *, elev=TOUR_VIEW["elev"], azim=TOUR_VIEW["azim"],
                 roll=TOUR_VIEW["roll"], size=500, shading=True, background=None, zoom=1.0,
                 supersample=2):
        V = as_vertices(V)
        F = as_faces(F, len(V))
        # times a power of two (exact), rows in no face 0: the pixel scale
        # (big - 1) / (2 * half) overflowed for a mesh 1e-307 across
        V = _unit_scale(V, F)
        shading = check_bool(shading, "shading")
        size = check_int(size, "size", at_least=2)
        supersample = check_int(supersample, "supersample", at_least=1)
        zoom = check_real(zoom, "zoom", above=0)
        # a copy: render() reads F again, and the caller's array changed in
        # place would no longer match the raster made here
        self.F, self.n = F.copy(), len(V)
        self.size, self.supersample = int(size), int(supersample)
        self.background = _background(background)
        k = self.supersample
        big = self.size * k
        R = view_matrix(elev, azim, roll)
        # framed on the vertices in faces (one far vertex in no face shrank
        # the mesh to a pixel)
        used = np.unique(F)
        C = (V - (V[used].min(0) + V[used].max(0)) / 2) @ R.T  # camera coords: right, up, toward
        half = np.abs(C[used, :2]).max() * 1.04 / zoom
        if not half > 0:  # every vertex at one point: nothing to see, any scale
            half = 1.0
        s = (big - 1) / (2 * half)
        P = np.column_stack([(C[:, 0] + half) * s, (half - C[:, 1]) * s, -C[:, 2]])
        face = _nearest_faces(P, F, big, big)
        hit = np.flatnonzero(face >= 0)
        index = np.int32 if big * big < 2**31 else np.int64
        py, px = np.divmod(hit.astype(index), index(big))
        # the output pixel of each covered sub-pixel, and the coverage of each output pixel
        pixel = (py // k).astype(np.intp) * self.size + px // k
        self._alpha = np.bincount(pixel, minlength=self.size**2) / k**2
        order, whole = _subpixel_order(np.take(face, hit), pixel, k * k)
        self._face = np.take(face, np.take(hit, order))
        px, py, pixel = np.take(px, order), np.take(py, order), np.take(pixel, order)
        T = P[F]
        self._dx = (px - np.take(T[:, 0, 0], self._face)).astype(np.float32)
        self._dy = (py - np.take(T[:, 0, 1], self._face)).astype(np.float32)
        # The first `whole` output pixels are seen whole through one face:
        # their k**2 sub-pixels follow each other, and their colour is the
        # mean of those, with no background; the other covered pixels
        # (a face's edge or the silhouette) are summed by bincount.
        q = whole * k * k
        self._whole = whole
        self._whole_pixel = pixel[:q:k * k]
        self._part_pixel, self._part_index = np.unique(pixel[q:], return_inverse=True)
        if self.background is None:  # straight colours: the mean of the covered sub-pixels
            self._part_norm = 1 / (self._alpha[self._part_pixel] * k**2)
            blank = np.ones((1, self.size**2))  # white where no face is seen
            blank[:, self._part_pixel] = 0.0
        else:  # composited onto the background, opaque
            self._part_norm = np.full(len(self._part_pixel), 1 / k**2)
            blank = (1 - self._alpha) * self.background[:, None]  # (3, size**2)
        self._blank = blank.astype(np.float32)  # where whole pixels are written over
        self._part_back = blank[:, self._part_pixel]
        self._runs = _runs(self._face, q)
        # gradients of the barycentric coordinates, (m, 3) each
        _, G = _edge_functions(T)
        self._gx, self._gy = G[:, :, 0], G[:, :, 1]
        self._light = None
        if shading:
            L = (_LIGHT / np.linalg.norm(_LIGHT)).astype(np.float32)
            N = self._coefficients(_vertex_normals(V, F) @ R.T)
            self._light = light = np.empty(len(hit), dtype=np.float32)
            for b, runs in self._blocks():
                n = [self._affine(N[c], runs, b) for c in range(3)]
                dot = n[0] * L[0] + n[1] * L[1] + n[2] * L[2]
                norm = np.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).clip(1e-12)
                np.abs(dot, out=dot)
                dot /= norm
                dot *= 0.65
                dot += 0.35
                light[b] = dot

    def _blocks(self):
        """Slices of the covered sub-pixels of about ``_BLOCK`` each, cut
        between runs of one face and where the whole pixels end, with their
        runs ``(faces, lengths)``."""
        faces, lengths = self._runs
        ends = np.cumsum(lengths)
        # the runs of the whole pixels: those that end by their last sub-pixel
        whole = int(np.searchsorted(ends, self._whole * self.supersample**2, side="right"))
        start, r = 0, 0
        while r < len(lengths):
            # the runs that end within _BLOCK of the start (one at least),
            # on one side of the end of the whole pixels
            stop = max(int(np.searchsorted(ends, start + _BLOCK, side="right")), r + 1)
            if r < whole:
                stop = min(stop, whole)
            end = int(ends[stop - 1])
            yield slice(start, end), (faces[r:stop], lengths[r:stop])
            start, r = end, stop

    def _coefficients(self, A):
        """Per-face affine coefficients of per-vertex values A (n, d):
        (d, 3, m) float32, a0, ax, ay."""
        AF = A[self.F]  # (m, 3, d)
        return np.stack([AF[:, 0, :].T, np.einsum("mj,mjd->dm", self._gx, AF),
                         np.einsum("mj,mjd->dm", self._gy, AF)], axis=1).astype(np.float32)

    def _affine(self, coef, runs, b):
        """a0 + ax * dx + ay * dy at the sub-pixels ``b`` (a slice of
        :meth:`_blocks`), coef = (a0, ax, ay) per face: the sub-pixels of a
        face follow each other, so its coefficients are repeated, not gathered."""
        f, n = runs
        out = np.repeat(coef[1][f], n)
        out *= self._dx[b]
        t = np.repeat(coef[2][f], n)
        t *= self._dy[b]
        out += t
        out += np.repeat(coef[0][f], n)
        return out

    def render(self, UV, texture):
        """The textured picture, an RGBA (size, size, 4) float array.

        Parameters
        ----------
        UV : (n, 2) float array
            Texture coordinates, OBJ convention (see :func:`nt_toolbox.uv_to_pixel`).
        texture : (h, w) or (h, w, c) array
            Floats in [0, 1] (clipped), or integers in [0, 255] whatever
            their dtype, divided by 255. Grey when ``c`` is 1, RGB from the
            first three channels otherwise.
        """
        return self._render(UV, texture, np.float64)

    def _render(self, UV, texture, dtype):
        """:meth:`render` as an array of ``dtype``: matplotlib draws float32
        images faster than float64 ones, with the same 8-bit result."""
        UV = as_vertices(UV, "UV", dim=2, rows=self.n)
        return self._texture_through(UV, _prepare_texture(texture), dtype)

    def _texture_through(self, UV, prepared, dtype):
        """:meth:`_render` of checked ``UV`` and a :func:`_prepare_texture`
        result (the slider prepares its texture once, re-textures each step)."""
        pad, shape = prepared
        h, w = shape[:2]
        # texture coordinates are affine over a face: interpolate (row, col) directly
        RC = self._coefficients(_uv_to_pixel(UV, h, w))
        # Per output pixel: the mean of its covered sub-pixels (straight
        # colours, alpha the coverage), or their sum over k**2 composited onto
        # the background (opaque). A block lies in the whole pixels (which
        # it holds whole: a run of one face is made of them) or after them.
        kk = self.supersample**2
        q = self._whole * kk
        channel = [min(ch, len(pad) - 1) for ch in range(3)]  # grey: three times the one
        planes = self._blank[[min(ch, len(self._blank) - 1) for ch in range(3)]]  # a copy
        part = np.empty((len(pad), len(self._face) - q), dtype=np.float32)
        for b, runs in self._blocks():
            c = part[:, b.start - q:b.stop - q] if b.start >= q else \
                np.empty((len(pad), b.stop - b.start), dtype=np.float32)
            _bilinear_block(pad, h, w, self._affine(RC[0], runs, b),
                            self._affine(RC[1], runs, b), c)
            if self._light is not None:
                c *= self._light[b]
            np.clip(c, 0, 1, out=c)
            if b.start < q:  # the mean of each whole pixel's kk sub-pixels, in cache still
                S = c.reshape(len(pad), -1, kk)
                mean = S[:, :, 0] + S[:, :, 1] if kk > 1 else S[:, :, 0].copy()
                for j in range(2, kk):
                    mean += S[:, :, j]
                mean *= np.float32(1 / kk)
                pixels = self._whole_pixel[b.start // kk:b.stop // kk]
                for ch in range(3):
                    planes[ch, pixels] = mean[channel[ch]]
        out = np.empty((self.size**2, 4), dtype=dtype)
        for ch in range(3):
            sums = np.bincount(self._part_index, weights=part[channel[ch]],
                               minlength=len(self._part_pixel)).astype(np.float64, copy=False)
            sums *= self._part_norm  # (bincount of no sub-pixel is int64)
            sums += self._part_back[min(ch, len(self._part_back) - 1)]
            planes[ch, self._part_pixel] = sums
            out[:, ch] = planes[ch]
        out[:, 3] = self._alpha if self.background is None else 1.0
        return out.reshape(self.size, self.size, 4)


def _subpixel_order(face, pixel, kk):
    """The order in which :class:`TexturedView` keeps its covered sub-pixels.

    First the output pixels whose ``kk`` sub-pixels are all covered by one
    face, each pixel's sub-pixels together, then the sub-pixels of the other
    covered pixels; within each part, by face (the sub-pixels of a face in a
    few runs), then by pixel, then as given (raster order).

    Returns
    -------
    order : (s,) int array
        The permutation of the sub-pixels.
    whole : int
        How many output pixels come first, whole.
    """
    by_pixel = np.argsort(pixel, kind="stable")
    ps, fs = pixel[by_pixel], face[by_pixel]
    starts = np.flatnonzero(np.r_[True, ps[1:] != ps[:-1]]) if len(ps) else np.zeros(0, int)
    counts = np.diff(np.r_[starts, len(ps)])
    one_face = np.minimum.reduceat(fs, starts) == np.maximum.reduceat(fs, starts) if len(ps) \
        else np.zeros(0, bool)
    whole = (counts == kk) & one_face
    last = ~np.repeat(whole, counts)
    order = by_pixel[np.lexsort((ps, fs, last))]  # lexsort is stable: raster order within a pixel
    return order, int(whole.sum())


def _runs(face, cut):
    """Runs of equal faces in ``face`` (the part boundary ``cut`` ends one
    too): ``(faces, lengths)``."""
    change = np.flatnonzero(face[1:] != face[:-1]) + 1
    starts = np.union1d(np.r_[0, change], [cut]) if len(face) else np.zeros(0, int)
    starts = starts[starts < len(face)]
    return np.take(face, starts), np.diff(np.r_[starts, len(face)])
