"""Interactive exploration of the boundary shift (ipywidgets), and selectors
driving one 3D view (:func:`nt_toolbox.view3d`).

The factorization of the interior Laplacian is done once, by a
:class:`~nt_toolbox.HarmonicSolver`; moving the slider only builds a new
boundary placement and re-solves, then sets the 3D view's UVs and updates the
artists of one figure.

Every box these functions return also carries a PNG of its still picture in
its display data: a viewer without a live kernel (GitHub, nbval, the HTML
report of ``scripts/tour.sh``) shows that picture instead of the widget's
text representation.
"""

import numpy as np

from ._validate import (as_faces, as_index_array, as_vertices, check_bool, check_choice, check_int,
                        read_only)
from .boundary import map_to_square
from .plotting import _fit_unit_square, _frame_2d
from .solve import HarmonicSolver
from .textured_view import TOUR_VIEW, TexturedView, _prepare_texture
from .topology import _edges

__all__ = ["ShiftExplorer", "shift_explorer", "eye_angle", "distortion_view", "method_view"]


def eye_angle(UV, landmarks):
    """Angle in degrees of the line from the left eye to the right eye.

    Parameters
    ----------
    UV : (n, 2) float array
    landmarks : (3,) int array
        Vertex indices of the left eye, right eye and mouth.

    Returns
    -------
    float
        0 when the eyes are horizontal (left eye on the left).

    Raises
    ------
    ValueError
        ``UV`` not of shape (n, 2); ``landmarks`` with fewer than two
        indices, repeated ones, or indices out of range.
    TypeError
        ``landmarks`` not integers.
    """
    UV = as_vertices(UV, "UV", dim=2)
    landmarks = _landmarks(landmarks, len(UV))
    d = UV[landmarks[1]] - UV[landmarks[0]]
    if not np.any(d):  # atan2(0, 0) = 0 would say "horizontal"
        raise ValueError(
            f"the eyes, vertices {int(landmarks[0])} and {int(landmarks[1])}, are at the "
            f"same position {UV[landmarks[0]].tolist()} in UV: their line has no angle"
        )
    return float(np.degrees(np.arctan2(d[1], d[0])))


def _landmarks(landmarks, n):
    """Distinct vertex indices in [0, n), at least the two eyes."""
    landmarks = as_index_array(landmarks, n, "landmarks")
    if len(landmarks) < 2:
        raise ValueError(
            f"landmarks must hold at least the two eyes (left, right[, mouth]); "
            f"got {len(landmarks)} indices"
        )
    return landmarks


