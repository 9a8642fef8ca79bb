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
