"""Tests of nt_toolbox.atlas: charts that are disks, no folds, no overlaps,
texture coordinates in the unit square, the stretch against nt.distortion."""

import os
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.distance import pdist

import nt_toolbox as nt
from nt_toolbox.atlas import (_Surface, _arap, _face_adjacency, _flatten, _flatten_all, _is_disk, _lscm_solve,
                              _member, _near, _one_path, _pack, _pack_grid, _raster, _segment_crossings,
                              _stretch_terms)

from _meshes import double_torus, grid_disk
from _meshes import tetrahedron as _tetrahedron_faces


def tetrahedron():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    return V, _tetrahedron_faces()


@pytest.fixture
def torus_mesh():
    """The torus dataset (genus 1, 12,800 vertices), from NT_TOOLBOX_DATA."""
    path = Path(os.environ.get("NT_TOOLBOX_DATA", "")) / "torus.off"
    if not path.is_file():
        pytest.skip("torus.off is not in NT_TOOLBOX_DATA")
    return nt.read_mesh(path)


def uv_sphere(k=12):
    """A closed genus-0 surface: latitude-longitude sphere with two poles."""
    th = np.linspace(0, np.pi, k + 1)[1:-1]
    ph = np.linspace(0, 2 * np.pi, 2 * k, endpoint=False)
    T, P = np.meshgrid(th, ph, indexing="ij")
    V = np.column_stack([np.sin(T).ravel() * np.cos(P).ravel(), np.sin(T).ravel() * np.sin(P).ravel(),
                         np.cos(T).ravel()])
    V = np.vstack([[0, 0, 1], V, [0, 0, -1]])
    r, c = len(th), len(ph)
    idx = 1 + np.arange(r * c).reshape(r, c)
    F = [[0, idx[0, j], idx[0, (j + 1) % c]] for j in range(c)]
    for i in range(r - 1):
        for j in range(c):
            a, b = idx[i, j], idx[i, (j + 1) % c]
            d, e = idx[i + 1, j], idx[i + 1, (j + 1) % c]
            F += [[a, d, e], [a, e, b]]
    F += [[len(V) - 1, idx[-1, (j + 1) % c], idx[-1, j]] for j in range(c)]
    return V, np.array(F)


def check_atlas(V, F, A):
    """The facts every atlas must satisfy, checked independently of the
    construction."""
    m = len(F)
    assert A.FUV.shape == (m, 3) and A.chart.shape == (m,)
    assert A.UV.shape[1] == 2 and A.UV.min() >= 0 and A.UV.max() <= 1
    np.testing.assert_array_equal(A.vertex[A.FUV], F)  # the same faces, cut at the seams
    assert A.chart.min() == 0 and A.chart.max() == A.charts - 1
    # each chart is one disk of the cut mesh, its texture coordinates its own
    for c in range(A.charts):
        Fc = A.FUV[A.chart == c]
        assert _is_disk(Fc[_areas(V, F)[A.chart == c] > 0]) or len(Fc) == 1
    owners = np.full(len(A.UV), -1)
    owners[A.FUV.ravel()] = np.repeat(A.chart, 3)
    assert np.all(owners[A.FUV] == A.chart[:, None])
    # no folds: every face of non-zero 3D area is counter-clockwise in UV
    P = A.UV[A.FUV]
    e1, e2 = P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]
    a = (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]) / 2
    nonzero = _areas(V, F) > 0
    assert np.all(a[nonzero] > 0) and np.all(a[~nonzero] == 0)
    assert A.folds == 0 and A.overlaps == 0
    # no overlaps: no pixel centre of a fine raster strictly inside two faces
    assert _raster_overlaps(A.UV, A.FUV[nonzero], 1024) == 0
    # the summary's stretch is nt.distortion's L2 stretch on the cut mesh
    d = nt.distortion(V[A.vertex], A.FUV[nonzero], A.UV)
    assert A.stretch == pytest.approx(d.summary()["stretch_l2_mesh"], rel=1e-9)
    side = max(np.ptp(A.UV[:, 0]), np.ptp(A.UV[:, 1]))
    assert A.packing_efficiency == pytest.approx(a[nonzero].sum() / side**2, rel=1e-12)


def _areas(V, F):
    P = V[F]
    two = np.linalg.norm(np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]), axis=1)
    longest = np.max([np.sum((P[:, i] - P[:, (i + 1) % 3]) ** 2, axis=1) for i in range(3)], axis=0)
    return np.where(two <= 1e-12 * longest, 0.0, two / 2)


