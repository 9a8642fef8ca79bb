"""Where the harmonic map's CHOLMOD time goes, what an order that cost
nothing would leave (the bound at the small sizes of issue 19), and what
solving the probe's column with the map's saves.

On ``nefertiti-dense`` refined ``--levels`` times, the interior block of the
README's Laplacian (split before the clock, as the harmonic map splits it),
factored by CHOLMOD called directly (``nt_toolbox._cholmod.Cholesky``, what
``solver="auto"`` takes with requirements.txt). Each the best of
``--repeat`` calls, all taken in turns:

``libigl``       ``igl.harmonic(V, F, b, bc, 1)``;
``ours``         the README's ``harmonic_map(laplacian(cotangent_weights(V, F)), B, Z)``;
``AMD inside``   CHOLMOD's analysis (AMD, then the symbolic factorization) and
                 numeric factorization, as the harmonic map calls them;
``AMD alone``    AMD's order of the same block (``cvxopt.amd.order``, the AMD
                 that CHOLMOD links);
``order given``  CHOLMOD's analysis and factorization given AMD's order, computed
                 before the clock: what they cost once the order is free;
``geometric``    the package's geometric nested-dissection order of the free
                 vertices from ``V`` (``solve._interior_order``, what
                 ``harmonic_map(..., V=V, ordering="geometric")`` computes), and
                 CHOLMOD given it;
``solve``        one solve of the two columns of ``Z`` with the factor;
``probe apart``  the probe's column solved on its own, then the two of ``Z``
                 (what ``HarmonicSolver`` does: it probes at the factorization);
``probe joined`` the three in one solve (what ``harmonic_map`` does);
``ours, probe apart``  ``HarmonicSolver(laplacian(cotangent_weights(V, F)), B).solve(Z)``,
                 the README's call with its probe apart.

The last column, ``libigl / (ours - AMD)``, is libigl's time over ours less
AMD's share (``AMD inside - order given``): the ratio the README's call would
reach if an order as good as AMD's cost nothing. Stored values are the
factor's (``Cholesky.entries``, its supernodes' zeros included).

Usage::

    NT_TOOLBOX_DATA=/path/to/meshes python benchmarks/bench_cholmod_phases.py
    python benchmarks/bench_cholmod_phases.py --levels 0 1 --repeat 41
"""

import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, HERE)

import nt_toolbox as nt  # noqa: E402
from nt_toolbox import _backends, _cholmod  # noqa: E402
from nt_toolbox.solve import _interior_order, _split_lower  # noqa: E402
from bench_harmonic import mesh  # noqa: E402
from bench_vs_libigl import best_alternating  # noqa: E402


