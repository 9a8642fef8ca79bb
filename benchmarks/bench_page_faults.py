"""Fresh memory: the README's harmonic map right after libigl's, and after itself.

In one process, in turns, on ``nefertiti-dense`` refined ``--levels`` times:
libigl's harmonic map, then ours (the README's call, as in
``bench_vs_libigl.py``, where it always follows libigl's), then ours again
(after ours). For each: the best and median wall time, and the median count
of minor page faults per call (``getrusage``'s ``ru_minflt``: pages the call
touched for the first time, which the kernel maps and fills with zeros, a
few microseconds each).

Why: glibc's ``free`` gives the top of the heap back to the system once it
exceeds a threshold (``M_TRIM_THRESHOLD``), and serves large blocks by
``mmap`` (``M_MMAP_THRESHOLD``); both thresholds move with what the
process has freed. In some processes, what libigl frees goes back to the
system, and the next call, ours, takes every page it uses afresh: hundreds
of faults at 4.5k vertices, thousands at 18k. Run the same with both
thresholds fixed, and the faults (and the difference) go::

    GLIBC_TUNABLES=glibc.malloc.trim_threshold=268435456:glibc.malloc.mmap_threshold=33554432 \\
        python benchmarks/bench_page_faults.py

``--footprint`` also counts each call's pages after ``malloc_trim(0)``
(glibc), which gives all free heap memory back first: the fresh memory the
call needs, as in a process that has freed everything.

Usage::

    NT_TOOLBOX_DATA=/path/to/meshes python benchmarks/bench_page_faults.py
    python benchmarks/bench_page_faults.py --levels 0 1 --repeat 41 --footprint
"""

import argparse
import ctypes
import ctypes.util
import json
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, HERE)

import nt_toolbox as nt  # noqa: E402
from bench_harmonic import mesh  # noqa: E402
from bench_vs_libigl import minor_faults  # noqa: E402

CALLS = ("libigl", "ours after libigl", "ours after ours")


def malloc_trim():
    """glibc's ``malloc_trim(0)``, or None where there is no glibc."""
    name = ctypes.util.find_library("c")
    try:
        trim = ctypes.CDLL(name).malloc_trim
    except (OSError, AttributeError, TypeError):
        return None
    trim.argtypes, trim.restype = [ctypes.c_size_t], ctypes.c_int
    return lambda: trim(0)


def calls(V, F):
    import igl

    B = nt.boundary_loop(F)
    Z = nt.map_to_circle(V, B, spacing="arclength")

    def ours():
        return nt.harmonic_map(nt.laplacian(nt.cotangent_weights(V, F)), B, Z)

    return {"libigl": lambda: igl.harmonic(V, F, B.astype(np.int64), Z, 1), "ours": ours}


def measure(f):
    before = minor_faults()
    start = time.perf_counter()
    f()
    seconds = time.perf_counter() - start
    return seconds, (minor_faults() - before if before is not None else None)


def median(counts):
    counts = [c for c in counts if c is not None]
    return int(np.median(counts)) if counts else None


def row(V, F, repeat, footprint):
    fs = calls(V, F)
    runs = {name: [] for name in CALLS}
    for _ in range(repeat):
        for name in CALLS:
            runs[name].append(measure(fs[name.split()[0]]))
    out = {"vertices": len(V), "diff": float(np.abs(fs["ours"]() - fs["libigl"]()).max())}
    for name, rs in runs.items():
        t = [s for s, _ in rs]
        out[name] = {"best": min(t), "median": float(np.median(t)),
                     "faults": median([c for _, c in rs])}
    trim = malloc_trim() if footprint else None
    if trim is not None:
        pages = {name: [] for name in fs}
        for _ in range(3):
            for name, f in fs.items():
                trim()
                pages[name].append(measure(f)[1])
        out["footprint"] = {name: median(c) for name, c in pages.items()}
    return out


def report_lines(r):
    igl = r["libigl"]["best"]
    cells = [f"{name} {1e3 * r[name]['best']:.2f} ms (median {1e3 * r[name]['median']:.2f}), "
             f"{r[name]['faults']} faults" for name in CALLS]
    lines = [f"{r['vertices']:,} vertices: " + "; ".join(cells),
             f"  libigl / ours: {igl / r['ours after libigl']['best']:.2f}x after libigl, "
             f"{igl / r['ours after ours']['best']:.2f}x after ours (the maps "
             f"{r['diff']:.1e} apart)"]
    if "footprint" in r:
        lines.append("  pages after malloc_trim(0): " + ", ".join(
            f"{name} {n}" for name, n in r["footprint"].items()))
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--levels", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--repeat", type=int, default=21)
    ap.add_argument("--footprint", action="store_true",
                    help="also each call's fresh pages after malloc_trim(0) (glibc)")
    ap.add_argument("--json", help="write the results here")
    args = ap.parse_args()
    if minor_faults() is None:
        sys.exit("this system's getrusage does not count page faults")
    rows = []
    for level in args.levels:
        V, F = mesh(level)
        r = row(V, F, args.repeat if len(V) < 100_000 else 3, args.footprint)
        print("\n".join(report_lines(r)), flush=True)
        rows.append(r)
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"date": time.strftime("%Y-%m-%d %H:%M"),
                       "tunables": os.environ.get("GLIBC_TUNABLES", ""), "rows": rows}, f, indent=1)


if __name__ == "__main__":
    main()