def _raster_overlaps(UV, F, size):
    """Pixel centres of a ``size`` x ``size`` grid strictly inside more than
    one triangle (barycentric coordinates all > 1e-9)."""
    count = np.zeros(size * size, dtype=np.int64)
    P = UV[F] * size - 0.5  # pixel (i, j) has its centre at (j, i)
    lo = np.floor(P.min(axis=1)).astype(int).clip(0, size - 1)
    hi = np.ceil(P.max(axis=1)).astype(int).clip(0, size - 1)
    for f in range(len(F)):
        xs, ys = np.meshgrid(np.arange(lo[f, 0], hi[f, 0] + 1), np.arange(lo[f, 1], hi[f, 1] + 1))
        x, y = xs.ravel().astype(float), ys.ravel().astype(float)
        (x0, y0), (x1, y1), (x2, y2) = P[f]
        det = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
        b1 = ((x - x0) * (y2 - y0) - (x2 - x0) * (y - y0)) / det
        b2 = ((x1 - x0) * (y - y0) - (x - x0) * (y1 - y0)) / det
        inside = (b1 > 1e-9) & (b2 > 1e-9) & (1 - b1 - b2 > 1e-9)
        count[ys.ravel()[inside] * size + xs.ravel()[inside]] += 1
    return int(np.count_nonzero(count > 1))


def test_tetrahedron():
    V, F = tetrahedron()
    A = nt.atlas(V, F)
    check_atlas(V, F, A)
    assert A.charts >= 1 and A.summary()["charts"] == A.charts


def test_disk_is_one_chart():
    """A planar disk flattens isometrically in one chart: stretch 1."""
    from conftest import grid_mesh

    V, F = grid_mesh(8, jitter=0.2)
    A = nt.atlas(V, F)
    check_atlas(V, F, A)
    assert A.charts == 1
    assert A.stretch == pytest.approx(1.0, abs=1e-9)


def test_closed_sphere():
    V, F = uv_sphere()
    A = nt.atlas(V, F)
    check_atlas(V, F, A)
    assert 2 <= A.charts <= 8
    assert A.stretch < 1.1


def test_the_strictest_max_stretch():
    """max_stretch=1 admits only isometric charts: the sphere is cut down to
    charts that flatten exactly (single triangles at worst), and the atlas
    is still made: the splits end, each triangle being its own chart's map."""
    V, F = uv_sphere()
    A = nt.atlas(V, F, max_stretch=1.0)
    check_atlas(V, F, A)
    assert A.stretch == pytest.approx(1.0, abs=1e-6) and A.charts > 8


def test_genus_two_and_a_second_component():
    """A closed genus-2 surface and a tetrahedron beside it: each piece gets
    its own charts."""
    V1, F1 = double_torus()
    assert nt.euler_characteristic(F1) == -2 and not nt.boundary_loops(F1)
    V2, F2 = tetrahedron()
    V = np.vstack([V1, V2 + [5.0, 0, 0]])
    F = np.vstack([F1, F2 + len(V1)])
    A = nt.atlas(V, F)
    check_atlas(V, F, A)
    tet = np.unique(A.chart[len(F1):])
    assert not np.isin(tet, A.chart[: len(F1)]).any()


def test_zero_area_faces_keep_zero_area():
    """Faces with collinear or repeated corners are not folds: their UV
    area is exactly zero, and the other faces are mapped as before."""
    from conftest import grid_mesh

    V, F = grid_mesh(6)
    # a vertex in the middle of edge (0, 1) and a sliver face along it;
    # and a face that repeats a vertex
    V = np.vstack([V, (V[0] + V[1]) / 2])
    k = len(V) - 1
    F = np.vstack([F, [[0, k, 1], [2, 2, 3]]])
    A = nt.atlas(V, F)
    check_atlas(V, F, A)
    assert A.chart.shape == (len(F),)


def test_torus_dataset(torus_mesh):
    V, F = torus_mesh
    A = nt.atlas(V, F)
    check_atlas(V, F, A)
    assert A.stretch < 1.05


def test_non_manifold_edge_is_refused():
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1]])
    F = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])
    with pytest.raises(ValueError, match="manifold"):
        nt.atlas(V, F)


