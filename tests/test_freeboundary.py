"""Tests of nt_toolbox.freeboundary: LSCM and ARAP."""

import warnings

import igl
import numpy as np
import scipy.sparse as sp
import pytest

import nt_toolbox as nt
from _meshes import tetrahedron
from conftest import grid_mesh


def _grid(ku=9, kv=7, seed=0, jitter=0.3):
    """A jittered planar grid of [0, 2] x [0, 1] with random diagonals."""
    rng = np.random.default_rng(seed)
    x, y = np.meshgrid(np.linspace(0, 2, ku), np.linspace(0, 1, kv))
    V = np.column_stack([x.ravel(), y.ravel(), np.zeros(ku * kv)])
    inner = (V[:, 0] > 0) & (V[:, 0] < 2) & (V[:, 1] > 0) & (V[:, 1] < 1)
    V[inner, :2] += rng.uniform(-jitter, jitter, (inner.sum(), 2)) / (kv - 1)
    i, j = np.meshgrid(np.arange(ku - 1), np.arange(kv - 1))
    a = (j * ku + i).ravel()
    d = rng.random(a.size) < 0.5
    F1 = np.where(d[:, None], np.column_stack([a, a + 1, a + ku + 1]), np.column_stack([a, a + 1, a + ku]))
    F2 = np.where(d[:, None], np.column_stack([a, a + ku + 1, a + ku]), np.column_stack([a + 1, a + ku + 1, a + ku]))
    return V, np.concatenate([F1, F2])


def _rotation3(seed):
    Q, _ = np.linalg.qr(np.random.default_rng(seed).standard_normal((3, 3)))
    return Q if np.linalg.det(Q) > 0 else -Q


def _singular_values(V, F, UV):
    """Per-face singular values of the map from the 3D triangle to UV."""
    from nt_toolbox.freeboundary import _local_frames

    X, _ = _local_frames(V, F)
    dX = np.stack([X[:, 1] - X[:, 0], X[:, 2] - X[:, 0]], axis=2)  # (m, 2, 2)
    P = UV[F]
    dU = np.stack([P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]], axis=2)
    J = dU @ np.linalg.inv(dX)
    return np.linalg.svd(J, compute_uv=False)


def _similarity_residual(X, Y):
    """Least-squares residual of Y = s R X + t with R a proper rotation (complex fit)."""
    x = X[:, 0] + 1j * X[:, 1]
    y = Y[:, 0] + 1j * Y[:, 1]
    A = np.column_stack([x, np.ones_like(x)])
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    return np.abs(A @ coef - y).max(), coef[0]


# --- LSCM --------------------------------------------------------------------


@pytest.mark.parametrize("name", ["nefertiti", "mannequin"])
def test_lscm_matches_igl_with_the_same_pins(name):
    V, F = nt.load_mesh(name)
    UV = nt.lscm(V, F)
    B = nt.boundary_loop(F)
    D = np.linalg.norm(V[B][:, None] - V[B][None], axis=2)
    i, j = np.unravel_index(np.argmax(D), D.shape)
    pins = np.array([B[i], B[j]])
    np.testing.assert_allclose(UV[pins], [[0, 0], [D[i, j], 0]], atol=1e-14)
    ref, _ = igl.lscm(V, F, pins, UV[pins])
    np.testing.assert_allclose(UV, ref, atol=1e-8)


def test_lscm_matches_igl_with_given_pins():
    V, F = nt.load_mesh("nefertiti")
    pins = np.array([3, 120, 250])
    pin_uv = np.array([[0.0, 0], [1, 0.2], [0.3, 1]])
    UV = nt.lscm(V, F, pins=pins, pin_uv=pin_uv)
    ref, _ = igl.lscm(V, F, pins, pin_uv)
    np.testing.assert_allclose(UV, ref, atol=1e-8)
    np.testing.assert_array_equal(UV[pins], pin_uv)


def test_lscm_and_arap_factor_with_auto_s_first_direct_backend(monkeypatch):
    """Both factor with the first installed direct backend of auto's table
    (CHOLMOD through cvxopt with requirements.txt) and agree with libigl."""
    from nt_toolbox import _backends

    V, F = nt.load_mesh("nefertiti")
    used = []
    factor = _backends.factor
    monkeypatch.setattr(_backends, "factor",
                        lambda A, solver, **kw: used.append(solver) or factor(A, solver, **kw))
    UV = nt.lscm(V, F)
    B = nt.boundary_loop(F)
    D = np.linalg.norm(V[B][:, None] - V[B][None], axis=2)
    i, j = np.unravel_index(np.argmax(D), D.shape)
    pins = np.array([B[i], B[j]])
    ref, _ = igl.lscm(V, F, pins, UV[pins])
    np.testing.assert_allclose(UV, ref, atol=1e-8)
    nt.arap(V, F, init=UV, iterations=2)
    first = next(s for s in _backends.auto_candidates(len(V), True, True)
                 if s != "amg" and _backends.module(s) is not None)
    assert len(used) == 2 and set(used) == {first}
    if "cvxopt" in nt.available_solvers():
        assert first == "cvxopt"


