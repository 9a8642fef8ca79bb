"""Shared fixtures: small analytic meshes and the tour's datasets.

The datasets are found through NT_TOOLBOX_DATA (CI points it at
../shared/data/meshes); without it and offline, the tests that need them skip.
"""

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


def _have_data():
    if os.environ.get("NT_TOOLBOX_DATA"):
        return True
    import nt_toolbox as nt

    try:
        nt.mesh_path("nefertiti")
        return True
    except RuntimeError:
        return False


@pytest.fixture(scope="session")
def nefertiti():
    if not _have_data():
        pytest.skip("nefertiti.off not available: set NT_TOOLBOX_DATA or connect to the network")
    import nt_toolbox as nt

    return nt.load_mesh("nefertiti")
