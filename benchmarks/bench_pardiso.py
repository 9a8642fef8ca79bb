"""PARDISO re-solve cost: the package's direct call of MKL against pypardiso's public API.

The tour's slider re-solves the harmonic map for each new boundary placement
with the factorization kept. This times one re-solve (two columns, the two
coordinates) at ``nefertiti-dense`` subdivided ``--level`` times (2: 72k
vertices) through

``ctypes``     ``nt_toolbox._backends._Pardiso.solve`` (phase 33 only, the
               1-based index arrays made once at factorization);
``pypardiso``  ``PyPardisoSolver.solve(A, b)`` on the same upper triangle,
               factored once beforehand (it hashes and compares ``A`` and
               converts its index arrays on every call), with the two
               columns at once and one at a time;

in one process, and prints the medians and their ratio. Needs pypardiso.

Usage::

    NT_TOOLBOX_DATA=/path/to/meshes python benchmarks/bench_pardiso.py --level 2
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


def median_seconds(f, repeat):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        f()
        times.append(time.perf_counter() - start)
    return float(np.median(times))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--level", type=int, default=2, help="subdivisions of nefertiti-dense")
    ap.add_argument("--repeat", type=int, default=30)
    args = ap.parse_args()
    if _backends.module("pardiso") is None:
        sys.exit("pypardiso is not installed")
    V, F = mesh(args.level)
    B = nt.boundary_loop(F)
    L = nt.laplacian(nt.cotangent_weights(V, F)).tocsr()
    free = np.setdiff1d(np.arange(len(V)), B)
    A = L[free][:, free].tocsr()
    A.sort_indices()
    b = np.random.default_rng(0).standard_normal((A.shape[0], 2))
    ours = _backends._factor_pardiso(A, True)
    U = _backends._upper(A)
    theirs = _backends._pardiso_solver(2)
    theirs.set_iparm(8, 0)  # the same settings: no refinement steps
    theirs.factorize(U)
    assert np.abs(ours.solve(b) - theirs.solve(U, b)).max() < 1e-8 * np.abs(b).max()
    t_ours = median_seconds(lambda: ours.solve(b), args.repeat)
    t_both = median_seconds(lambda: theirs.solve(U, b), args.repeat)
    t_cols = median_seconds(lambda: [theirs.solve(U, np.ascontiguousarray(b[:, c]))
                                     for c in range(2)], args.repeat)
    print(f"{len(V):,} vertices ({A.shape[0]:,} free), one re-solve of 2 columns, median of "
          f"{args.repeat}, load {os.getloadavg()[0]:.1f}:")
    print(f"  ctypes (nt_toolbox)          {1e3 * t_ours:8.1f} ms")
    print(f"  pypardiso, 2 columns at once {1e3 * t_both:8.1f} ms   {t_both / t_ours:5.1f}x")
    print(f"  pypardiso, one at a time     {1e3 * t_cols:8.1f} ms   {t_cols / t_ours:5.1f}x")


if __name__ == "__main__":
    main()