def test_a_cholesky_stopped_by_rounding_hands_over_to_the_next_backend(monkeypatch):
    """The systems are positive definite in exact arithmetic: a Cholesky
    backend that meets a non-positive pivot (rounding, on a very long and
    thin mesh) is followed by the next one, not by "the system is singular;
    are the pinned vertices distinct?"."""
    from nt_toolbox import _backends

    V, F = _grid()
    ref = nt.lscm(V, F)
    used = []
    factor = _backends.factor

    def refuse_the_first(A, solver, **kw):
        used.append(solver)
        if len(used) == 1:
            raise _backends.NotPositiveDefinite
        return factor(A, solver, **kw)

    monkeypatch.setattr(_backends, "factor", refuse_the_first)
    np.testing.assert_allclose(nt.lscm(V, F), ref, rtol=0, atol=1e-12)
    assert len(used) == 2 and used[0] != used[1]


def test_lscm_of_a_planar_mesh_is_a_similarity():
    V, F = _grid()
    V3 = V @ _rotation3(1).T + [1, 2, 3]  # planar, but not in the xy plane
    UV = nt.lscm(V3, F, pins=[0, 5], pin_uv=[[0.3, -1], [2, 1]])
    # z -> a z + b fits exactly: an orientation-preserving similarity
    residual, _ = _similarity_residual(V[:, :2], UV)
    assert residual < 1e-10


def test_lscm_default_scale_is_that_of_the_surface():
    V, F = _grid()
    UV = nt.lscm(V, F)
    residual, scale = _similarity_residual(V[:, :2], UV)
    assert residual < 1e-10 and abs(scale) == pytest.approx(1.0)


def test_lscm_rejects_bad_pins():
    V, F = _grid()
    with pytest.raises(ValueError, match="at least 2 vertices"):
        nt.lscm(V, F, pins=[0])
    with pytest.raises(ValueError, match="pin_uv needs pins"):
        nt.lscm(V, F, pin_uv=[[0, 0], [1, 0]])
    with pytest.raises(ValueError, match="pin_uv is required with 3 pins"):
        nt.lscm(V, F, pins=[0, 1, 2])
    with pytest.raises(ValueError, match=r"one row per pin, shape \(2, 2\)"):
        nt.lscm(V, F, pins=[0, 1], pin_uv=[[0.0, 0], [1, 0], [2, 0]])
    with pytest.raises(ValueError, match="2 rows of pin_uv are all equal"):
        nt.lscm(V, F, pins=[0, 1], pin_uv=[[1.0, 0], [1, 0]])
    with pytest.raises(ValueError, match="3 rows of pin_uv are all equal"):
        nt.lscm(V, F, pins=[0, 1, 2], pin_uv=[[1.0, 1]] * 3)
    with pytest.raises(ValueError, match="must not repeat"):
        nt.lscm(V, F, pins=[0, 0])
    W = V.copy()
    W[1] = W[0]  # two vertices at one point, default pin_uv: the pins are blamed
    with pytest.raises(ValueError, match="pins 0 and 1 are at the same 3D position"):
        nt.lscm(W, F, pins=[0, 1])


def test_given_pins_or_init_still_check_the_topology():
    """Pins or an initial map given by the caller skip boundary_loop; the
    orientation and the boundary are still checked."""
    V, F = _grid()
    G = F.copy()
    G[0] = G[0, ::-1]  # one face against its neighbours
    with pytest.raises(ValueError, match="not consistently oriented"):
        nt.lscm(V, G, pins=[0, 1])
    with pytest.raises(ValueError, match="not consistently oriented"):
        nt.arap(V, G, init=V[:, :2])
    S, T = nt.load_mesh("mushroom")  # closed
    with pytest.raises(ValueError, match="closed surface"):
        nt.lscm(S, T, pins=[0, 1])
    with pytest.raises(ValueError, match="closed surface"):
        nt.arap(S, T, init=S[:, :2])


def test_lscm_default_pins_are_the_farthest_boundary_pair():
    """The farthest pair, first in row-major order on ties, as the (p, p)
    distance table would give it, without building that table (nor
    comparing all the points of a flat set: 44 s for a planar strip's
    40,002 boundary vertices)."""
    from nt_toolbox import freeboundary as fb

    rng = np.random.default_rng(5)
    for P in (rng.standard_normal((300, 3)), np.c_[rng.standard_normal((200, 2)), np.zeros(200)],
              np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]] * 30), rng.random((5, 3)),
              np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]] * 30)[::-1],
              np.outer(rng.random(100), [1.0, 2, 3]),  # collinear
              np.c_[rng.standard_normal((1500, 2)) @ [[1, 0.3, 0.2], [0, 1, 0.5]]],  # coplanar
              # nearly coplanar: Qhull dropped true hull vertices (a pair 35% short)
              *(np.c_[rng.standard_normal((300, 2)), t * rng.standard_normal(300)] + offset
                for t, offset in ((1e-14, 0.0), (1e-11, 1e3)) for _ in range(8))):
        D = np.sum((P[:, None] - P[None]) ** 2, axis=2)
        i, j = np.unravel_index(np.argmax(D), D.shape)
        assert fb._farthest_pair(P) == (i, j, pytest.approx(np.sqrt(D[i, j]), rel=1e-15))


@pytest.mark.parametrize("s", [2.0**-700, 1e-15, 1e-12, 1e12, 2.0**700])
def test_arap_tutte_start_at_any_scale(s):
    """The Tutte start has the size of the surface: the map of a scaled mesh
    is the scaled map (it was left to the rounding of vertex 0's position
    on the unit circle, with flips from 1e-15 down)."""
    V, F = nt.load_mesh("nefertiti")
    UV = nt.arap(V, F, init="tutte", iterations=20)
    UVs = nt.arap(V * s, F, init="tutte", iterations=20)
    np.testing.assert_allclose(UVs / s, UV, rtol=0, atol=1e-9 * np.abs(UV).max())