def row(V, F, repeat):
    """The times (s) of the module docstring's calls on one mesh, best of
    ``repeat`` in turns, the factors' stored values, whether AMD's order
    given is CHOLMOD's own, and the factor's distance to the harmonic map."""
    import cvxopt.amd
    import igl

    B = nt.boundary_loop(F)
    Z = nt.map_to_circle(V, B, spacing="arclength")
    L = nt.laplacian(nt.cotangent_weights(V, F))
    free = np.ones(L.shape[0], dtype=bool)
    free[B] = False
    lower, L_IB = _split_lower(L, free, B)
    k = len(lower[2]) - 1
    columns = _cholmod.compressed_columns(*lower, k)
    M = _backends._cvxopt_sparse(*columns, k)  # for cvxopt.amd, built before the clock
    amd = np.asarray(cvxopt.amd.order(M), dtype=np.int64).ravel()
    geometric = _interior_order(L, V, free)
    rhs = -(L_IB @ Z)
    probe = np.random.default_rng(0).standard_normal((k, 1))
    joined = np.asfortranarray(np.hstack([rhs, probe]))
    factor = _cholmod.Cholesky(*columns, k)
    calls = {
        "libigl": lambda: igl.harmonic(V, F, B.astype(np.int64), Z, 1),
        "ours": lambda: nt.harmonic_map(nt.laplacian(nt.cotangent_weights(V, F)), B, Z),
        "AMD inside": lambda: _cholmod.Cholesky(*columns, k),
        "AMD alone": lambda: cvxopt.amd.order(M),
        "order given": lambda: _cholmod.Cholesky(*columns, k, amd),
        "geometric order": lambda: _interior_order(L, V, free),
        "geometric given": lambda: _cholmod.Cholesky(*columns, k, geometric),
        "solve": lambda: factor(rhs),
        "probe apart": lambda: (factor(probe), factor(rhs)),
        "probe joined": lambda: factor(joined),
        "ours, probe apart": lambda: nt.HarmonicSolver(
            nt.laplacian(nt.cotangent_weights(V, F)), B).solve(Z),
    }
    results = best_alternating(*calls.values(), repeat=repeat)
    seconds = {name: t for name, (t, _) in zip(calls, results)}
    out = dict(zip(calls, (result for _, result in results)))
    entries = {name: out[name].entries for name in ("AMD inside", "order given", "geometric given")}
    return {"vertices": len(V), "unknowns": k, "seconds": seconds, "entries": entries,
            # the row "order given" is AMD's share only if it is AMD's own
            # order: the same count of stored values, supernodes' zeros included
            "same_order": entries["AMD inside"] == entries["order given"],
            "diff": float(np.abs(factor(rhs) - nt.harmonic_map(L, B, Z)[free]).max()),
            # the columns of Z solved with the probe's or without: the same numbers
            "joined_diff": float(np.abs(factor(joined)[:, :2] - factor(rhs)).max())}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--levels", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--repeat", type=int, default=21)
    args = parser.parse_args()
    if _cholmod.library() is None:
        sys.exit("CHOLMOD cannot be called directly here (cvxopt missing, or another release)")
    ms = 1e3
    print("times in ms, best of", args.repeat, "in turns")
    print(f"{'vertices':>9} {'unknowns':>8} {'libigl':>7} {'ours':>7} {'AMD inside':>10} "
          f"{'AMD alone':>9} {'order given':>11} {'geometric':>15} {'solve':>6} "
          f"{'stored values (AMD, given, geometric)':>39} {'libigl/ours':>11} "
          f"{'libigl/(ours-AMD)':>17}")
    for level in args.levels:
        V, F = mesh(level)
        r = row(V, F, args.repeat)
        t, entries = r["seconds"], r["entries"]
        amd_share = t["AMD inside"] - t["order given"]
        values = " ".join(f"{entries[name]:,}"
                          for name in ("AMD inside", "order given", "geometric given"))
        geometric = f"{ms * t['geometric order']:.2f} + {ms * t['geometric given']:.2f}"
        print(f"{r['vertices']:>9,} {r['unknowns']:>8,} "
              f"{ms * t['libigl']:>7.2f} {ms * t['ours']:>7.2f} "
              f"{ms * t['AMD inside']:>10.2f} {ms * t['AMD alone']:>9.2f} "
              f"{ms * t['order given']:>11.2f} {geometric:>15} {ms * t['solve']:>6.2f} "
              f"{values:>39} {t['libigl'] / t['ours']:>10.2f}x "
              f"{t['libigl'] / (t['ours'] - amd_share):>16.2f}x")
        print(f"{'':>9} the probe's column apart and joined: solves "
              f"{ms * t['probe apart']:.2f} and {ms * t['probe joined']:.2f} ms "
              f"({t['probe apart'] / t['probe joined']:.2f}x), the README's call "
              f"{ms * t['ours, probe apart']:.2f} and {ms * t['ours']:.2f} ms "
              f"({t['ours, probe apart'] / t['ours']:.2f}x)")
        if not r["same_order"]:
            print("  (cvxopt.amd's order is not the one CHOLMOD computes: "
                  "'order given' is not AMD's share)")
        if not r["joined_diff"] < 1e-12:
            sys.exit(f"Z's columns solved with the probe's are {r['joined_diff']:.1e} "
                     "from those solved alone")
        if not r["diff"] < 1e-10:
            sys.exit(f"the factor's solve is {r['diff']:.1e} from harmonic_map's")


if __name__ == "__main__":
    main()
