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

``jobs=1``      the meshes one after the other in this process (the baseline;
                what ``nt-param FOLDER --jobs 1`` runs, and the default for
                a single mesh)
``jobs=N``      a pool of N processes, one per mesh at a time (``--jobs``)
``dask:N``      a ``LocalCluster(n_workers=N, threads_per_worker=1)`` started
                under ``nt_toolbox.batch.DASK_CONFIG``, as docs/cli.md says to
                start a cluster for batches, before the clock (its start-up
                time is printed apart)
``dask-defaults:N``  (``--dask-defaults``) the same cluster with Dask's own
                configuration (its nanny's ``MALLOC_TRIM_THRESHOLD_=65536``,
                the workers' profiler, the event loops' 20 ms tick)

Each cluster runs in a process of its own, started before the first round:
a LocalCluster's scheduler and nannies are threads of the process that
starts it, and would share this one (and its GIL) with ``jobs=1``.

With ``--repeat R`` the configurations run in R rounds, each round one run
of each in turn (``jobs=1``, ``jobs=N``, ``dask:N``, ...; each into a fresh
OUTDIR, the clusters started once), so that a change of the host's load
falls on all of them alike; the best time of each is kept. Every process
imports the package of this checkout: PYTHONPATH is set to it (a
forkserver of Python 3.11 does not take the caller's ``sys.path``), and
checked.

Printed for each run: the wall time, meshes per second, the sums of the
per-mesh times and of their CPU times (``BatchRecord.cpu_seconds``: below
the wall time when the mesh waited for a core that another process held;
above the same sum for ``jobs=1`` when the same work ran slower), the
workers' idle time (workers x wall time - the sum of the per-mesh times:
the hand-offs between meshes, the tail when one worker has nothing left,
and the work outside the meshes, such as hashing the inputs), and the
machine's own ceiling just before and just after the run: how much more a
pure-Python loop (no file, no BLAS, no large array) gets done in N
processes at once than in one, over 0.5 s each. On a machine to itself
that is N; other processes, or virtual CPUs that share a core of the host,
make it less, and no batch of N workers can beat it. Then the speed-up of
the best times over ``jobs=1``, and the load average before and after.

Usage::

    NT_TOOLBOX_DATA=/path/to/meshes python benchmarks/bench_batch.py
    python benchmarks/bench_batch.py --repeat 3 --dask-defaults          # as in the README
    python benchmarks/bench_batch.py --count 12 --workers 2 --no-dask   # quick
"""

import argparse
import contextlib
import json
import multiprocessing
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, ROOT)
sys.path.insert(0, HERE)
# the pool's forkserver and Dask's workers read PYTHONPATH, not this sys.path
os.environ["PYTHONPATH"] = os.pathsep.join([ROOT] + [p for p in os.environ.get(
    "PYTHONPATH", "").split(os.pathsep) if p])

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


def _loop(until):
    """Rounds of a pure-Python loop done between now and ``until`` (a
    time.time()), from ``until - CEILING_SECONDS`` on."""
    while time.time() < until - CEILING_SECONDS:
        time.sleep(0.001)
    rounds = 0
    while time.time() < until:
        s = 0
        for i in range(20_000):
            s += i * i
        rounds += 1
    return rounds


CEILING_SECONDS = 0.5


def ceiling(pool, n):
    """How much more work ``n`` processes of ``pool`` do at once than one,
    on a pure-Python loop over CEILING_SECONDS (the best case for a batch)."""
    def together(k):
        until = time.time() + 0.2 + CEILING_SECONDS  # all start at the same instant
        return sum(pool.map(_loop, [until] * k, chunksize=1))

    return together(n) / together(1)


def package_of_workers():
    """Where a fresh process (a pool's or a Dask worker's) imports nt_toolbox from."""
    code = "import nt_toolbox; print(nt_toolbox.__file__)"
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True, cwd=tempfile.gettempdir()).stdout.strip()


def timed(label, workers, inputs, outdir, pool, **kwargs):
    before = ceiling(pool, workers)
    start = time.perf_counter()
    records = nt.parameterize_many(inputs, outdir, **kwargs)
    seconds = time.perf_counter() - start
    after = ceiling(pool, workers)
    statuses = {s: sum(r.status == s for r in records) for s in ("ok", "error", "skipped")}
    busy = sum(r.seconds or 0 for r in records)
    cpu = sum(getattr(r, "cpu_seconds", None) or 0 for r in records)  # (an older package: 0)
    print(f"  {label:>16}: {seconds:6.2f} s wall, {len(records) / seconds:5.2f} meshes/s, "
          f"per-mesh sums {busy:6.2f} s, CPU {cpu:6.2f} s, "
          f"idle {workers * seconds - busy:5.2f} s, "
          f"ceiling {before:.2f}x, {after:.2f}x  "
          f"({statuses['ok']} ok, {statuses['error']} error, {statuses['skipped']} skipped)",
          flush=True)
    return seconds, [r.status for r in records]


_CLUSTER = """
import json, sys
import dask
from dask.distributed import LocalCluster
with dask.config.set(json.loads(sys.argv[2])), LocalCluster(
        n_workers=int(sys.argv[1]), threads_per_worker=1, processes=True,
        dashboard_address=":0") as cluster:
    print(cluster.scheduler_address, flush=True)
    sys.stdin.read()  # until the benchmark closes it