class ShiftExplorer:
    """A figure of the square parameterization and the textured mesh that
    follows the boundary shift.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    B : (p,) int array
    solver : HarmonicSolver
        Factorization of the interior block, reused for every shift.
    texture : (h, w, 3) float array
        Mapped on the mesh through the parameterization, its boundary's
        bounding box at shift 0 fitted to the image (the unit square of
        :func:`map_to_square` as it is; for the circle, the bounding box of
        its boundary points, [-1, 1]^2 only when p is a multiple of 4), not
        re-aligned, so the slider shows what the shift does to the texture.
    landmarks : (3,) int array, optional
        Vertex indices of the eyes and the mouth, drawn on the domain.
    placement : callable, optional
        ``placement(V, B, shift=k) -> Z``; :func:`map_to_square` by default.
    size : int, optional
        Pixel size of the textured rendering (:class:`TexturedView`, 2x2
        supersampled, composited onto the figure's colour when that is
        opaque).
    figsize : (float, float), optional
        Size of the figure in inches. By default, the size at which both
        panels are ``size`` pixels square and the textured picture is shown
        pixel for pixel; a given size lays the panels out in it, and the
        picture is resampled to its axes.
    dpi : float, optional
        Resolution of the figure (the size of its text against the panels').

    Attributes
    ----------
    figure : matplotlib Figure
    title : str
        The title of the parameterization's panel, as drawn.
    UV : (n, 2) array of the current shift.
    shift : int
        The current shift, in ``0 .. p - 1``.
    V, F, B, solver, placement :
        What the explorer re-solves and draws (read-only).

    Raises
    ------
    TypeError
        ``solver`` not a :class:`HarmonicSolver`.
    ValueError
        ``B`` not the solver's boundary, ``V`` not of the solver's size,
        bad ``landmarks``.
    """

    def __init__(self, V, F, B, solver, texture, *, landmarks=None, placement=map_to_square,
                 size=360, figsize=None, dpi=85):
        from matplotlib.figure import Figure

        if not isinstance(solver, HarmonicSolver):
            raise TypeError(f"solver must be a HarmonicSolver; got {type(solver).__name__}")
        V = as_vertices(V, rows=solver.n, per="vertex of the solver's Laplacian")
        F = as_faces(F, len(V))
        B = np.asarray(B)
        if B.shape != solver.B.shape or not np.array_equal(B, solver.B):
            # the placement's row k goes to solver.B[k]: another order of the
            # same vertices would give a wrong map without any error
            raise ValueError(
                "B must be the boundary the solver was built with (the same vertices "
                "in the same order): solver.B"
            )
        # Copies (solver.B is one, read-only): update() reads them again, and
        # the caller's arrays changed in place would give another map.
        # (read-only properties: rebinding them would desynchronize the figure)
        self._V, self._F, self._B = V.copy(), F.copy(), solver.B
        # landmarks and texture too: as_index_array returns an int64 array
        # itself, and the caller's changed in place moved the eye line
        self._solver, self._texture = solver, np.array(texture)
        self._prepared = None
        self._landmarks = None if landmarks is None else _landmarks(landmarks, len(V)).copy()
        self._placement, self.size = placement, check_int(size, "size", at_least=2)
        # A bare Figure (not pyplot): no global state, nothing shown twice
        # inline. Without a figsize, a first guess that _fit_panels corrects,
        # with room for the titles (a small picture's are wider than it).
        if figsize is None:
            figsize = (max(2 * self.size + 60, 640) / dpi, (self.size + 100) / dpi)
            fit = True
        else:
            fit = False
        self.figure = Figure(figsize=figsize, dpi=dpi, layout="constrained")
        # The camera does not move: rasterize once, re-texture on every
        # shift. The picture is composited onto the figure's colour: opaque,
        # it is resampled as it is (a transparent one is premultiplied by its
        # alpha and divided again at each draw), and looks the same.
        face = self.figure.get_facecolor()
        self._view = TexturedView(V, F, size=size, background=face[:3] if face[3] == 1 else None,
                                  **TOUR_VIEW)
        self._ax_uv, self._ax_tex = self.figure.subplots(1, 2)
        self.shift = 0
        self.UV = solver.solve(placement(V, B, shift=0))
        self._edges = _edges(F)
        # The wireframe of plot_parameterization (its colour and frame) as
        # one line through every edge, NaN between edges: a shift sets its
        # points (no path per edge to make again) and Agg strokes one path.
        self._edge_xy = np.full((len(self._edges), 3, 2), np.nan)
        (self._lines,) = self._ax_uv.plot(*self._edge_points().T, color="tab:blue", linewidth=0.5,
                                          solid_capstyle="butt")
        _frame_2d(self._ax_uv, self.UV[np.unique(F)])
        (self._first,) = self._ax_uv.plot(*self.UV[self.B[0]], "*", color="black", markersize=12,
                                          label="$B[0]$")
        self._marks = None
        if self.landmarks is not None:
            P = self.UV[np.append(self.landmarks, self.landmarks[0])]
            (self._marks,) = self._ax_uv.plot(P[:, 0], P[:, 1], ".-", color="crimson",
                                              linewidth=2, markersize=10, label="eyes, mouth")
        # the frame of the whole boundary curve: the placement's at shift 0
        # (a shift moves the vertices along the same curve)
        Z = self.UV[self.B]
        lo, hi = Z.min(axis=0), Z.max(axis=0)
        # the texture's square is that frame too, fitted (the identity for
        # map_to_square; (UV + 1) / 2 for map_to_circle)
        self._uv_lo, self._uv_span = lo, float((hi - lo).max()) or 1.0
        pad = 0.03 * float((hi - lo).max())
        self._ax_uv.set_xlim(lo[0] - pad, hi[0] + pad)
        self._ax_uv.set_ylim(lo[1] - pad, hi[1] + pad)
        self._ax_uv.legend(loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=2, fontsize=9,
                           frameon=False)
        self._image = self._ax_tex.imshow(self._render())
        self._ax_tex.set_axis_off()
        self._ax_tex.set_title("texture mapped through it", fontsize=11)
        self._words, self._values = self._title_texts()
        # Laid out once: every shift draws the same artists in the same
        # places, so the constrained layout (text extents of every label, a
        # third of a draw) is not solved again at each step.
        self.figure.draw_without_rendering()
        # the picture's box in Agg's buffer (rows from the top), when the
        # figure shows it pixel for pixel on an opaque face (the picture is
        # then opaque too): each step writes its RGBA bytes there instead of
        # having matplotlib resample them
        self._box = None
        if fit:
            box = self._fit_panels()
            # one pixel per pixel: matplotlib's "nearest" copies the bytes
            self._image.set_interpolation("nearest")
            self._box = box if face[3] == 1 else None
        self.figure.set_layout_engine("none")
        self._background = None  # the figure without what a shift changes (see png)

    def _fit_panels(self):
        """Size the figure so that both axes are ``size`` pixels square, on
        whole pixels; returns the picture's (row, column) slices in the
        figure's pixels, rows from the top.

        The constrained layout's margins (titles, legend) are in pixels
        whatever the figure's size: the figure laid out grows by what the
        axes lack (twice across: two panels) and is laid out again, until
        they are ``size`` pixels to within rounding (the first growth does it
        unless the guess was too narrow); each axes is then placed on the
        whole pixels nearest its centre."""
        fig, size = self.figure, self.size
        width, height = fig.bbox.width, fig.bbox.height
        for _ in range(4):
            # square (equal aspect), the smaller of the two panels
            side = min(ax.get_window_extent().height for ax in (self._ax_uv, self._ax_tex))
            if abs(side - size) < 0.5:
                break
            width = int(np.ceil(width + 2 * (size - side)))
            height = int(np.ceil(height + size - side))
            fig.set_size_inches(_inches(width, fig.dpi), _inches(height, fig.dpi))
            fig.draw_without_rendering()
        width, height = int(fig.bbox.width), int(fig.bbox.height)
        W, H = fig.bbox.width, fig.bbox.height
        for ax in (self._ax_uv, self._ax_tex):
            box = ax.get_window_extent()
            x0 = int(np.clip(round((box.x0 + box.x1 - size) / 2), 0, width - size))
            y0 = int(np.clip(round((box.y0 + box.y1 - size) / 2), 0, height - size))
            ax.set_position([x0 / W, y0 / H, size / W, size / H])
        # Agg's rows go down from the top of its height (int(H) == height)
        return slice(height - y0 - size, height - y0), slice(x0, x0 + size)

    def _render(self):
        """The textured picture as the bytes the figure shows, (size, size, 4)
        uint8 RGBA, each channel ``round(255 x)`` of the render's."""
        # the texture prepared once (clipped float32 planes); each step only
        # interpolates the new UVs and samples it
        if self._prepared is None:
            self._prepared = _prepare_texture(self._texture)
        x = self._view._texture_through(self.texture_uv(), self._prepared, np.float32)
        x *= np.float32(255)
        x += np.float32(0.5)
        return x.astype(np.uint8)  # x in [0.5, 255.5]: the cast truncates to the nearest

    def _title_lines(self):
        """The lines of the parameterization's title, top first, each as
        (the words a shift leaves alone, the value that follows them)."""
        name = getattr(self.placement, "__name__", "")
        kind = {"map_to_square": "square ", "map_to_circle": "circle "}.get(name, "")
        lines = [(f"{kind}parameterization, shift δ = ", f"{self.shift}")]
        if self.landmarks is not None:
            lines.append(("eye line at ", f"{eye_angle(self.UV, self.landmarks):+.1f}°"))
        return lines

    @property
    def title(self):
        """The title of the parameterization's panel, as drawn (the shift,
        and the eye line's angle with ``landmarks``)."""
        return "\n".join(words + value for words, value in self._title_lines())

    def _title_texts(self):
        """The title as two texts per line, its words right-aligned and its
        value left-aligned at one point: the words are drawn once with the
        rest of the figure, a shift draws only the values (the glyphs are
        most of a title's drawing time). Each line is centred over the axes
        as its first value has it, its baseline placed as those of an axes
        title of the same lines; returns (words, values), lists of Text."""
        from matplotlib import rcParams
        from matplotlib.text import Text
        from matplotlib.transforms import offset_copy

        from matplotlib.backends.backend_agg import FigureCanvasAgg

        fig, ax, size = self.figure, self._ax_uv, 11
        # the canvas png() draws on (text extents do not depend on its size)
        renderer = FigureCanvasAgg(fig).get_renderer()

        def extent(text):
            t = Text(text=text, fontsize=size)
            t.set_figure(fig)
            return t.get_window_extent(renderer)

        def width(text):
            return extent(text).width

        # matplotlib's spacing of a text's lines: each line is as high
        step = (extent("lp\nlp").height - extent("lp").height) * 72 / fig.dpi  # points
        lines = self._title_lines()
        words, values = [], []
        for i, (w, v) in enumerate(lines):
            # the last line where an axes title has its baseline, the others above
            at = offset_copy(ax.transAxes, fig, x=(width(w) - width(v)) / 2 * 72 / fig.dpi,
                             y=rcParams["axes.titlepad"] + (len(lines) - 1 - i) * step,
                             units="points")
            style = dict(transform=at, fontsize=size, va="baseline")
            words.append(ax.text(0.5, 1.0, w, ha="right", **style))
            values.append(ax.text(0.5, 1.0, v, ha="left", **style))
        return words, values

    V = property(lambda self: read_only(self._V),
                 doc="(n, 3) vertex positions (a copy of the input).")
    F = property(lambda self: read_only(self._F), doc="(m, 3) faces (a copy of the input).")
    B = property(lambda self: self._B, doc="(p,) the solver's boundary loop.")
    solver = property(lambda self: self._solver, doc="The HarmonicSolver re-solved on update.")
    placement = property(lambda self: self._placement, doc="``placement(V, B, shift=k) -> Z``.")
    texture = property(lambda self: read_only(self._texture),
                       doc="The texture mapped on the mesh (a copy of the input).")
    landmarks = property(lambda self: None if self._landmarks is None
                         else read_only(self._landmarks),
                         doc="(k,) vertex indices of the eyes and mouth, or None (a copy).")

    def update(self, shift):
        """Re-solve for a new shift (no refactorization) and update the artists.

        Parameters
        ----------
        shift : int
            Any integer; shifts ``p`` apart are the same placement, so it is
            taken modulo ``p = len(B)``.

        Returns
        -------
        matplotlib Figure
            :attr:`figure`, updated.
        """
        self._solve(shift)
        return self._draw()

    def _solve(self, shift):
        self.shift = _shift(shift, len(self.B))
        self.UV = self.solver.solve(self.placement(self.V, self.B, shift=self.shift))

    def texture_uv(self):
        """:attr:`UV` in the texture's square: the placement's frame at shift
        0 fitted to [0, 1]^2, as the figure maps the texture.

        Returns
        -------
        (n, 2) float array
        """
        return (self.UV - self._uv_lo) / self._uv_span

    def _edge_points(self):
        """(3 * #E, 2): the two ends of each edge of :attr:`UV`, then NaN."""
        self._edge_xy[:, :2] = self.UV[self._edges]
        return self._edge_xy.reshape(-1, 2)

    def _draw(self):
        self._lines.set_data(*self._edge_points().T)
        self._first.set_data([self.UV[self.B[0], 0]], [self.UV[self.B[0], 1]])
        if self._marks is not None:
            P = self.UV[np.append(self.landmarks, self.landmarks[0])]
            self._marks.set_data(P[:, 0], P[:, 1])
        self._image.set_data(self._render())
        for text, (_, value) in zip(self._values, self._title_lines()):
            text.set_text(value)
        return self.figure

    def _changing(self):
        """The artists a shift changes: the mesh's edges, the marks, the
        textured picture and the values in the title of the parameterization."""
        marks = [self._first] + ([self._marks] if self._marks is not None else [])
        return [self._lines, *marks, self._image, *self._values]

    def png(self):
        """The current figure as PNG bytes, the pixels of
        ``figure.savefig(format="png")``."""
        return self._encoded("png", compress_level=1)  # zlib's fastest level

    def _encoded(self, fmt, **options):
        """The figure's pixels encoded by Pillow as ``fmt``.

        The figure without the artists a shift changes is drawn once and
        kept (Agg's ``copy_from_bbox``); each call pastes it back and draws
        those artists over it (none of them overlaps another artist), which
        gives the pixels of a full drawing.
        """
        import io

        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from PIL import Image

        canvas = self.figure.canvas
        if not isinstance(canvas, FigureCanvasAgg):
            canvas = FigureCanvasAgg(self.figure)
            self._background = None
        changing = self._changing()
        if self._background is None:
            shown = [a.get_visible() for a in changing]
            for a in changing:
                a.set_visible(False)
            try:
                canvas.draw()
                self._background = canvas.copy_from_bbox(self.figure.bbox)
            finally:
                for a, v in zip(changing, shown):
                    a.set_visible(v)
            # everything once more: the axes place their titles as they draw
            # (the drawing above, without them, placed them lower)
            canvas.draw()
        canvas.restore_region(self._background)
        renderer = canvas.get_renderer()
        for a in changing:
            if a is self._image and self._box is not None:
                # matplotlib's "nearest" at one pixel per pixel would give
                # these bytes (png() has savefig's pixels): copied, not resampled
                np.asarray(canvas.buffer_rgba())[self._box] = self._image.get_array()
            else:
                a.draw(renderer)
        # Agg's RGBA buffer read as RGBX, without a copy: JPEG writes the
        # three colours of it, PNG needs them converted to RGB first
        image = Image.frombuffer("RGBX", canvas.get_width_height(), canvas.buffer_rgba(), "raw",
                                 "RGBX", 0, 1)
        buf = io.BytesIO()
        (image if fmt == "jpeg" else image.convert("RGB")).save(buf, format=fmt, **options)
        return buf.getvalue()

    def widget(self, value=0, *, view3d=False, **view_options):
        """An ipywidgets box: an integer slider over 0..p-1 and the figure,
        and with ``view3d=True`` a 3D view of the textured mesh above it.

        Each step of the slider re-solves, sets the 3D view's ``uv`` (only
        the UVs go to the browser: the face turns with the mouse while the
        slider moves), then redraws the figure.

        Parameters
        ----------
        value : int, optional
            The shift shown first, taken modulo ``p`` as in :meth:`update`.
        view3d : bool, optional
            Add the WebGL view of :func:`nt_toolbox.view3d`. Without
            anywidget, a :class:`~nt_toolbox.StillPictureWarning` says so and
            the box has the figure only.
        **view_options
            Options of :func:`nt_toolbox.view3d` (``height``, ``wireframe``...).

        Returns
        -------
        ipywidgets.VBox
            The slider, the 3D view with ``view3d=True`` (also its ``view``
            attribute), and the figure: an ``ipywidgets.Image`` whose JPEG
            frame each step replaces.
        """
        value = _shift(value, len(self.B), "value")
        view3d = check_bool(view3d, "view3d")
        widgets = _ipywidgets("ShiftExplorer.widget", "update(shift), figure and png() work "
                                                      "without it")
        view = None
        if view3d:
            view = _make_view(self.V, self.F, self.texture_uv(), self.texture, **view_options)
        p = len(self.B)
        slider = widgets.IntSlider(value=value, min=0, max=p - 1, step=1, description="shift δ",
                                   continuous_update=True,
                                   layout=widgets.Layout(width="60%"),
                                   style={"description_width": "initial"})
        # The figure as an Image widget, its JPEG frame replaced at each
        # step: one binary message (an Output widget sent it as base64 in
        # JSON, the browser sent the whole output back as the Output's new
        # state and the kernel echoed it, three times the frame's bytes
        # through the kernel, the server and the page at every step).
        # A JPEG: a quarter of a PNG's encoding time, a third of its bytes.
        figure = widgets.Image(format="jpeg")

        def redraw(change=None):
            self._solve(slider.value)
            if view is not None:  # first: the 3D view does not wait for matplotlib
                view.uv = self.texture_uv()
            self._draw()
            figure.value = self._encoded("jpeg", quality=90)

        slider.observe(redraw, names="value")
        redraw()
        children = [slider] + ([view] if view is not None else []) + [figure]
        box = _still_box(children, self.png,
                         lambda: f"<shift explorer at δ = {self.shift}: run the notebook to "
                                 "move the slider>")
        box.view = view
        return box


