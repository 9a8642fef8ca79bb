"""Throughput of nt-param over many meshes: one process, a pool, a Dask cluster.

The collection: the shared meshes (nefertiti, nefertiti-dense, mannequin, and
the closed or holed mushroom, torus and pig, which get a texture atlas, as
in a real collection) and 1-to-4 midpoint subdivisions of the three disks,
cycled with a random rotation each until there are ``--count`` files (40 by
default), written as OFF to a temporary folder. (mannequin's cotangent map
flips 4 triangles: with the default ``--on-flip raise`` its copies are error
rows, after the work.)

Each configuration runs ``nt.parameterize_many`` over the whole folder into
a fresh OUTDIR, with the command's default options:

``jobs=1``      the meshes one after the other in this process (the baseline)
``jobs=N``      a pool of N processes, one per mesh at a time (``--jobs``)
``dask:N``      a ``LocalCluster(n_workers=N, threads_per_worker=1)`` started
                under ``nt_toolbox.batch.DASK_CONFIG``, as docs/cli.md says to
                start a cluster for batches, before the clock (its start-up
                time is printed apart)
``dask-defaults:N``  (``--dask-defaults``) the same cluster with Dask's own
                configuration (its nanny's ``MALLOC_TRIM_THRESHOLD_=65536``,
                the workers' profiler); last, since that nanny leaves the
                variable in this process's environment

With ``--repeat R`` each configuration runs R times, one after the other
(each into a fresh OUTDIR, the clusters started once), and its best time
is kept. Printed: the wall time, meshes per second, the sum of the per-mesh
times, the workers' idle time (workers x wall time - that sum: the hand-offs
between meshes, the tail when one worker has nothing left, and the work
outside the meshes, such as hashing the inputs), and the speed-up of the best times over ``jobs=1`` in the same run,
plus the load average before and after (a loaded machine makes the
speed-ups meaningless).

Usage::

    NT_TOOLBOX_DATA=/path/to/meshes python benchmarks/bench_batch.py
    python benchmarks/bench_batch.py --repeat 3 --dask-defaults          # as in the README
    python benchmarks/bench_batch.py --count 12 --workers 2 --no-dask   # quick
"""

import argparse
import contextlib
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, HERE)

import nt_toolbox as nt  # noqa: E402
from bench_harmonic import subdivide  # noqa: E402

DISKS = ("nefertiti", "mannequin", "nefertiti-dense")
OTHERS = ("mushroom", "torus", "pig")


def rotation(rng):
    """A random rotation (QR of a Gaussian matrix, determinant +1)."""
    Q, R = np.linalg.qr(rng.standard_normal((3, 3)))
    Q *= np.sign(np.diag(R))
    return Q if np.linalg.det(Q) > 0 else -Q


def collection(folder, count, max_faces, seed=0):
    """Write ``count`` OFF files to ``folder``; returns their face counts."""
    base = []
    for name in DISKS:
        V, F = nt.load_mesh(name)
        while len(F) <= max_faces:
            base.append((name, V, F))
            V, F = subdivide(V, F)
    base += [(name, *nt.load_mesh(name)) for name in OTHERS]
    rng = np.random.default_rng(seed)
    faces = []
    for i in range(count):
        name, V, F = base[i % len(base)]
        nt.write_mesh(Path(folder) / f"{i:02d}-{name}-{len(F)}.off", V @ rotation(rng).T, F)
        faces.append(len(F))
    return faces


def timed(label, workers, inputs, outdir, **kwargs):
    start = time.perf_counter()
    records = nt.parameterize_many(inputs, outdir, **kwargs)
    seconds = time.perf_counter() - start
    statuses = {s: sum(r.status == s for r in records) for s in ("ok", "error", "skipped")}
    busy = sum(r.seconds or 0 for r in records)
    print(f"  {label:>16}: {seconds:7.2f} s wall, {len(records) / seconds:5.2f} meshes/s, "
          f"sum of per-mesh times {busy:7.2f} s, idle {workers * seconds - busy:5.2f} s  "
          f"({statuses['ok']} ok, {statuses['error']} error, {statuses['skipped']} skipped)",
          flush=True)
    return seconds, records


def best(label, workers, repeat, inputs, outdir, expected=None, **kwargs):
    """The best wall time of ``repeat`` runs, each into a fresh folder under
    ``outdir``; every run must give the statuses ``expected``."""
    times = []
    for i in range(repeat):
        seconds, records = timed(label, workers, inputs, Path(outdir) / str(i), **kwargs)
        statuses = [r.status for r in records]
        assert expected is None or statuses == expected, (label, statuses)
        expected = statuses
        times.append(seconds)
    return min(times), expected


@contextlib.contextmanager
def dask_cluster(n, config):
    """A LocalCluster of ``n`` one-thread workers, under ``config`` for as long
    as it runs (a nanny that restarts its worker reads the configuration
    then)."""
    import dask
    from dask.distributed import LocalCluster

    start = time.perf_counter()
    with dask.config.set(config), LocalCluster(n_workers=n, threads_per_worker=1,
                                               processes=True, dashboard_address=":0") as cluster:
        print(f"  (LocalCluster of {n} workers started in {time.perf_counter() - start:.1f} s)")
        yield cluster


def loadavg():
    return "load average %.2f, %.2f, %.2f" % os.getloadavg()


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--count", type=int, default=40, help="meshes in the collection (default 40)")
    p.add_argument("--workers", type=int, default=2, help="processes / Dask workers (default 2)")
    p.add_argument("--max-faces", type=int, default=40_000,
                   help="largest subdivision kept, in faces (default 40,000)")
    p.add_argument("--no-dask", action="store_true", help="skip the LocalCluster")
    p.add_argument("--dask-defaults", action="store_true",
                   help="also time a LocalCluster with Dask's default configuration")
    p.add_argument("--repeat", type=int, default=1,
                   help="runs of each configuration, the best kept (default 1)")
    args = p.parse_args(argv)

    print(f"{os.cpu_count()} cores; {loadavg()}")
    with tempfile.TemporaryDirectory(prefix="bench-batch-") as tmp:
        src = Path(tmp) / "meshes"
        src.mkdir()
        faces = collection(src, args.count, args.max_faces)
        print(f"{len(faces)} meshes, {min(faces)} to {max(faces)} faces, {sum(faces)} in all")
        n, r, results = args.workers, args.repeat, {}
        results["jobs=1"], expected = best("jobs=1", 1, r, [src], Path(tmp) / "one", jobs=1)
        results[f"jobs={n}"], _ = best(f"jobs={n}", n, r, [src], Path(tmp) / "pool", expected,
                                       jobs=n)
        clusters = [] if args.no_dask else [(f"dask:{n}", nt.batch.DASK_CONFIG)]
        if args.dask_defaults:
            clusters.append((f"dask-defaults:{n}", {}))
        for label, config in clusters:
            with dask_cluster(n, config) as cluster:
                results[label], _ = best(label, n, r, [src],
                                         Path(tmp) / label.replace(":", "-"), expected,
                                         client=cluster.scheduler_address)
        print(f"speed-up over jobs=1 (same run, best of {r}):")
        for label, seconds in results.items():
            print(f"  {label:>16}: {seconds:7.2f} s, {results['jobs=1'] / seconds:.2f}x")
    print(loadavg())


if __name__ == "__main__":
    main()
