"""The rasterizer: coverage, depth test, interpolation; the textured renderer."""

import numpy as np
import pytest

import nt_toolbox as nt
from nt_toolbox.render import interpolate, rasterize, view_matrix
from conftest import grid_mesh


def test_two_triangles_cover_their_square_once():
    P = np.array([[2.0, 2.0, 0.0], [12.0, 2.0, 0.0], [12.0, 12.0, 0.0], [2.0, 12.0, 0.0]])
    F = np.array([[0, 1, 2], [0, 2, 3]])
    face, bary = rasterize(P, F, (16, 16))
    covered = face >= 0
    rows, cols = np.nonzero(covered)
    assert rows.min() == 2 and rows.max() == 12 and cols.min() == 2 and cols.max() == 12
    assert covered.sum() == 11 * 11
    np.testing.assert_allclose(bary[covered].sum(axis=1), 1.0)


def test_nearer_triangle_wins_regardless_of_order():
    tri = np.array([[0.0, 0.0], [20.0, 0.0], [0.0, 20.0]])
    far = np.column_stack([tri, np.full(3, 5.0)])
    near = np.column_stack([tri + 2, np.full(3, 1.0)])
    P = np.vstack([far, near])
    for F in (np.array([[0, 1, 2], [3, 4, 5]]), np.array([[3, 4, 5], [0, 1, 2]])):
        face, _ = rasterize(P, F, (24, 24))
        near_index = int(np.flatnonzero((F == 3).any(axis=1))[0])
        assert face[5, 5] == near_index  # inside both: the near one
        assert face[1, 1] != near_index and face[1, 1] >= 0  # only in the far one


def test_interpolation_is_exact_for_linear_functions():
    V, F = grid_mesh(6, jitter=0.3)
    P = np.column_stack([V[:, 0] * 40, V[:, 1] * 40, np.zeros(len(V))])
    face, bary = rasterize(P, F, (41, 41))
    values = 3 * P[:, 0] - 2 * P[:, 1] + 1
    out = interpolate(face, bary, F, values)
    r, c = np.nonzero(face >= 0)
    np.testing.assert_allclose(out[r, c], 3 * c - 2 * r + 1, atol=1e-9)
    assert (face >= 0).all()  # the whole square is covered: no cracks between triangles


def test_chunking_gives_the_same_image(monkeypatch):
    import nt_toolbox.render as render

    V, F = grid_mesh(12, jitter=0.2)
    P = np.column_stack([V[:, :2] * 60, V[:, 0]])
    face1, bary1 = rasterize(P, F, (61, 61))
    monkeypatch.setattr(render, "_CHUNK", 50)
    face2, bary2 = rasterize(P, F, (61, 61))
    np.testing.assert_array_equal(face1, face2)
    np.testing.assert_allclose(bary1, bary2)


def test_view_matrix_is_a_rotation_and_front_view_looks_down_z():
    for angles in [(90, -90, 0), (30, -60, 0), (60, 0, 90)]:
        R = view_matrix(*angles)
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) == pytest.approx(1)
    np.testing.assert_allclose(view_matrix(**nt.TOUR_VIEW), np.eye(3), atol=1e-12)


def test_textured_flat_square_reproduces_the_texture():
    """A flat square seen from the front with UV = its own coordinates shows
    the texture itself."""
    V, F = grid_mesh(5)
    V[:, :2] -= 0.5  # centred
    UV = V[:, :2] + 0.5
    texture = np.zeros((64, 64, 3))
    texture[:32, :, 0] = 1.0  # top half red
    texture[:, :32, 2] = 1.0  # left half blue
    img = nt.render_textured_mesh(V, F, UV, texture, size=104, shading=False, supersample=1)
    assert img.shape == (104, 104, 4)
    inside = img[..., 3] == 1
    assert inside[10:94, 10:94].all() and not inside[0, 0]
    # quadrants: top-left magenta, top-right red, bottom-left blue, bottom-right black
    np.testing.assert_allclose(img[20, 20, :3], [1, 0, 1], atol=1e-6)
    np.testing.assert_allclose(img[20, 84, :3], [1, 0, 0], atol=1e-6)
    np.testing.assert_allclose(img[84, 20, :3], [0, 0, 1], atol=1e-6)
    np.testing.assert_allclose(img[84, 84, :3], [0, 0, 0], atol=1e-6)


