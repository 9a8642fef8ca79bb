"""Textures: affine alignment of images, UV and pixel coordinates, textures to map."""

import numpy as np
from scipy import ndimage

from ._validate import as_image_shape, check_choice, check_int

__all__ = ["image_similitude", "fit_affine", "uv_to_pixel", "pixel_to_uv", "checkerboard"]

_KINDS = {"affine", "similarity"}
# scipy's "constant" returns the fill value past the last row or column by
# any amount (1e-16 from a least-squares fit), blanking edge pixels that lie
# in the image; "grid-constant" pads with zeros and interpolates, as skimage does.
_MODES = {"edge": "nearest", "constant": "grid-constant", "reflect": "mirror"}


def _points(P, name, what="(row, col) points", finite=True):
    """A (k, 2) float array, or a TypeError/ValueError naming ``name``."""
    try:
        A = np.asarray(P)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a (k, 2) array of numbers") from None
    if A.dtype.kind not in "iuf":  # complex (its imaginary part dropped), strings, objects
        raise TypeError(f"{name} must be a (k, 2) array of real numbers; got dtype {A.dtype}")
    A = A.astype(np.float64, copy=False)
    if A.ndim != 2 or A.shape[1] != 2:
        raise ValueError(f"pass {name} with shape (k, 2) of {what}; got {A.shape}")
    if finite and not np.all(np.isfinite(A)):
        raise ValueError(f"{name} must be finite")
    return A


def fit_affine(src, dst, *, kind="affine"):
    """Least-squares affine (or similarity) map sending ``src`` to ``dst``.

    Parameters
    ----------
    src, dst : (k, 2) float arrays
        Matching points. ``'affine'`` needs k >= 3 points not on a line
        (exact for 3); ``'similarity'`` (rotation, uniform scale,
        translation) needs k >= 2.
    kind : {'affine', 'similarity'}

    Returns
    -------
    A : (2, 2) float array
    t : (2,) float array
        The map is ``x -> A @ x + t``.
    """
    return _fit_affine(*_point_pairs(src, dst, kind), kind)


def _point_pairs(src, dst, kind):
    """The checks of :func:`fit_affine`: ``kind``, and ``src``, ``dst`` as
    (k, 2) finite float arrays of one length, enough points for ``kind``."""
    check_choice(kind, "kind", _KINDS)
    src, dst = _points(src, "src"), _points(dst, "dst")
    if len(src) != len(dst):
        raise ValueError(f"src and dst must hold as many points; got {len(src)} and {len(dst)}")
    if len(src) < (3 if kind == "affine" else 2):
        what = "an affine map needs at least 3" if kind == "affine" else "a similarity needs at least 2"
        raise ValueError(f"{what} point pairs; got {len(src)}")
    return src, dst


def _fit_affine(src, dst, kind):
    """:func:`fit_affine` of arguments checked by :func:`_point_pairs`."""
    k = len(src)
    # Centred, and src scaled by a power of two (exact): the design matrix
    # [x, y, 1] mixed the points' scale with 1, and lost digits (3.0 off at
    # 1e15, "collinear" for a 1-pixel triangle at 3e7). The translation of a
    # least-squares fit maps the centroids onto each other.
    cs, cd = src.mean(axis=0), dst.mean(axis=0)
    X, Y = src - cs, dst - cd
    top = float(np.abs(X).max())
    if not top > 0:
        what = "affine map" if kind == "affine" else "similarity"
        raise ValueError(f"src points coincide: the {what} is not determined")
    e = int(np.frexp(top)[1])
    X = np.ldexp(X, -e)
    if kind == "affine":
        sv = np.linalg.svd(X, compute_uv=False)
        if not sv[1] > 1e-12 * sv[0]:
            raise ValueError("src points are collinear: the affine map is not determined")
        A = np.linalg.lstsq(X, Y, rcond=None)[0].T
    else:
        # x' = a x - b y, y' = b x + a y on the centred points
        M = np.zeros((2 * k, 2))
        M[0::2] = np.column_stack([X[:, 0], -X[:, 1]])
        M[1::2] = np.column_stack([X[:, 1], X[:, 0]])
        (a, b), *_ = np.linalg.lstsq(M, Y.reshape(-1), rcond=None)
        A = np.array([[a, -b], [b, a]])
    A = np.ldexp(A, -e)
    return A, cd - A @ cs


def _as_float_image(image, name="texture"):
    """An image as floats in [0, 1] (integers: 0 to 255, the package's rule).

    Floats are returned as they are; booleans as 0 and 1; integers, which
    must be in [0, 255] whatever their dtype (as ``write_textured_obj``
    takes them), divided by 255.
    """
    A = np.asarray(image)
    if A.dtype == bool:
        return A.astype(np.float64)
    if np.issubdtype(A.dtype, np.integer):
        if A.size:
            lo, hi = int(A.min()), int(A.max())
            if lo < 0 or hi > 255:
                raise ValueError(
                    f"an integer {name} must have values in [0, 255]; got values in [{lo}, {hi}]"
                )
        return A / 255.0
    if not np.issubdtype(A.dtype, np.floating):
        raise TypeError(f"{name} must hold numbers; got dtype {A.dtype}")
    return A