def _inches(pixels, dpi):
    """The size in inches that matplotlib makes ``pixels`` wide at ``dpi``:
    ``pixels / dpi * dpi`` may round below the whole number, and Agg's
    canvas would be one pixel short (it truncates)."""
    x = pixels / dpi
    while x * dpi < pixels:
        x = np.nextafter(x, np.inf)
    return x


def _ipywidgets(who, works_without):
    try:
        import ipywidgets
    except ImportError:
        raise ImportError(
            f"{who} needs ipywidgets: pip install 'nt_toolbox[widgets]' "
            f"(or ipywidgets); {works_without}"
        ) from None
    return ipywidgets


def _make_view(V, F, UV=None, texture=None, **options):
    """nt.view3d, or None after its warning when anywidget is missing."""
    import importlib

    # the module (the package's attribute "view3d" is the function)
    module = importlib.import_module(".view3d", __package__)
    if module.View3D is None:
        module.view3d(V, F, UV, texture, **options)  # checks, warns; its figure not needed
        return None
    return module.view3d(V, F, UV, texture, **options)


def _still_box(children, png, text):
    """A VBox whose display data also holds ``png()`` and ``text()``."""
    import ipywidgets as widgets

    class StillBox(widgets.VBox):
        def _repr_mimebundle_(self, **kwargs):
            data = super()._repr_mimebundle_(**kwargs)
            if isinstance(data, tuple):  # (data, metadata)
                data = data[0]
            data = dict(data or {})
            data["image/png"] = png()
            data["text/plain"] = text()
            views = [c for c in self.children if hasattr(c, "to_html")]
            if views and views[0].__class__.__module__ == "nt_toolbox.view3d":
                from .view3d import embed_html

                if embed_html():  # an HTML report: the view that turns, then the picture
                    import base64

                    img = base64.b64encode(data["image/png"]).decode("ascii")
                    data["text/html"] = (views[0].to_html()
                                         + f'<img src="data:image/png;base64,{img}">')
            return data

    return StillBox(children)


