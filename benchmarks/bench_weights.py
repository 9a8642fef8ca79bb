"""The cotangent weights: ``nt.cotangent_weights`` against the former
construction and against ``igl.cotmatrix``, in one process, in turns.

``cotangent_weights`` puts each half-edge's cotangent in the upper triangle
``U`` and returns ``U + U^T``; the former construction (the baseline here)
put every half-edge in both ways, (6m,) entries, and summed them by one
conversion to CSR (``weights._edge_matrix``). Both are timed without the
checks of the arguments (``operators._cotangent_weights``, the kernel
behind the public call) and start from the same corner cotangents.
``igl.cotmatrix`` is libigl's whole call (its matrix is ``-(D - W) / 2``,
with the diagonal).

On ``nefertiti-dense`` refined ``--levels`` times: the best and median of
each, the median of the paired ratios (ours over the baseline, the two
called one after the other, each first in every other pair; libigl's calls
after all the pairs) and how often ours was the faster, and whether the two
matrices agree bit for bit.

Usage::

    NT_TOOLBOX_DATA=/path/to/meshes python benchmarks/bench_weights.py
    python benchmarks/bench_weights.py --levels 0 1 --pairs 400
"""

import argparse
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, HERE)

from nt_toolbox._geometry import corner_cotangents  # noqa: E402
from nt_toolbox.operators import _cotangent_weights  # noqa: E402
from nt_toolbox.weights import _edge_matrix  # noqa: E402
from bench_harmonic import mesh  # noqa: E402


def both_ways(V, F):
    """The former ``_cotangent_weights``: every half-edge ``(i, j)`` at
    ``(i, j)`` and ``(j, i)``, summed by one conversion to CSR."""
    cot, _ = corner_cotangents(V, F)
    Ft = F.T.astype(np.int32 if len(V) < 2**31 else np.int64)
    i = Ft[[1, 2, 0, 2, 0, 1]].reshape(-1)
    j = Ft[[2, 0, 1, 1, 2, 0]].reshape(-1)
    W = _edge_matrix(i, j, np.concatenate([cot.reshape(-1), cot.reshape(-1)]), len(V))
    if not W.data.all():
        W.eliminate_zeros()
    return W


def row(V, F, pairs):
    import igl

    calls = {"ours": lambda: _cotangent_weights(V, F), "both ways": lambda: both_ways(V, F),
             "igl.cotmatrix": lambda: igl.cotmatrix(V, F)}
    W, R = calls["ours"](), calls["both ways"]()
    same = bool(np.array_equal(W.indptr, R.indptr) and np.array_equal(W.indices, R.indices)
                and np.array_equal(W.data, R.data))
    times = {name: [] for name in calls}

    def run(name):
        start = time.perf_counter()
        calls[name]()
        times[name].append(time.perf_counter() - start)

    # the pair in turns, each first in every other turn (what a call leaves
    # in the caches and the allocator changes the next one); libigl after
    for k in range(pairs):
        for name in ("ours", "both ways")[::1 if k % 2 else -1]:
            run(name)
    for _ in range(pairs):
        run("igl.cotmatrix")
    t = {name: np.array(v) for name, v in times.items()}
    paired = t["ours"] / t["both ways"]
    return {"vertices": len(V), "same": same, "pairs": pairs,
            **{name: {"best": float(v.min()), "median": float(np.median(v))} for name, v in t.items()},
            "paired_ratio": float(np.median(paired)), "ours_faster": float(np.mean(paired < 1))}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--levels", type=int, nargs="+", default=[0, 1, 2, 3])
    ap.add_argument("--pairs", type=int, default=None,
                    help="turns (default 600, 200, 40, 10 at levels 0 to 3, then 3)")
    args = ap.parse_args()
    for level in args.levels:
        V, F = mesh(level)
        r = row(V, F, args.pairs or {0: 600, 1: 200, 2: 40, 3: 10}.get(level, 3))
        cells = ", ".join(f"{name} {1e3 * r[name]['best']:.3f} ms (median {1e3 * r[name]['median']:.3f})"
                          for name in ("ours", "both ways", "igl.cotmatrix"))
        print(f"{r['vertices']:,} vertices, {r['pairs']} turns: {cells}; ours / both ways "
              f"{r['paired_ratio']:.3f} (paired median), ours faster in "
              f"{100 * r['ours_faster']:.0f}% of the pairs; the same matrix: {r['same']}",
              flush=True)


if __name__ == "__main__":
    main()