@pytest.mark.parametrize("s", [1e-150, 1e-80, 1.0, 1e80, 1e150])
def test_arap_energy_at_any_scale(s):
    """E(s V, s UV) = s**2 E(V, UV), and a map of another scale than V works."""
    V, F = nt.load_mesh("nefertiti")
    UV = nt.lscm(V, F)
    E = nt.arap_energy(V, F, UV)
    assert nt.arap_energy(V * s, F, UV * s) == pytest.approx(E * s * s, rel=1e-9)
    # V tiny or huge, UV of unit size: the rigid part is negligible or dominant
    Es = nt.arap_energy(V * s, F, UV)
    assert np.isfinite(Es) and Es > 0


def test_lscm_rejects_zero_area_faces():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0]])
    with pytest.raises(ValueError, match="1 faces of zero area"):
        nt.lscm(V, np.array([[0, 1, 3], [1, 0, 2]]), pins=[0, 3])  # [1, 0, 2]: collinear


def test_lscm_rejects_a_disconnected_mesh():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 0, 0], [6, 0, 0], [5, 1, 0]])
    F = np.array([[0, 1, 2], [3, 4, 5]])
    for call in (lambda: nt.lscm(V, F, pins=[0, 1]), lambda: nt.lscm(V, F),
                 lambda: nt.arap(V, F, init=V[:, :2])):
        with pytest.raises(ValueError, match="F has 2 connected pieces"):
            call()


# --- ARAP --------------------------------------------------------------------


def _rolled_plane(radius=0.8, ku=13, kv=7, seed=0):
    """A strip of triangles between the generators of a cylinder: developable.

    Columns of vertices lie on generators (jittered only along them), so each
    quad between two generators is planar and the mesh is isometric to the
    flat mesh ``V2`` whose columns are one chord length apart.
    """
    rng = np.random.default_rng(seed)
    theta = np.linspace(0, 2.5, ku)
    chord = 2 * radius * np.sin((theta[1] - theta[0]) / 2)
    t, v = np.meshgrid(theta, np.linspace(0, 1, kv))
    v = v + rng.uniform(-0.3, 0.3, v.shape) / (kv - 1) * (v > 0) * (v < 1)
    col = np.meshgrid(np.arange(ku), np.arange(kv))[0]
    V2 = np.column_stack([chord * col.ravel(), v.ravel(), np.zeros(ku * kv)])
    V = np.column_stack([radius * np.cos(t.ravel()), radius * np.sin(t.ravel()), v.ravel()])
    _, F = _grid(ku, kv, seed=seed)
    return V2, V, F


def test_arap_unrolls_a_developable_surface():
    V2, V, F = _rolled_plane()
    for init in ("tutte", "lscm"):
        UV, energies = nt.arap(V, F, init=init, iterations=300, tol=1e-12, return_energies=True)
        s = _singular_values(V, F, UV)
        assert np.abs(s - 1).max() < 1e-6, init
        assert energies[-1] < 1e-10 * energies[0]
        assert np.all(np.diff(energies) <= 1e-12 * energies[0])  # local/global descends
        # an isometry of the plane: the flat grid up to a rigid motion
        residual, scale = _similarity_residual(V2[:, :2], UV)
        assert residual < 1e-6 and abs(scale) == pytest.approx(1, abs=1e-6)


def test_arap_energy_lower_than_its_initialisation():
    V, F = nt.load_mesh("nefertiti")
    init = nt.lscm(V, F)
    UV = nt.arap(V, F, init=init)
    assert nt.arap_energy(V, F, UV) < 0.5 * nt.arap_energy(V, F, init)


def test_arap_matches_igl():
    # libigl's ARAP with per-triangle ("elements") energy and no constraints
    # reaches the same minimum from the same initial map.
    V, F = nt.load_mesh("nefertiti")
    init = nt.lscm(V, F)
    data = igl.ARAPData()
    data.energy = igl.ARAP_ENERGY_TYPE_ELEMENTS
    data.max_iter = 100
    igl.arap_precomputation(V, F, 2, np.zeros(0, dtype=np.int32), data)
    ref = igl.arap_solve(np.zeros((0, 2)), data, init)
    UV = nt.arap(V, F, init=init, iterations=100, tol=0)
    assert nt.arap_energy(V, F, UV) == pytest.approx(nt.arap_energy(V, F, ref), rel=1e-8)


def test_arap_energy_is_zero_for_rigid_motions():
    V, F = _grid()
    c, s = np.cos(0.3), np.sin(0.3)
    UV = V[:, :2] @ np.array([[c, s], [-s, c]]) + [4, -1]
    assert nt.arap_energy(V, F, UV) == pytest.approx(0, abs=1e-20)
    assert nt.arap_energy(V, F, 2 * UV) > 0.1


def test_arap_zero_iterations_returns_the_initial_map():
    V, F = _grid()
    init = 1.5 * V[:, :2]
    np.testing.assert_array_equal(nt.arap(V, F, init=init, iterations=0), init)
    # exactly, not (init - c) + c (1 ulp off on about half the rows)
    init = init + np.random.default_rng(0).uniform(-0.01, 0.01, init.shape) + [0.3, 0.7]
    np.testing.assert_array_equal(nt.arap(V, F, init=init, iterations=0), init)
    # a huge mesh and a tiny map: the map's scaling by the mesh's power of two went subnormal
    np.testing.assert_array_equal(nt.arap(V * 1e300, F, init=init * 1e-10, iterations=0), init * 1e-10)


