"""The README's calls against libigl's, side by side in one process.

Meshes: ``nefertiti-dense`` (4,565 vertices) refined by 1-to-4 midpoint
subdivision (``--levels``: 0 to 4 for 4.5k to 1.15M vertices), and the tour's
``nefertiti`` (299 vertices) for the per-call overhead.

Rows, each the best of ``--repeat`` runs (at most ``--repeat-large`` from
100,000 vertices; wall time, in this process), ours
and libigl's called in turns (on a machine whose load changes, both then
meet the same moments of it):

``harmonic``  ``harmonic_map(laplacian(cotangent_weights(V, F)), B, Z)`` (no
              ``V``, as in the README) against ``igl.harmonic(V, F, B, Z, 1)``,
              ``B`` the boundary loop and ``Z`` its arclength circle, both
              computed before the clock; and, in the same turns, the
              backend's own work alone (:func:`backend_alone`), whose time
              libigl's divided by bounds what any harmonic map on that
              backend could reach;
``lscm``      ``nt.lscm(V, F, pins=P, pin_uv=Q)`` against ``igl.lscm`` with the
              same two pins (the package's default ones);
``arap``      ``nt.arap(V, F, init=U, iterations=k, tol=0)`` against libigl's
              ARAP (per-triangle energy, vertex 0 fixed, ``max_iter = k``)
              from the same initial map ``U`` (LSCM), up to ``--arap-max``
              vertices (the load at the end of the row recorded);
``pipeline``  on ``nefertiti``: weights, Laplacian, boundary loop, circle and
              harmonic map, each call's time (the per-call Python overhead)
              and their sum.

Each row records the largest difference from libigl (relative to the size of
the map), the backends installed, and the harmonic and LSCM rows the median
count of minor page faults per call of each side (fresh memory, see
``bench_page_faults.py``). ``--json`` writes the table,
``--markdown FILE.json`` prints the README's table from such a file.

Usage::

    NT_TOOLBOX_DATA=/path/to/meshes python benchmarks/bench_vs_libigl.py --json vs.json
    python benchmarks/bench_vs_libigl.py --hide pardiso cholmod --json vs-req.json  # requirements only
    python benchmarks/bench_vs_libigl.py --markdown vs.json
    python benchmarks/bench_vs_libigl.py --rows arap --levels 0 1 2 --repeat 5  # ARAP alone
"""

import argparse
import json
import os
import platform
import sys
import time

import numpy as np
import scipy.sparse as sp

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, HERE)

import nt_toolbox as nt  # noqa: E402
from bench_harmonic import mesh  # noqa: E402