def test_render_checks_its_options():
    V, F = grid_mesh(3)
    with pytest.raises(ValueError, match="size must be an integer >= 2"):
        nt.render_textured_mesh(V, F, V[:, :2], np.zeros((4, 4, 3)), size=1)
    with pytest.raises(ValueError, match="supersample must be an integer >= 1; got 0"):
        nt.render_textured_mesh(V, F, V[:, :2], np.zeros((4, 4, 3)), supersample=0)
    with pytest.raises(ValueError, match=r"pass UV with shape \(9, 2\); got \(9, 3\)"):
        nt.render_textured_mesh(V, F, V, np.zeros((4, 4, 3)))


def test_textured_view_retextures_without_rasterizing_again(monkeypatch):
    import nt_toolbox.textured_view as textured_view

    V, F = grid_mesh(5)
    board = nt.checkerboard(16, 2)
    expected = nt.render_textured_mesh(V, F, V[:, :2], board, size=32, supersample=1, shading=False)
    view = nt.TexturedView(V, F, size=32, supersample=1, shading=False)
    monkeypatch.setattr(textured_view, "_nearest_faces",
                        lambda *a: pytest.fail("rasterized again"))
    a = view.render(V[:, :2], board)
    b = view.render(np.column_stack([1 - V[:, 0], V[:, 1]]), board)  # mirrored texture
    np.testing.assert_allclose(a, expected)
    seen = a[..., 3] == 1
    assert not np.allclose(a[seen], b[seen])
    with pytest.raises(ValueError, match=r"one row per vertex, shape \(25, 2\); got \(3, 2\)"):
        view.render(np.zeros((3, 2)), board)


def test_row_spans_are_the_pixels_of_the_barycentric_test():
    """The row spans hold exactly the pixel centres whose barycentric
    coordinates are all >= -1e-9 (vertices on pixel centres too), without
    testing each pixel."""
    from nt_toolbox.render import _edge_functions, _ranks, _row_spans

    rng = np.random.default_rng(3)
    checked = 0
    for trial in range(50):
        P = rng.uniform(-5, 45, (3, 2))
        if trial % 2:
            P = np.round(P)
        x, y = P[None, :, 0], P[None, :, 1]
        det, G = _edge_functions(np.column_stack([P, np.zeros(3)])[None])
        if det[0] == 0:
            continue
        x0 = np.clip(np.ceil(x.min(1)), 0, 39).astype(np.int64)
        x1 = np.clip(np.floor(x.max(1)), 0, 39).astype(np.int64)
        y0 = np.clip(np.ceil(y.min(1)), 0, 39).astype(np.int64)
        y1 = np.clip(np.floor(y.max(1)), 0, 39).astype(np.int64)
        if x1[0] < x0[0] or y1[0] < y0[0]:
            continue
        rf, ry, xs, cnt = _row_spans(np.array([0]), G, x0, x1, y0, y1 - y0 + 1)
        assert (rf == 0).all() and (cnt > 0).all()
        px, py = np.repeat(xs, cnt) + _ranks(cnt), np.repeat(ry, cnt)
        # every pixel centre of the image, the barycentric test of the old rasterizer
        gy, gx = np.mgrid[0:40, 0:40].reshape(2, -1).astype(float)
        xa, ya = P[0]
        l1 = ((gx - xa) * (P[2, 1] - ya) - (P[2, 0] - xa) * (gy - ya)) / det[0]
        l2 = ((P[1, 0] - xa) * (gy - ya) - (gx - xa) * (P[1, 1] - ya)) / det[0]
        keep = (l1 >= -1e-9) & (l2 >= -1e-9) & (1 - l1 - l2 >= -1e-9)
        inside = set(zip(gy[keep].astype(int).tolist(), gx[keep].astype(int).tolist()))
        spans = list(zip(py.tolist(), px.tolist()))
        assert len(spans) == len(set(spans))  # no pixel twice
        assert set(spans) == inside
        checked += keep.any()
    assert checked > 20