def test_arap_rejects_bad_options():
    V, F = _grid()
    with pytest.raises(ValueError, match=r"init must be one of \{'lscm', 'tutte'\} or an \(n, 2\) array"):
        nt.arap(V, F, init="harmonic")
    with pytest.raises(ValueError, match=r"init must have one row per vertex, shape \(63, 2\)"):
        nt.arap(V, F, init=np.zeros((5, 2)))
    with pytest.raises(ValueError, match="iterations must be an integer >= 0"):
        nt.arap(V, F, iterations=-1)
    with pytest.raises(TypeError, match="iterations must be an integer"):
        nt.arap(V, F, iterations=2.5)
    with pytest.raises(ValueError, match="tol must be a finite number >= 0"):
        nt.arap(V, F, tol=-1.0)
    with pytest.raises(ValueError, match=r"UV must have one row per vertex"):
        nt.arap_energy(V, F, np.zeros((3, 2)))


@pytest.mark.parametrize("method", ["lscm", "arap"])
@pytest.mark.parametrize("scale", [1e-9, 1e-200])
def test_tiny_meshes_keep_their_default_pins(method, scale):
    """np.allclose's absolute 1e-8 took two distinct pins of a mesh of size
    1e-9 for one point; only equal rows are rejected now."""
    V, F = _grid()
    ref = getattr(nt, method)(V, F)
    UV = getattr(nt, method)(V * scale, F)
    assert np.all(np.isfinite(UV))
    np.testing.assert_allclose(UV / scale, ref, rtol=0, atol=1e-6)
    with pytest.raises(ValueError, match="the 2 rows of pin_uv are all equal"):
        nt.lscm(V, F, pins=[0, 5], pin_uv=[[1e-12, 0.0], [1e-12, 0.0]])


def test_empty_pins_message():
    V, F = _grid()
    with pytest.raises(ValueError, match="at least 2 vertices; got 0"):
        nt.lscm(V, F, pins=[], pin_uv=np.zeros((0, 2)))


def test_free_boundary_methods_name_vertices_in_no_face():
    """They blamed the pins or the connectivity (three messages for arap's
    three init options) where the harmonic path names remove_unreferenced."""
    V, F = nt.load_mesh("nefertiti")
    V2, F2 = np.vstack([[[9.0, 9, 9]], V]), F + 1  # vertex 0 in no face
    for call in (lambda: nt.lscm(V2, F2), lambda: nt.lscm(V2, F2, pins=[1, 8]),
                 lambda: nt.arap(V2, F2), lambda: nt.arap(V2, F2, init="tutte"),
                 lambda: nt.arap(V2, F2, init=V2[:, :2]),
                 lambda: nt.parameterize(V2, F2, method="lscm")):
        with pytest.raises(ValueError, match=r"in no face \(e.g. vertex 0\)"):
            call()


# --- accuracy and robustness -------------------------------------------------


def _strip(ku, kv, seed=0, jitter=0.25):
    """A planar ku x kv grid of unit cells, jittered inside, random diagonals."""
    rng = np.random.default_rng(seed)
    x, y = np.meshgrid(np.arange(ku, dtype=float), np.arange(kv, dtype=float))
    V = np.column_stack([x.ravel(), y.ravel(), np.zeros(ku * kv)])
    inner = (x.ravel() > 0) & (x.ravel() < ku - 1) & (y.ravel() > 0) & (y.ravel() < kv - 1)
    V[inner, :2] += rng.uniform(-jitter, jitter, (inner.sum(), 2))
    i, j = np.meshgrid(np.arange(ku - 1), np.arange(kv - 1))
    a = (j * ku + i).ravel()
    d = rng.random(a.size) < 0.5
    F1 = np.where(d[:, None], np.c_[a, a + 1, a + ku + 1], np.c_[a, a + 1, a + ku])
    F2 = np.where(d[:, None], np.c_[a, a + ku + 1, a + ku], np.c_[a + 1, a + ku + 1, a + ku])
    return V, np.concatenate([F1, F2])


def test_lscm_reproduces_a_long_planar_strip():
    """The normal equations square the condition number: one solve left a
    1001 x 4 strip 4e-7 of its size off the similarity (10,001 x 3: 5e-4)."""
    V, F = _strip(1001, 4)
    UV = nt.lscm(V, F)
    res, _ = _similarity_residual(V[:, :2], UV)
    assert res < 1e-10 * np.ptp(UV[:, 0])


def test_lscm_beyond_double_precision_says_so():
    # (20,001 x 2: beyond PARDISO's and SuperLU's reach, not CHOLMOD's; and
    # CHOLMOD through cvxopt may stop at a pivot that rounding made negative:
    # the next backend is tried, and says how many digits are left)
    V, F = _strip(40001, 2)
    with pytest.raises(ValueError, match="numerically singular.*long and thin"):
        nt.lscm(V, F)


