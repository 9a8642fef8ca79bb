"""Shared fixtures: small analytic meshes and the tour's datasets.

The datasets are found through NT_TOOLBOX_DATA (CI points it at
../shared/data/meshes). Without them (no NT_TOOLBOX_DATA, nothing in the cache,
offline), every test that needs a mesh skips with one reason, counted once in
the summary (:data:`NO_MESHES`), and the others run. The hooks below do it:
a test that fails because a dataset could not be fetched becomes that skip,
and so do the tours under nbval. With the meshes there, nothing is changed:
every test runs, and a failure is a failure.
"""

import functools
import os

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")


def grid_mesh(k=6, *, jitter=0.0, seed=0):
    """A planar (k x k)-vertex grid of the unit square, split into triangles.

    Returns V (n, 3) with z = 0, F (m, 3) counter-clockwise seen from +z.
    Interior vertices are moved by up to ``jitter`` of the spacing.
    """
    t = np.linspace(0.0, 1.0, k)
    X, Y = np.meshgrid(t, t)
    V = np.column_stack([X.ravel(), Y.ravel(), np.zeros(k * k)])
    if jitter:
        rng = np.random.default_rng(seed)
        inner = (X.ravel() > 0) & (X.ravel() < 1) & (Y.ravel() > 0) & (Y.ravel() < 1)
        V[inner, :2] += rng.uniform(-jitter, jitter, (inner.sum(), 2)) / (k - 1)
    idx = np.arange(k * k).reshape(k, k)
    a, b = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel()
    c, d = idx[1:, 1:].ravel(), idx[1:, :-1].ravel()
    F = np.concatenate([np.column_stack([a, b, c]), np.column_stack([a, c, d])])
    return V, F.astype(np.int64)


def require_solver(solver, package=None):
    """Skip when ``solver`` is not installed, or fail when the environment
    variable NT_REQUIRE_SOLVERS names it (CI installs every backend, and a
    backend that stops loading must not turn its tests into skips)."""
    import nt_toolbox as nt

    if solver in nt.available_solvers():
        return
    what = f"solver={solver!r}" + (f" needs {package}, which is" if package else "") + " not installed"
    if solver in os.environ.get("NT_REQUIRE_SOLVERS", "").split():
        pytest.fail(what + " (NT_REQUIRE_SOLVERS asks for it)")
    pytest.skip(what)


def have_solver(solver):
    """Whether ``solver`` is installed (for a test's optional part); a
    backend that NT_REQUIRE_SOLVERS names but cannot load fails the test."""
    import nt_toolbox as nt

    if solver in nt.available_solvers():
        return True
    if solver in os.environ.get("NT_REQUIRE_SOLVERS", "").split():
        pytest.fail(f"solver={solver!r} is not installed (NT_REQUIRE_SOLVERS asks for it)")
    return False


@pytest.fixture
def grid():
    return grid_mesh(7, jitter=0.3)


NO_MESHES = ("meshes not available: set NT_TOOLBOX_DATA to a folder holding them "
             "(see README, 'Where the data comes from'), or connect to the network")


@functools.lru_cache(maxsize=None)
def _have_data():
    """Whether the tour's mesh can be had: NT_TOOLBOX_DATA, the cache, or a
    download (which fails within a second or two offline)."""
    import logging

    import pooch

    import nt_toolbox as nt

    logger = pooch.get_logger()  # ("Downloading data from ..." before the first test)
    level = logger.level
    logger.setLevel(max(level, logging.WARNING))
    try:
        nt.mesh_path("nefertiti")
        return True
    except (RuntimeError, ValueError):
        return False
    finally:
        logger.setLevel(level)


@pytest.fixture(scope="session")
def nefertiti():
    if not _have_data():
        pytest.skip(NO_MESHES)
    import nt_toolbox as nt

    return nt.load_mesh("nefertiti")


# --- Without the meshes: one skip reason -----------------------------------


class _NoMeshes:
    """Registered (as a plugin, so that it sees the doctests and the tours
    too, not only tests/) when the meshes cannot be had.

    A test that tries to fetch a mesh is recorded by a wrapper around
    ``mesh_path`` (what ``load_mesh`` and the command line call; what it
    returns and raises is unchanged); if it then fails, or errors in a
    fixture, it is reported skipped. The tours load their mesh in a kernel
    of their own and skip as a whole, under nbval and in the browser test. Every skip for want of data, these
    and the ``skipif`` of the test modules, gets one location and one
    reason, so that ``-rs`` prints them on one line with their count.
    """

    def __init__(self):
        import nt_toolbox as nt
        import nt_toolbox.datasets as datasets

        self.needed = False
        original = datasets.mesh_path

        @functools.wraps(original)
        def mesh_path(name):
            try:
                return original(name)
            except RuntimeError:  # not found, and the download failed
                self.needed = True
                raise

        datasets.mesh_path = nt.mesh_path = mesh_path
        self.where = (__file__, _NoMeshes.__init__.__code__.co_firstlineno)

    def pytest_runtest_setup(self, item):
        # the tours, under nbval or in JupyterLab (the browser test)
        if str(item.path).endswith(".ipynb") or item.get_closest_marker("browser"):
            pytest.skip(NO_MESHES)

    @pytest.hookimpl(hookwrapper=True)
    def pytest_runtest_makereport(self, item, call):
        if call.when == "setup":
            self.needed = False
        report = (yield).get_result()
        # (a fixture of a wider scope that failed so is raised again, uncalled)
        self.needed |= call.excinfo is not None and _for_want_of_a_mesh(call.excinfo.value)
        if report.failed and self.needed:
            report.outcome = "skipped"
        if report.skipped and (self.needed or "NT_TOOLBOX_DATA" in str(report.longrepr)):
            report.longrepr = (*self.where, "Skipped: " + NO_MESHES)


def _for_want_of_a_mesh(exc):
    """Whether ``exc``, or an exception it was raised from, is ``mesh_path``'s
    failure to find or fetch a mesh."""
    seen = set()
    while exc is not None and id(exc) not in seen:
        seen.add(id(exc))
        if isinstance(exc, RuntimeError) and str(exc).startswith("could not get dataset"):
            return True
        exc = exc.__cause__ or exc.__context__
    return False


def pytest_configure(config):
    if not _have_data():
        config.pluginmanager.register(_NoMeshes(), "nt_toolbox_no_meshes")
