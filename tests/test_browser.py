"""The tour's boundary-shift slider in a real browser.

nbval checks what a kernel prints; it cannot see a widget work. This test
starts JupyterLab on localhost (a free port, a temporary root directory holding
a copy of ``tours/``, a random token that never leaves the test), opens the
tour in Debian's headless Chromium driven by Playwright, runs all cells from
the Run menu, moves the shift slider with the keyboard, then drags it with the
mouse, and checks that

* no cell shows an error or anything on stderr,
* the figure below the slider is redrawn (its picture changes),
* the output does not collapse while it is redrawn (no flicker),
* the 3D view above the figure (nt.view3d, WebGL by SwiftShader: no GPU)
  draws the face, turns when dragged, and a slider step changes the texture
  on the surface but not its silhouette; the times from the key press to the
  new picture, in the 3D view and in the figure below it, over five steps,
  are printed and kept in notes.json (measured, not asserted: the machine is
  shared).

The same 3D view is then checked in Notebook 7 (the ``notebook`` package: an
application of its own built from JupyterLab's components, with its own page,
top bar, kernel status and handling of keyboard shortcuts).
A small notebook written to a temporary directory shows ``nt.view3d`` on the
textured face and the shift slider of ``ShiftExplorer.widget(view3d=True)``;
after Run All, no cell shows an error, both views draw the face, a drag turns
the first, and a click on the slider changes the texture on the second.

Screenshots go to the test's temporary directory, and also to
``$NT_BROWSER_SCREENSHOTS`` when that is set. Without Playwright, JupyterLab
(or Notebook 7, for its tests) or a Chromium binary (``/usr/bin/chromium``, or
``$NT_CHROMIUM``) the tests are skipped and say why; they never download a
browser.
"""

import contextlib
import importlib
import json
import os
import re
import secrets
import shutil
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.parse
import urllib.request
from pathlib import Path

import pytest

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parents[1]
TOURS = ROOT / "tours"
NOTEBOOK = "mesh_parameterization.ipynb"
#: The notebook of the Notebook 7 tests (written to their temporary root).
NB7_NOTEBOOK = "view3d_notebook7.ipynb"
#: Label of the slider that moves the first boundary vertex on the square.
SLIDER_LABEL = re.compile(r"shift|δ", re.IGNORECASE)
#: The text fallback of a widget that is shown but not alive (saved outputs).
_WIDGET_REPR = re.compile(r"^\s*(VBox|HBox|Box|IntSlider|FloatSlider|interactive|Output)\(")

CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    # WebGL on the CPU (SwiftShader through ANGLE): the machines have no GPU,
    # and Chromium refuses SwiftShader's WebGL unless told it may
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--ignore-gpu-blocklist",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
VIEWPORT = {"width": 1280, "height": 900}

SERVER_START_S = 90
KERNEL_IDLE_S = 150
REDRAW_S = 60

# Offline JupyterLab: no news feed, no update check, no extension manager
# talking to PyPI, all cells attached to the DOM (so every output can be read).
SERVER_CONFIG = {
    "LabApp": {
        "news_url": None,
        "check_for_updates_class": "jupyterlab.handlers.announcements.NeverCheckForUpdate",
        "extension_manager": "readonly",
    },
    "LanguageServerManager": {"autodetect": False},
}
LAB_SETTINGS = {
    "@jupyterlab/apputils-extension/notification": {"fetchNews": "false", "checkForUpdates": False},
    "@jupyterlab/notebook-extension/tracker": {"windowingMode": "none"},
}


# --------------------------------------------------------------------------- #
# What the test needs, or a skip that says what is missing


def _chromium():
    path = os.environ.get("NT_CHROMIUM", "/usr/bin/chromium")
    if not (os.path.isfile(path) and os.access(path, os.X_OK)):
        pytest.skip(f"browser test skipped: no Chromium executable at {path} "
                    "(install Debian's package: apt-get install -y chromium, or set NT_CHROMIUM)")
    return path


def _sync_playwright():
    try:
        from playwright.sync_api import sync_playwright
    except ImportError as exc:
        pytest.skip(f"browser test skipped: playwright is not importable ({exc}); "
                    "pip install playwright (never `playwright install`: Debian's chromium is used)")
    return sync_playwright


def _check_jupyterlab():
    try:
        for name in ("jupyterlab", "jupyterlab_widgets"):
            importlib.import_module(name)
    except ImportError as exc:
        pytest.skip(f"browser test skipped: JupyterLab or its widget extension is missing ({exc}); "
                    "pip install jupyterlab ipywidgets")