@pytest.mark.parametrize(
    "kwargs, error, match",
    [
        ({"resolution": 0}, ValueError, "resolution must be a positive"),
        ({"resolution": 2.5}, TypeError, "resolution must be an integer"),
        ({"padding": -1}, ValueError, "padding must be"),
        ({"max_angle": 0}, ValueError, "max_angle must be"),
        ({"max_stretch": 0.5}, ValueError, "max_stretch must be"),
        ({"merge_cost": "a"}, TypeError, "merge_cost must be a number"),
        ({"arap_iterations": -1}, ValueError, "arap_iterations must be an integer >= 0"),
        ({"arap_iterations": 1.0}, TypeError, "arap_iterations must be an integer"),
    ],
)
def test_bad_options(kwargs, error, match):
    V, F = tetrahedron()
    with pytest.raises(error, match=match):
        nt.atlas(V, F, **kwargs)


def test_padding_is_kept_between_charts():
    """Charts at least ``padding`` texels apart (the closest points of two
    charts' boundaries), and at least half of it from the square's edges."""
    V, F = uv_sphere()
    A = nt.atlas(V, F, resolution=256, padding=4)
    assert A.charts >= 2
    texel = A.UV * 256
    assert texel.min() >= 2 - 1e-9 and texel.max() <= 254 + 1e-9
    for c in range(A.charts):
        Pc = texel[np.unique(A.FUV[A.chart == c])]
        Po = texel[np.unique(A.FUV[A.chart != c])]
        # the vertices of two charts are at least the padding apart in the
        # max norm (the packing dilates each chart by a square)
        d = np.abs(Pc[:, None] - Po[None]).max(axis=2)
        assert d.min() >= 4 - 1e-9


def test_segment_crossings_against_brute_force():
    rng = np.random.default_rng(1)
    P = rng.random((60, 2))
    S = rng.integers(0, 60, (80, 2))
    S = S[S[:, 0] != S[:, 1]]
    got = {tuple(p) for p in _segment_crossings(P, S).tolist()}
    want = set()
    for i in range(len(S)):
        for j in range(i + 1, len(S)):
            if set(S[i]) & set(S[j]):
                continue
            a, b, c, d = P[S[i, 0]], P[S[i, 1]], P[S[j, 0]], P[S[j, 1]]

            def o(p, q, r):
                return np.sign((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]))

            if o(c, d, a) * o(c, d, b) <= 0 and o(a, b, c) * o(a, b, d) <= 0:
                want.add((i, j))
    assert got == want and want


def test_near_keeps_every_segment_that_meets_a_moving_one():
    """The segments _glue tests for crossings: every one that crosses or
    touches a moving segment (here one only touches it, at the corner of
    the moving segments' box), and not one far away."""
    rng = np.random.default_rng(3)
    P = np.vstack([rng.random((60, 2)), [[2, 2], [3, 3], [3, 3], [3, 4], [10, 10], [11, 11]]])
    S = rng.integers(0, 60, (80, 2))
    S = np.vstack([S[S[:, 0] != S[:, 1]], [[60, 61], [62, 63], [64, 65]]])
    moving = rng.random(len(S)) < 0.2
    moving[-3:] = [True, False, False]
    near = _near(P, S, moving)
    crossing = _segment_crossings(P, S)
    meets = crossing[moving[crossing].any(axis=1)]
    assert [len(S) - 3, len(S) - 2] in meets.tolist() and len(meets) > 1
    assert near[meets].all() and near[moving].all()
    assert not near[-1]
    assert not _near(P, S, np.zeros(len(S), dtype=bool)).any()


def test_member_is_isin():
    rng = np.random.default_rng(5)
    keys = rng.integers(-50, 50, 60)
    x = np.concatenate([rng.integers(-70, 70, 200), [keys.max(), keys.min(), 10**9, -10**9]])
    np.testing.assert_array_equal(_member(x, keys), np.isin(x, keys))
    assert not _member(x, keys[:0]).any()


def test_stretch_terms_of_an_isometry_and_a_scaling():
    """Sander's L2 stretch is 1 for an isometry, 1/s for a scaling by s."""
    V = np.array([[0.0, 0, 0], [1, 0, 0], [0.3, 0.8, 0]])
    F = np.array([[0, 1, 2]])
    A, a, AL2 = _stretch_terms(V, V[:, :2], F)
    assert AL2[0] / A[0] == pytest.approx(1.0)
    A, a, AL2 = _stretch_terms(V, 2 * V[:, :2], F)
    assert np.sqrt(AL2[0] / A[0]) == pytest.approx(0.5)