def image_similitude(image, src, dst, *, kind="affine", output_shape=None, mode="edge", order=1):
    """Warp an image so that what was at ``src`` appears at ``dst``.

    Parameters
    ----------
    image : (h, w) or (h, w, c) array
        Grey or colour (any number of channels).
    src, dst : (k, 2) float arrays
        (row, col) pixel coordinates: ``src`` in ``image``, ``dst`` in the
        output. Three pairs determine an affine map; more are fitted by least
        squares.
    kind : {'affine', 'similarity'}, optional
    output_shape : (h', w'), optional
        Size of the output (default: the input's).
    mode : {'edge', 'constant', 'reflect'}, optional
        What is sampled outside ``image``: its nearest edge pixel, 0, or a
        mirror image.
    order : int, optional
        Spline order of the interpolation (1: bilinear).

    Returns
    -------
    warped : float array
        ``warped[q] = image[T^-1(q)]`` with ``T`` the fitted map. An integer
        image (values 0 to 255, e.g. uint8) is first scaled to [0, 1], as
        the renderers and ``write_textured_obj`` read integers; floats keep
        their values.

    See Also
    --------
    fit_affine

    Examples
    --------
    >>> import numpy as np
    >>> import nt_toolbox as nt
    >>> im = np.zeros((5, 5)); im[1, 1] = 1
    >>> out = nt.image_similitude(im, [[1, 1], [1, 3], [3, 1]], [[2, 2], [2, 4], [4, 2]])
    >>> np.argwhere(out > 0.5).tolist()
    [[2, 2]]
    """
    img = np.asarray(image)
    if img.ndim not in (2, 3) or img.shape[0] < 1 or img.shape[1] < 1 or (
            img.ndim == 3 and img.shape[2] < 1):
        raise ValueError(
            f"image must have shape (h, w) or (h, w, c) with h, w, c >= 1; got {img.shape}"
        )
    if img.dtype.kind == "c" or not (np.issubdtype(img.dtype, np.number) or img.dtype == bool):
        raise TypeError(f"image must hold real numbers; got dtype {img.dtype}")
    check_choice(mode, "mode", _MODES)
    src, d = _point_pairs(src, dst, kind)
    A, t = _fit_affine(src, d, kind)
    if not np.abs(d - d.mean(axis=0)).max() > 1e-12 * max(float(np.abs(d).max()), 1e-300):
        # (A is then rounding, and passed the test below against itself)
        raise ValueError("the fitted map is singular (dst points coincide)")
    # singular relative to its own scale (a map scaled by 1e-7 is fine)
    if not abs(np.linalg.det(A)) > 1e-12 * np.sum(A * A):
        raise ValueError("the fitted map is singular (dst points collinear)")
    Ainv = np.linalg.inv(A)
    order = check_int(order, "order", at_least=0, at_most=5)  # a spline order
    out_shape = img.shape[:2] if output_shape is None else as_image_shape(output_shape, "output_shape")
    img = np.asarray(_as_float_image(img, "image"), dtype=np.float64)
    # ndimage maps output coordinate o to input Ainv @ o + offset
    offset = -Ainv @ t
    kwargs = dict(matrix=Ainv, offset=offset, output_shape=out_shape, order=order, mode=_MODES[mode])
    if img.ndim == 2:
        return ndimage.affine_transform(img, **kwargs)
    return np.stack([ndimage.affine_transform(img[..., c], **kwargs) for c in range(img.shape[2])], axis=-1)


def uv_to_pixel(UV, shape):
    """Texture coordinates to (row, col) pixel coordinates of an image.

    The convention of OBJ and OpenGL: ``(0, 0)`` is the bottom-left corner of
    the image and ``(1, 1)`` the top-right; ``u`` runs along columns, ``v``
    up the rows. In the returned coordinates pixel ``(r, c)`` covers
    ``[r - 0.5, r + 0.5] x [c - 0.5, c + 0.5]``, with its centre at ``(r, c)``:
    ``(u, v) = (0, 1)``, the top-left corner of the image, is
    ``(-0.5, -0.5)``.

    Parameters
    ----------
    UV : (k, 2) float array
    shape : (h, w, ...) tuple

    Returns
    -------
    (k, 2) float array of (row, col), pixel centres at integers.
    """
    UV = _points(UV, "UV", "(u, v) texture coordinates", finite=False)
    return _uv_to_pixel(UV, *_image_size(shape))


def _uv_to_pixel(UV, h, w):
    """:func:`uv_to_pixel` of a (k, 2) float array and an image of h x w (no checks)."""
    return np.column_stack([(1.0 - UV[:, 1]) * h - 0.5, UV[:, 0] * w - 0.5])