def _check_notebook7():
    try:
        notebook = importlib.import_module("notebook")
        importlib.import_module("jupyterlab_widgets")
    except ImportError as exc:
        pytest.skip(f"Notebook 7 test skipped: Notebook 7 or the widget extension is missing "
                    f"({exc}); pip install 'notebook>=7' ipywidgets")
    version = getattr(notebook, "__version__", "0")
    if int(version.split(".")[0]) < 7:
        pytest.skip(f"Notebook 7 test skipped: notebook {version} is the classic Notebook, "
                    "not built on JupyterLab; pip install 'notebook>=7'")


# --------------------------------------------------------------------------- #
# JupyterLab and Notebook 7 on localhost


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _write_json(path, data):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data, indent=1))


def _prepare_root(tmp):
    """Copy tours/ (with its jupytext pair) to tmp/root, and point the notebook
    at the kernel of the interpreter that runs JupyterLab."""
    if not (TOURS / NOTEBOOK).is_file():
        pytest.fail(f"the tour {TOURS / NOTEBOOK} is missing")
    root = tmp / "root"
    shutil.copytree(TOURS, root, ignore=shutil.ignore_patterns(".ipynb_checkpoints", "__pycache__"))
    nb_path = root / NOTEBOOK
    nb = json.loads(nb_path.read_text(encoding="utf-8"))
    if nb.get("metadata", {}).get("kernelspec", {}).get("name") != "python3":
        stat = nb_path.stat()
        nb.setdefault("metadata", {})["kernelspec"] = {
            "name": "python3", "display_name": "Python 3 (ipykernel)", "language": "python"}
        nb_path.write_text(json.dumps(nb, indent=1, ensure_ascii=False), encoding="utf-8")
        # Keep the time stamp: jupytext compares it with the paired .py's.
        os.utime(nb_path, ns=(stat.st_atime_ns, stat.st_mtime_ns))
    return root


def _server_env(tmp, token):
    env = dict(os.environ)
    # A user's JupyterLab draws with the inline backend, not the test suite's Agg.
    env.pop("MPLBACKEND", None)
    env["JUPYTER_TOKEN"] = token  # not on the command line, where ps would show it
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT)] + [p for p in [env.get("PYTHONPATH")] if p])
    # Fresh config, runtime and data dirs: the notebook is not trusted by a
    # signature left by an earlier run, as for someone who just cloned the repo.
    for var, sub in [("JUPYTER_CONFIG_DIR", "config"), ("JUPYTER_RUNTIME_DIR", "runtime"),
                     ("JUPYTER_DATA_DIR", "data"),
                     ("JUPYTERLAB_SETTINGS_DIR", "lab-settings"),
                     ("JUPYTERLAB_WORKSPACES_DIR", "lab-workspaces"), ("IPYTHONDIR", "ipython")]:
        env[var] = str(tmp / sub)
        (tmp / sub).mkdir(parents=True, exist_ok=True)
    shared = ROOT.parent / "shared" / "data" / "meshes"  # where CI lays shared/
    if "NT_TOOLBOX_DATA" not in env and shared.is_dir():
        env["NT_TOOLBOX_DATA"] = str(shared)
    _write_json(tmp / "config" / "jupyter_server_config.json", SERVER_CONFIG)
    for name, settings in LAB_SETTINGS.items():
        _write_json(tmp / "lab-settings" / f"{name}.jupyterlab-settings", settings)
    return env


def _request(url, token, *, method="GET", timeout=5):
    req = urllib.request.Request(url, method=method, headers={"Authorization": f"token {token}"})
    with urllib.request.urlopen(req, timeout=timeout) as r:
        return r.status


def _redacted_log(path, token, lines=40):
    text = path.read_text(errors="replace") if path.exists() else ""
    return "\n".join(text.replace(token, "<token>").splitlines()[-lines:])


