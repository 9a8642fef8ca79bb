"""Where nt.arap's time goes: its steps timed one by one, and its backends.

On ``nefertiti-dense`` refined ``--level`` times (bench_harmonic's ``mesh``:
0 to 2 for 4.5k to 72k vertices), 20 iterations from the LSCM map, the steps
of ``freeboundary._arap`` in its order (argument checks, edge vectors,
Laplacian, factorization and probe, the local steps, the right-hand sides,
the solves), each summed over a run, best and median of ``--repeat`` runs.
With ``--solvers``: the whole ``nt.arap`` with each direct backend in turn
(``solver="auto"``'s candidates replaced by that one), alternately.

Usage::

    NT_TOOLBOX_DATA=/path/to/meshes python benchmarks/bench_arap_steps.py --level 2 --repeat 7
    python benchmarks/bench_arap_steps.py --level 2 --repeat 8 --solvers pardiso superlu
"""

import argparse
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, HERE)

import nt_toolbox as nt  # noqa: E402
from bench_harmonic import mesh  # noqa: E402
from nt_toolbox import _backends  # noqa: E402
from nt_toolbox import freeboundary as fb  # noqa: E402
from nt_toolbox._conditioning import probe_error  # noqa: E402
from nt_toolbox._geometry import to_unit  # noqa: E402
from nt_toolbox.operators import _cotangent_weights, _laplacian  # noqa: E402

ITERATIONS = 20


def steps(V, F, init):
    """One run of _arap's steps (tol = 0), the seconds of each."""
    times = {}
    clock = [time.perf_counter()]

    def tick(name):
        now = time.perf_counter()
        times[name] = times.get(name, 0.0) + now - clock[0]
        clock[0] = now

    n = len(V)
    fb._arap_arguments(V, F, init=init, iterations=ITERATIONS, tol=0)
    tick("argument checks")
    Vs, ev = to_unit(V, F)
    DX = fb._edge_vectors(Vs, F)
    tick("edge vectors")
    L = _laplacian(_cotangent_weights(Vs, F))
    tick("Laplacian")
    L = L[1:, 1:]
    solve = fb._factor_spd(L, Vs[1:])
    probe_error(L, solve)  # as _arap
    tick("factorization and probe")
    UV = np.ldexp(init, -ev)
    UV = UV - UV[0]
    step = fb._LocalGlobal(F, DX, n)
    uv = UV.view(np.complex128)[:, 0]
    tick("operators")
    rho, _ = step.local(uv)
    tick("local steps and energies")
    for _ in range(ITERATIONS):
        b = step.rhs(rho)[1:].view(np.float64).reshape(-1, 2)
        tick("right-hand sides")
        UV[1:] = solve(b)
        tick("solves")
        rho, _ = step.local(uv)
        tick("local steps and energies")
    return times


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--level", type=int, default=2)
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--solvers", nargs="*", default=[], choices=["pardiso", "cholmod", "superlu"])
    args = ap.parse_args()
    V, F = mesh(args.level)
    init = nt.lscm(V, F)
    print(f"{len(V):,} vertices, {ITERATIONS} iterations, load {os.getloadavg()[0]:.1f}")
    runs = [steps(V, F, init) for _ in range(args.repeat)]
    print("| step | best | median |\n|---|---:|---:|")
    for name in runs[0]:
        t = [r[name] for r in runs]
        print(f"| {name} | {min(t):.3f} s | {np.median(t):.3f} s |")
    missing = [s for s in args.solvers if _backends.module(s) is None]
    if missing:
        print(f"not installed, left out: {', '.join(missing)}")
    args.solvers = [s for s in args.solvers if s not in missing]
    if args.solvers:
        auto = _backends.auto_candidates
        times = {s: [] for s in args.solvers}
        for _ in range(args.repeat):
            for s in args.solvers:
                _backends.auto_candidates = lambda n, spd, ordered=False, s=s: (s,)
                start = time.perf_counter()
                nt.arap(V, F, init=init, iterations=ITERATIONS, tol=0)
                times[s].append(time.perf_counter() - start)
        _backends.auto_candidates = auto
        for s, t in times.items():
            print(f"nt.arap with {s}: best {min(t):.3f} s, median {np.median(t):.3f} s")
    print(f"load at the end {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
