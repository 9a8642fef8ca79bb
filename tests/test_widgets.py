"""The shift slider: one factorization, re-solves on change, artists updated."""

import matplotlib.pyplot as plt
import numpy as np
import pytest

import nt_toolbox as nt

widgets = pytest.importorskip("ipywidgets")


@pytest.fixture
def explorer(nefertiti):
    V, F = nefertiti
    B = nt.boundary_loop(F)
    solver = nt.HarmonicSolver(nt.laplacian(nt.cotangent_weights(V, F, clamp=1e-2)), B)
    yield nt.ShiftExplorer(V, F, B, solver, nt.checkerboard(64, 4),
                           landmarks=nt.mesh_landmarks("nefertiti"), size=60)
    plt.close("all")


def test_update_reuses_the_factorization(explorer, monkeypatch):
    V, B = explorer.V, explorer.B
    L = nt.laplacian(nt.cotangent_weights(V, explorer.F, clamp=1e-2))
    expected = nt.harmonic_map(L, B, nt.map_to_square(V, B, shift=7))
    calls = []
    monkeypatch.setattr(nt.HarmonicSolver, "_factor", lambda *a: calls.append(a))
    before = explorer._image.get_array().copy()
    explorer.update(7)
    assert calls == []  # no new factorization
    np.testing.assert_allclose(explorer.UV, expected, atol=1e-12)
    edges = nt.edges(explorer.F)
    xy = explorer._lines.get_xydata().reshape(len(edges), 3, 2)  # each edge, then NaN
    np.testing.assert_allclose(xy[:, :2], explorer.UV[edges])
    assert np.isnan(xy[:, 2]).all()
    assert not np.array_equal(before, explorer._image.get_array())
    assert "δ = 7" in explorer.title


def test_widget_without_ipywidgets_says_what_to_install(explorer, monkeypatch):
    """It raised a bare ModuleNotFoundError; the tour's cell
    falls back to the picture on this ImportError."""
    import sys

    monkeypatch.setitem(sys.modules, "ipywidgets", None)  # import fails
    with pytest.raises(ImportError, match=r"pip install 'nt_toolbox\[widgets\]'"):
        explorer.widget(value=5)
    assert explorer.png().startswith(b"\x89PNG")


def test_widget_has_a_slider_over_all_shifts(explorer):
    box = explorer.widget(value=5)
    slider, figure = box.children
    assert isinstance(slider, widgets.IntSlider) and isinstance(figure, widgets.Image)
    assert (slider.min, slider.max, slider.value) == (0, len(explorer.B) - 1, 5)
    assert explorer.shift == 5
    frame = figure.value
    slider.value = 9
    assert explorer.shift == 9
    # the figure's frame replaced: the png() figure at shift 9, as a JPEG
    assert figure.format == "jpeg" and figure.value != frame and figure.value[:3] == b"\xff\xd8\xff"
    a, b = _pixels(figure.value).astype(float), _pixels(explorer.png()).astype(float)
    assert a.shape == b.shape and np.abs(a - b).mean() < 4


def test_eye_angle_and_errors(nefertiti):
    UV = np.array([[0.0, 0.0], [1.0, 1.0], [0.5, -1.0]])
    assert nt.eye_angle(UV, [0, 1, 2]) == pytest.approx(45.0)
    V, F = nefertiti
    with pytest.raises(TypeError, match="solver must be a HarmonicSolver"):
        nt.ShiftExplorer(V, F, nt.boundary_loop(F), None, np.zeros((4, 4, 3)))


def test_shift_explorer_box_carries_a_png_for_static_viewers(nefertiti):
    V, F = nefertiti
    B = nt.boundary_loop(F)
    solver = nt.HarmonicSolver(nt.laplacian(nt.cotangent_weights(V, F, clamp=1e-2)), B)
    box = nt.shift_explorer(V, F, B, solver, nt.checkerboard(32, 4), value=3, size=40)
    data = box._repr_mimebundle_()
    assert data["image/png"].startswith(b"\x89PNG")
    assert "application/vnd.jupyter.widget-view+json" in data
    assert "δ = 3" in data["text/plain"]
    plt.close("all")