def _image_size(shape):
    """(h, w) from an image shape ``(h, w, ...)``, positive integers."""
    try:
        flat = np.ndim(shape) == 1
    except ValueError:  # ragged: numpy cannot even count the dimensions
        flat = False
    if not flat or len(shape) < 2:
        raise TypeError(f"shape must be an image shape (h, w, ...); got {shape!r}")
    h, w = shape[0], shape[1]
    if not all(isinstance(k, (int, np.integer)) and not isinstance(k, bool) and k > 0
               for k in (h, w)):
        raise ValueError(f"shape must start with two positive integers (h, w); got {shape!r}")
    return int(h), int(w)


_BLOCK = 65536  # points per block: the temporaries of a block stay in cache


def _pad_edges(image):
    """Channels of ``image`` (h, w, c) as float32 planes (c, (h + 1) * (w + 1)),
    with one more row and column copying the last ones."""
    h, w, nc = image.shape
    pad = np.empty((nc, h + 1, w + 1), dtype=np.float32)
    pad[:, :h, :w] = np.moveaxis(np.asarray(image), 2, 0)
    pad[:, h, :w] = pad[:, h - 1, :w]
    pad[:, :, w] = pad[:, :, w - 1]
    return pad.reshape(nc, -1)


def _bilinear(image, r, c):
    """Bilinear interpolation of an image at (row, col) points, edges extended.

    Equal to ``scipy.ndimage.map_coordinates(image[..., ch], [r, c],
    order=1, mode="nearest")`` for each channel, to float32 rounding.

    Parameters
    ----------
    image : (h, w, c) array
    r, c : (k,) float arrays
        Rows and columns, pixel centres at integers.

    Returns
    -------
    (c, k) float32 array
    """
    h, w = image.shape[:2]
    return _bilinear_padded(_pad_edges(image), h, w, r, c)


def _bilinear_padded(pad, h, w, r, c):
    """:func:`_bilinear` of the planes ``pad`` of :func:`_pad_edges`, by blocks."""
    out = np.empty((len(pad), len(r)), dtype=np.float32)
    for s in range(0, len(r), _BLOCK):
        b = slice(s, s + _BLOCK)
        _bilinear_block(pad, h, w, r[b], c[b], out[:, b])
    return out


def _bilinear_block(pad, h, w, r, c, out):
    """Bilinear lookup into ``pad`` at (r, c), one gather per corner and
    channel, written to ``out`` (channels, k) float32."""
    fr = np.clip(r, 0, h - 1, dtype=np.float32)
    fc = np.clip(c, 0, w - 1, dtype=np.float32)
    idx = fr.astype(np.intp)  # floor, as fr >= 0
    j = fc.astype(np.intp)
    fr -= np.floor(fr)  # fractional parts
    fc -= np.floor(fc)
    idx *= w + 1
    idx += j
    a = np.empty(len(idx), dtype=np.float32)
    b = np.empty(len(idx), dtype=np.float32)
    # The indices are in range of every slice below (the last, (h - 1) *
    # (w + 1) + w - 1 in p[w + 2:], is its last element), so any mode of
    # np.take gives the same values, and "wrap" is its fastest loop.
    for ch, p in enumerate(pad):
        top = out[ch]
        # corner (i, j) of p; p[1:] gives (i, j + 1), p[w + 1:] (i + 1, j), ...
        np.take(p, idx, out=top, mode="wrap")
        np.take(p[1:], idx, out=a, mode="wrap")
        a -= top
        a *= fc
        top += a  # row i, interpolated along the columns
        np.take(p[w + 1:], idx, out=b, mode="wrap")
        np.take(p[w + 2:], idx, out=a, mode="wrap")
        a -= b
        a *= fc
        b += a  # row i + 1
        b -= top
        b *= fr
        top += b


def pixel_to_uv(RC, shape):
    """(row, col) pixel coordinates to texture coordinates: the inverse of
    :func:`uv_to_pixel`.

    Parameters
    ----------
    RC : (k, 2) float array
        (row, col), pixel centres at integers.
    shape : (h, w, ...) tuple

    Returns
    -------
    (k, 2) float array of (u, v).
    """
    RC = _points(RC, "RC", "(row, col) points", finite=False)
    h, w = _image_size(shape)
    return np.column_stack([(RC[:, 1] + 0.5) / w, 1.0 - (RC[:, 0] + 0.5) / h])


def checkerboard(size=512, squares=16):
    """A checkerboard texture of light and dark grey squares (0.92 and 0.25).

    Parameters
    ----------
    size : int
        Image side in pixels.
    squares : int
        Squares along each side.

    Returns
    -------
    (size, size, 3) float array in [0, 1] (light grey and dark grey, so that
    shading stays visible).
    """
    size = check_int(size, "size", at_least=1)
    squares = check_int(squares, "squares", at_least=1, at_most=size)  # a pixel per square at least
    k = (np.arange(size) * squares) // size
    board = (k[:, None] + k[None, :]) % 2
    grey = np.where(board, 0.92, 0.25)
    return np.repeat(grey[..., None], 3, axis=2)