def _brute_force_depth(P, F, shape):
    """Nearest depth at each pixel centre, face by face over the whole image
    (inf where no face): the z-buffer's definition, without its machinery."""
    h, w = shape
    gy, gx = np.mgrid[0:h, 0:w].astype(float)
    best = np.full(shape, np.inf)
    for a, b, c in F:
        (xa, ya, za), (xb, yb, zb), (xc, yc, zc) = P[a], P[b], P[c]
        d = (xb - xa) * (yc - ya) - (xc - xa) * (yb - ya)
        if d == 0:
            continue
        l1 = ((gx - xa) * (yc - ya) - (xc - xa) * (gy - ya)) / d
        l2 = ((xb - xa) * (gy - ya) - (gx - xa) * (yb - ya)) / d
        l0 = 1 - l1 - l2
        inside = (l0 >= -1e-9) & (l1 >= -1e-9) & (l2 >= -1e-9)
        best = np.where(inside, np.minimum(best, l0 * za + l1 * zb + l2 * zc), best)
    return best


@pytest.mark.parametrize("scale", [30.0, 1.5])  # wide faces (row spans), tiny faces (boxes)
@pytest.mark.parametrize("chunk", [None, 40])
def test_rasterize_finds_the_nearest_face_of_a_triangle_soup(scale, chunk, monkeypatch):
    """Overlapping random triangles: every pixel centre inside some face gets
    the nearest one, its barycentric coordinates reproduce its corners'
    depth, and no other pixel is covered."""
    import nt_toolbox.render as render

    if chunk:
        monkeypatch.setattr(render, "_CHUNK", chunk)
    rng = np.random.default_rng(7)
    m = 60 if scale > 2 else 600
    centres = rng.uniform(-4, 52, (m, 1, 2))
    P = np.concatenate([centres + rng.normal(0, scale, (m, 3, 2)),
                        rng.uniform(0, 10, (m, 3, 1))], axis=2).reshape(-1, 3)
    F = np.arange(3 * m).reshape(m, 3)
    face, bary = rasterize(P, F, (48, 50))
    expected = _brute_force_depth(P, F, (48, 50))
    covered = face >= 0
    np.testing.assert_array_equal(covered, np.isfinite(expected))
    depth = np.einsum("ij,ij->i", bary[covered], P[F[face[covered]], 2])
    np.testing.assert_allclose(depth, expected[covered], atol=1e-6)  # 2**-30 of the range: 1e-8
    np.testing.assert_allclose(bary[covered].sum(axis=1), 1.0)
    assert (bary[covered] >= -1e-9).all() and (bary[~covered] == 0).all()


def test_equal_depths_go_to_the_lowest_face():
    P = np.array([[2.0, 2.0, 1.0], [30.0, 2.0, 1.0], [2.0, 30.0, 1.0]])
    face, _ = rasterize(np.vstack([P, P]), np.array([[3, 4, 5], [0, 1, 2]]), (32, 32))
    assert set(np.unique(face)) == {-1, 0}