def test_b_must_be_the_solvers_boundary(nefertiti):
    """The placement's row k is solved as solver.B[k]: B in another order
    would give a wrong map silently."""
    V, F = nefertiti
    B = nt.boundary_loop(F)
    solver = nt.HarmonicSolver(nt.laplacian(nt.cotangent_weights(V, F, clamp=1e-2)), B)
    for other in (B[::-1], np.roll(B, 3), B[:-1]):
        with pytest.raises(ValueError, match="the boundary the solver was built with"):
            nt.ShiftExplorer(V, F, other, solver, nt.checkerboard(16, 4), size=20)
    plt.close("all")


def test_any_placement_is_framed_and_shifts_wrap(nefertiti):
    V, F = nefertiti
    B = nt.boundary_loop(F)
    solver = nt.HarmonicSolver(nt.laplacian(nt.cotangent_weights(V, F, clamp=1e-2)), B)
    ex = nt.ShiftExplorer(V, F, B, solver, nt.checkerboard(16, 4), placement=nt.map_to_circle,
                          size=20)
    x0, x1 = ex._ax_uv.get_xlim()
    y0, y1 = ex._ax_uv.get_ylim()
    assert x0 < -1 < 1 < x1 and y0 < -1 < 1 < y1  # the whole unit circle shows
    assert ex.title.startswith("circle parameterization")
    ex.update(len(B) + 3)
    assert ex.shift == 3 and "δ = 3" in ex.title
    np.testing.assert_allclose(ex.UV, solver.solve(nt.map_to_circle(V, B, shift=3)), atol=0)
    plt.close("all")


def test_circle_placement_textures_through_the_unit_square(nefertiti):
    """With map_to_circle the texture is mapped through (UV + 1) / 2, the
    circle's frame fitted to the image (it was sampled through [-1, 1]^2:
    three quarters of the face were smeared edge pixels)."""
    V, F = nefertiti
    B = nt.boundary_loop(F)
    solver = nt.HarmonicSolver(nt.laplacian(nt.cotangent_weights(V, F, clamp=1e-2)), B)
    tex = nt.checkerboard(64, 4)
    ex = nt.ShiftExplorer(V, F, B, solver, tex, placement=nt.map_to_circle, size=60)
    view = nt.TexturedView(V, F, size=60, background="white", **nt.TOUR_VIEW)  # the figure's
    lo = ex.UV[B].min(axis=0)
    span = (ex.UV[B].max(axis=0) - lo).max()
    np.testing.assert_allclose(lo, -1, atol=1e-2)  # the circle: [-1, 1]^2
    for shift in (0, 9):
        ex.update(shift)
        # the render's colours to the nearest of 256 levels
        expected = view._render((ex.UV - lo) / span, tex, np.float32)
        np.testing.assert_allclose(ex._image.get_array() / 255, expected, atol=0.5 / 255 + 1e-6)
    plt.close("all")


def test_eye_angle_and_the_explorer_check_their_landmarks(nefertiti):
    UV = np.array([[0.0, 0.0], [1.0, 1.0], [0.5, -1.0]])
    for bad, error, match in [
        ([-1, 1, 2], ValueError, r"landmarks holds indices in \[-1, 2\]"),  # wrapped before
        ([0, 7, 2], ValueError, r"landmarks holds indices in \[0, 7\]"),
        ([0], ValueError, "landmarks must hold at least the two eyes"),
        ([0.0, 1.0, 2.0], TypeError, "landmarks must be an integer index array"),
        ([[0, 1, 2]], ValueError, "landmarks must be 1-D"),
    ]:
        with pytest.raises(error, match=match):
            nt.eye_angle(UV, bad)
    with pytest.raises(ValueError, match=r"pass UV with shape \(n, 2\)"):
        nt.eye_angle(np.zeros((3, 3)), [0, 1, 2])
    assert nt.eye_angle(UV.tolist(), np.array([0, 1, 2], dtype=np.uint8)) == pytest.approx(45.0)
    V, F = nefertiti
    B = nt.boundary_loop(F)
    solver = nt.HarmonicSolver(nt.laplacian(nt.cotangent_weights(V, F, clamp=1e-2)), B)
    with pytest.raises(ValueError, match="landmarks holds indices"):
        nt.ShiftExplorer(V, F, B, solver, nt.checkerboard(16, 4), landmarks=[0, 1, len(V)],
                         size=20)
    with pytest.raises(ValueError, match="one row per vertex of the solver"):
        nt.ShiftExplorer(np.vstack([V, V[:1]]), F, B, solver, nt.checkerboard(16, 4), size=20)
    plt.close("all")