def _bumpy_disk():
    return grid_disk(9, z=lambda x, y: 0.4 * np.sin(2 * x) * y)


def test_chart_lscm_is_lscm():
    """The charts' LSCM, assembled from per-face weights computed once, is
    nt.lscm's map with the same pins: two, or many at perturbed places."""
    V, F = _bumpy_disk()
    S = _Surface(V, F, _face_adjacency(F))
    pins = np.array([0, 80])
    pin_uv = np.array([[0.0, 0.0], [np.linalg.norm(V[0] - V[80]), 0.0]])
    np.testing.assert_allclose(_lscm_solve(S.w, F, len(V), pins, pin_uv),
                               nt.lscm(V, F, pins=pins, pin_uv=pin_uv), rtol=0, atol=1e-12)
    pins = nt.boundary_loop(F)[::3]
    pin_uv = nt.lscm(V, F)[pins] + 0.01 * np.random.default_rng(0).standard_normal((len(pins), 2))
    np.testing.assert_allclose(_lscm_solve(S.w, F, len(V), pins, pin_uv),
                               nt.lscm(V, F, pins=pins, pin_uv=pin_uv), rtol=0, atol=1e-12)


def test_charts_flattened_together_as_each_alone():
    """Several charts solved as one block-diagonal system give each chart
    the map it has alone: the same vertices, map and stretch terms, and
    the same verdict (a strict max_stretch fails the most curved strip)."""
    V, F = _bumpy_disk()
    S = _Surface(V, F, _face_adjacency(F))
    x = V[F].mean(axis=1)[:, 0]
    parts = [np.flatnonzero(x < 0.3), np.flatnonzero((x >= 0.3) & (x < 0.7)), np.flatnonzero(x >= 0.7)]
    for max_stretch in (1.1, 1.000001):  # (the strips stretch 1 + 3e-6, 3e-7 and 7e-9)
        together = _flatten_all(S, parts, max_stretch=max_stretch)
        alone = [_flatten(S, part, max_stretch=max_stretch) for part in parts]
        assert [ch is None for ch, _ in together] == [ch is None for ch, _ in alone]
        for (a, ta), (b, tb) in zip(together, alone):
            for t, u in zip(ta, tb):
                np.testing.assert_allclose(t, u, rtol=1e-9)
            if a is not None:
                np.testing.assert_array_equal(a.verts, b.verts)
                np.testing.assert_allclose(a.UV, b.UV, rtol=0, atol=1e-12)
                assert {tuple(e) for e in a.boundary.tolist()} == {tuple(e) for e in b.boundary.tolist()}
    assert sum(ch is None for ch, _ in together) == 1


def test_chart_arap_is_arap():
    """The charts' ARAP iterations are nt.arap's from the same map, and
    their energy does not increase."""
    V, F = _bumpy_disk()
    S = _Surface(V, F, _face_adjacency(F))
    UV = nt.lscm(V, F)
    iterates = _arap(S.cot, S.DX, F, UV, iterations=5, tol=0)
    assert len(iterates) == 4  # after 1, 2, 4 and 5 steps
    np.testing.assert_allclose(iterates[-1], nt.arap(V, F, init=UV, iterations=5, tol=0), rtol=0, atol=1e-12)
    energies = [nt.arap_energy(V, F, U) for U in [UV] + iterates]
    assert all(b <= a * (1 + 1e-12) for a, b in zip(energies, energies[1:]))


def test_two_disks_meeting_along_one_path_make_a_disk():
    """The merge's test on two charts' shared vertices and edges agrees
    with the union's own topology: a U-shaped strip of cells and a block
    inside it (one path of contact), or across its two arms (two paths: an
    annulus)."""
    k = 6  # 5 x 5 cells
    V, F = grid_disk(k)
    n_cells = (k - 1) ** 2

    def faces(cells):
        pos = np.array([r * (k - 1) + c for r, c in cells])
        return np.concatenate([pos, pos + n_cells])

    U = [(r, 0) for r in range(5)] + [(0, c) for c in (1, 2, 3)] + [(r, 4) for r in range(5)]
    inside = [(1, c) for c in (1, 2, 3)]
    across = [(4, c) for c in (1, 2, 3)]
    for block, disk in ((inside, True), (across, False)):
        a, b = faces(U), faces(block)
        assert _is_disk(F[a]) and _is_disk(F[b])
        ea = {tuple(sorted(e)) for f in F[a] for e in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0]))}
        eb = {tuple(sorted(e)) for f in F[b] for e in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0]))}
        contact = len(ea & eb)
        assert _is_disk(F[np.concatenate([a, b])]) == disk
        assert _one_path(np.unique(F[a]), np.unique(F[b]), contact) == disk