def _reference_render(V, F, UV, texture, *, size, supersample, shading, background):
    """The renderer before it was vectorized per face: public rasterize and
    interpolate, scipy's bilinear lookup, k x k block means."""
    from scipy import ndimage

    from nt_toolbox.plotting import _LIGHT

    big = size * supersample
    R = view_matrix(**nt.TOUR_VIEW)
    C = (V - (V.min(0) + V.max(0)) / 2) @ R.T
    half = np.abs(C[:, :2]).max() * 1.04
    s = (big - 1) / (2 * half)
    P = np.column_stack([(C[:, 0] + half) * s, (half - C[:, 1]) * s, -C[:, 2]])
    face, bary = rasterize(P, F, (big, big))
    hit = face >= 0
    rc = nt.uv_to_pixel(interpolate(face, bary, F, UV)[hit], texture.shape)
    cols = np.stack([ndimage.map_coordinates(texture[..., c], rc.T, order=1, mode="nearest")
                     for c in range(3)], axis=1)
    if shading:
        N = interpolate(face, bary, F, nt.vertex_normals(V, F) @ R.T)[hit]
        N /= np.linalg.norm(N, axis=1, keepdims=True)
        cols *= (0.35 + 0.65 * np.abs(N @ (_LIGHT / np.linalg.norm(_LIGHT))))[:, None]
    rgb = np.zeros((big, big, 3))
    rgb[hit] = np.clip(cols, 0, 1)
    k = supersample
    rgb = rgb.reshape(size, k, size, k, 3).mean(axis=(1, 3))
    alpha = hit.reshape(size, k, size, k).mean(axis=(1, 3))
    if background is None:  # straight colours, white where nothing is covered
        straight = np.where(alpha[..., None] > 0, rgb / np.where(alpha > 0, alpha, 1)[..., None], 1.0)
        return np.dstack([straight, alpha])
    return np.dstack([rgb + (1 - alpha[..., None]) * background, np.ones_like(alpha)])


@pytest.mark.parametrize("background", [None, (0.2, 0.5, 0.9)])
@pytest.mark.parametrize("supersample, shading", [(1, False), (2, True), (3, True)])
def test_textured_view_equals_the_reference_renderer(supersample, shading, background):
    """A bumpy grid that hides part of itself (a fold seen from the front),
    textured with noise: the view matches the straightforward renderer."""
    V, F = grid_mesh(9, jitter=0.3)
    V[:, 2] = 0.3 * np.sin(5 * V[:, 0]) * np.cos(3 * V[:, 1])
    V[V[:, 0] > 0.7, 0] = 1.4 - V[V[:, 0] > 0.7, 0]  # folded over: occlusion
    UV = V[:, :2] * [0.8, 1.1] + 0.05
    texture = np.random.default_rng(2).random((23, 17, 3))
    background = None if background is None else np.array(background)
    expected = _reference_render(V, F, UV, texture, size=40, supersample=supersample,
                                 shading=shading, background=background)
    view = nt.TexturedView(V, F, size=40, supersample=supersample, shading=shading,
                           background=background)
    got = view.render(UV, texture)
    assert got.shape == (40, 40, 4) and got.dtype == np.float64
    assert 0 < got[..., 3].mean() < 1 if background is None else np.all(got[..., 3] == 1)
    np.testing.assert_allclose(got, expected, atol=1e-5)
    np.testing.assert_allclose(view._render(UV, texture, np.float32), got, atol=1e-6)


def test_render_checks_the_texture_channels():
    V, F = grid_mesh(3)
    grey = nt.render_textured_mesh(V, F, V[:, :2], np.full((4, 4), 0.5), size=8, shading=False)
    seen = grey[..., 3] == 1
    np.testing.assert_allclose(grey[seen, :3], 0.5, atol=1e-6)
    with pytest.raises(ValueError, match=r"texture must have shape .* got \(4, 4, 2\)"):
        nt.render_textured_mesh(V, F, V[:, :2], np.zeros((4, 4, 2)))


def test_rasterize_checks_its_positions():
    """An infinite corner covered most of the image; (n, 2) raised IndexError."""
    P = np.array([[1.0, 1, 0], [5, 1, 0], [1, 5, 0]])
    F = np.array([[0, 1, 2]])
    assert (nt.render.rasterize(P, F, (8, 8))[0] == 0).sum() > 0
    Q = P.copy()
    Q[1, 0] = np.inf
    with pytest.raises(ValueError, match="P must be finite at the corners"):
        nt.render.rasterize(Q, F, (8, 8))
    with pytest.raises(ValueError, match=r"pass P with shape \(n, 3\); got \(3, 2\)"):
        nt.render.rasterize(P[:, :2], F, (8, 8))
    # a row that no face uses may hold anything
    assert (nt.render.rasterize(np.vstack([P, [np.nan] * 3]), F, (8, 8))[0] == 0).sum() > 0


