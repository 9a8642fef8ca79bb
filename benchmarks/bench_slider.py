"""One step of the tour's shift slider, at a given picture size, on nefertiti.

A step of ``ShiftExplorer.widget``'s slider is

``solve``      the harmonic map for the new shift, with the factorization
               kept (``HarmonicSolver.solve`` of ``map_to_square(shift=k)``);
``texture``    the mesh re-textured through the new UVs (``TexturedView``,
               rasterized once: ``size`` x ``size`` pixels, 2x2 supersampled);
``encode``     the figure (the UV plot and the textured picture) as the JPEG
               frame the browser receives (the parts that a shift leaves
               alone drawn once, the rest drawn over them, the picture's
               bytes written where the figure shows it pixel for pixel);
               ``png`` is the same as ``ShiftExplorer.png()``, the still
               picture.

The baseline, in the same process, is the plain matplotlib way to get the
picture: ``figure.savefig(format="png")`` of the same figure, which draws
everything (tick labels, legend, frames) at every step; ``png()`` has its
pixels (tests/test_widgets.py holds them together). Prints the median of
each part over ``--steps`` shifts and the best, the whole step's (solve,
texture, encode) median and best, and the ratio of medians.

Usage::

    NT_TOOLBOX_DATA=/path/to/meshes python benchmarks/bench_slider.py [--size 500]
"""

import argparse
import io
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

import nt_toolbox as nt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--size", type=int, default=500, help="side of the textured picture (px)")
    ap.add_argument("--steps", type=int, default=40, help="slider steps timed")
    args = ap.parse_args()

    from skimage import data

    V, F = nt.load_mesh("nefertiti")
    B = nt.boundary_loop(F)
    solver = nt.HarmonicSolver(nt.laplacian(nt.cotangent_weights(V, F)), B)
    explorer = nt.ShiftExplorer(V, F, B, solver, data.astronaut(), size=args.size)
    explorer.update(1)
    explorer.png()  # the first call draws the parts that do not change
    parts = {"solve": [], "texture": [], "encode": [], "png": [], "baseline encode": []}
    p = len(B)
    for k in range(args.steps):
        shift = (7 * k + 3) % p
        t0 = time.perf_counter()
        explorer._solve(shift)
        t1 = time.perf_counter()
        explorer._draw()  # the edges and marks moved, the picture re-textured
        t2 = time.perf_counter()
        explorer._encoded("jpeg", quality=90)  # what the slider's redraw sends
        t3 = time.perf_counter()
        explorer.png()
        t4 = time.perf_counter()
        explorer.figure.savefig(io.BytesIO(), format="png")
        t5 = time.perf_counter()
        for name, dt in zip(parts, (t1 - t0, t2 - t1, t3 - t2, t4 - t3, t5 - t4)):
            parts[name].append(dt)
    ms = {name: 1e3 * float(np.median(t)) for name, t in parts.items()}
    best = {name: 1e3 * float(np.min(t)) for name, t in parts.items()}
    # the step as a whole, step by step: solve + texture + encode
    steps = 1e3 * (np.array(parts["solve"]) + parts["texture"] + parts["encode"])
    base = ms["solve"] + ms["texture"] + ms["baseline encode"]
    print(f"nefertiti ({len(V)} vertices), a slider step at {args.size} px, over "
          f"{args.steps} steps (ms), load {os.getloadavg()[0]:.2f}:")
    print(f"  {'':16s} {'median':>7s} {'best':>7s}")
    for name, value in ms.items():
        print(f"  {name:16s} {value:7.1f} {best[name]:7.1f}")
    step = float(np.median(steps))
    print(f"  step             {step:7.1f} {steps.min():7.1f}   (baseline {base:.1f}: "
          f"{base / step:.2f}x; target < 40)")


if __name__ == "__main__":
    main()