def test_explorer_keeps_its_own_copies(nefertiti):
    """update() reads V, F and B again: the caller's arrays changed in place
    afterwards must not change the map."""
    V, F = nefertiti
    V, F = V.copy(), F.copy()
    B = nt.boundary_loop(F)
    solver = nt.HarmonicSolver(nt.laplacian(nt.cotangent_weights(V, F, clamp=1e-2)), B)
    explorer = nt.ShiftExplorer(V, F, B, solver, nt.checkerboard(16, 4), size=20)
    explorer.update(4)
    expected = explorer.UV.copy()
    V *= 2.0
    F[:, [1, 2]] = F[:, [2, 1]]
    B[:] = np.roll(B, 3)
    explorer.update(0)
    explorer.update(4)
    np.testing.assert_array_equal(explorer.UV, expected)
    plt.close("all")


def test_shifts_are_integers_taken_modulo_p(explorer):
    p = len(explorer.B)
    with pytest.raises(TypeError, match="shift must be an integer; got float 1.5"):
        explorer.update(1.5)
    with pytest.raises(TypeError, match="value must be an integer"):
        explorer.widget(value="3")
    assert not explorer.V.flags.writeable and not explorer.F.flags.writeable
    slider = explorer.widget(value=p + 6).children[0]
    assert slider.value == 6 and explorer.shift == 6
    explorer.update(-1)
    assert explorer.shift == p - 1
    for name in ("V", "F", "B", "solver", "placement"):
        with pytest.raises(AttributeError):
            setattr(explorer, name, getattr(explorer, name))


def test_explorer_keeps_copies_of_landmarks_and_texture(explorer):
    marks = nt.mesh_landmarks("nefertiti").copy()
    tex = nt.checkerboard(64, 4)
    V, F = explorer.V, explorer.F
    ex = nt.ShiftExplorer(V, F, explorer.B, explorer.solver, tex, landmarks=marks, size=60)
    twin = nt.ShiftExplorer(V, F, explorer.B, explorer.solver, tex.copy(), landmarks=marks.copy(),
                            size=60)
    marks[:] = marks[::-1]
    tex[:] = 0
    ex.update(3)  # reads both again
    twin.update(3)
    assert ex.png() == twin.png()
    for name in ("landmarks", "texture"):
        with pytest.raises(AttributeError):
            setattr(ex, name, None)
        assert not getattr(ex, name).flags.writeable


def test_eye_angle_of_coincident_eyes_is_an_error():
    UV = np.array([[0.0, 0], [0, 0], [1, 1]])
    with pytest.raises(ValueError, match="eyes, vertices 0 and 1.*same position"):
        nt.eye_angle(UV, [0, 1, 2])


# --------------------------------------------------------------------------- #
# The 3D view driven by the slider and by the selectors (nt.view3d)


def test_slider_sets_the_3d_views_uv_only(explorer, monkeypatch):
    pytest.importorskip("anywidget")
    box = explorer.widget(value=2, view3d=True, height=200)
    slider, view, figure = box.children
    assert view is box.view and view.height == 200 and isinstance(figure, widgets.Image)
    np.testing.assert_allclose(view.arrays()["uv"], explorer.texture_uv(), atol=1e-6)
    sent = []
    monkeypatch.setattr(view, "_send", lambda msg, buffers=None: sent.append(msg))
    slider.value = 9
    assert [set(m["state"]) | {p[0] for p in m["buffer_paths"]} for m in sent] == [{"_uv"}]
    # the UVs of shift 9, in the texture's square (the figure's mapping)
    UV9 = explorer.solver.solve(nt.map_to_square(explorer.V, explorer.B, shift=9))
    np.testing.assert_allclose(view.uv, UV9, atol=1e-12)  # map_to_square: lo 0, span 1
    assert "image/png" in box._repr_mimebundle_()


def test_slider_without_anywidget_keeps_the_figure(explorer, monkeypatch):
    pytest.importorskip("anywidget")
    import importlib

    monkeypatch.setattr(importlib.import_module("nt_toolbox.view3d"), "View3D", None)
    with pytest.warns(nt.StillPictureWarning, match="needs anywidget"):
        box = explorer.widget(view3d=True)
    assert box.view is None and len(box.children) == 2