def _check_maps(maps, n, name="maps"):
    if not isinstance(maps, dict) or not maps:
        raise TypeError(f"{name} must be a non-empty dict {{name: UV}}; got {type(maps).__name__}")
    out = {}
    for key, UV in maps.items():
        out[str(key)] = as_vertices(UV, f"{name}[{key!r}]", dim=2, rows=n)
    return out


def method_view(V, F, maps, texture=None, *, value=None, squares=20, **view_options):
    """One 3D view of the mesh textured through one of several maps, and a
    selector of the map.

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    maps : dict of str to (n, 2) float array
        The maps (the methods), each fitted into the texture's square by its
        bounding box, keeping its aspect ratio.
    texture : image, optional
        A checkerboard of ``squares`` squares per side by default.
    value : str, optional
        The map shown first (the first one by default).
    **view_options
        Options of :func:`nt_toolbox.view3d`.

    Returns
    -------
    ipywidgets.VBox
        A dropdown and the view (its ``view`` attribute; None without
        anywidget, when the box shows the still picture of the chosen map).
    """
    from .texture import checkerboard

    V = as_vertices(V)
    F = as_faces(F, len(V))
    maps = {k: _fit_unit_square(UV) for k, UV in _check_maps(maps, len(V)).items()}
    if value is None:
        value = next(iter(maps))
    check_choice(value, "value", maps)
    texture = checkerboard(1024, squares) if texture is None else texture
    widgets = _ipywidgets("method_view", "nt.plot_checkerboard draws each map")
    view = _make_view(V, F, maps[value], texture, **view_options)
    pick = widgets.Dropdown(options=list(maps), value=value, description="method")
    current = {"name": value}

    def still():
        from .view3d import _png, still_figure

        return _png(still_figure(V, F, maps[current["name"]], texture, **_still_options(
            view_options)))

    out = widgets.Output()

    def choose(change):
        current["name"] = change["new"]
        if view is not None:
            view.uv = maps[change["new"]]
        else:
            _show_png(out, still())

    pick.observe(choose, names="value")
    if view is None:
        _show_png(out, still())
    box = _still_box([pick, view if view is not None else out], still,
                     lambda: f"<3D view of the {current['name']} map: run the notebook to turn it>")
    box.view = view
    return box