@contextlib.contextmanager
def _jupyter_server(app, name, root, tmp, token):
    """``python -m app`` (jupyterlab or notebook) serving ``root`` on a free
    port with the private dirs of :func:`_server_env`; yields its base URL,
    and shuts it down (and so its kernels) on exit."""
    env = _server_env(tmp, token)
    port = _free_port()
    log_path = tmp / f"{app}.log"
    cmd = [sys.executable, "-m", app, "--no-browser", "--ServerApp.open_browser=False",
           "--ServerApp.ip=127.0.0.1", f"--ServerApp.port={port}", "--ServerApp.port_retries=0",
           f"--ServerApp.root_dir={root}", "--ServerApp.terminals_enabled=False",
           "--allow-root"]  # CI runs as root
    base = f"http://127.0.0.1:{port}"
    with open(log_path, "wb") as log:
        proc = subprocess.Popen(cmd, cwd=root, env=env, stdin=subprocess.DEVNULL,
                                stdout=log, stderr=subprocess.STDOUT)
    try:
        deadline = time.monotonic() + SERVER_START_S
        while True:
            if proc.poll() is not None:
                pytest.fail(f"{name} exited with code {proc.returncode}:\n"
                            + _redacted_log(log_path, token))
            try:
                if _request(base + "/api/status", token) == 200:
                    break
            except (urllib.error.URLError, OSError):
                pass
            if time.monotonic() > deadline:
                pytest.fail(f"{name} did not answer within {SERVER_START_S} s:\n"
                            + _redacted_log(log_path, token))
            time.sleep(0.5)
        yield base
    finally:
        try:  # a clean shutdown also stops the kernels it started
            _request(base + "/api/shutdown", token, method="POST")
            proc.wait(timeout=20)
        except (urllib.error.URLError, OSError, subprocess.TimeoutExpired):
            proc.terminate()
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    """JupyterLab serving a copy of tours/; yields (base_url, token, tmp dir)."""
    _check_jupyterlab()
    _sync_playwright()  # skip before starting a server that no browser would open
    _chromium()
    tmp = tmp_path_factory.mktemp("browser")
    token = secrets.token_hex(24)
    root = _prepare_root(tmp)
    with _jupyter_server("jupyterlab", "JupyterLab", root, tmp, token) as base:
        yield base, token, tmp


# --------------------------------------------------------------------------- #
# The notebook in Chromium

# Every code cell has a number in its prompt (none a star, none blank).
_ALL_CELLS_RAN = """() => {
  const prompts = [...document.querySelectorAll(
      '.jp-NotebookPanel:not(.lm-mod-hidden) .jp-CodeCell .jp-InputArea-prompt')];
  return prompts.length > 0 && prompts.every(p => /\\[\\d+\\]/.test(p.textContent));
}"""
# Run All stops at the first exception; done then too.
_SHOWS_ERROR = """() => [...document.querySelectorAll(
  '.jp-NotebookPanel:not(.lm-mod-hidden) .jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"]'
)].some(e => /Traceback|Error/.test(e.textContent))"""

# The kernel is connected and idle (the toolbar's indicator says "idle" for a
# moment before the kernel connects, the status bar does not).
_KERNEL_IDLE = """() => {
  const ind = document.querySelector(
      '.jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook-ExecutionIndicator');
  const bar = [...document.querySelectorAll('.jp-StatusBar-TextItem')].map(e => e.textContent);
  return ind !== null && ind.dataset.status === 'idle' && bar.some(t => /\\bIdle\\b/.test(t));
}"""
# Notebook 7 has no status bar; its top bar's kernel status is empty and fades
# out once the kernel is connected and idle or busy (it names any other state,
# and has no class before the first).
_NB7_KERNEL_IDLE = """() => {
  const ind = document.querySelector(
      '.jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook-ExecutionIndicator');
  const top = document.querySelector('.jp-NotebookKernelStatus');
  return ind !== null && ind.dataset.status === 'idle' && top !== null
      && top.classList.contains('jp-NotebookKernelStatus-fade') && top.textContent === '';
}"""

# Track the height of the widget's output area while it is redrawn, and count
# the figures drawn in it.
_WATCH_OUTPUT = """(el) => {
  window.__nt = {heights: [el.getBoundingClientRect().height], images: 0};
  window.__ntResize = new ResizeObserver(entries => {
    for (const e of entries) window.__nt.heights.push(e.contentRect.height);
  });
  window.__ntResize.observe(el);
  window.__ntMutation = new MutationObserver(records => {
    for (const r of records)
      for (const n of r.addedNodes)
        if (n.nodeType === 1) window.__nt.images += n.matches('img') + n.querySelectorAll('img').length;
    if (el.matches('img')) window.__nt.images += records.some(r => r.attributeName === 'src');
  });
  window.__ntMutation.observe(el, {childList: true, subtree: true, attributes: true,
                                   attributeFilter: ['src']});
}"""
_UNWATCH_OUTPUT = """() => {
  window.__ntResize.disconnect();
  window.__ntMutation.disconnect();
  return window.__nt;
}"""


# The slider's figure: an <img> (ipywidgets' Image, its src replaced at each
# step), or an <img> inside ``el``.
_FIGURE_IMG = "el.matches('img') ? el : el.querySelector('img')"

# When the slider's figure shows a new picture: the first frame drawn after a
# new picture has loaded in the <img> (window.__ntFigure.t1, performance.now()),
# and when its new src came (t0).
_WATCH_NEW_FIGURE = """(el) => {
  const figure = () => %s;
  const before = (figure() || {}).src || null;
  window.__ntFigure = {t0: null, t1: null};
  const shown = () => requestAnimationFrame(() => {
    if (window.__ntFigure.t1 === null) window.__ntFigure.t1 = performance.now();
  });
  window.__ntFigureObs = new MutationObserver(() => {
    const img = figure();
    if (!img || img.src === before || window.__ntFigure.t0 !== null) return;
    window.__ntFigure.t0 = performance.now();
    if (img.complete) shown(); else img.addEventListener('load', shown, {once: true});
  });
  window.__ntFigureObs.observe(el, {childList: true, subtree: true, attributes: true,
                                    attributeFilter: ['src']});
}""" % _FIGURE_IMG


