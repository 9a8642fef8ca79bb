"""Fixed-boundary harmonic map at scale: nt_toolbox vs libigl vs the tour.

Meshes: ``nefertiti-dense`` (4,565 vertices) refined 1 to 4 times by 1-to-4
midpoint subdivision (18k, 72k, 288k, 1.15M vertices), built in memory.

Methods, each timed in a fresh subprocess so that its peak memory (maximum
resident set size) can be read:

``libigl``       igl.boundary_loop + igl.map_vertices_to_circle + igl.harmonic(V, F, b, bc, 1)
``nt:<solver>``  cotangent_weights, laplacian, boundary_loop, map_to_circle
                 (arclength spacing, as libigl) and HarmonicSolver(solver=...,
                 V=V) and its solve (``--no-v``: without ``V``, as the README)
``bare:<solver>`` only factor + solve of the interior block with the backend
                 itself (the matrix is built before the clock starts)
``tour-dense``   the tour's dense n x n solve (only where it fits: --dense-max)

Also: assembly and boundary-loop timings against igl.cotmatrix and
igl.boundary_loop, the slider re-solve ratio, the accuracy against
igl.harmonic, and a textured-rendering benchmark (nt.render_textured_mesh vs
the tour's scatter of 1,000 random points per face, at the tour's 10 x 10 in
figure).

Usage::

    NT_TOOLBOX_DATA=/path/to/meshes python benchmarks/bench_harmonic.py \\
        --json out.json --plot scaling.png            # everything, < 15 min here
    python benchmarks/bench_harmonic.py --levels 0 1 2 --no-render   # quick
"""

import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, HERE)

import nt_toolbox as nt  # noqa: E402

# -- meshes ----------------------------------------------------------------