def distortion_view(V, F, maps, *, measure="conformal", value=None, vmax=None, **view_options):
    """One 3D view of the mesh coloured by a distortion measure, with
    selectors of the map and of the measure.

    The colours are those of :func:`nt_toolbox.plot_distortion`: ratios on a
    log scale, white at 1 (blue below, red above), the others from their
    optimum; degenerate faces black (in UV) or grey (in 3D).

    Parameters
    ----------
    V : (n, 3) float array
    F : (m, 3) int array
    maps : dict of str to (n, 2) float array
    measure : {'conformal', 'area', 'stretch_l2', 'stretch_linf', \
'symmetric_dirichlet', 'angle_error'}
        The measure shown first.
    value : str, optional
        The map shown first (the first one by default).
    vmax : float, optional
        Top of the colour scale, as in :func:`nt_toolbox.plot_distortion`
        (the 99th percentile by default), for every measure chosen.
    **view_options
        Options of :func:`nt_toolbox.view3d` (``height``, ``wireframe``...).

    Returns
    -------
    ipywidgets.VBox
        Two dropdowns and the view (its ``view`` attribute; None without
        anywidget, when the box shows the still picture of
        :func:`nt_toolbox.plot_distortion`).
    """
    from .distortion import _distortion
    from .plotting import _DISTORTION_STYLE, _distortion_colors

    V = as_vertices(V)
    F = as_faces(F, len(V))
    maps = _check_maps(maps, len(V))
    if value is None:
        value = next(iter(maps))
    check_choice(value, "value", maps)
    measures = sorted(_DISTORTION_STYLE)
    check_choice(measure, "measure", measures)
    dist = {k: _distortion(V, F, UV) for k, UV in maps.items()}
    _distortion_colors(dist[value], measure, vmax)  # a bad vmax fails here, before any widget
    widgets = _ipywidgets("distortion_view", "nt.plot_distortion draws each measure")
    current = {"map": value, "measure": measure}

    def colours():
        return _distortion_colors(dist[current["map"]], current["measure"], vmax)[0]

    view = _make_view(V, F, **view_options)
    if view is not None:
        view.set_colors(colours(), at="face")
    pick_map = widgets.Dropdown(options=list(maps), value=value, description="map")
    pick_measure = widgets.Dropdown(options=measures, value=measure, description="measure")
    out = widgets.Output()

    def still():
        import io

        from .plotting import plot_distortion

        out = plot_distortion(V, F, maps[current["map"]], measure=current["measure"], vmax=vmax,
                              **_still_options(view_options, ("elev", "azim")))
        fig = out["mesh"].axes.figure
        buf = io.BytesIO()
        fig.savefig(buf, format="png")
        import matplotlib.pyplot as plt

        plt.close(fig)  # plot_distortion draws on a pyplot figure
        return buf.getvalue()

    def choose(change):
        current["map"], current["measure"] = pick_map.value, pick_measure.value
        if view is not None:
            view.set_colors(colours(), at="face")
        else:
            _show_png(out, still())

    pick_map.observe(choose, names="value")
    pick_measure.observe(choose, names="value")
    if view is None:
        _show_png(out, still())
    box = _still_box([widgets.HBox([pick_map, pick_measure]),
                      view if view is not None else out], still,
                     lambda: f"<3D view of the {current['measure']} distortion of the "
                             f"{current['map']} map: run the notebook to turn it>")
    box.view = view
    return box


def _still_options(view_options, keys=("elev", "azim", "roll")):
    return {k: view_options[k] for k in keys if k in view_options}


def _show_png(out, png):
    from IPython.display import Image, display

    with out:
        out.clear_output(wait=True)
        display(Image(png))


def _shift(shift, p, name="shift"):
    """``shift`` modulo ``p``, an integer (as map_to_square takes it)."""
    return check_int(shift, name) % p


def shift_explorer(V, F, B, solver, texture, *, landmarks=None, value=0, **kwargs):
    """Slider over the boundary shift δ redrawing the square parameterization
    and the textured mesh; see :class:`ShiftExplorer`.

    Parameters
    ----------
    V, F, B, solver, texture, landmarks :
        As in :class:`ShiftExplorer`.
    value : int, optional
        The shift shown first (modulo ``p = len(B)``).
    **kwargs
        ``placement``, ``size``, ``figsize``, ``dpi`` of :class:`ShiftExplorer`.

    Returns
    -------
    ipywidgets.VBox
    """
    return ShiftExplorer(V, F, B, solver, texture, landmarks=landmarks, **kwargs).widget(value)