# How big the figure is drawn, next to the room the notebook gives it.
_IMAGE_SIZES = """img => ({
  png: [img.naturalWidth, img.naturalHeight],
  shown: [img.clientWidth, img.clientHeight],
  output_area: img.closest('.jp-OutputArea').clientWidth,
})"""


class Screens:
    """Numbered screenshots and notes in tmp/screenshots (and $NT_BROWSER_SCREENSHOTS),
    their names starting with ``prefix`` (one folder for both front ends)."""

    def __init__(self, tmp, prefix=""):
        self.dir = tmp / "screenshots"
        self.dir.mkdir(exist_ok=True)
        self.copy_to = os.environ.get("NT_BROWSER_SCREENSHOTS")
        self.prefix = prefix
        self.count = 0

    def take(self, target, name):
        self.count += 1
        path = self.dir / f"{self.prefix}{self.count:02d}-{name}.png"
        target.screenshot(path=str(path))
        if self.copy_to:
            Path(self.copy_to).mkdir(parents=True, exist_ok=True)
            shutil.copy(path, self.copy_to)
        return path

    def note(self, key, value):
        """Record a measurement in notes.json beside the screenshots."""
        path = self.dir / f"{self.prefix}notes.json"
        notes = json.loads(path.read_text()) if path.exists() else {}
        notes[key] = value
        _write_json(path, notes)
        if self.copy_to:
            shutil.copy(path, self.copy_to)


def _stderr_outputs(page):
    """Texts of every stderr / error output shown in the notebook."""
    return page.eval_on_selector_all(
        '.jp-NotebookPanel:not(.lm-mod-hidden) '
        '.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"]',
        "els => els.map(e => e.innerText)")


def _wait_idle(page, seconds, idle=_KERNEL_IDLE):
    page.wait_for_function(idle, timeout=seconds * 1000, polling=250)


def _menu(page, menu, command):
    page.click(f".lm-MenuBar-item:has-text('{menu}')")
    page.click(f".lm-Menu-item[data-command='{command}']")


def _open_and_run_all(page, base, token, screens, *, path=f"/lab/tree/{NOTEBOOK}",
                      idle=_KERNEL_IDLE):
    """Open ``path`` (the tour in JupyterLab by default), clear its outputs and
    run all its cells; ``idle`` tells when the front end's kernel is idle."""
    # Log in through the form, so the token is in no URL or error message.
    page.goto(f"{base}/login?next={urllib.parse.quote(path)}")
    page.fill("#password_input", token)
    page.click("#login_submit")
    _wait_idle(page, KERNEL_IDLE_S, idle)
    screens.take(page, "opened")  # what a reader sees first: the stored outputs
    # A widget saved without its state shows its text fallback until it is run.
    stored = page.locator(".jp-OutputArea-output").filter(has_text=_WIDGET_REPR)
    for k in range(stored.count()):
        stored.nth(k).scroll_into_view_if_needed()
        screens.take(stored.nth(k), f"opened-widget-{k}")
        screens.note(f"opened widget {k}", stored.nth(k).inner_text())
    # Clear the stored outputs and prompt numbers, so that "every prompt has a
    # number" below means this run, then Run All, as a user would.
    _menu(page, "Edit", "editmenu:clear-all")
    page.wait_for_function(f"() => !({_ALL_CELLS_RAN})()", timeout=10_000)
    _menu(page, "Run", "runmenu:run-all")
    page.wait_for_function(f"() => ({_ALL_CELLS_RAN})() || (({_SHOWS_ERROR})() && ({idle})())",
                           timeout=KERNEL_IDLE_S * 1000, polling=500)
    _wait_idle(page, KERNEL_IDLE_S, idle)
    screens.take(page, "ran-all")


@pytest.fixture(scope="module")
def playwright_driver():
    """One Playwright for the module (its sync API cannot be started twice at once)."""
    sync_playwright = _sync_playwright()
    with sync_playwright() as p:
        yield p


@contextlib.contextmanager
def _browser_page(p, tmp, token, screens):
    """A page of headless Chromium (profile in tmp); the front end's errors
    and warnings go to the notes, and a screenshot of the page on failure."""
    context = p.chromium.launch_persistent_context(
        str(tmp / "chromium-profile"), executable_path=_chromium(), headless=True,
        args=CHROMIUM_ARGS, viewport=VIEWPORT)
    console = []  # the front end's errors, kept for whoever reads the notes
    try:
        page = context.pages[0] if context.pages else context.new_page()
        page.set_default_timeout(30_000)
        page.on("console", lambda m: console.append(f"{m.type}: {m.text}")
                if m.type in ("error", "warning") else None)
        page.on("pageerror", lambda e: console.append(f"uncaught: {e}"))
        try:
            yield page
        except Exception:
            screens.take(page, "failed")
            raise
    finally:
        screens.note("browser console", [m.replace(token, "<token>") for m in console])
        context.close()