def subdivide(V, F):
    """1-to-4 midpoint subdivision: each edge gets its midpoint, each face 4 faces."""
    n = len(V)
    E = np.sort(np.concatenate([F[:, [1, 2]], F[:, [2, 0]], F[:, [0, 1]]]), axis=1)
    keys, inverse = np.unique(E[:, 0] * n + E[:, 1], return_inverse=True)
    mid = n + inverse.reshape(3, -1).T  # mid[:, k]: midpoint of the edge opposite corner k
    V2 = np.vstack([V, (V[keys // n] + V[keys % n]) / 2])
    i, j, k = F.T
    mi, mj, mk = mid.T
    F2 = np.concatenate([np.c_[i, mk, mj], np.c_[j, mi, mk], np.c_[k, mj, mi], np.c_[mi, mj, mk]])
    return V2, F2


def mesh(level):
    V, F = nt.load_mesh("nefertiti-dense")
    for _ in range(level):
        V, F = subdivide(V, F)
    return V, F


def maxrss_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def clock():
    return time.perf_counter()


# -- methods (run inside a worker) -------------------------------------------

def run_libigl(V, F):
    import igl

    t0 = clock()
    b = igl.boundary_loop(F)
    bc = igl.map_vertices_to_circle(V, b)
    UV = igl.harmonic(V, F, b, bc, 1)
    return {"time": clock() - t0}, UV


def run_nt(V, F, solver, positions=True):
    """The package's pipeline, stage by stage; ``positions=False``: without
    ``V`` (the README's call: the backend's own order)."""
    st = {}
    t0 = clock()
    W = nt.cotangent_weights(V, F)
    t1 = clock()
    L = nt.laplacian(W)
    t2 = clock()
    B = nt.boundary_loop(F)
    t3 = clock()
    Z = nt.map_to_circle(V, B, spacing="arclength")
    t4 = clock()
    S = nt.HarmonicSolver(L, B, solver=solver, V=V if positions else None)
    UV = S.solve(Z)
    t5 = clock()
    st.update(time=t5 - t0, weights=t1 - t0, laplacian=t2 - t1, boundary=t3 - t2,
              placement=t4 - t3, solve=t5 - t4, factor=S.factor_seconds, used=S.solver,
              ordering=S.ordering, ordering_seconds=S.ordering_seconds)
    return st, (UV, L, B, Z)


def interior_system(V, F):
    L = nt.laplacian(nt.cotangent_weights(V, F))
    B = nt.boundary_loop(F)
    Z = nt.map_to_circle(V, B, spacing="arclength")
    free = np.ones(len(V), bool)
    free[B] = False
    L_I = L[free]
    return L_I[:, free].tocsr(), np.asfortranarray(-(L_I[:, B] @ Z)), V[free]


def run_bare(A, rhs, solver, X=None):
    """Factor + solve with the backend's own API, nothing else.

    With ``X`` (positions of the rows), the backend gets the package's
    geometric order, computed before the clock: the factor + solve that
    HarmonicSolver(..., V=V) wraps."""
    import scipy.sparse as sp
    import scipy.sparse.linalg as spla

    order = None
    if X is not None:
        from nt_toolbox._ordering import geometric_ordering

        order = geometric_ordering(A.indptr, A.indices, X)
        if solver not in ("pardiso", "cvxopt"):  # natural order on the permuted block
            A = A[order][:, order].tocsr()
            rhs = np.asfortranarray(rhs[order])
    if solver == "pardiso":
        import pypardiso

        M = sp.triu(A, format="csr")
        M.sort_indices()
        ps = pypardiso.PyPardisoSolver(mtype=2)  # (its search for MKL is not timed)
        for key, value in {1: 1, 2: 2, 8: 0, 10: 8, 11: 0, 13: 0}.items():
            ps.set_iparm(key, value)
        if order is not None:
            ps.set_iparm(5, 1)
            ps.perm = (order + 1).astype(np.int32)
        t0 = clock()
        ps.factorize(M)
        x = ps.solve(M, rhs)
    elif solver == "cholmod":
        from sksparse.cholmod import cholesky

        C = A.tocsc()
        t0 = clock()
        x = cholesky(C, ordering_method="metis" if order is None else "natural")(rhs)
    elif solver == "cvxopt":
        from cvxopt import cholmod, matrix, spmatrix

        n = A.shape[0]
        t0 = clock()  # (the conversion to cvxopt's lower triangle is timed)
        rows = np.repeat(np.arange(n, dtype=np.int64), np.diff(A.indptr))
        keep = A.indices >= rows
        M = spmatrix(A.data[keep], A.indices[keep].astype(np.int64), rows[keep], (n, n))
        cholmod.options.update(supernodal=2, nmethods=0 if order is None else 1)
        F = cholmod.symbolic(M) if order is None else cholmod.symbolic(M, p=matrix(order))
        cholmod.numeric(M, F)
        X = matrix(rhs)
        cholmod.solve(F, X)
        x = np.array(X)
    elif solver == "amg":
        import pyamg

        A = sp.csr_matrix(A)
        t0 = clock()
        ml = pyamg.smoothed_aggregation_solver(A, symmetry="symmetric")
        M = ml.aspreconditioner(cycle="V")
        x = np.column_stack([spla.cg(A, rhs[:, c], rtol=1e-10, atol=0.0, M=M)[0]
                             for c in range(rhs.shape[1])])
    else:
        C = A.tocsc()
        t0 = clock()
        lu = spla.splu(C, permc_spec="COLAMD" if order is None else "NATURAL",
                       diag_pivot_thresh=0.0, options={"SymmetricMode": True})
        x = lu.solve(rhs)
    t = clock() - t0
    return {"time": t, "residual": float(np.abs(A @ x - rhs).max())}


def run_dense(V, F):
    """The tour: dense L, boundary rows replaced by identity rows, np.linalg.solve."""
    t0 = clock()
    W = nt.cotangent_weights(V, F).toarray()
    L = np.diag(W.sum(axis=1)) - W
    B = nt.boundary_loop(F)
    Z = nt.map_to_circle(V, B, spacing="arclength")
    L1 = L.copy()
    L1[B, :] = 0
    L1[B, B] = 1
    R = np.zeros((len(V), 2))
    R[B] = Z
    UV = np.linalg.solve(L1, R)
    return {"time": clock() - t0}, UV


def warm_up(method):
    """One tiny solve with the method's backend before the clock: loads its
    shared libraries (MKL: 0.1 to 0.3 s) and starts its threads, as the
    imports are done before the clock for every method, libigl included."""
    solver = method.split(":")[1].partition("+")[0] if ":" in method else None
    if solver is None:
        return
    k = 4
    x, y = np.meshgrid(np.linspace(0, 1, k), np.linspace(0, 1, k))
    V = np.column_stack([x.ravel(), y.ravel(), np.zeros(k * k)])
    i = np.arange(k * k).reshape(k, k)
    a, b, c, d = i[:-1, :-1].ravel(), i[:-1, 1:].ravel(), i[1:, 1:].ravel(), i[1:, :-1].ravel()
    F = np.concatenate([np.c_[a, b, c], np.c_[a, c, d]])
    B = nt.boundary_loop(F)
    L = nt.laplacian(nt.cotangent_weights(V, F))
    for s in ([solver] if solver != "auto" else nt.available_solvers()):
        nt.HarmonicSolver(L, B, solver=s, V=V, ordering="geometric" if s != "amg" else "auto").solve(V[B, :2])


def worker(spec):
    """Run one method on one mesh and print a JSON line."""
    level, method = spec["level"], spec["method"]
    nt.available_solvers()  # import the backends before the clock (pypardiso: 1.2 s)
    warm_up(method)
    V, F = mesh(level)
    out = {"level": level, "method": method, "n": len(V), "m": len(F),
           "rss_before_mb": maxrss_mb()}
    if method == "libigl":
        res, _ = run_libigl(V, F)
    elif method == "tour-dense":
        res, _ = run_dense(V, F)
    elif method.startswith("nt:"):
        solver = method.split(":")[1]
        res, (UV, L, B, Z) = run_nt(V, F, solver, positions=not spec.get("no_v"))
        out["peak_mb"] = maxrss_mb()
        if spec.get("accuracy"):
            import igl

            ref = igl.harmonic(V, F, B, Z, 1)
            res["err_vs_igl"] = float(np.abs(UV - ref).max())
            res["boundary_exact"] = bool(np.array_equal(UV[B], Z))
    elif method.startswith("bare:"):
        A, rhs, X = interior_system(V, F)
        out["rss_before_mb"] = maxrss_mb()
        solver, _, geo = method[5:].partition("+")
        res = run_bare(A, rhs, solver, X if geo else None)
    else:
        raise ValueError(f"unknown method {method!r}")
    out.update(res)
    out.setdefault("peak_mb", maxrss_mb())
    print("RESULT " + json.dumps(out), flush=True)


def spawn(spec, timeout):
    cmd = [sys.executable, os.path.abspath(__file__), "--worker", json.dumps(spec)]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {**spec, "error": f"timeout after {timeout} s"}
    for line in proc.stdout.splitlines():
        if line.startswith("RESULT "):
            return json.loads(line[7:])
    tail = (proc.stderr or proc.stdout).strip().splitlines()[-1:] or ["no output"]
    return {**spec, "error": f"exit {proc.returncode}: {tail[0][:200]}"}


# -- in-process measurements ---------------------------------------------------

def best_of(f, repeat=3):
    times = []
    for _ in range(repeat):
        t0 = clock()
        f()
        times.append(clock() - t0)
    return min(times)


def assembly_times(V, F, repeat):
    import igl

    r = {
        "nt.cotangent_weights+laplacian": best_of(lambda: nt.laplacian(nt.cotangent_weights(V, F)), repeat),
        "igl.cotmatrix": best_of(lambda: igl.cotmatrix(V, F), repeat),
        "nt.boundary_loop": best_of(lambda: nt.boundary_loop(F), repeat),
        "nt.euler_characteristic (not used by it)": best_of(lambda: nt.euler_characteristic(F), repeat),
        "igl.boundary_loop": best_of(lambda: igl.boundary_loop(F), repeat),
    }
    # same results as libigl: cotmatrix has the factor 1/2 and the opposite sign
    L = nt.laplacian(nt.cotangent_weights(V, F))
    assert abs(L + 2 * igl.cotmatrix(V, F)).max() < 1e-8 * abs(L).max()
    B, Bi = nt.boundary_loop(F), igl.boundary_loop(F)
    assert np.array_equal(B, np.roll(Bi, -int(np.argmin(Bi))))
    return r


def slider(level, solvers):
    """First solve (factor + solve) vs re-solve with a new boundary placement."""
    V, F = mesh(level)
    L = nt.laplacian(nt.cotangent_weights(V, F))
    B = nt.boundary_loop(F)
    rows = []
    for s in solvers:
        t0 = clock()
        S = nt.HarmonicSolver(L, B, solver=s, V=V)
        Y0 = S.solve(nt.map_to_square(V, B, shift=0))
        first = clock() - t0
        re = []
        for shift in (3, 7, 11):
            Z = nt.map_to_square(V, B, shift=shift)
            t1 = clock()
            Y = S.solve(Z)
            re.append(clock() - t1)
        fresh = nt.HarmonicSolver(L, B, solver=s, V=V).solve(Z)
        rows.append({"solver": S.solver, "requested": s, "n": len(V), "first": first, "resolve": min(re),
                     "ratio": min(re) / first, "same_as_fresh": float(np.abs(Y - fresh).max()),
                     "moved": float(np.abs(Y - Y0).max())})
    return rows


# -- textured rendering ----------------------------------------------------

def tour_scatter_render(V, F, UV, texture, path, seed=0):
    """The tour's textured display: 1,000 random barycentric points per face,
    coloured by a spline interpolation of the texture, one 3-D scatter per face
    (figsize 10 x 10, s=5), as in the Numerical Tours notebook."""
    import matplotlib.pyplot as plt
    from scipy import interpolate

    rng = np.random.default_rng(seed)
    fig = plt.figure(figsize=(10, 10))
    ax = fig.add_subplot(111, projection="3d")
    h, w = texture.shape[:2]
    # UV (0,0) is the bottom-left of the image (OBJ convention), row 0 its top.
    ys, xs = np.linspace(1, 0, h), np.linspace(0, 1, w)
    splines = [interpolate.RectBivariateSpline(ys[::-1], xs, texture[::-1, :, c]) for c in range(3)]
    lambd = rng.random((3, 1000))
    lambd /= lambd.sum(axis=0)
    for f in F:
        p = lambd.T @ UV[f]
        col = np.clip(np.stack([s.ev(p[:, 1], p[:, 0]) for s in splines], axis=1), 0, 1)
        P = lambd.T @ V[f]
        ax.scatter(P[:, 0], P[:, 1], P[:, 2], c=col, s=5, lw=0, alpha=1)
    ax.view_init(elev=nt.TOUR_VIEW["elev"], azim=nt.TOUR_VIEW["azim"])
    ax.axis("off")
    fig.savefig(path, dpi=100)
    plt.close(fig)


def nt_render(V, F, UV, texture, path, size=1000):
    """nt.plot_textured_mesh on the same 10 x 10 in figure, rendered at its
    1000 x 1000 pixels (size=1000) or at the function's default 500."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(10, 10))
    nt.plot_textured_mesh(V, F, UV, texture, ax=ax, size=size)
    fig.savefig(path, dpi=100)
    plt.close(fig)


def render_bench(outdir):
    import matplotlib

    matplotlib.use("Agg")
    V, F = nt.load_mesh("nefertiti")
    B = nt.boundary_loop(F)
    UV = nt.harmonic_map(nt.laplacian(nt.cotangent_weights(V, F)), B, nt.map_to_square(V, B))
    tex = nt.load_texture("astronaut")
    os.makedirs(outdir, exist_ok=True)
    a, b = os.path.join(outdir, "render_nt.png"), os.path.join(outdir, "render_tour.png")
    nt_render(V, F, UV, tex, a)  # warm-up: imports, font cache
    t_nt = best_of(lambda: nt_render(V, F, UV, tex, a), 3)
    t_500 = best_of(lambda: nt_render(V, F, UV, tex, a.replace(".png", "_500.png"), size=500), 3)
    t0 = clock()
    tour_scatter_render(V, F, UV, tex, b)
    t_tour = clock() - t0
    return {"mesh": "nefertiti", "faces": len(F), "figsize": [10, 10], "dpi": 100,
            "nt_render_textured": t_nt, "tour_scatter": t_tour, "speedup": t_tour / t_nt,
            "nt_render_textured_size500": t_500, "speedup_size500": t_tour / t_500,
            "images": [a, b]}


# -- report ------------------------------------------------------------------

def table(results):
    by = {}
    for r in results:
        by.setdefault(r["level"], {})[r["method"]] = r
    lines = ["| n | m | method | time (s) | libigl / time | time / bare | peak RSS (MB) | vs igl.harmonic |",
             "|---:|---:|---|---:|---:|---:|---:|---|"]
    for level in sorted(by):
        rows = by[level]
        igl_t = rows.get("libigl", {}).get("time")
        bares = [r["time"] for k, r in rows.items() if k.startswith("bare:") and "time" in r]
        bare_best = min(bares) if bares else None
        for name, r in rows.items():
            if "error" in r:
                lines.append(f"| {r.get('n', '')} | {r.get('m', '')} | {name} | {r['error']} | | | | |")
                continue
            t = r["time"]
            vs_igl = f"{igl_t / t:.2f}x" if igl_t else ""
            vs_bare = f"{t / bare_best:.2f}" if bare_best and not name.startswith("bare:") else ""
            if name.startswith("bare:") and bare_best:
                vs_bare = f"{t / bare_best:.2f}"
            acc = ""
            if "err_vs_igl" in r:
                acc = f"{r['err_vs_igl']:.1e}" + (", B exact" if r.get("boundary_exact") else ", B NOT exact")
            label = name + (f" ({r['used']})" if r.get("used") and name.endswith(":auto") else "")
            if r.get("ordering") == "geometric":
                label += " +geo"
            lines.append(f"| {r['n']} | {r['m']} | {label} | {t:.2f} | {vs_igl} | {vs_bare} | "
                         f"{r['peak_mb']:.0f} | {acc} |")
    return "\n".join(lines)


def stages_table(results):
    lines = ["| n | method | weights | laplacian | boundary | placement | solve (factor; of which ordering) "
             "| boundary / solve |",
             "|---:|---|---:|---:|---:|---:|---:|---:|"]
    for r in results:
        if r["method"].startswith("nt:") and "solve" in r:
            lines.append(f"| {r['n']} | {r['method']} ({r['used']}) | {r['weights']:.2f} | {r['laplacian']:.2f} | "
                         f"{r['boundary']:.2f} | {r['placement']:.3f} | {r['solve']:.2f} ({r['factor']:.2f}; "
                         f"{r.get('ordering_seconds', 0):.2f}) | {r['boundary'] / r['solve']:.3f} |")
    return "\n".join(lines)


def plot(results, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5))
    methods = sorted({r["method"] for r in results})
    colors = plt.get_cmap("tab20").colors
    for k, name in enumerate(methods):
        pts = sorted((r["n"], r["time"]) for r in results if r["method"] == name and "time" in r)
        if pts:
            n, t = zip(*pts)
            style = "--" if name.startswith("bare:") else "-"
            kw = ({"color": "black", "linewidth": 2.5} if name == "libigl"
                  else {"color": colors[(2 * k) % 20 + (k // 10) % 2]})
            ax.loglog(n, t, style, marker="o", label=name, **kw)
    ax.set_xlabel("vertices n")
    ax.set_ylabel("wall time (s)")
    ax.set_title("Fixed-boundary harmonic map, nefertiti-dense subdivided")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def cpu_name():
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--worker", help=argparse.SUPPRESS)
    p.add_argument("--levels", type=int, nargs="*", default=[0, 1, 2, 3, 4],
                   help="subdivision levels (0 = 4,565 vertices ... 4 = 1.15M); default 0-4")
    p.add_argument("--solvers", nargs="+", default=None,
                   help="backends to run (default: all installed, and 'auto')")
    p.add_argument("--bare", choices=["all", "fastest", "none"], default="all",
                   help="which bare factor+solve runs: every solver, or only pardiso/cholmod/cvxopt")
    p.add_argument("--superlu-max", type=int, default=300_000,
                   help="run the bare SuperLU factorizations up to this many vertices (default "
                        "300000; at 1.15M COLAMD takes ~3 min and 4 GB here); 0: no limit")
    p.add_argument("--no-igl", action="store_true", help="skip libigl")
    p.add_argument("--no-v", action="store_true",
                   help="the nt: methods without V, as the README calls harmonic_map (the "
                        "backend's own order instead of the geometric one)")
    p.add_argument("--dense-max", type=int, default=5000,
                   help="run the tour's dense solve up to this many vertices (default 5000)")
    p.add_argument("--accuracy-max-level", type=int, default=3,
                   help="check every nt solver against igl.harmonic up to this level")
    p.add_argument("--slider-level", type=int, default=2, help="mesh of the re-solve test (-1: skip)")
    p.add_argument("--no-render", action="store_true", help="skip the textured rendering benchmark")
    p.add_argument("--no-assembly", action="store_true", help="skip assembly/boundary timings")
    p.add_argument("--outdir", default=os.environ.get("NT_BENCH_OUT", "bench-out"),
                   help="folder for the rendered images (default ./bench-out)")
    p.add_argument("--json", help="write all results to this JSON file")
    p.add_argument("--plot", help="write a log-log scaling plot (PNG) to this path")
    p.add_argument("--timeout", type=float, default=600, help="seconds per method run")
    p.add_argument("--repeat", type=int, default=1,
                   help="runs per method, the fastest kept (default 1): on a shared machine "
                        "times are noisy, and a run just after a large process exits is often "
                        "slower")
    a = p.parse_args(argv)
    if a.worker:
        worker(json.loads(a.worker))
        return
    t_start = clock()
    installed = nt.available_solvers()
    solvers = a.solvers or ["auto", *installed]
    bare_solvers = [s for s in installed if s in solvers or "auto" in solvers]
    if a.bare == "fastest":
        bare_solvers = [s for s in bare_solvers if s in ("pardiso", "cholmod", "cvxopt")] or bare_solvers[:1]
    elif a.bare == "none":
        bare_solvers = []
    info = {"date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
            "machine": f"{cpu_name()}, {os.cpu_count()} cores, "
                       f"{platform.system()} {platform.release()}",
            "python": platform.python_version(), "numpy": np.__version__,
            "installed_solvers": installed}
    try:
        import igl  # noqa: F401
        from importlib.metadata import version

        info["libigl"] = version("libigl")
    except Exception:  # noqa: BLE001
        a.no_igl = True
    print(f"# {info['date']}, {info['machine']}, solvers {', '.join(installed)}", flush=True)
    results, assembly = [], {}
    for level in a.levels:
        V, F = mesh(level)
        n = len(V)
        print(f"## level {level}: n = {n}, m = {len(F)}", flush=True)
        if not a.no_assembly:
            assembly[n] = assembly_times(V, F, 3)
            for k, v in assembly[n].items():
                print(f"   {k:40s} {v:8.3f} s", flush=True)
        del V, F
        methods = ([] if a.no_igl else ["libigl"]) + [f"nt:{s}" for s in solvers] \
            + [f"bare:{s}" for s in bare_solvers] \
            + [f"bare:{s}+geo" for s in bare_solvers if s != "amg"] \
            + (["tour-dense"] if n <= a.dense_max else [])
        if a.superlu_max and n > a.superlu_max:
            methods = [m for m in methods if not m.startswith("bare:superlu")]
        for m in methods:
            spec = {"level": level, "method": m, "no_v": a.no_v,
                    "accuracy": (not a.no_igl) and m.startswith("nt:")
                    and level <= a.accuracy_max_level}
            runs = [spawn(spec, a.timeout) for _ in range(a.repeat)]
            ok = [x for x in runs if "time" in x]
            r = min(ok, key=lambda x: x["time"]) if ok else runs[0]
            r["runs"] = [round(x["time"], 3) for x in ok]
            results.append(r)
            msg = r.get("error") or f"{r['time']:.2f} s, peak {r['peak_mb']:.0f} MB" + (
                f", err vs igl {r['err_vs_igl']:.1e}" if "err_vs_igl" in r else "")
            print(f"   {m:16s} {msg}", flush=True)
    report = {"info": info, "results": results,
              "assembly": {str(k): v for k, v in assembly.items()}}
    if a.slider_level >= 0:
        report["slider"] = slider(a.slider_level, ["auto", *(s for s in solvers if s != "auto")])
    if not a.no_render:
        report["render"] = render_bench(a.outdir)
    report["total_seconds"] = clock() - t_start
    print()
    print(table(results))
    print()
    print(stages_table(results))
    if report.get("slider"):
        print("\nSlider (map_to_square, new shift, same B):")
        print("| n | solver | first solve (s) | re-solve (s) | ratio | re-solve vs fresh |")
        print("|---:|---|---:|---:|---:|---:|")
        for r in report["slider"]:
            name = f"auto ({r['solver']})" if r.get("requested") == "auto" else r["solver"]
            print(f"| {r['n']} | {name} | {r['first']:.3f} | {r['resolve']:.4f} | "
                  f"{r['ratio']:.3f} | {r['same_as_fresh']:.1e} |")
    if report.get("render"):
        r = report["render"]
        print(f"\nTextured rendering, {r['mesh']} ({r['faces']} faces), 10 x 10 in at 100 dpi: "
              f"plot_textured_mesh(size=1000) {r['nt_render_textured']:.2f} s "
              f"(size=500: {r['nt_render_textured_size500']:.2f} s), tour scatter "
              f"{r['tour_scatter']:.1f} s, speedup {r['speedup']:.1f}x "
              f"({r['speedup_size500']:.1f}x); images in {a.outdir}")
    print(f"\ntotal {report['total_seconds']:.0f} s")
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(report, fh, indent=1)
    if a.plot:
        plot(results, a.plot)


if __name__ == "__main__":
    main()