def test_raster_is_exact_and_conservative():
    """The cells a chart dilated by d meets, from its boundary: every point
    of the dilated chart is in a marked cell, and every marked cell is
    within d (max norm) of the chart, up to the sampling's step. The chart
    is a star-shaped polygon, some vertices on cell lines and centre
    lines, some edges along them."""
    rng = np.random.default_rng(3)
    t = np.sort(rng.random(23)) * 2 * np.pi
    P = np.column_stack([np.cos(t), np.sin(t)]) * rng.uniform(1, 6, (23, 1)) + 6
    P[:4] = [[9.0, 6.5], [9.5, 7.5], [9.5, 8.0], [8.5, 8.0]]
    P = np.vstack([[6.0, 6.0], P])
    B = np.column_stack([np.arange(1, 24), np.roll(np.arange(1, 24), -1)])
    T = np.column_stack([np.zeros(23, dtype=int), B])  # a fan from the centre
    for d in (0.0, 0.6, 1.3):
        M = _raster(P, B, d)
        Q = P - P.min(axis=0) + d
        # dense samples of the triangles, moved by every offset of [-d, d]^2
        b = rng.dirichlet(np.ones(3), 3000)
        X = np.concatenate([b @ Q[f] for f in T] + [Q])
        off = np.stack(np.meshgrid(np.linspace(-d, d, 9), np.linspace(-d, d, 9)), -1).reshape(-1, 2)
        Y = (X[:, None] + off[None]).reshape(-1, 2)
        cells = np.floor(Y).astype(int)
        assert M[cells[:, 1], cells[:, 0]].all()
        # each marked cell's nearest sample of the chart is within d + the sampling's step
        rows, cols = np.nonzero(M)
        centre = np.column_stack([cols, rows]) + 0.5
        gap = np.array([np.abs(X - c).max(axis=1).min() for c in centre]) - 0.5
        assert gap.max() <= d + 0.1



def test_raster_marks_the_cells_along_a_vertical_edge():
    """A boundary edge with dx = 0 (the minimum-area rotation puts hull
    edges on the box, so vertical edges are common) spans its own two
    heights: a thin chart between two centre lines is marked all along."""
    P = np.array([[0.3, 0.0], [0.5, 0.0], [0.5, 6.0], [0.3, 6.0]])
    B = np.array([[0, 1], [1, 2], [2, 3], [3, 0]])
    M = _raster(P, B, 0.0)
    assert M.shape == (7, 1) and M.all()

def _write_off(path, V, F):
    nt.write_mesh(path, V, F)
    return str(path)


def test_cli_makes_an_atlas_of_a_closed_mesh_and_says_so(tmp_path):
    import io

    from nt_toolbox.cli import main

    V, F = uv_sphere(8)
    mesh = _write_off(tmp_path / "ball.off", V, F)
    err = io.StringIO()
    assert main([mesh, "-o", str(tmp_path / "out"), "--texture", "checkerboard"], stderr=err) == 0
    lines = err.getvalue().splitlines()
    said = [line for line in lines if "not a disk" in line]
    assert said == ["nt-param: the mesh is not a disk (genus 0, 0 boundary loops): making a texture atlas"]
    V2, F2, UV, FUV = nt.read_mesh(tmp_path / "out" / "ball.obj", return_uv=True, per_corner=True)
    np.testing.assert_array_equal(F2, F)
    np.testing.assert_allclose(V2, V, rtol=0, atol=1e-15)
    assert UV.min() >= 0 and UV.max() <= 1 and len(UV) > len(V)  # seams
    import json

    report = json.loads((tmp_path / "out" / "ball_distortion.json").read_text())
    assert report["atlas"]["folds"] == 0 and report["atlas"]["charts"] >= 2