@pytest.fixture(scope="module")
def notebook(lab, playwright_driver):
    """The tour opened in Chromium with all cells run; yields (page, screens)."""
    base, token, tmp = lab
    screens = Screens(tmp)
    with _browser_page(playwright_driver, tmp, token, screens) as page:
        _open_and_run_all(page, base, token, screens)
        yield page, screens


def test_run_all_cells_shows_no_error(notebook):
    page, _ = notebook
    shown = _stderr_outputs(page)
    assert not shown, "cells show errors or stderr output:\n\n" + "\n---\n".join(shown)


_IMG_SRC = "el => { const img = %s; return img ? img.src : null; }" % _FIGURE_IMG


def _wait_redrawn(page, output, before, seconds):
    """Wait until the figure differs from ``before`` and has stopped changing
    (the kernel idle and the same image for a second); return the seconds taken."""
    t0 = time.monotonic()
    last, stable = None, 0
    while time.monotonic() - t0 < seconds:
        src = output.evaluate(_IMG_SRC)
        idle = page.evaluate(_KERNEL_IDLE)
        stable = stable + 1 if (idle and src == last and src not in (None, before)) else 0
        if stable >= 4:
            return round(time.monotonic() - t0 - 1.0, 2)
        last = src
        page.wait_for_timeout(250)
    pytest.fail(f"the figure was not redrawn within {seconds} s of moving the slider")


@pytest.fixture(scope="module")
def shift_slider(notebook):
    """Locators of the shift slider, its handle, readout, widget and output."""
    page, _ = notebook
    sliders = page.locator(".widget-hslider")
    labels = sliders.locator(".widget-label").all_inner_texts()
    slider = sliders.filter(has=page.locator(".widget-label", has_text=SLIDER_LABEL))
    assert slider.count() == 1, f"expected one slider labelled {SLIDER_LABEL.pattern!r}; found {labels}"
    # The slider's cell holds the Image widget of the figure.
    cell = page.locator(".jp-CodeCell").filter(has=slider)
    output = cell.locator("img.widget-image").first
    output.wait_for(timeout=REDRAW_S * 1000)
    return {"slider": slider, "handle": slider.locator(".noUi-handle"),
            "track": slider.locator(".noUi-target"), "readout": slider.locator(".widget-readout"),
            "widget": cell.locator(".jp-OutputArea-output").filter(has=slider), "output": output}


def _check_move(notebook, shift_slider, name, move):
    """Move the slider with ``move()``; check the redraw, no flicker, no error."""
    page, screens = notebook
    w = shift_slider
    w["widget"].scroll_into_view_if_needed()
    screens.take(w["widget"], f"{name}-before")
    before_png = w["output"].evaluate(_IMG_SRC)
    before_value = w["readout"].inner_text()
    w["output"].evaluate(_WATCH_OUTPUT)

    move()
    seconds = _wait_redrawn(page, w["output"], before_png, REDRAW_S)
    screens.take(w["widget"], f"{name}-after")
    watched = w["output"].evaluate(_UNWATCH_OUTPUT)
    heights = watched["heights"]
    after_value = w["readout"].inner_text()
    screens.note(name, {"value": [before_value, after_value], "settled_after_s": seconds,
                        "figures_drawn": watched["images"], "output_heights": heights,
                        "figure": w["output"].evaluate(_IMAGE_SIZES)})

    assert after_value != before_value, f"the slider's readout stayed at {before_value!r}"
    assert min(heights) > 0.5 * heights[-1], (
        f"the figure's output collapsed while redrawing (heights {heights}): the page jumps; "
        "use clear_output(wait=True) or update the figure in place")
    shown = _stderr_outputs(page)
    assert not shown, "moving the slider shows errors or stderr output:\n\n" + "\n---\n".join(shown)


def test_slider_keyboard_redraws_figure(notebook, shift_slider):
    handle = shift_slider["handle"]

    def move():
        handle.focus()
        for _ in range(3):
            handle.press("ArrowRight")

    _check_move(notebook, shift_slider, "keyboard", move)