def test_barycentric_coordinates_of_small_faces_far_from_the_origin():
    """Taken from corner 0: the constant terms of the edge functions cancel
    for a face of 1e-3 pixel at (3000, 3000) (coordinates 2.8e-4 off)."""
    from nt_toolbox.render import _barycentric, _edge_functions

    rng = np.random.default_rng(0)
    T = 3000.0 + rng.random((50, 1, 2)) + 1e-3 * rng.random((50, 3, 2))
    T3 = np.concatenate([T, np.zeros((50, 3, 1))], axis=2)
    lam = rng.dirichlet([1, 1, 1], 50)
    p = np.einsum("fk,fkd->fd", lam, T)
    got = _barycentric(_edge_functions(T3)[1], T[:, 0], np.arange(50), p[:, 0], p[:, 1])
    np.testing.assert_allclose(np.einsum("fk,fkd->fd", got, T), p, atol=1e-9)
    np.testing.assert_allclose(got, lam, atol=1e-6)


@pytest.mark.parametrize("supersample", [1, 2, 3])
def test_textured_view_order_of_sub_pixels(supersample, monkeypatch):
    """The sub-pixels are kept whole pixels first, each one's k**2 together
    and in one face, the rest after, each part by face; the picture does not
    depend on where the blocks are cut (runs of a face split or not)."""
    import nt_toolbox.textured_view as textured_view

    V, F = grid_mesh(9, jitter=0.3)
    V[:, 2] = 0.3 * np.sin(5 * V[:, 0]) * np.cos(3 * V[:, 1])
    V[V[:, 0] > 0.7, 0] = 1.4 - V[V[:, 0] > 0.7, 0]  # folded over: occlusion
    texture = np.random.default_rng(2).random((23, 17, 3))
    UV = V[:, :2] * [0.8, 1.1] + 0.05
    view = nt.TexturedView(V, F, size=40, supersample=supersample)
    kk, whole = supersample**2, view._whole
    q = whole * kk
    faces = view._face[:q].reshape(whole, kk)
    assert 0 < whole < (view._alpha == 1).sum() + 1 and np.all(faces == faces[:, :1])
    if supersample > 1:  # face edges and the silhouette: sub-pixels of several faces, or fewer
        assert q < len(view._face)
    assert np.all(view._alpha[view._whole_pixel] == 1)
    assert np.all(np.diff(view._face[:q]) >= 0) and np.all(np.diff(view._face[q:]) >= 0)
    assert len(np.intersect1d(view._whole_pixel, view._part_pixel)) == 0
    faces, lengths = view._runs
    np.testing.assert_array_equal(np.repeat(faces, lengths), view._face)
    expected = view.render(UV, texture)
    for block in (1, 7, 64):
        monkeypatch.setattr(textured_view, "_BLOCK", block)
        np.testing.assert_array_equal(view.render(UV, texture), expected)
        cuts = [b.stop for b, _ in view._blocks()]
        assert cuts[-1] == len(view._face) and len(cuts) >= len(view._face) // max(block, lengths.max())
        # blocks hold whole pixels whole, or none of them
        assert q in cuts and all(cut % kk == 0 for cut in cuts if cut <= q)


def test_textured_view_keeps_its_own_faces():
    """render() reads F again: the caller's F changed in place (here the
    same triangles, reoriented) must not change the picture made from the
    raster of construction time."""
    V, F = grid_mesh(5, jitter=0.2)
    F = F.copy()
    board = nt.checkerboard(16, 2)
    view = nt.TexturedView(V, F, size=32, supersample=1, shading=False)
    expected = view.render(V[:, :2], board)
    F[:, [1, 2]] = F[:, [2, 1]]
    F[0, 0] = 10**6
    np.testing.assert_array_equal(view.render(V[:, :2], board), expected)