"""


@contextlib.contextmanager
def dask_cluster(n, config):
    """The scheduler address of a LocalCluster of ``n`` one-thread workers,
    under ``config`` for as long as it runs (a nanny that restarts its
    worker reads the configuration then), in a process of its own: its
    scheduler and nannies (threads of the process that starts it) must not
    share this process, and its GIL, with the meshes of ``jobs=1``, nor
    their environment variables with it."""
    start = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-c", _CLUSTER, str(n), json.dumps(config)],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        address = proc.stdout.readline().strip()
        assert address, "the LocalCluster did not start"
        print(f"  (LocalCluster of {n} workers started in {time.perf_counter() - start:.1f} s)")
        yield address
    finally:
        proc.stdin.close()
        proc.wait(timeout=120)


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
                   help="rounds of the configurations, the best of each kept (default 1)")
    args = p.parse_args(argv)

    print(f"{os.cpu_count()} cores; {loadavg()}")
    found = package_of_workers()
    assert os.path.dirname(found) == os.path.dirname(nt.__file__), (found, nt.__file__)
    print(f"nt_toolbox from {os.path.dirname(nt.__file__)} here and in the workers")
    n, r, times, expected = args.workers, args.repeat, {}, None
    with tempfile.TemporaryDirectory(prefix="bench-batch-") as tmp, \
            contextlib.ExitStack() as stack:
        src = Path(tmp) / "meshes"
        src.mkdir()
        faces = collection(src, args.count, args.max_faces)
        print(f"{len(faces)} meshes, {min(faces)} to {max(faces)} faces, {sum(faces)} in all")
        # spawned: the forkserver is the pool's, and a fork would copy the locks of threads
        pool = stack.enter_context(multiprocessing.get_context("spawn").Pool(n))
        configurations = [("jobs=1", 1, {"jobs": 1}), (f"jobs={n}", n, {"jobs": n})]
        if not args.no_dask:
            address = stack.enter_context(dask_cluster(n, nt.batch.DASK_CONFIG))
            configurations.append((f"dask:{n}", n, {"client": address}))
        if args.dask_defaults:
            address = stack.enter_context(dask_cluster(n, {}))
            configurations.append((f"dask-defaults:{n}", n, {"client": address}))

        def run(label, workers, kwargs, i):
            nonlocal expected
            seconds, statuses = timed(label, workers, [src], Path(tmp) / label.replace(
                ":", "-").replace("=", "-") / str(i), pool, **kwargs)
            assert expected is None or statuses == expected, (label, statuses)
            expected = statuses
            times.setdefault(label, []).append(seconds)

        for i in range(r):
            print(f"round {i + 1} of {r}:")
            for label, workers, kwargs in configurations:
                run(label, workers, kwargs, i)
        print(f"speed-up over jobs=1 (best of {r} each):")
        one = min(times["jobs=1"])
        for label, seconds in times.items():
            print(f"  {label:>16}: {min(seconds):7.2f} s, {one / min(seconds):.2f}x")
    print(loadavg())


if __name__ == "__main__":
    main()