def test_slider_drag_redraws_figure(notebook, shift_slider):
    page, _ = notebook

    def move():
        h = shift_slider["handle"].bounding_box()
        t = shift_slider["track"].bounding_box()
        x, y = h["x"] + h["width"] / 2, h["y"] + h["height"] / 2
        page.mouse.move(x, y)
        page.mouse.down()
        page.mouse.move(min(x + 0.3 * t["width"], t["x"] + t["width"]), y, steps=15)
        page.mouse.up()

    _check_move(notebook, shift_slider, "drag", move)
    notebook[1].take(page, "page-after")


# --------------------------------------------------------------------------- #
# The 3D view (nt.view3d) in the slider's box


def _canvas_pixels(canvas):
    """The canvas as an (h, w, 3) uint8 array (a screenshot of the element)."""
    import io

    import numpy as np
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(canvas.screenshot())).convert("RGB"))


def _mesh_mask(pixels):
    """Pixels that are not the white background."""
    return (pixels < 245).any(axis=2)


# The view's frame count once every frame asked for until now is drawn: it
# draws in an animation frame's callback, one asked for before this one's,
# so two animation frames later nothing is pending (no sleep).
_FRAMES_DRAWN = """el => new Promise(done => requestAnimationFrame(
  () => requestAnimationFrame(() => done(Number(el.dataset.frames)))))"""


def _wait_view(page, cell, seconds):
    """Locators of the 3D view in ``cell`` and of its canvas, once the view
    is set up and has drawn every frame it asked for."""
    from playwright.sync_api import TimeoutError as PlaywrightTimeoutError

    view = cell.locator(".nt-view3d").first
    try:
        view.wait_for(timeout=seconds * 1000)
    except PlaywrightTimeoutError:  # say what the cell shows instead
        pytest.fail(f"no 3D view within {seconds} s; the cell shows:\n" + cell.inner_text()[:2000])
    fallback = view.locator(".nt-view3d-fallback")
    if fallback.count():
        pytest.fail("the 3D view shows its still picture: " + fallback.inner_text())
    # ready: set up; frames: how many frames it has drawn (in animation frames)
    page.wait_for_function("el => el.dataset.ready === '1' && Number(el.dataset.frames) > 0",
                           arg=view.element_handle(), timeout=seconds * 1000)
    view.scroll_into_view_if_needed()
    view.evaluate(_FRAMES_DRAWN)
    return {"view": view, "canvas": view.locator("canvas").first}


def _check_draws_the_face(screens, view3d, name):
    screens.take(view3d["view"], name)
    pixels = _canvas_pixels(view3d["canvas"])
    mask = _mesh_mask(pixels)
    screens.note(f"{name} drawn", {"canvas": list(pixels.shape[:2]), "covered": float(mask.mean())})
    assert mask.mean() > 0.05, f"the canvas is blank: {mask.mean():.1%} of it is not background"
    assert pixels[mask].std(axis=0).max() > 20, "the face is one flat colour: no texture"


def _check_turns_when_dragged(page, screens, view3d, name):
    import numpy as np

    view, canvas = view3d["view"], view3d["canvas"]
    frames = view.evaluate(_FRAMES_DRAWN)
    before = _canvas_pixels(canvas)
    box = canvas.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 120, y + 30, steps=12)
    page.mouse.up()
    drawn = view.evaluate(_FRAMES_DRAWN) - frames
    after = _canvas_pixels(canvas)
    screens.take(view, f"{name}-dragged")
    changed = float((np.abs(after.astype(int) - before).max(axis=2) > 30).mean())
    screens.note(f"{name} drag", {"pixels changed": changed, "frames drawn": drawn})
    assert drawn > 0, "the drag drew no frame"
    assert changed > 0.02, f"dragging changed {changed:.2%} of the pixels: the view did not turn"
    silhouette = float((_mesh_mask(after) != _mesh_mask(before)).mean())
    assert silhouette > 0.005, "the outline did not move: the view did not turn"


def _step_changes(before, after):
    """(outline, texture): the share of the outline's pixels that changed
    side, and of the pixels covered before and after whose colour changed."""
    import numpy as np

    mb, ma = _mesh_mask(before), _mesh_mask(after)
    outline = float((mb != ma).sum() / max(mb.sum(), 1))
    inside = mb & ma
    texture = float((np.abs(after.astype(int) - before)[inside].max(axis=1) > 30).mean())
    return outline, texture


@pytest.fixture(scope="module")
def view3d(notebook, shift_slider):
    """Locators of the 3D view in the slider's box and of its canvas."""
    page, _ = notebook
    cell = page.locator(".jp-CodeCell").filter(has=shift_slider["slider"])
    return _wait_view(page, cell, REDRAW_S)


def test_3d_view_draws_the_face(notebook, view3d):
    _check_draws_the_face(notebook[1], view3d, "view3d")


def test_3d_view_turns_when_dragged(notebook, view3d):
    page, screens = notebook
    _check_turns_when_dragged(page, screens, view3d, "view3d")


