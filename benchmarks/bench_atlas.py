"""Texture atlases: nt_toolbox.atlas against xatlas, on the same meshes, in one run.

Meshes: ``mushroom`` (closed), ``torus`` (genus 1), ``pig`` (7 holes),
``bunny-closed`` (closed, 34,835 vertices), ``nefertiti`` (a disk), read from
``$NT_TOOLBOX_DATA`` (or the dataset registry), and closed genus-2 surfaces
made here (marching cubes of an implicit double torus): ``genus2`` (3,752
vertices, the tests' surface on a finer grid) and ``genus2-fine`` (6,288
vertices), where xatlas takes over a second.

Both atlases are measured by the same code:

``charts``      number of charts (xatlas: ``Atlas.chart_count``)
``stretch``     L2 stretch of Sander et al. (2001), area-weighted, normalised so
                that 1 is isometric: ``nt.distortion(V[vertex], FUV, UV)``'s
                ``stretch_l2_mesh`` on the mesh cut at the seams (xatlas's UV in
                texels, as its atlas is not always square)
``packing``     UV area over the area of the bounding square of the UV
``folds``       faces of non-zero 3D area whose UV orientation differs from
                the majority of their chart, or of zero UV area (a mirrored
                chart is not folded)
``overlaps``    crossing pairs of seam edges in UV
``seconds``     wall time of ``nt.atlas(V, F)`` and of xatlas's
                ``add_mesh`` + ``generate`` (default options)

xatlas is a benchmark-only dependency (``pip install xatlas``); without it
the nt_toolbox columns are printed alone.

Usage::

    NT_TOOLBOX_DATA=/path/to/meshes python benchmarks/bench_atlas.py --json out.json
    python benchmarks/bench_atlas.py --meshes mushroom genus2      # quick
"""

import argparse
import json
import os
import platform
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "tests"))

import nt_toolbox as nt  # noqa: E402
from _meshes import double_torus  # noqa: E402  (the genus-2 surface of the tests)
from nt_toolbox.atlas import _boundary_edges, _segment_crossings  # noqa: E402

MESHES = ["mushroom", "torus", "pig", "bunny-closed", "nefertiti", "genus2", "genus2-fine"]
#: the marching-cubes grid of each genus-2 surface (``double_torus(n)``)
GENUS2 = {"genus2": 40, "genus2-fine": 52}


def load(name):
    if name in GENUS2:
        return double_torus(GENUS2[name])
    folder = os.environ.get("NT_TOOLBOX_DATA")
    if folder and os.path.isfile(os.path.join(folder, f"{name}.off")):
        return nt.read_mesh(os.path.join(folder, f"{name}.off"))
    return nt.load_mesh(name)


def _uv_charts(FUV, k):
    """Connected pieces of the UV mesh (faces sharing a texture coordinate)."""
    import scipy.sparse as sp
    from scipy.sparse.csgraph import connected_components

    m = len(FUV)
    rows = np.repeat(np.arange(m), 3)
    G = sp.coo_array((np.ones(3 * m), (rows, FUV.ravel())), shape=(m, k)).tocsr()
    _, labels = connected_components(G @ G.T, directed=False)
    return labels


def measure(V, F, UV, FUV, charts):
    """The figures of an atlas ``(UV, FUV)`` of ``(V, F)``, the same for both tools."""
    vertex = np.empty(len(UV), dtype=np.int64)
    vertex[FUV.ravel()] = F.ravel()
    P = UV[FUV]
    e1, e2 = P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]
    a = (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]) / 2
    Q = V[F]
    two = np.linalg.norm(np.cross(Q[:, 1] - Q[:, 0], Q[:, 2] - Q[:, 0]), axis=1)
    longest = np.max([np.sum((Q[:, i] - Q[:, (i + 1) % 3]) ** 2, axis=1) for i in range(3)], axis=0)
    real = two > 1e-12 * longest
    labels = _uv_charts(FUV, len(UV))
    sign = np.sign(np.bincount(labels, weights=a))  # the orientation of each chart
    folds = int(np.count_nonzero(real & (a * sign[labels] <= 0)))
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # degenerate UV faces of the other tool
        stretch = nt.distortion(V[vertex], FUV[real], UV).summary()["stretch_l2_mesh"]
    side = max(np.ptp(UV[:, 0]), np.ptp(UV[:, 1]))
    return {
        "charts": int(charts),
        "stretch": float(stretch),
        "packing": float(np.abs(a[real]).sum() / side**2),
        "folds": folds,
        "overlaps": int(len(_segment_crossings(UV, _boundary_edges(FUV[real])))),
    }