def test_cli_atlas_option_on_a_disk(tmp_path):
    import io

    from conftest import grid_mesh
    from nt_toolbox.cli import main

    V, F = grid_mesh(5)
    mesh = _write_off(tmp_path / "sq.off", V, F)
    err = io.StringIO()
    assert main([mesh, "-o", str(tmp_path / "out"), "--atlas"], stderr=err) == 0
    assert "nt-param: making a texture atlas (--atlas)" in err.getvalue().splitlines()
    err = io.StringIO()
    assert main([mesh, "-o", str(tmp_path / "out2"), "--atlas", "--geometry-image", "8"], stderr=err) == 2
    assert "--geometry-image needs one map of a disk" in err.getvalue()
    assert not (tmp_path / "out2").exists()


def test_the_benchmark_measures_an_atlas_as_the_atlas_does():
    """benchmarks/bench_atlas.py measures xatlas and nt.atlas by one
    function; on nt.atlas's output it must give the atlas's own summary."""
    import importlib.util

    path = Path(__file__).resolve().parent.parent / "benchmarks" / "bench_atlas.py"
    spec = importlib.util.spec_from_file_location("bench_atlas", path)
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    V, F = uv_sphere(8)
    A = nt.atlas(V, F)
    r = bench.measure(V, F, A.UV, A.FUV, A.charts)
    assert r["charts"] == A.charts and r["folds"] == A.folds == 0 and r["overlaps"] == A.overlaps == 0
    assert r["stretch"] == pytest.approx(A.stretch, rel=1e-12)
    assert r["packing"] == pytest.approx(A.packing_efficiency, rel=1e-12)
    # a chart mirrored as a whole is not folded; one face turned against its chart is
    UV = A.UV.copy()
    UV[:, 0] = 1 - UV[:, 0]
    assert bench.measure(V, F, UV, A.FUV, A.charts)["folds"] == 0
    Vs = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    Fs = np.array([[0, 1, 2], [0, 2, 3]])
    folded = np.array([[0.0, 0], [1, 0], [1, 1], [0.8, 0.2]])  # vertex 3 across edge (0, 2)
    assert bench.measure(Vs, Fs, Vs[:, :2], Fs, 1)["folds"] == 0
    assert bench.measure(Vs, Fs, folded, Fs, 1)["folds"] == 1


def _star(rng, k, radius, center=(0.0, 0.0)):
    """A star-shaped polygon of ``k`` vertices, counter-clockwise, and its
    edges."""
    t = np.sort(rng.random(k)) * 2 * np.pi
    P = np.column_stack([np.cos(t), np.sin(t)]) * rng.uniform(0.3, 1.0, (k, 1)) * radius + center
    return P, np.column_stack([np.arange(k), np.roll(np.arange(k), -1)])


def _point_segment_distances(X, A, B):
    """Euclidean distance of each point ``X`` (p, 2) to each segment ``[A, B]``
    (s, 2): a (p, s) array."""
    AB = B - A
    t = np.einsum("psk,sk->ps", X[:, None] - A[None], AB) / np.einsum("sk,sk->s", AB, AB)
    foot = A[None] + np.clip(t, 0, 1)[..., None] * AB[None]
    return np.linalg.norm(X[:, None] - foot, axis=2)


def _packing_charts():
    """Charts to pack: star-shaped polygons of several sizes, concave, and
    long thin triangles (which pack loosely)."""
    rng = np.random.default_rng(7)
    shapes, boundaries = [], []
    for radius in (5.0, 4.0, 3.0, 3.0, 2.0, 1.5, 1.0, 1.0, 0.7, 0.5):
        P, B = _star(rng, 17, radius)
        shapes.append(P)
        boundaries.append(B)
    for length in (6.0, 4.0, 2.5):
        shapes.append(np.array([[0.0, 0.0], [length, 0.0], [length / 2, 0.4]]))
        boundaries.append(np.array([[0, 1], [1, 2], [2, 0]]))
    return shapes, boundaries


def _check_packing(out, boundaries, W, padding):
    """Every chart within ``padding / 2`` of the square's edges, no two
    charts crossing, and any two at least ``padding`` apart: the least
    distance between the boundaries of two charts that do not cross is
    that of an endpoint of one segment to a segment of the other."""
    P = np.concatenate(out)
    assert P.min() >= padding / 2 - 1e-9 and P.max() <= W - padding / 2 + 1e-9
    start = np.cumsum([0] + [len(Q) for Q in out])
    S = np.concatenate([B + s for B, s in zip(boundaries, start)])
    owner = np.repeat(np.arange(len(out)), [len(B) for B in boundaries])
    I = _segment_crossings(P, S)
    assert np.all(owner[I[:, 0]] == owner[I[:, 1]])  # (a chart's own consecutive edges share endpoints)
    for i in range(len(out)):
        for j in range(len(out)):
            if i != j:
                Bj = boundaries[j]
                d = _point_segment_distances(out[i], out[j][Bj[:, 0]], out[j][Bj[:, 1]])
                assert d.min() >= padding - 1e-9