#: Slider steps timed in the browser (one after another, each on an idle kernel).
TIMED_STEPS = 5


def _time_step(page, view, figure, handle):
    """Press the right arrow on the slider's focused handle once; the times
    (ms) from its keydown in the page to the new UVs in the 3D view, to the
    frame drawn with them, to the figure's new JPEG frame in the page and to
    the frame that shows it."""
    updates = int(view.evaluate("el => Number(el.dataset.uvUpdates || 0)"))
    # when the new picture is drawn: the frame after the new UVs arrived
    view.evaluate("""el => {
      window.__ntView = {t0: null, t1: null};
      const obs = new MutationObserver(() => {
        if (window.__ntView.t1 === null && Number(el.dataset.uvUpdates || 0) > %d)
          window.__ntView.t1 = performance.now();
      });
      obs.observe(el, {attributes: true, attributeFilter: ['data-frames']});
      window.__ntViewObs = obs;
    }""" % updates)
    figure.evaluate(_WATCH_NEW_FIGURE)
    handle.focus()
    # the key press: when its keydown reaches the page, not when the test
    # asks for it (Playwright's round trips to the browser left out)
    page.evaluate("() => document.addEventListener('keydown', () => { "
                  "window.__ntView.t0 = performance.now(); }, {capture: true, once: true})")
    page.keyboard.press("ArrowRight")
    page.wait_for_function("() => window.__ntView.t1 !== null", timeout=REDRAW_S * 1000)
    page.wait_for_function("() => window.__ntFigure.t1 !== null", timeout=REDRAW_S * 1000)
    return page.evaluate("""el => {
      window.__ntViewObs.disconnect();
      window.__ntFigureObs.disconnect();
      const v = window.__ntView, f = window.__ntFigure;
      return {uvs: Number(el.dataset.uvArrived) - v.t0, view: v.t1 - v.t0,
              frame: f.t0 - v.t0, figure: f.t1 - v.t0};
    }""", view.element_handle())


def test_slider_step_changes_the_texture_not_the_silhouette(notebook, shift_slider, view3d):
    import numpy as np

    page, screens = notebook
    view, canvas = view3d["view"], view3d["canvas"]
    steps = []
    for k in range(TIMED_STEPS):
        _wait_idle(page, KERNEL_IDLE_S)
        page.wait_for_timeout(500)
        if k == 0:
            before = _canvas_pixels(canvas)
        steps.append(_time_step(page, view, shift_slider["output"], shift_slider["handle"]))
        if k == 0:
            _wait_idle(page, KERNEL_IDLE_S)
            page.wait_for_timeout(300)
            after = _canvas_pixels(canvas)
            screens.take(view, "view3d-after-step")
    ms = {key: [round(step[key]) for step in steps] for key in steps[0]}
    med = {key: float(np.median(t)) for key, t in ms.items()}
    print(f"\n{TIMED_STEPS} slider steps (JupyterLab, SwiftShader), key press -> ... ms, "
          "each step's and the median:")
    print(f"3D view: new picture {ms['view']} ({med['view']:.0f}); the new UVs arrived "
          f"after {ms['uvs']} ({med['uvs']:.0f})")
    print(f"figure below it: new picture {ms['figure']} ({med['figure']:.0f}); its JPEG frame "
          f"came after {ms['frame']} ({med['frame']:.0f}): the kernel re-solves, re-textures, "
          "encodes")
    outline, texture = _step_changes(before, after)
    screens.note("view3d slider steps", {"key press to ms": ms, "median ms": med,
                                         "outline changed": outline, "texture changed": texture})
    assert texture > 0.05, f"a slider step changed {texture:.1%} of the surface's pixels"
    assert outline < 0.01, f"a slider step moved the outline ({outline:.2%} of its pixels)"


# --------------------------------------------------------------------------- #
# The 3D view in Notebook 7

#: The cells of the Notebook 7 notebook: the data, a view, the slider's box.
NB7_CELLS = [
    """\
import nt_toolbox as nt

V, F = nt.load_mesh("nefertiti")
B = nt.boundary_loop(F)
solver = nt.HarmonicSolver(nt.laplacian(nt.cotangent_weights(V, F, clamp=1e-2)), B)
UV = solver.solve(nt.map_to_circle(V, B))
texture = nt.load_texture("astronaut")""",
    "nt.view3d(V, F, UV, texture, height=320)",
    "nt.ShiftExplorer(V, F, B, solver, texture).widget(view3d=True, height=320)",
]


def _write_notebook(path, cells):
    import nbformat

    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c) for c in cells])
    nb.metadata["kernelspec"] = {
        "name": "python3", "display_name": "Python 3 (ipykernel)", "language": "python"}
    nbformat.write(nb, str(path))