def best(f, repeat):
    """Smallest wall time of ``repeat`` calls of ``f``, and its last result."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        out = f()
        times.append(time.perf_counter() - start)
    return min(times), out


def minor_faults():
    """This process's minor page faults so far (``getrusage``: pages the
    kernel maps, zero-filled, at their first touch), or None where they are
    not counted."""
    try:
        import resource
    except ImportError:  # (Windows)
        return None
    return resource.getrusage(resource.RUSAGE_SELF).ru_minflt


def best_alternating(*fs, repeat, faults=None):
    """``best`` of each of ``fs``, called in turns (f, g, f, g, ...): on a
    loaded machine all then meet the same moments of load. ``faults``: a
    list, given the median count of minor page faults per call of each
    (None where not counted): see ``bench_page_faults.py``."""
    times, outs = [[] for _ in fs], [None] * len(fs)
    counts = [[] for _ in fs]
    for _ in range(repeat):
        for i, h in enumerate(fs):
            before = minor_faults()
            start = time.perf_counter()
            outs[i] = h()
            times[i].append(time.perf_counter() - start)
            if before is not None:
                counts[i].append(minor_faults() - before)
    if faults is not None:
        faults[:] = [int(np.median(c)) if c else None for c in counts]
    return [(min(t), out) for t, out in zip(times, outs)]


def backend_alone(L, B):
    """The backend's own work in the harmonic map, without ours: the
    analysis and factorization of the interior block (split before the
    clock) by the backend "auto" takes, and one solve of three columns (the
    probe's and the two of ``Z``, which the harmonic map solves together).
    No call of the harmonic map can take less; libigl's time over this one
    bounds our ratio."""
    from nt_toolbox import _backends
    from nt_toolbox.solve import _split

    L = sp.csr_array(L)
    L.sort_indices()
    free = np.ones(L.shape[0], dtype=bool)
    free[B] = False
    A = _split(L, free, B)[0]
    solver = next(s for s in _backends.auto_candidates(A.shape[0], True)
                  if _backends.module(s) is not None)
    rhs = np.random.default_rng(0).standard_normal((A.shape[0], 3))

    def run():
        return _backends.factor(A, solver, spd=True)(rhs)
    return run, solver


def harmonic_row(V, F, repeat):
    import igl

    B = nt.boundary_loop(F)
    Z = nt.map_to_circle(V, B, spacing="arclength")
    alone, solver = backend_alone(nt.laplacian(nt.cotangent_weights(V, F)), B)
    faults = []
    (t_igl, ref), (t_nt, UV), (t_alone, _) = best_alternating(
        lambda: igl.harmonic(V, F, B.astype(np.int64), Z, 1),
        lambda: nt.harmonic_map(nt.laplacian(nt.cotangent_weights(V, F)), B, Z),
        alone, repeat=repeat, faults=faults)
    return {"igl": t_igl, "nt": t_nt, "diff": float(np.abs(UV - ref).max()),
            "backend": solver, "backend_alone": t_alone,
            "faults": dict(zip(("igl", "nt", "backend_alone"), faults))}


def lscm_row(V, F, repeat):
    import igl

    from nt_toolbox.freeboundary import _farthest_boundary_pair

    pins, d = _farthest_boundary_pair(V, F)
    pin_uv = np.array([[0.0, 0.0], [d, 0.0]])
    faults = []
    (t_igl, ref), (t_nt, UV) = best_alternating(
        lambda: igl.lscm(V, F, pins.astype(np.int64), pin_uv),
        lambda: nt.lscm(V, F, pins=pins, pin_uv=pin_uv), repeat=repeat, faults=faults)
    ref = ref[0] if isinstance(ref, tuple) else ref
    return {"igl": t_igl, "nt": t_nt, "diff": float(np.abs(UV - ref).max() / d),
            "faults": dict(zip(("igl", "nt"), faults))}


def arap_row(V, F, repeat, iterations):
    import igl

    init = nt.lscm(V, F)

    def libigl():
        data = igl.ARAPData()
        data.energy = igl.ARAP_ENERGY_TYPE_ELEMENTS
        data.max_iter = iterations
        # vertex 0 fixed at its initial position, as nt.arap keeps it
        igl.arap_precomputation(V, F, 2, np.zeros(1, dtype=np.int64), data)
        return igl.arap_solve(init[:1].copy(), data, init.copy())

    def ours():
        return nt.arap(V, F, init=init, iterations=iterations, tol=0)

    try:
        (t_igl, ref), (t_nt, UV) = best_alternating(libigl, ours, repeat=repeat)
    except RuntimeError as exc:  # libigl's precomputation refuses some meshes
        t_igl, ref = None, None
        print(f"  libigl ARAP failed: {exc}", file=sys.stderr)
        t_nt, UV = best(ours, repeat)
    row = {"igl": t_igl, "nt": t_nt, "iterations": iterations, "load": os.getloadavg()[0]}
    if ref is not None:
        row["energy_ratio"] = nt.arap_energy(V, F, UV) / nt.arap_energy(V, F, ref)
    return row


def pipeline_row(repeat):
    V, F = nt.load_mesh("nefertiti")
    W = nt.cotangent_weights(V, F)
    L = nt.laplacian(W)
    B = nt.boundary_loop(F)
    Z = nt.map_to_circle(V, B)
    calls = {
        "cotangent_weights": lambda: nt.cotangent_weights(V, F),
        "laplacian": lambda: nt.laplacian(W),
        "boundary_loop": lambda: nt.boundary_loop(F),
        "map_to_circle": lambda: nt.map_to_circle(V, B),
        "harmonic_map": lambda: nt.harmonic_map(L, B, Z),
    }
    row = {name: best(f, repeat)[0] for name, f in calls.items()}
    row["whole"] = best(lambda: nt.harmonic_map(
        nt.laplacian(nt.cotangent_weights(V, F)), (b := nt.boundary_loop(F)),
        nt.map_to_circle(V, b)), repeat)[0]
    row["vertices"] = len(V)
    return row


def markdown(report):
    lines = [
        f"Measured {report['date']} on {report['machine']} (load {report['load']:.1f}), "
        f"backends: {', '.join(report['solvers'])}.",
        "",
        "| vertices | harmonic libigl | ours | ratio | `igl.lscm` | `nt.lscm` | ratio "
        "| libigl ARAP | `nt.arap` | ratio |",
        "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]

    def cell(row):
        if not row or row.get("igl") is None:
            return "| | | "
        return f"| {row['igl']:.3f} s | {row['nt']:.3f} s | {row['igl'] / row['nt']:.2f}x "

    for r in report["rows"]:
        lines.append(f"| {r['vertices']:,} " + cell(r.get("harmonic")) + cell(r.get("lscm"))
                     + cell(r.get("arap")) + "|")
    alone = [(r["vertices"], r["harmonic"]) for r in report["rows"]
             if r.get("harmonic", {}).get("backend_alone")]
    if alone:
        lines += ["", "The harmonic map's backend alone (its analysis, factorization and "
                  "one solve of three columns, on the block split before the clock), the rest of "
                  "our call (weights, Laplacian, split, checks), and libigl's time over the "
                  "backend's, the most any call on that backend could reach: "
                  + "; ".join(f"{v:,}: {h['backend']} {1e3 * h['backend_alone']:.1f} ms + "
                              f"{1e3 * (h['nt'] - h['backend_alone']):.1f} ms, "
                              f"{h['igl'] / h['backend_alone']:.2f}x" for v, h in alone) + "."]
    counted = [(label, r["vertices"], r[key]["faults"])
               for key, label in (("harmonic", "harmonic map"), ("lscm", "LSCM"))
               for r in report["rows"] if (r.get(key) or {}).get("faults", {}).get("nt") is not None]
    if counted:
        lines += ["", "Minor page faults per call (the median; pages touched for the first "
                  "time, which the kernel fills with zeros: see `bench_page_faults.py`), ours "
                  "and libigl's: " + "; ".join(f"{label} {v:,}: {f['nt']:,} and {f['igl']:,}"
                                                 for label, v, f in counted) + "."]
    p = report.get("pipeline")
    if p:
        lines += ["", f"`nefertiti` ({p['vertices']} vertices), per call: "
                  + ", ".join(f"`{k}` {1e3 * v:.2f} ms" for k, v in p.items()
                              if k not in ("whole", "vertices"))
                  + f"; the whole pipeline {1e3 * p['whole']:.2f} ms."]
    return "\n".join(lines)


ROWS = ["harmonic", "lscm", "arap", "pipeline"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--levels", type=int, nargs="+", default=[0, 1, 2, 3])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--repeat-large", type=int, default=3,
                    help="at most this many runs from 100,000 vertices (default 3)")
    ap.add_argument("--lscm-max", type=int, default=300_000, help="largest mesh for LSCM")
    ap.add_argument("--arap-max", type=int, default=80_000, help="largest mesh for ARAP")
    ap.add_argument("--arap-iterations", type=int, default=20)
    ap.add_argument("--rows", nargs="+", default=ROWS, choices=ROWS,
                    help="the rows to run (--rows arap: ARAP alone)")
    ap.add_argument("--hide", nargs="*", default=[], choices=["pardiso", "cholmod", "cvxopt", "amg"],
                    help="backends to treat as not installed (--hide pardiso cholmod: "
                         "requirements.txt only)")
    ap.add_argument("--json", help="write the results here")
    ap.add_argument("--markdown", metavar="JSON", help="print the table of a results file")
    args = ap.parse_args()
    if args.markdown:
        with open(args.markdown) as f:
            print(markdown(json.load(f)))
        return
    if args.hide:
        from nt_toolbox import _backends

        found = _backends.module
        _backends.module = lambda name: None if name in args.hide else found(name)
    report = {"date": time.strftime("%Y-%m-%d"), "machine": platform.processor() or platform.machine(),
              "cores": os.cpu_count(), "solvers": list(nt.available_solvers()), "rows": []}
    for level in args.levels:
        V, F = mesh(level)
        # (one libigl call of LSCM takes half a minute at 288k)
        repeat = args.repeat if len(V) < 100_000 else min(args.repeat, args.repeat_large)
        row = {"vertices": len(V), "repeat": repeat}
        if "harmonic" in args.rows:
            row["harmonic"] = harmonic_row(V, F, repeat)
        if "lscm" in args.rows and len(V) <= args.lscm_max:
            row["lscm"] = lscm_row(V, F, repeat)
        if "arap" in args.rows and len(V) <= args.arap_max:
            row["arap"] = arap_row(V, F, repeat, args.arap_iterations)
        print(json.dumps(row), flush=True)
        report["rows"].append(row)
    if "pipeline" in args.rows:
        report["pipeline"] = pipeline_row(200)
    report["load"] = os.getloadavg()[0]
    print(markdown(report))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(report, f, indent=1)


if __name__ == "__main__":
    main()