def test_pack_keeps_charts_apart_and_in_the_square():
    shapes, boundaries = _packing_charts()
    for W, padding in ((512, 3.0), (1024, 2.0), (300, 0.0)):
        out = _pack(shapes, boundaries, W, padding)
        assert len(out) == len(shapes)
        _check_packing(out, boundaries, W, padding)
        # each chart is its shape moved, turned and scaled by one factor for all
        scale = [np.linalg.norm(Q[1] - Q[0]) / np.linalg.norm(P[1] - P[0]) for P, Q in zip(shapes, out)]
        np.testing.assert_allclose(scale, scale[0], rtol=1e-9)
        for P, Q in zip(shapes, out):
            np.testing.assert_allclose(pdist(Q), pdist(P) * scale[0], rtol=1e-9)
        # the layout fills the square along one side: no scale left unused
        assert max(np.ptp(np.concatenate(out), axis=0)) == pytest.approx(W - padding, rel=1e-12)


def test_pack_scales_a_tall_packing_down_and_keeps_the_padding(monkeypatch):
    """A packing taller than the square is scaled down to it: its charts,
    packed ``(1 + slack)`` times the padding apart, stay ``padding`` apart
    while the factor is at least ``1 / (1 + slack)``."""
    atlas_module = sys.modules["nt_toolbox.atlas"]
    heights = []

    def recorded(cells, G, rows):
        h, place = _pack_grid(cells, G, rows)
        heights.append((h, G))
        return h, place

    monkeypatch.setattr(atlas_module, "_pack_grid", recorded)
    shapes, boundaries = _packing_charts()
    out = _pack(shapes, boundaries, 512, 3.0, attempts=1, slack=1.0)
    assert len(heights) == 1 and heights[0][0] > heights[0][1]  # taller than the square
    _check_packing(out, boundaries, 512, 3.0)


def test_pack_gives_none_when_nothing_fits():
    shapes, boundaries = _packing_charts()
    assert _pack(shapes, boundaries, 64, 70.0) is None


def _bottom_left(cells, G, rows):
    """:func:`_pack_grid` by brute force: each chart, largest box first, in
    the turn that ends lowest at its lowest (then leftmost) free place."""
    taken = np.zeros((rows, G), dtype=bool)
    top, place = 0, [None] * len(cells)
    for i in sorted(range(len(cells)), key=lambda i: -cells[i][0].size):
        best = None
        for r in sorted(range(len(cells[i])), key=lambda r: cells[i][r].shape[0]):
            M = cells[i][r]
            h, w = M.shape
            if best is not None and h >= best[0]:
                break
            free = [(y, x) for y in range(min(top, rows - h) + 1) for x in range(G - w + 1)
                    if not np.any(taken[y:y + h, x:x + w] & M)]
            if free and (best is None or free[0][0] + h < best[0]):
                best = (free[0][0] + h, r, free[0][1], free[0][0])
        if best is None:
            return np.inf, None
        end, r, x, y = best
        M = cells[i][r]
        taken[y:y + M.shape[0], x:x + M.shape[1]] |= M
        top = max(top, end)
        place[i] = (r, x, y)
    return top, place


def test_pack_grid_is_bottom_left():
    """The FFT correlations (a half turn's from its turn's spectrum) find
    the places of the brute-force bottom-left packing."""
    from nt_toolbox.atlas import _quarter_turns

    rng = np.random.default_rng(11)
    cells = []
    for size in (9, 8, 7, 6, 6, 5, 4, 4, 3, 3, 2, 2):
        M = rng.random((size, size + 3)) < 0.6
        M[0, :], M[:, 0] = True, True  # an L-shaped frame: the box is its own, the chart hollow
        cells.append(_quarter_turns(M) + _quarter_turns(M[:, ::-1][:size - 1 or 1]))
    for G, rows in ((24, 48), (20, 40), (16, 20)):
        h, place = _pack_grid(cells, G, rows)
        assert (h, place) == _bottom_left(cells, G, rows)
    assert _pack_grid(cells, 16, 20)[1] is None  # (16 columns, 20 rows: too few)
