"""The benchmark script runs and checks what it times (no timing here).

benchmarks/bench_harmonic.py on the smallest mesh, a few methods, each in
its own subprocess as in the real runs: every method must finish, and every
package pipeline must agree with igl.harmonic with the boundary rows exact.
"""

import json
import os
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(os.path.dirname(HERE), "benchmarks", "bench_harmonic.py")


@pytest.mark.slow
def test_benchmark_smoke(tmp_path, nefertiti):
    out = tmp_path / "results.json"
    cmd = [sys.executable, SCRIPT, "--levels", "0", "--solvers", "auto", "superlu",
           "--bare", "fastest", "--dense-max", "0", "--no-render", "--no-assembly",
           "--slider-level", "0",
           "--json", str(out), "--plot", str(tmp_path / "scaling.png")]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300,
                          env={**os.environ, "MPLBACKEND": "Agg"})
    assert proc.returncode == 0, proc.stderr[-2000:]
    report = json.loads(out.read_text())
    results = {r["method"]: r for r in report["results"]}
    assert {"libigl", "nt:auto", "nt:superlu"} <= set(results)
    assert any(m.startswith("bare:") for m in results)
    for name, r in results.items():
        assert "error" not in r, (name, r.get("error"))
        assert r["time"] > 0 and r["peak_mb"] > 0
        if name.startswith("nt:"):
            assert r["err_vs_igl"] < 1e-8 and r["boundary_exact"], name
    for row in report["slider"]:
        assert row["same_as_fresh"] < 1e-8 and row["moved"] > 0
    assert (tmp_path / "scaling.png").stat().st_size > 0
    assert "| n | m | method |" in proc.stdout


def _vs_libigl():
    sys.path.insert(0, os.path.join(os.path.dirname(HERE), "benchmarks"))
    try:
        import bench_vs_libigl
    finally:
        sys.path.pop(0)
    return bench_vs_libigl


def test_backend_alone_solves_the_interior_block(nefertiti):
    # bench_vs_libigl's bound on the harmonic map's ratio times the backend
    # on the Dirichlet block itself: what it solves must be that block.
    import numpy as np

    import nt_toolbox as nt
    from nt_toolbox import _backends

    V, F = nefertiti
    B = nt.boundary_loop(F)
    L = nt.laplacian(nt.cotangent_weights(V, F))
    run, solver = _vs_libigl().backend_alone(L, B)
    assert solver == next(s for s in _backends.auto_candidates(len(V) - len(B), True)
                          if _backends.module(s) is not None)
    X = run()  # the three columns in one solve, as the harmonic map makes it
    I = np.setdiff1d(np.arange(len(V)), B)
    rhs = np.random.default_rng(0).standard_normal((len(I), 3))
    assert X.shape == (len(I), 3)
    assert np.allclose(L.toarray()[np.ix_(I, I)] @ X, rhs, rtol=0, atol=1e-10)


def test_vs_libigl_markdown_states_the_bound():
    report = {"date": "2026-12-25", "machine": "x86_64", "load": 1.0, "solvers": ["cvxopt"],
              "rows": [{"vertices": 4565, "harmonic": {"igl": 0.009, "nt": 0.010, "diff": 0.0,
                                                       "backend": "cvxopt",
                                                       "backend_alone": 0.006}}]}
    text = _vs_libigl().markdown(report)
    assert "| 4,565 | 0.009 s | 0.010 s | 0.90x |" in text
    assert "4,565: cvxopt 6.0 ms + 4.0 ms, 1.50x" in text
    assert "page faults" not in text  # (a report of before they were counted)
    report["rows"][0]["harmonic"]["faults"] = {"igl": 12, "nt": 3456, "backend_alone": 0}
    assert "harmonic map 4,565: 3,456 and 12." in _vs_libigl().markdown(report)


def _bench(name):
    sys.path.insert(0, os.path.join(os.path.dirname(HERE), "benchmarks"))
    try:
        return __import__(name)
    finally:
        sys.path.pop(0)