@pytest.fixture
def two_maps(nefertiti):
    V, F = nefertiti
    B = nt.boundary_loop(F)
    L = nt.laplacian(nt.cotangent_weights(V, F, clamp=1e-2))
    return V, F, {"circle": nt.harmonic_map(L, B, nt.map_to_circle(V, B)),
                  "square": nt.harmonic_map(L, B, nt.map_to_square(V, B))}


def test_method_view_selector_sets_the_fitted_uv(two_maps):
    pytest.importorskip("anywidget")
    V, F, maps = two_maps
    box = nt.method_view(V, F, maps, value="circle")
    pick, view = box.children
    assert pick.options == ("circle", "square")
    # fitted into the unit square: a translation and one scale, touching 0 and 1
    uv, UV = view.uv, maps["circle"]
    s = np.ptp(uv[:, 0]) / np.ptp(UV[:, 0])
    np.testing.assert_allclose(uv - uv[0], s * (UV - UV[0]), atol=1e-12)
    np.testing.assert_allclose(uv.min(axis=0), 0, atol=1e-12)
    assert np.isclose(uv.max(), 1, atol=1e-12)
    pick.value = "square"
    np.testing.assert_allclose(view.uv, maps["square"], atol=1e-12)  # already [0, 1]^2
    assert box._repr_mimebundle_()["image/png"][:4] == b"\x89PNG"
    with pytest.raises(ValueError, match="value must be one of"):
        nt.method_view(V, F, maps, value="disk")
    with pytest.raises(ValueError, match=r"maps\['bad'\] must have one row per vertex"):
        nt.method_view(V, F, {"bad": maps["circle"][:-1]})
    with pytest.raises(TypeError, match="non-empty dict"):
        nt.method_view(V, F, [])


def test_distortion_view_colours_are_plot_distortions(two_maps):
    pytest.importorskip("anywidget")
    from nt_toolbox.plotting import _distortion_colors

    V, F, maps = two_maps
    box = nt.distortion_view(V, F, maps, measure="area")
    (pick_map, pick_measure), view = box.children[0].children, box.children[1]
    assert view._color_mode == "face"

    def expected(name, measure):
        rgba = _distortion_colors(nt.distortion(V, F, maps[name]), measure, None)[0]
        return np.round(rgba[:, :3] * 255)

    np.testing.assert_array_equal(view.arrays()["colors"], expected("circle", "area"))
    pick_measure.value = "conformal"
    pick_map.value = "square"
    np.testing.assert_array_equal(view.arrays()["colors"], expected("square", "conformal"))
    assert box._repr_mimebundle_()["image/png"][:4] == b"\x89PNG"
    with pytest.raises(ValueError, match="measure must be one of"):
        nt.distortion_view(V, F, maps, measure="shear")
    with pytest.raises(ValueError, match="vmax must be"):
        nt.distortion_view(V, F, maps, measure="area", vmax=0.5)


def _pixels(png):
    import io

    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


def test_png_has_the_pixels_of_savefig(explorer):
    """png() draws only what a shift changes over the rest drawn once; its
    pixels are those of a full savefig, step after step."""
    import io

    for shift in (0, 5, 17, 5):
        explorer.update(shift)
        fast = _pixels(explorer.png())
    buf = io.BytesIO()
    explorer.figure.savefig(buf, format="png")
    np.testing.assert_array_equal(fast, _pixels(buf.getvalue()))
    explorer.update(9)
    assert not np.array_equal(_pixels(explorer.png()), fast)  # the step shows