@pytest.fixture(scope="module")
def notebook7(tmp_path_factory, playwright_driver):
    """A notebook of NB7_CELLS opened in Notebook 7 with all cells run;
    yields (page, screens)."""
    _check_notebook7()
    _chromium()
    tmp = tmp_path_factory.mktemp("notebook7")
    root = tmp / "root"
    root.mkdir()
    _write_notebook(root / NB7_NOTEBOOK, NB7_CELLS)
    token = secrets.token_hex(24)
    screens = Screens(tmp, prefix="notebook7-")
    with _jupyter_server("notebook", "Notebook 7", root, tmp, token) as base, \
            _browser_page(playwright_driver, tmp, token, screens) as page:
        t0 = time.monotonic()
        _open_and_run_all(page, base, token, screens, path=f"/notebooks/{NB7_NOTEBOOK}",
                          idle=_NB7_KERNEL_IDLE)
        screens.note("open and run all s", round(time.monotonic() - t0, 1))
        yield page, screens


@pytest.fixture(scope="module")
def nb7_view(notebook7):
    """The view of ``nt.view3d`` (the second cell), drawn."""
    page, _ = notebook7
    return _wait_view(page, page.locator(".jp-CodeCell").nth(1), REDRAW_S)


@pytest.fixture(scope="module")
def nb7_explorer(notebook7):
    """The slider's box (third cell): its track, readout and 3D view, drawn."""
    page, _ = notebook7
    cell = page.locator(".jp-CodeCell").filter(has=page.locator(".widget-hslider"))
    assert cell.count() == 1, f"expected one cell with a slider; found {cell.count()}"
    return {**_wait_view(page, cell, REDRAW_S), "track": cell.locator(".noUi-target"),
            "readout": cell.locator(".widget-readout")}


def test_notebook7_run_all_shows_no_error(notebook7):
    page, _ = notebook7
    shown = _stderr_outputs(page)
    assert not shown, "cells show errors or stderr output:\n\n" + "\n---\n".join(shown)
    prompts = page.locator(".jp-CodeCell .jp-InputArea-prompt").all_inner_texts()
    assert len(prompts) == len(NB7_CELLS) and page.evaluate(_ALL_CELLS_RAN), (
        f"not every cell ran: prompts {prompts}")


def test_notebook7_3d_view_draws_the_face(notebook7, nb7_view):
    _check_draws_the_face(notebook7[1], nb7_view, "view3d")


def test_notebook7_3d_view_turns_when_dragged(notebook7, nb7_view):
    page, screens = notebook7
    _check_turns_when_dragged(page, screens, nb7_view, "view3d")


def test_notebook7_slider_box_3d_view_draws_the_face(notebook7, nb7_explorer):
    _check_draws_the_face(notebook7[1], nb7_explorer, "explorer-view3d")


def test_notebook7_slider_click_changes_the_texture_not_the_silhouette(notebook7, nb7_explorer):
    page, screens = notebook7
    view, canvas = nb7_explorer["view"], nb7_explorer["canvas"]
    view.evaluate(_FRAMES_DRAWN)
    before = _canvas_pixels(canvas)
    value = nb7_explorer["readout"].inner_text()
    updates = int(view.evaluate("el => Number(el.dataset.uvUpdates || 0)"))
    # A click at a third of the track (one change of value), not the arrow
    # keys: Notebook 7 handles its shortcuts before the page's own key handlers
    # do (JupyterLab after them), so on the focused handle the arrows move the
    # notebook's cursor instead (ipywidgets issue 3926 is the same for typing).
    nb7_explorer["track"].scroll_into_view_if_needed()
    track = nb7_explorer["track"].bounding_box()
    page.mouse.click(track["x"] + 0.3 * track["width"], track["y"] + track["height"] / 2)
    page.wait_for_function(f"el => Number(el.dataset.uvUpdates || 0) > {updates}",
                           arg=view.element_handle(), timeout=REDRAW_S * 1000)
    _wait_idle(page, KERNEL_IDLE_S, _NB7_KERNEL_IDLE)
    view.evaluate(_FRAMES_DRAWN)
    after = _canvas_pixels(canvas)
    screens.take(view, "explorer-view3d-after-click")
    outline, texture = _step_changes(before, after)
    value_after = nb7_explorer["readout"].inner_text()
    screens.note("explorer slider click", {"value": [value, value_after],
                                           "outline changed": outline, "texture changed": texture})
    assert value_after != value, f"the slider's readout stayed at {value!r}"
    assert texture > 0.05, f"a slider click changed {texture:.1%} of the surface's pixels"
    assert outline < 0.01, f"a slider click moved the outline ({outline:.2%} of its pixels)"
    shown = _stderr_outputs(page)
    assert not shown, "moving the slider shows errors or stderr output:\n\n" + "\n---\n".join(shown)