def test_page_faults_are_counted_per_call():
    # what bench_page_faults.py and bench_vs_libigl.py report: the pages a
    # call touches for the first time (80 MB of fresh ones, 4 kB or 2 MB
    # pages: at least 40 faults)
    import numpy as np

    bench = _bench("bench_vs_libigl")
    if bench.minor_faults() is None:
        pytest.skip("getrusage counts no page faults here")
    faults = []
    bench.best_alternating(lambda: np.ones(10_000_000), lambda: None, repeat=3, faults=faults)
    assert faults[0] >= 40 and faults[1] < 40


def test_bench_page_faults_row(nefertiti):
    pytest.importorskip("igl")
    bench = _bench("bench_page_faults")
    V, F = nefertiti
    r = bench.row(V, F, repeat=2, footprint=True)
    assert r["vertices"] == len(V) and r["diff"] < 1e-10
    for name in bench.CALLS:
        assert 0 < r[name]["best"] <= r[name]["median"] and r[name]["faults"] >= 0
    if bench.malloc_trim() is not None:  # glibc
        assert set(r["footprint"]) == {"libigl", "ours"}
    lines = bench.report_lines(r)
    assert lines[0].startswith(f"{len(V):,} vertices: libigl ") and "after ours" in lines[1]


def test_bench_harmonic_runs_the_readme_call_without_v(nefertiti, monkeypatch):
    # --no-v: the nt: methods as the README calls harmonic_map, the backend's own order
    import numpy as np

    import nt_toolbox as nt

    sys.path.insert(0, os.path.join(os.path.dirname(HERE), "benchmarks"))
    try:
        import bench_harmonic
    finally:
        sys.path.pop(0)
    given = []
    solver = nt.HarmonicSolver
    monkeypatch.setattr(bench_harmonic.nt, "HarmonicSolver",
                        lambda *a, V=None, **kw: given.append(V) or solver(*a, V=V, **kw))
    V, F = nefertiti
    _, (UV, *_) = bench_harmonic.run_nt(V, F, "superlu")
    _, (UV2, *_) = bench_harmonic.run_nt(V, F, "superlu", positions=False)
    assert given[0] is V and given[1] is None
    np.testing.assert_allclose(UV2, UV, rtol=0, atol=1e-10)


def test_bench_cholmod_direct_compares_the_two_paths():
    # its baseline must really be cvxopt.cholmod, its other run the direct
    # calls, and the library put back after either
    pytest.importorskip("cvxopt")
    from nt_toolbox import _backends, _cholmod

    sys.path.insert(0, os.path.join(os.path.dirname(HERE), "benchmarks"))
    try:
        import bench_cholmod_direct as bench
    finally:
        sys.path.pop(0)
    import scipy.sparse as sp

    A = sp.csr_array(sp.diags_array([2.0] * 5) - sp.eye_array(5, k=1) - sp.eye_array(5, k=-1))
    kinds = [bench.through(direct, lambda: type(_backends.factor(A, "cvxopt", spd=True)))()
             for direct in (False, True)]
    assert kinds == [_backends._CvxoptCholesky, _cholmod.Cholesky]
    assert _cholmod.library is bench.LIBRARY and _cholmod.library() is not None


def test_bench_weights_compares_the_same_matrix(nefertiti):
    # its baseline is the former construction, which must give the same matrix
    pytest.importorskip("igl")
    bench = _bench("bench_weights")
    V, F = nefertiti
    r = bench.row(V, F, pairs=2)
    assert r["same"] and r["vertices"] == len(V)
    assert 0 < r["ours"]["best"] and 0 < r["both ways"]["best"] and 0 <= r["ours_faster"] <= 1


def test_bench_cholmod_phases_gives_amd_its_own_order(nefertiti):
    # the row "order given" is AMD's share of CHOLMOD's time only if
    # cvxopt.amd computes the order CHOLMOD computes inside (the same count
    # of stored values)
    pytest.importorskip("igl")
    pytest.importorskip("cvxopt")
    from nt_toolbox import _cholmod

    if _cholmod.library() is None:
        pytest.skip("CHOLMOD cannot be called directly here")
    bench = _bench("bench_cholmod_phases")
    V, F = nefertiti
    r = bench.row(V, F, repeat=1)
    assert r["same_order"] and r["diff"] < 1e-10 and r["joined_diff"] < 1e-12
    assert r["vertices"] == len(V) and 0 < r["unknowns"] < len(V)
    assert all(t > 0 for t in r["seconds"].values())