@pytest.mark.parametrize("offset", [1e6, 1e8])
def test_lscm_and_arap_far_from_the_origin(offset):
    """The translation was solved with the shape: pins at 1e6 cost a map
    5e-3 across 3.4e-5 of its size (a thousand ulps of the offset)."""
    V, F = _grid(9, 7, seed=3)
    V = V * 2.5e-3 + [0, 0, 1e-3] * np.sin(7 * V[:, [0]])
    pins = np.array([0, 62])
    pin_uv = np.array([[0.0, 0.0], [5e-3, 0.0]])
    ref = nt.lscm(V, F, pins=pins, pin_uv=pin_uv)
    far = nt.lscm(V, F, pins=pins, pin_uv=pin_uv + offset)
    np.testing.assert_array_equal(far[pins], pin_uv + offset)
    assert np.abs(far - offset - ref).max() <= 8 * np.spacing(offset)
    ref = nt.arap(V, F, init=ref, iterations=3)
    far = nt.arap(V, F, init=ref + offset, iterations=3)
    assert far[0].tolist() == (ref[0] + offset).tolist()
    assert np.abs(far - offset - nt.arap(V, F, init=ref, iterations=3)).max() <= 8 * np.spacing(offset)


def _sliver_mesh():
    """A curved 12 x 12 grid whose middle face is split into three at a point
    1.1e-12 of its longest edge from it: an interior face of twice its area
    1.1e-12 of that edge squared, cotangents of 4.5e11 (check_mesh passes it)."""
    k = 12
    x, y = np.meshgrid(np.linspace(0, 1, k), np.linspace(0, 1, k))
    V = np.c_[x.ravel(), y.ravel(), 0.2 * np.sin(3 * x.ravel()) * np.cos(2 * y.ravel())]
    i, j = np.meshgrid(np.arange(k - 1), np.arange(k - 1))
    q = (j * k + i).ravel()
    F = np.concatenate([np.c_[q, q + 1, q + k + 1], np.c_[q, q + k + 1, q + k]])
    f = np.argmin(np.linalg.norm(V[F].mean(1)[:, :2] - 0.5, axis=1))
    a, b, c = F[f]
    ab = V[b] - V[a]
    up = np.cross(np.cross(ab, V[c] - V[a]), ab)
    m = (V[a] + V[b]) / 2 + up / np.linalg.norm(up) * 1.1e-12 * np.linalg.norm(ab)
    V = np.vstack([V, m])
    F = np.vstack([np.delete(F, f, axis=0), [[a, b, len(V) - 1], [b, c, len(V) - 1], [c, a, len(V) - 1]]])
    return V, F


def test_a_valid_sliver_is_not_called_singular():
    """A pivot ratio of 4e-14 was reported as "numerically singular; is the
    mesh connected...?"."""
    V, F = _sliver_mesh()
    assert not nt.check_mesh(V, F).problems
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", nt.IllConditionedWarning)  # it is ill-conditioned
        UV = nt.lscm(V, F)
        assert nt.distortion(V, F, UV).flipped.sum() == 0
        UV = nt.arap(V, F, iterations=5)
    assert nt.distortion(V, F, UV).flipped.sum() == 0


def _jacobian_energy(V, F, UV):
    """The ARAP energy as sum_t 2 A_t sum_i (sigma_i - 1)^2, the signed singular
    values of each face's Jacobian (from np.linalg.svd), with no cotangent."""
    from nt_toolbox.freeboundary import _local_frames

    X, area = _local_frames(V, F)
    dX = np.stack([X[:, 1] - X[:, 0], X[:, 2] - X[:, 0]], axis=2)
    P = UV[F]
    J = np.stack([P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]], axis=2) @ np.linalg.inv(dX)
    sigma = np.linalg.svd(J, compute_uv=False)
    sigma[:, 1] *= np.sign(np.linalg.det(J))
    return float(np.sum(2 * area * np.sum((sigma - 1) ** 2, axis=1)))


def test_arap_energies_keep_their_digits_on_a_sliver():
    """The cotangent sum of arap_energy cancels there (terms of 4e8, an
    energy of 1e-4); the iteration's per-face closed form does not."""
    V, F = _sliver_mesh()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", nt.IllConditionedWarning)
        for k in (0, 1, 5):
            UV, E = nt.arap(V, F, iterations=k, tol=0, return_energies=True)
            assert E[-1] == pytest.approx(_jacobian_energy(V, F, UV), rel=1e-12), k


def test_default_pins_on_an_annulus():
    """The default pins called boundary_loop: "the mesh is not a disk"."""
    t = np.linspace(0, 2 * np.pi, 25)[:-1]
    r = np.array([1.0, 1.5, 2.0])
    V = np.column_stack([np.outer(r, np.cos(t)).ravel(), np.outer(r, np.sin(t)).ravel(), np.zeros(72)])
    i, j = np.meshgrid(np.arange(24), np.arange(2))
    a, b = (j * 24 + i).ravel(), (j * 24 + (i + 1) % 24).ravel()
    F = np.concatenate([np.c_[a, b + 24, b], np.c_[a, a + 24, b + 24]])  # counter-clockwise
    assert len(nt.boundary_loops(F)) == 2
    UV = nt.lscm(V, F)
    pins = np.flatnonzero(np.all(UV == [0, 0], axis=1))
    res, _ = _similarity_residual(V[:, :2], UV)
    assert res < 1e-12 and len(pins) == 1 and np.isclose(np.linalg.norm(V[pins[0]]), 2.0)
    assert nt.distortion(V, F, nt.arap(V, F, iterations=3)).flipped.sum() == 0
    with pytest.raises(ValueError, match="not a disk"):
        nt.arap(V, F, init="tutte")