def test_the_figure_shows_the_picture_pixel_for_pixel(explorer):
    """The textured picture is drawn unresampled: its axes are size pixels
    square on whole pixels, and both png() and savefig have its bytes there
    (png() writes them into Agg's buffer, savefig resamples them at one
    pixel per pixel)."""
    import io

    size = explorer.size
    for ax in (explorer._ax_uv, explorer._ax_tex):
        box = ax.get_window_extent()
        np.testing.assert_allclose([box.width, box.height], size, atol=1e-9)
        np.testing.assert_allclose([box.x0 % 1, box.y0 % 1], 0, atol=1e-9)
    explorer.update(11)
    picture = explorer._image.get_array()
    assert picture.shape == (size, size, 4) and picture.dtype == np.uint8
    assert explorer._image.get_interpolation() == "nearest"
    buf = io.BytesIO()
    explorer.figure.savefig(buf, format="png")
    # the axes' box in the buffer's rows (from the top) and columns
    width, height = explorer.figure.canvas.get_width_height()
    box = explorer._ax_tex.get_window_extent()
    rows, cols = explorer._box
    assert (rows.start, rows.stop) == (height - round(box.y1), height - round(box.y0))
    assert (cols.start, cols.stop) == (round(box.x0), round(box.x1))
    for png in (explorer.png(), buf.getvalue()):
        shown = _pixels(png)
        assert shown.shape == (height, width, 3)
        np.testing.assert_array_equal(shown[rows, cols], picture[..., :3])


def test_a_given_figsize_resamples_the_picture(nefertiti):
    """figsize given: the panels laid out in it, the picture resampled by
    matplotlib (not written in the buffer); png() keeps savefig's pixels."""
    import io

    V, F = nefertiti
    B = nt.boundary_loop(F)
    solver = nt.HarmonicSolver(nt.laplacian(nt.cotangent_weights(V, F, clamp=1e-2)), B)
    ex = nt.ShiftExplorer(V, F, B, solver, nt.checkerboard(64, 4), size=60, figsize=(6.0, 3.0),
                          dpi=50)
    assert ex._box is None and ex.figure.canvas.get_width_height() == (300, 150)
    assert abs(ex._ax_tex.get_window_extent().width - 60) > 10
    assert ex._image.get_interpolation() != "nearest"  # matplotlib's resampling
    for shift in (3, 8):
        ex.update(shift)
        fast = _pixels(ex.png())
    buf = io.BytesIO()
    ex.figure.savefig(buf, format="png")
    np.testing.assert_array_equal(fast, _pixels(buf.getvalue()))
    plt.close("all")


def test_title_draws_only_its_values_at_each_step(explorer):
    """The title's words are drawn with the rest of the figure, once; a shift
    changes only the texts of its values, which start where the words end."""
    import io

    assert [w.get_text() for w in explorer._words] == ["square parameterization, shift δ = ",
                                                       "eye line at "]
    explorer.update(12)
    angle = nt.eye_angle(explorer.UV, explorer.landmarks)
    assert [v.get_text() for v in explorer._values] == ["12", f"{angle:+.1f}°"]
    assert explorer.title == f"square parameterization, shift δ = 12\neye line at {angle:+.1f}°"
    changing = explorer._changing()
    assert all(v in changing for v in explorer._values)
    assert not any(w in changing for w in explorer._words)
    explorer.png()
    renderer = explorer.figure.canvas.get_renderer()
    for w, v in zip(explorer._words, explorer._values):
        a, b = w.get_window_extent(renderer), v.get_window_extent(renderer)
        assert abs(a.x1 - b.x0) < 1e-6 and abs(a.y0 - b.y0) < 1e-6  # one line, no gap
    # the two lines centred over the axes, to a digit's width
    axes = explorer._ax_uv.get_window_extent()
    for w, v in zip(explorer._words, explorer._values):
        left, right = w.get_window_extent(renderer).x0, v.get_window_extent(renderer).x1
        assert abs((left + right) / 2 - (axes.x0 + axes.x1) / 2) < 8
    buf = io.BytesIO()
    explorer.figure.savefig(buf, format="png")
    np.testing.assert_array_equal(_pixels(explorer.png()), _pixels(buf.getvalue()))


def test_inches_give_whole_pixels():
    from nt_toolbox.widgets import _inches

    for dpi in (72, 85, 96, 77.7):
        for px in range(10, 400):
            x = _inches(px, dpi)
            assert int(x * dpi) == px and x * dpi - px < 1e-9


def test_slider_frames_are_the_png_in_jpeg(explorer):
    """What the slider sends while it moves: the figure of png() as a JPEG."""
    explorer.update(6)
    jpeg = explorer._encoded("jpeg", quality=90)
    assert jpeg[:3] == b"\xff\xd8\xff"
    a, b = _pixels(jpeg).astype(float), _pixels(explorer.png()).astype(float)
    assert a.shape == b.shape and np.abs(a - b).mean() < 4  # of 255: JPEG's loss only