@pytest.mark.parametrize("s", [1e-200, 1e-80, 1e80, 1e200])
def test_shaded_rendering_at_any_scale(s):
    """The shading's normals came from raw cross products: 0.59 off at 1e80
    and 1e-200, NaN at 1e200."""
    V, F = grid_mesh(6, jitter=0.3)
    V = V.copy()
    V[:, 2] = 0.3 * np.sin(3 * V[:, 0]) * V[:, 1]
    board = nt.checkerboard(16, 2)
    ref = nt.render_textured_mesh(V, F, V[:, :2], board, size=32)
    np.testing.assert_allclose(nt.render_textured_mesh(V * s, F, V[:, :2], board, size=32), ref,
                               atol=1e-6)


def test_outline_pixels_are_blended_once():
    """Colours composited onto the background, with alpha the coverage,
    were blended with what lies under the picture a second time: a
    half-covered black pixel showed at 0.73 on white instead of 0.5, and a
    red background only as a fringe."""
    V = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    F = np.array([[0, 1, 2], [0, 2, 3]])
    black = np.zeros((4, 4))
    img = nt.render_textured_mesh(V, F, V[:, :2], black, size=32, shading=False,
                                  elev=90, azim=-90, roll=0, zoom=0.7)
    edge = (img[..., 3] > 0.2) & (img[..., 3] < 0.8)
    assert edge.any()
    np.testing.assert_allclose(img[edge, :3], 0.0, atol=1e-6)  # straight colours: black
    over_white = img[..., :3] * img[..., 3:] + (1 - img[..., 3:])  # what imshow shows
    np.testing.assert_allclose(over_white[edge, 0], 1 - img[edge, 3], atol=1e-6)
    red = nt.render_textured_mesh(V, F, V[:, :2], black, size=32, shading=False, elev=90,
                                  azim=-90, roll=0, zoom=0.7, background="red")
    assert np.all(red[..., 3] == 1)
    np.testing.assert_allclose(red[0, 0, :3], [1, 0, 0])
    np.testing.assert_allclose(red[edge, :3], (1 - img[edge, 3:]) * [1, 0, 0], atol=1e-6)


def test_depth_at_tiny_scales():
    """2**30 / span overflowed below a depth span of about 6e-300: every
    depth NaN, and the lowest face index won (the back one here)."""
    P = np.array([[0.0, 0, 1], [9, 0, 1], [0, 9, 1], [0, 0, 0], [9, 0, 0], [0, 9, 0]])
    F = np.array([[0, 1, 2], [3, 4, 5]])  # face 1 has the smaller depth: in front
    for s in (1.0, 1e-250, 1e-301):
        face, _ = rasterize(P * [1, 1, s], F, (4, 4))
        assert face[1, 1] == 1, s
    V, F = grid_mesh(5, jitter=0.2)
    V[:, 2] = 0.3 * np.sin(4 * V[:, 0])
    tex = np.random.default_rng(0).random((8, 8, 3))
    ref = nt.render_textured_mesh(V, F, V[:, :2], tex, size=40)
    np.testing.assert_allclose(nt.render_textured_mesh(V * 1e-300, F, V[:, :2], tex, size=40),
                               ref, atol=1e-6)


def test_unreferenced_vertices_do_not_frame_the_picture():
    V, F = grid_mesh(4)
    ref = nt.render_textured_mesh(V, F, V[:, :2], np.ones((4, 4)), size=30)
    far = nt.render_textured_mesh(np.vstack([V, [1e3, 0, 0]]), F, np.vstack([V[:, :2], [0, 0]]),
                                  np.ones((4, 4)), size=30)
    np.testing.assert_allclose(far, ref, atol=1e-12)