def test_arap_argument_types_and_overflow():
    V, F = _grid(5, 4)
    for bad in ("1e-3", None):
        with pytest.raises(TypeError, match="tol must be a number"):
            nt.arap(V, F, tol=bad)
    # beyond the float range: inf, as documented, without numpy's overflow warning
    assert nt.arap_energy(V * 1e160, F, V[:, :2] * 1e160 * [1, -1]) == np.inf


def test_lscm_refines_until_the_corrections_stop_shrinking():
    """Three steps stopped an unjittered 10,001 x 3 strip at 2.7e-7 of its
    size (with a warning blaming faces of zero area); it converges by 30x a
    step, to 2e-12 in eight."""
    V, F = _strip(10001, 3, jitter=0.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error", nt.IllConditionedWarning)
        UV = nt.lscm(V, F)
    res, _ = _similarity_residual(V[:, :2], UV)
    assert res < 1e-10 * np.ptp(UV[:, 0])


# -- documented promises found by a mutation audit (were test_promises_more.py) --

def test_arap_keeps_vertex_0_where_the_initial_map_put_it():
    # arap's docstring: "Vertex 0 keeps its initial position"
    from _meshes import grid_disk

    V, F = grid_disk(5, z=lambda x, y: 0.3 * np.sin(3 * x))
    init = 2.0 * V[:, :2] + [10.0, -3.0]
    UV = nt.arap(V, F, init=init, iterations=5)
    assert not np.allclose(UV, init)
    np.testing.assert_array_equal(UV[0], init[0])


def test_arap_stops_at_the_documented_relative_decrease():
    # arap's tol: "stop when the energy decreases by less than tol times its
    # value"; no test looks at where it stops (tol ignored)
    from _meshes import grid_disk

    V, F = grid_disk(6, z=lambda x, y: 0.4 * (x - 0.5) ** 2 + 0.3 * y**2)
    for tol in (1e-1, 1e-3, 1e-6):
        _, E = nt.arap(V, F, init="tutte", iterations=500, tol=tol, return_energies=True)
        drops = [(a - b) / a for a, b in zip(E[:-1], E[1:])]
        assert len(E) < 501, tol
        assert drops[-1] <= tol and all(d > tol for d in drops[:-1]), (tol, drops)


def _grid_with_a_hole(k=12, jitter=0.2, seed=0):
    """A planar k x k grid of the unit square, jittered, without the faces of
    its middle cells: a connected mesh with two boundary loops."""
    V, F = grid_mesh(k, jitter=jitter, seed=seed)
    centre = V[F].mean(axis=1)[:, :2]
    keep = np.abs(centre - 0.5).max(axis=1) > 0.2
    F = F[keep]
    used = np.unique(F)
    remap = np.full(len(V), -1)
    remap[used] = np.arange(len(used))
    return V[used], remap[F]


def test_free_boundary_methods_on_a_grid_with_a_hole():
    """LSCM needs no single loop: a planar mesh with a hole is reproduced up
    to a similarity, without flips; ARAP keeps it flip-free and isometric;
    parameterize takes both methods on it."""
    V, F = _grid_with_a_hole()
    assert len(nt.boundary_loops(F)) == 2 and nt.euler_characteristic(F) == 0
    UV = nt.lscm(V, F)
    res, _ = _similarity_residual(V[:, :2], UV)
    assert res < 1e-10 * np.ptp(UV[:, 0])
    assert nt.distortion(V, F, UV).flipped.sum() == 0
    UV = nt.arap(V, F, iterations=10)
    assert nt.distortion(V, F, UV).flipped.sum() == 0
    assert nt.arap_energy(V, F, UV) < 1e-16  # a planar mesh: a rigid motion of itself
    for method in ("lscm", "arap"):
        UV, info = nt.parameterize(V, F, method=method, return_info=True)
        assert nt.distortion(V, F, UV).flipped.sum() == 0


def test_lscm_matches_igl_with_holes():
    """The pig (7 holes) with the default pins: libigl's LSCM with the same pins."""
    V, F = nt.load_mesh("pig")
    assert len(nt.boundary_loops(F)) > 1
    UV = nt.lscm(V, F)
    pins = np.flatnonzero(np.all(UV == [0, 0], axis=1))[:1]
    far = np.flatnonzero((UV[:, 1] == 0) & (UV[:, 0] > 0))
    pins = np.r_[pins, far[:1]]
    ref, _ = igl.lscm(V, F, pins, UV[pins])
    np.testing.assert_allclose(UV, ref, rtol=0, atol=1e-8 * np.ptp(UV))


def test_free_boundary_methods_refuse_closed_and_disconnected_meshes():
    V, F = _grid_with_a_hole()
    G = tetrahedron()
    T = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    for method in ("lscm", "arap"):
        with pytest.raises(ValueError, match="closed surface"):
            nt.parameterize(T, G, method=method)
        with pytest.raises(ValueError, match="closed surface"):
            getattr(nt, method)(T, G)
    V2 = np.vstack([V, V + [2.0, 0, 0]])
    F2 = np.vstack([F, F + len(V)])
    for f in (nt.lscm, nt.arap):
        with pytest.raises(ValueError, match="2 connected pieces"):
            f(V2, F2)
    with pytest.raises(ValueError, match="2 connected pieces"):
        nt.parameterize(V2, F2, method="lscm")
    with pytest.raises(ValueError, match="must be a disk"):  # the fixed-boundary methods
        nt.parameterize(V, F, method="harmonic")


def test_lscm_hessian_is_the_normal_matrix_of_the_energy():
    """Q = [[L, 0], [0, L]] / 2 - 2 M, from the cotangent Laplacian and the
    boundary's signed-area form, equals A^T A (||A x||^2 the LSCM energy),
    on a disk and on a mesh with holes."""
    from nt_toolbox.freeboundary import _lscm_hessian, _lscm_matrix

    for V, F in (nt.load_mesh("nefertiti"), _grid_with_a_hole()):
        A = _lscm_matrix(V, F)
        Q = _lscm_hessian(V, F)
        N = (A.T @ A).toarray()
        assert np.abs(Q.toarray() - N).max() <= 1e-12 * np.abs(N).max()
    # the area form alone: x^T M x is the signed area of the image
    V, F = _grid_with_a_hole()
    UV = V[:, :2] @ np.array([[2.0, 0.3], [-0.1, 1.5]])
    L = nt.laplacian(nt.cotangent_weights(V, F))
    x = np.r_[UV[:, 0], UV[:, 1]]
    M = (sp.block_diag([L, L]) * 0.5 - _lscm_hessian(V, F)) / 2
    P = UV[F]
    area = 0.5 * np.sum((P[:, 1, 0] - P[:, 0, 0]) * (P[:, 2, 1] - P[:, 0, 1])
                        - (P[:, 2, 0] - P[:, 0, 0]) * (P[:, 1, 1] - P[:, 0, 1]))
    assert x @ (M @ x) == pytest.approx(area, rel=1e-12)


def test_lscm_weights_equal_their_plain_reference():
    """The kernel of _lscm_weights (corners gathered coordinate by
    coordinate) gives the weights of the face frames' plain formulas
    (_lscm_weights_reference) to rounding, on a curved mesh and on a jittered
    grid, and refuses a face of zero area as _local_frames does."""
    from nt_toolbox.freeboundary import _lscm_weights, _lscm_weights_reference

    for V, F in (nt.load_mesh("nefertiti"), _grid(), _grid_with_a_hole()):
        w, ref = _lscm_weights(V, F), _lscm_weights_reference(V, F)
        assert w.shape == (len(F), 3) and w.dtype == complex
        assert np.abs(w - ref).max() <= 1e-14 * np.abs(ref).max()
        # a translation costs no energy: each face's weights (its edges) sum to 0
        np.testing.assert_allclose(w.sum(axis=1), 0, atol=1e-14 * np.abs(ref).max())
    V, F = _grid()
    V = V.copy()
    V[F[5, 2]] = V[F[5, 0]] / 2 + V[F[5, 1]] / 2  # face 5 flat
    with pytest.raises(ValueError, match="faces of zero area"):
        _lscm_weights(V, F)


def test_complex_hermitian_is_the_lscm_hessian():
    """H = A^H A of the complex (m, n) matrix of the energy |A z|^2 has for
    real form [[Re H, -Im H], [Im H, Re H]] libigl's lscm_hessian
    [[L, 0], [0, L]] / 2 - 2 M (Desbrun et al. 2002, eq. 7), on a disk and
    on a mesh with holes; its pinned columns give b = -A_p z_p."""
    from nt_toolbox._backends import _real_form
    from nt_toolbox.freeboundary import _lscm_hessian, _lscm_system, _lscm_weights

    for V, F in (nt.load_mesh("nefertiti"), _grid_with_a_hole()):
        n = len(V)
        w = _lscm_weights(V, F)
        A, b, free = _lscm_system(w, F, n, np.zeros(0, dtype=np.int64), np.zeros(0))
        assert A.shape == (len(F), n) and free.tolist() == list(range(n)) and not b.any()
        H = sp.csr_array((A.conj().T @ A).tocsr())
        H.sort_indices()
        Q = _lscm_hessian(V, F).toarray()
        assert np.abs(_real_form(H).toarray() - Q).max() <= 1e-12 * np.abs(Q).max()
        # with pins: the free columns, and the pinned ones moved to b; also
        # with faces of one, two and three pinned corners (rows of 2, 1, 0)
        rng = np.random.default_rng(3)
        for pins in (np.array([3, 40]), np.unique(np.r_[F[0], F[1, :2], F[9, :1]])):
            z_pins = rng.standard_normal(len(pins)) + 1j * rng.standard_normal(len(pins))
            Af, bf, freef = _lscm_system(w, F, n, pins, z_pins)
            z = np.zeros(n, dtype=complex)
            z[pins] = z_pins
            np.testing.assert_array_equal(freef, np.setdiff1d(np.arange(n), pins))
            np.testing.assert_array_equal(np.diff(Af.indptr), (~np.isin(F, pins)).sum(axis=1))
            np.testing.assert_allclose(Af.toarray(), A.toarray()[:, freef], rtol=0, atol=0)
            np.testing.assert_allclose(bf, -(A @ z), rtol=0, atol=1e-15 * np.abs(A.data).max())


@pytest.mark.parametrize("geometric", [False, True])
@pytest.mark.parametrize("given", [False, True])
def test_lscm_solves_one_complex_system_equal_to_the_real_reference(given, geometric,
                                                                    monkeypatch):
    """lscm factors one complex Hermitian block of the n - k free vertices
    (not the real one of 2 (n - k)), and its map is the plain real path's
    (_lscm_reference: libigl's lscm_hessian, spsolve) to rounding, with two
    pins and with three, in the backend's own order (these small meshes) and
    in the geometric one (_GEOMETRIC_MIN lowered to 0)."""
    from nt_toolbox import _backends, freeboundary
    from nt_toolbox.freeboundary import _farthest_boundary_pair, _lscm_reference

    if geometric:
        monkeypatch.setattr(freeboundary, "_GEOMETRIC_MIN", 0)
    blocks = []
    factor = _backends.factor
    def recorded(A, solver, **kw):
        blocks.append((A.shape, A.dtype, kw["order"] is not None))
        return factor(A, solver, **kw)

    monkeypatch.setattr(_backends, "factor", recorded)
    for V, F in (nt.load_mesh("nefertiti"), _grid_with_a_hole()):
        if given:
            pins = np.array([3, 120 % len(V), 250 % len(V)])
            pin_uv = np.array([[0.0, 0], [1, 0.2], [0.3, 1]])
        else:
            pins, d = _farthest_boundary_pair(V, F)
            pin_uv = np.array([[0.0, 0.0], [d, 0.0]])
        blocks.clear()
        UV = nt.lscm(V, F, pins=pins, pin_uv=pin_uv)
        k = len(V) - len(pins)
        assert blocks == [((k, k), np.complex128, geometric)]
        ref = _lscm_reference(V, F, pins, pin_uv)
        scale = np.ptp(pin_uv, axis=0).max()
        assert np.abs(UV - ref).max() <= 1e-11 * scale
        np.testing.assert_array_equal(UV[pins], pin_uv)


def test_closest_rotations_match_the_svd():
    """The closed form (S_00 + S_11, S_10 - S_01) normalised against the
    rotation of the SVD with its sign fixed (the polar decomposition)."""
    from nt_toolbox.freeboundary import _best_rotations

    rng = np.random.default_rng(4)
    cot, DX, DU = rng.standard_normal((500, 3)), rng.standard_normal((500, 3, 2)), rng.standard_normal((500, 3, 2))
    S = np.einsum("mk,mki,mkj->mij", cot, DU, DX)
    U, _, Vt = np.linalg.svd(S)
    D = np.ones((500, 2))
    D[:, 1] = np.sign(np.linalg.det(U @ Vt))
    R = (U * D[:, None, :]) @ Vt
    c, s = _best_rotations(cot, DX, DU)
    np.testing.assert_allclose(np.stack([np.stack([c, -s], 1), np.stack([s, c], 1)], 1), R, atol=1e-12)
    c0, s0 = _best_rotations(np.zeros((1, 3)), DX[:1], DU[:1])  # S = 0: the identity
    assert (c0[0], s0[0]) == (1.0, 0.0)


def _curved_map():
    """A curved disk and a map of it with flipped faces (LSCM plus noise)."""
    from _meshes import grid_disk

    V, F = grid_disk(9, z=lambda x, y: 0.4 * (x - 0.5) ** 2 - 0.3 * y**2 + 0.2 * x * y)
    UV = nt.lscm(V, F) + np.random.default_rng(5).normal(0, 0.05, (len(V), 2))
    assert nt.distortion(V, F, UV).flipped.sum() > 0
    return V, F, UV


def test_arap_local_step_matches_the_cotangent_formulas():
    """The closed-form rotations and energy of _LocalGlobal against the
    cross-covariance of Liu et al. (_best_rotations) and the cotangent sum
    (_energy), on a map with flipped faces; its right-hand side H rho
    against the cotangent sum of b (one global step of _arap_step_reference)."""
    from nt_toolbox.freeboundary import (
        _arap_step_reference, _best_rotations, _edge_data, _energy, _LocalGlobal)

    V, F, UV = _curved_map()
    cot, DX = _edge_data(V, F)
    DU = UV[F[:, [1, 2, 0]]] - UV[F[:, [2, 0, 1]]]
    c, s = _best_rotations(cot, DX, DU)
    step = _LocalGlobal(F, DX, len(V))
    rho, E = step.local(UV[:, 0] + 1j * UV[:, 1])
    np.testing.assert_allclose(rho, c + 1j * s, rtol=0, atol=1e-13)
    assert E == pytest.approx(_energy(cot, DX, DU, (c, s)), rel=1e-13)
    # H rho is the b of L UV' = b: the global step from UV, vertex 0 kept
    L = nt.laplacian(nt.cotangent_weights(V, F))
    ref = _arap_step_reference(V, F, UV)
    b = step.rhs(rho)
    Lu = L @ (ref[:, 0] + 1j * ref[:, 1])
    np.testing.assert_allclose(b[1:], Lu[1:], rtol=0, atol=1e-12 * np.abs(b).max())


def test_arap_iterations_are_the_plain_local_global_steps():
    """nt.arap's iterates against _arap_step_reference's (the plain
    formulas, spsolve), and its energies against arap_energy of them."""
    from nt_toolbox.freeboundary import _arap_step_reference

    V, F, init = _curved_map()
    UV = init
    for k in range(1, 4):
        UV = _arap_step_reference(V, F, UV)
        ours, E = nt.arap(V, F, init=init, iterations=k, tol=0, return_energies=True)
        np.testing.assert_allclose(ours, UV, rtol=0, atol=1e-12 * np.ptp(UV))
        assert E[-1] == pytest.approx(nt.arap_energy(V, F, ours), rel=1e-12)
    assert E[0] == pytest.approx(nt.arap_energy(V, F, init), rel=1e-12)
