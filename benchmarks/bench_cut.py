"""Cut length of nt.cut_to_disk against libigl's cut_to_disk + cut_mesh.

For each mesh: the total length of the cut (the interior edges cut, plus the
mesh's own boundary, which libigl's cuts include), the number of cut edges,
the time, and whether the result is a disk per component (Euler
characteristic 1, one boundary loop). libigl leaves closed spheres uncut.

    NT_TOOLBOX_DATA=/path/to/meshes python benchmarks/bench_cut.py [--json out.json]
"""

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

import nt_toolbox as nt

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from _meshes import tori  # noqa: E402


def load(name):
    if name.startswith("genus-"):
        return tori(int(name.split("-")[1]))
    return nt.load_mesh(name)


def is_disk(F):
    return len(nt.boundary_loops(F)) == 1 and nt.euler_characteristic(F) == 1


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--meshes", nargs="+",
                   default=["mushroom", "bunny-closed", "torus", "genus-2", "genus-3", "pig"])
    p.add_argument("--json", help="write the rows here")
    p.add_argument("--remesh", type=int, default=0, metavar="SIZE",
                   help="also remesh each mesh by remesh_geometry_image at SIZE x SIZE and report "
                        "its distance to the input (RMS and max, in diagonals)")
    args = p.parse_args(argv)
    import igl

    rows = []
    for name in args.meshes:
        V, F = load(name)
        boundary = sum(np.linalg.norm(V[np.roll(B, -1)] - V[B], axis=1).sum() for B in nt.boundary_loops(F))
        t = time.perf_counter()
        Vc, Fc, J = nt.cut_to_disk(V, F)
        t_nt = time.perf_counter() - t
        C = nt.cut_graph(V, F)
        ours = float(np.linalg.norm(V[C[:, 0]] - V[C[:, 1]], axis=1).sum() + boundary)
        t = time.perf_counter()
        cuts = igl.cut_to_disk(F)
        mask = np.zeros(F.shape, dtype=bool)
        cut_edges = {tuple(sorted(e)) for c in cuts for e in zip(c[:-1], c[1:])}
        for k in range(3):
            a, b = F[:, k], F[:, (k + 1) % 3]
            mask[:, k] = [(min(x, y), max(x, y)) in cut_edges for x, y in zip(a.tolist(), b.tolist())]
        _, Fi, _ = igl.cut_mesh(V, F, mask)
        t_igl = time.perf_counter() - t
        theirs = float(sum(np.linalg.norm(np.diff(V[np.array(c)], axis=0), axis=1).sum() for c in cuts))
        diag = float(np.linalg.norm(V.max(0) - V.min(0)))
        row = {"mesh": name, "vertices": len(V), "euler": nt.euler_characteristic(F),
               "holes": len(nt.boundary_loops(F)),
               "nt_length": ours / diag, "nt_edges": len(C), "nt_seconds": t_nt, "nt_disk": is_disk(Fc),
               "igl_length": theirs / diag, "igl_edges": len(cut_edges), "igl_seconds": t_igl,
               "igl_disk": is_disk(Fi)}
        print(f"{name:13s} {len(V):6d} chi {row['euler']:3d} holes {row['holes']:2d} | nt {ours / diag:7.3f} "
              f"diag ({len(C)} edges, {t_nt:.2f} s, disk {row['nt_disk']}) | libigl {theirs / diag:7.3f} "
              f"({len(cut_edges)} edges, {t_igl:.2f} s, disk {row['igl_disk']}) | ratio "
              f"{ours / theirs if theirs else float('nan'):.2f}", flush=True)
        if args.remesh:
            t = time.perf_counter()
            Vg, Fg = nt.remesh_geometry_image(V, F, args.remesh)
            row["remesh_seconds"] = time.perf_counter() - t
            d = nt.surface_distance(V, F, Vg, Fg)
            row.update(remesh_rms=d["rms"] / diag, remesh_max=d["hausdorff"] / diag,
                       remesh_closed=not nt.boundary_loops(Fg),
                       remesh_euler=nt.euler_characteristic(Fg))
            print(f"{'':13s} remesh {args.remesh}: RMS {row['remesh_rms']:.4%}, max {row['remesh_max']:.3%} "
                  f"of the diagonal, Euler characteristic {row['remesh_euler']}, "
                  f"{row['remesh_seconds']:.1f} s", flush=True)
        rows.append(row)
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