def run_nt(V, F, repeat):
    best = np.inf
    for _ in range(repeat):
        t = time.perf_counter()
        A = nt.atlas(V, F)
        best = min(best, time.perf_counter() - t)
    r = measure(V, F, A.UV, A.FUV, A.charts)
    r["seconds"] = best
    if not abs(r["stretch"] - A.stretch) <= 1e-9 * A.stretch:  # the atlas's own figure agrees
        raise RuntimeError(f"stretch {r['stretch']} measured, {A.stretch} in the atlas")
    return r


def run_xatlas(V, F, repeat):
    import xatlas

    best = np.inf
    for _ in range(repeat):
        t = time.perf_counter()
        atlas = xatlas.Atlas()
        atlas.add_mesh(V.astype(np.float32), F.astype(np.uint32))
        atlas.generate()
        best = min(best, time.perf_counter() - t)
    vmapping, indices, uvs = atlas[0]
    UV = uvs.astype(np.float64) * [atlas.width, atlas.height]  # texels: isotropic
    FUV = indices.astype(np.int64)
    Fx = vmapping.astype(np.int64)[FUV]
    r = measure(V, Fx, UV, FUV, atlas.chart_count)
    r["seconds"] = best
    r["same_faces"] = bool(np.array_equal(np.sort(np.sort(Fx, axis=1), axis=0), np.sort(np.sort(F, axis=1), axis=0)))
    return r


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--meshes", nargs="+", default=MESHES, choices=MESHES)
    p.add_argument("--repeat", type=int, default=1, help="best of REPEAT runs of each tool")
    p.add_argument("--json", help="write the results here")
    args = p.parse_args(argv)
    try:
        import xatlas  # noqa: F401

        have_xatlas = True
    except ImportError:
        have_xatlas = False
        print("xatlas is not installed: nt_toolbox's figures only", file=sys.stderr)
    results = []
    head = f"{'mesh':>13} {'verts':>7} | {'tool':>8} {'charts':>6} {'stretch':>8} {'packing':>7} " \
           f"{'folds':>6} {'overl.':>6} {'seconds':>8}"
    print(head)
    print("-" * len(head))
    for name in args.meshes:
        V, F = load(name)
        row = {"mesh": name, "vertices": len(V), "faces": len(F), "nt": run_nt(V, F, args.repeat)}
        if have_xatlas:
            row["xatlas"] = run_xatlas(V, F, args.repeat)
        for tool in ("nt", "xatlas"):
            if tool in row:
                r = row[tool]
                print(f"{name:>13} {len(V):>7} | {tool:>8} {r['charts']:>6} {r['stretch']:>8.4f} "
                      f"{r['packing']:>7.3f} {r['folds']:>6} {r['overlaps']:>6} {r['seconds']:>8.2f}",
                      flush=True)
        if have_xatlas:
            a, b = row["nt"], row["xatlas"]
            row["goals"] = {
                "charts_at_most_xatlas": a["charts"] <= b["charts"],
                "stretch_at_most_xatlas": a["stretch"] <= b["stretch"],
                "packing_ratio": a["packing"] / b["packing"],
                "no_folds_no_overlaps": a["folds"] == 0 and a["overlaps"] == 0,
                "speedup": b["seconds"] / a["seconds"],
            }
            g = row["goals"]
            print(f"{'':>13} {'':>7} |   goals: charts {'ok' if g['charts_at_most_xatlas'] else 'NO'}, "
                  f"stretch {'ok' if g['stretch_at_most_xatlas'] else 'NO'}, packing "
                  f"{g['packing_ratio']:.2f}x, speed {g['speedup']:.1f}x", flush=True)
        results.append(row)
    if args.json:
        meta = {"python": platform.python_version(), "machine": platform.processor() or platform.machine(),
                "cpus": os.cpu_count(), "time_utc": time.strftime("%Y-%m-%d %H:%M", time.gmtime())}
        with open(args.json, "w") as fh:
            json.dump({"meta": meta, "results": results}, fh, indent=2)


if __name__ == "__main__":
    main()
