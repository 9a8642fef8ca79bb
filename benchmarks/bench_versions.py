"""This checkout against another one (an earlier commit), side by side in one run.

The same calls are timed with each tree's ``nt_toolbox``, in fresh
subprocesses that alternate between the trees (so that both see the same load),
on ``nefertiti-dense`` refined by midpoint subdivision (``--levels``):

``harmonic``   the README's ``harmonic_map(laplacian(cotangent_weights(V, F)), B, Z)``
               (no ``V``), ``B`` and ``Z`` (its circle) computed in the call too;
``with_V``     the same with ``harmonic_map(..., V=V)`` (the geometric order);
``cotangent``  ``cotangent_weights(V, F)`` alone;
``lscm``       ``lscm(V, F)`` with its default pins (up to ``--lscm-max`` vertices).

Each figure is the best of ``--repeat`` calls in one process, then the best
over ``--rounds`` processes per tree. The ratio is the other tree's time over
this one's (above 1: this checkout is faster). Usage, for the commit before a
change::

    git worktree add /tmp/before COMMIT
    NT_TOOLBOX_DATA=/path/to/meshes python benchmarks/bench_versions.py --other /tmp/before
"""

import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# Run in a subprocess with PYTHONPATH set to one tree; prints one JSON line.
CHILD = r"""
import json, sys, time
import numpy as np
import nt_toolbox as nt

level, repeat, lscm_max = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
V, F = nt.load_mesh("nefertiti-dense")
for _ in range(level):  # 1-to-4 midpoint subdivision, as bench_harmonic.subdivide
    n = len(V)
    E = np.sort(np.concatenate([F[:, [1, 2]], F[:, [2, 0]], F[:, [0, 1]]]), axis=1)
    keys, inverse = np.unique(E[:, 0] * n + E[:, 1], return_inverse=True)
    mid = n + inverse.reshape(3, -1).T
    V = np.vstack([V, (V[keys // n] + V[keys % n]) / 2])
    (i, j, k), (mi, mj, mk) = F.T, mid.T
    F = np.concatenate([np.c_[i, mk, mj], np.c_[j, mi, mk], np.c_[k, mj, mi], np.c_[mi, mj, mk]])

def best(f):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)

def harmonic(**kw):
    B = nt.boundary_loop(F)
    return nt.harmonic_map(nt.laplacian(nt.cotangent_weights(V, F)), B, nt.map_to_circle(V, B), **kw)

row = {"vertices": len(V), "harmonic": best(harmonic), "with_V": best(lambda: harmonic(V=V)),
       "cotangent": best(lambda: nt.cotangent_weights(V, F))}
if len(V) <= lscm_max:
    row["lscm"] = best(lambda: nt.lscm(V, F))
print(json.dumps(row))
"""

CALLS = ("harmonic", "with_V", "cotangent", "lscm")


def run_child(tree, level, args):
    env = dict(os.environ, PYTHONPATH=tree)
    out = subprocess.run([sys.executable, "-c", CHILD, str(level), str(args.repeat),
                          str(args.lscm_max)], env=env, capture_output=True, text=True, check=True,
                         cwd=tree)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--other", required=True, help="a checkout of the other commit")
    p.add_argument("--levels", type=int, nargs="+", default=[0, 1, 2, 3])
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--rounds", type=int, default=2)
    p.add_argument("--lscm-max", type=int, default=80_000)
    p.add_argument("--json", help="write the rows to this file")
    args = p.parse_args(argv)
    trees = {"this": ROOT, "other": os.path.abspath(args.other)}
    rows = []
    print(f"{'vertices':>9} | " + " | ".join(f"{c:>22}" for c in CALLS))
    print(f"{'':>9} | " + " | ".join(f"{'this / other (ratio)':>22}" for _ in CALLS))
    for level in args.levels:
        got = {name: [] for name in trees}
        for _ in range(args.rounds):
            for name, tree in trees.items():
                got[name].append(run_child(tree, level, args))
        best = {name: {k: min(r[k] for r in runs) for k in runs[0]} for name, runs in got.items()}
        rows.append({"level": level, **best})
        cells = []
        for c in CALLS:
            if c in best["this"] and c in best["other"]:
                a, b = best["this"][c], best["other"][c]
                cells.append(f"{a:7.3f} / {b:7.3f} ({b / a:4.2f}x)")
            else:
                cells.append(f"{'':>22}")
        print(f"{best['this']['vertices']:>9,} | " + " | ".join(cells), flush=True)
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(rows, fh, indent=1)


if __name__ == "__main__":
    main()