@pytest.mark.parametrize("bad", [np.nan, np.inf, "30"])
def test_view_angles_are_checked(bad):
    V, F = grid_mesh(3)
    before = len(__import__("matplotlib.pyplot").pyplot.get_fignums())
    for call in (lambda: view_matrix(elev=bad), lambda: nt.TexturedView(V, F, azim=bad),
                 lambda: nt.plot_mesh(V, F, roll=bad), lambda: nt.plot_distortion(V, F, V[:, :2], elev=bad),
                 lambda: nt.plot_checkerboard(V, F, V[:, :2], azim=bad)):
        with pytest.raises(TypeError if isinstance(bad, str) else ValueError,
                           match="must be a number; got str" if isinstance(bad, str) else "must be a finite number"):
            call()
    assert len(__import__("matplotlib.pyplot").pyplot.get_fignums()) == before


def test_texture_without_channels_is_refused():
    V, F = grid_mesh(3)
    with pytest.raises(ValueError, match=r"texture must have shape .* got \(4, 4, 0\)"):
        nt.render_textured_mesh(V, F, V[:, :2], np.zeros((4, 4, 0)))


def test_rasterize_and_interpolate_check_their_arguments():
    P = np.array([[0.0, 0, 0], [3, 0, 0], [0, 3, 0]])
    F = np.array([[0, 1, 2]])
    for bad in ((5.7, 6.2), ("8", "8"), True, (8,), (-1, 4), (np.nan, 4)):
        with pytest.raises(ValueError, match=r"shape must be \(h, w\)"):
            rasterize(P, F, bad)
    face, bary = rasterize(P, F, (4, 4))
    with pytest.raises(ValueError, match="values must have one row per vertex of F"):
        interpolate(face, bary, F, np.ones(2))
    with pytest.raises(ValueError, match="face and bary must be rasterize's outputs"):
        interpolate(face, bary[..., :2], F, np.ones(3))
    np.testing.assert_allclose(interpolate(face, bary, F.tolist(), P[:, :2])[0, 0], [0, 0])


def test_render_at_the_ends_of_the_float_range():
    """The pixel scale overflowed for a mesh 1e-307 across (a blank picture);
    depths from -1.7e308 to 1.7e308 have no float span (the back face won)."""
    V, F = grid_mesh(5, jitter=0.2)
    V[:, 2] = 0.3 * np.sin(4 * V[:, 0])
    tex = np.random.default_rng(0).random((8, 8, 3))
    ref = nt.render_textured_mesh(V, F, V[:, :2], tex, size=30)
    np.testing.assert_array_equal(nt.render_textured_mesh(V * 2.0**-1020, F, V[:, :2], tex, size=30), ref)
    P = np.array([[0.0, 0, 1.7e308], [9, 0, 1.7e308], [0, 9, 1.7e308], [0, 0, -1.7e308],
                  [9, 0, -1.7e308], [0, 9, -1.7e308]])
    face, _ = rasterize(P, np.array([[0, 1, 2], [3, 4, 5]]), (4, 4))
    assert face[1, 1] == 1  # the nearer (smaller depth)


def test_background_none_string_is_transparent():
    V, F = grid_mesh(3)
    a = nt.render_textured_mesh(V, F, V[:, :2], np.ones((4, 4)), size=20, background="none", zoom=0.5)
    b = nt.render_textured_mesh(V, F, V[:, :2], np.ones((4, 4)), size=20, zoom=0.5)
    np.testing.assert_array_equal(a, b)
    assert a[0, 0, 3] == 0


# -- documented promises found by a mutation audit (were test_promises_errors.py) --

def _documented_errors_of_render():
    return [
    ("interpolate_face", lambda: nt.render.interpolate(np.array([[5]]), np.ones((1, 1, 3)) / 3,
                                                       np.array([[0, 1, 2]]), np.zeros((3, 1))),
     ValueError, r"face holds indices outside \[-1, 1\): not rasterize's output for F"),
    ]


@pytest.mark.parametrize("case", _documented_errors_of_render(), ids=lambda c: c[0])
def test_documented_error_paths_of_render(case):
    _, call, error, match = case
    with pytest.raises(error, match=match):
        call()
