"""CHOLMOD called directly (``nt_toolbox._cholmod``) against the same CHOLMOD
through ``cvxopt.cholmod`` (the baseline), in one process, in turns.

Rows, on ``nefertiti-dense`` refined ``--levels`` times (4.5k to 288k
vertices), each the best of ``--repeat`` calls:

``harmonic``  the README's ``harmonic_map(laplacian(cotangent_weights(V, F)), B, Z)``;
``lscm``      ``nt.lscm(V, F)``;
``arap``      ``nt.arap(V, F, init=U, iterations=20, tol=0)`` (up to 72k);
``threads``   four ``HarmonicSolver(L, B).solve(Z)`` one after the other, then
              in two threads of two each (up to 72k): the direct calls
              release the GIL, cvxopt.cholmod holds it.

Each row prints both times, their ratio (baseline over direct) and the
largest difference between the two maps. ``--memory`` runs the README's call
at 1.15M vertices in fresh processes, one per path, with and without ``V``,
and prints each one's peak resident memory.

Usage::

    NT_TOOLBOX_DATA=/path/to/meshes python benchmarks/bench_cholmod_direct.py
    python benchmarks/bench_cholmod_direct.py --levels 0 1 --repeat 21
    python benchmarks/bench_cholmod_direct.py --memory
"""

import argparse
import os
import resource
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, HERE)

import nt_toolbox as nt  # noqa: E402
from nt_toolbox import _cholmod  # noqa: E402
from bench_harmonic import mesh  # noqa: E402
from bench_vs_libigl import best_alternating  # noqa: E402

LIBRARY = _cholmod.library


def through(direct, f):
    """``f`` with CHOLMOD called directly, or through cvxopt.cholmod (the
    backend's path when the library fails its checks)."""
    def run():
        _cholmod.library = LIBRARY if direct else (lambda: None)
        try:
            return f()
        finally:
            _cholmod.library = LIBRARY
    return run


def compare(name, f, repeat):
    (t_module, a), (t_direct, b) = best_alternating(through(False, f), through(True, f),
                                                    repeat=repeat)
    diff = float(np.abs(np.asarray(a) - np.asarray(b)).max())
    print(f"  {name:9s} cvxopt.cholmod {1e3 * t_module:9.2f} ms  direct {1e3 * t_direct:9.2f} ms"
          f"  {t_module / t_direct:.3f}x  (maps {diff:.1e} apart)", flush=True)


def threads_row(L, B, Z):
    """Four solvers serially, then in two threads of two, on each path."""
    import threading

    def job():
        return nt.HarmonicSolver(L, B).solve(Z)

    for direct in (False, True):
        def serial():
            for _ in range(4):
                job()

        def two_threads():
            ts = [threading.Thread(target=lambda: (job(), job())) for _ in range(2)]
            for t in ts:
                t.start()
            for t in ts:
                t.join()

        (t_serial, _), (t_threads, _) = best_alternating(through(direct, serial),
                                                         through(direct, two_threads), repeat=3)
        print(f"  threads   {'direct' if direct else 'cvxopt.cholmod':14s} 4 solvers {1e3 * t_serial:8.1f} ms,"
              f" in 2 threads {1e3 * t_threads:8.1f} ms: {t_serial / t_threads:.2f}x", flush=True)


def memory_child(direct, with_v):
    if not direct:
        _cholmod.library = lambda: None
    V, F = mesh(4)
    B = nt.boundary_loop(F)
    Z = nt.map_to_circle(V, B, spacing="arclength")
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    start = time.perf_counter()
    nt.harmonic_map(nt.laplacian(nt.cotangent_weights(V, F)), B, Z, **({"V": V} if with_v else {}))
    seconds = time.perf_counter() - start
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"  {'direct' if direct else 'cvxopt.cholmod':14s} {'with V' if with_v else 'no V':6s}"
          f" {seconds:6.2f} s, peak {peak:,.0f} MB ({before:,.0f} MB before the call)", flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--levels", type=int, nargs="+", default=[0, 1, 2, 3])
    parser.add_argument("--repeat", type=int, default=11)
    parser.add_argument("--memory", action="store_true",
                        help="the README's call at 1.15M in fresh processes, peak memory")
    parser.add_argument("--child", nargs=2, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        return memory_child(args.child[0] == "direct", args.child[1] == "V")
    if LIBRARY() is None:
        sys.exit("CHOLMOD cannot be called directly here (cvxopt missing, or its checks failed)")
    if args.memory:
        print("1,152,065 vertices, the README's harmonic call, fresh processes:")
        for with_v in ("V", "noV"):
            for path in ("module", "direct"):
                subprocess.run([sys.executable, __file__, "--child", path, with_v], check=True)
        return
    for level in args.levels:
        V, F = mesh(level)
        B = nt.boundary_loop(F)
        Z = nt.map_to_circle(V, B, spacing="arclength")
        repeat = args.repeat if level < 2 else max(3, args.repeat // (2 * (level - 1)))
        print(f"{len(V):,} vertices (best of {repeat}, in turns):")
        compare("harmonic", lambda: nt.harmonic_map(nt.laplacian(nt.cotangent_weights(V, F)), B, Z),
                repeat)
        compare("lscm", lambda: nt.lscm(V, F), repeat)
        if level <= 2:
            U = nt.lscm(V, F)
            compare("arap", lambda: nt.arap(V, F, init=U, iterations=20, tol=0),
                    max(3, repeat // 3))
            threads_row(nt.laplacian(nt.cotangent_weights(V, F)), B, Z)


if __name__ == "__main__":
    main()
