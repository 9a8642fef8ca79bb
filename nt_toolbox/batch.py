"""Many meshes: the work of ``nt-param`` over files, folders and datasets.

:func:`parameterize_many` gives every mesh the files that ``nt-param`` writes
for one (:mod:`nt_toolbox.cli` does the work of one mesh), on this machine
in a pool of processes or on a Dask cluster, and keeps a table of what was
done in ``OUTDIR/summary.csv``. It finishes every input whatever fails, and
a second run skips the meshes whose outputs are up to date.

How a run resumes
-----------------
After a mesh's files are written (all together, each through a temporary
file and a rename), a small manifest is written beside them, last and
atomically: ``OUTDIR/.nt-param/NAME.json``, with the SHA-256 of the input
file, of the options (the texture file's bytes and the package version
included) and of every output. A later run skips the mesh only when all
three still match, so a changed input, other options, an output deleted or
cut short, or a run stopped while it replaced the files, are done again
(the manifest of a previous run then no longer matches its outputs).

Processes
---------
``jobs`` worker processes, started from a forkserver that has imported the
package once, each do one mesh at a time, the largest files first (so that
the meshes left for the end, when some workers have nothing more to do,
are small ones), with the next one queued in its pipe, as on Dask (below).
A worker whose peak resident memory has passed :data:`RECYCLE_MB` ends
after its mesh, and a new one takes its place (and the mesh queued on it),
so the memory of a large mesh goes back to the system before the next one
starts; a worker that dies (killed, out of memory) makes one error row
rather than stopping the batch. Each worker's BLAS and solver threads are
limited to its share of the cores (cores // jobs, at least one).
``jobs=1`` runs the meshes one after the other in the calling process.

Dask
----
With ``client``, the meshes go to the cluster's workers, the largest files
first, two per worker at a time: one that it runs and one queued behind it,
which it starts as soon as the first ends, without waiting for this
process to hear of it and send another. A worker of one thread runs one
task at a time, and a queued task holds only the path of its mesh, so each
mesh still has its worker's memory to itself. Dask's nanny starts its workers with
``MALLOC_TRIM_THRESHOLD_=65536`` (its ``distributed.nanny.pre-spawn-environ``):
a malloc parameter set explicitly stops glibc from raising its threshold
for memory mapping (128 KiB) to the size of the blocks freed, so that
every larger array of a mesh is mapped, touched in a page at a time, and
unmapped when it is freed, and a mesh takes longer (benchmarks/README.md).
:data:`DASK_CONFIG` leaves the variable unset, as in a pool's workers,
turns off the workers' sampling profiler (a thread that takes the GIL every
10 ms), and checks the health of each event loop (the scheduler's, the
nannies', the workers') every second rather than every 20 ms: on a machine
where the cluster shares the cores with its workers, what the cluster does
besides the meshes is taken from them. It applies to the workers started
under it: ``with dask.config.set(DASK_CONFIG):`` around the whole life of
a ``LocalCluster`` (a nanny that restarts its worker reads it again), or
the same keys in the Dask YAML configuration where ``dask worker`` starts
(docs/cli.md). A cluster that is running already is used as it is.
"""

import argparse
import collections
import contextlib
import csv
import dataclasses
import functools
import hashlib
import io
import json
import os
import pickle
import signal
import sys
import time
import warnings
from pathlib import Path

from . import cli
from ._validate import check_bool
from .datasets import _sha256

__all__ = ["parameterize_many", "BatchRecord", "SUMMARY_COLUMNS", "DASK_CONFIG"]

#: The columns of ``OUTDIR/summary.csv``, one row per input.
SUMMARY_COLUMNS = ("input", "status", "seconds", "vertices", "faces", "method", "flipped",
                   "conformal_mean", "message", "output")

MESH_SUFFIXES = {".off", ".obj"}
MANIFESTS = ".nt-param"  # the folder of the manifests, in OUTDIR
SUMMARY = "summary.csv"
SCHEDULER_TIMEOUT = 5.0  # seconds to reach a Dask scheduler before failing
STOP_GRACE = 10.0  # seconds a process gets to clean up after an interrupt
RECYCLE_MB = 1024  # a pool process whose peak memory passed this ends after its mesh
QUEUED_PER_WORKER = 1  # meshes waiting on each worker (pool or Dask) behind the one it runs
#: The Dask configuration of the workers of a batch (module docstring): for
#: ``dask.config.set`` before the workers start.
DASK_CONFIG = {
    # unset rather than any value: glibc keeps adapting its mmap threshold
    "distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": None,
    # its thread takes the GIL every 10 ms from the mesh's Python code
    "distributed.worker.profile.enabled": False,
    # a check that the event loop is not blocked, for a log line and a metric:
    # every 20 ms it is most of the CPU that an idle cluster takes
    "distributed.admin.tick.interval": "1s",
}
# what the thread pools of BLAS, OpenMP and MKL read when they are loaded
_THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")

# argparse destinations that are not options of one mesh
_NOT_OPTIONS = {"mesh", "output", "jobs", "scheduler", "force", "quiet"}
_UP_TO_DATE = "up to date (same input file and options); --force redoes it"
_INTERRUPTED = "interrupted before it finished; run again to resume"


@dataclasses.dataclass(frozen=True)
class BatchRecord:
    """What became of one input of :func:`parameterize_many` (a row of
    ``summary.csv``).

    Attributes
    ----------
    input : str
        The mesh as given: a file (under its folder for a folder's meshes) or a
        dataset name.
    output : str
        Where its files are, relative to OUTDIR, without the suffixes:
        ``"sub/scan"`` for ``OUTDIR/sub/scan.obj``, ``scan_uv.png``, ...
    status : {'ok', 'error', 'skipped'}
        Done now, failed, or skipped as up to date.
    seconds : float or None
        Time of the mesh's run (for a skipped mesh, of the run that made its
        files).
    cpu_seconds : float or None
        CPU time of the process that ran the mesh, over its run (all its
        threads; None for a skipped mesh or a process that died). Below
        ``seconds`` when the mesh waited for a core that other processes
        held; the same work taking more of it means the core itself was
        slower (shared caches, or a virtual machine's host).
    vertices, faces : int or None
        Sizes of the mesh (None when it could not be read).
    method : str
        The ``--method``.
    flipped : int or None
        Triangles flipped by the map (``nt.distortion(...).summary()["flipped"]``).
    conformal_mean : float or None
        Area-weighted mean of the conformal distortion s1/s2 (1 is conformal).
    message : str
        For an error, the message that ``nt-param`` prints for that mesh
        alone; else the warnings, or why the mesh was skipped.
    warnings : tuple of str
        The warnings of the run, one line each.
    files : dict
        ``{key: path}`` of the files written (the report's ``"files"``).
    """

    input: str
    output: str
    status: str
    seconds: float | None = None
    cpu_seconds: float | None = None
    vertices: int | None = None
    faces: int | None = None
    method: str = ""
    flipped: int | None = None
    conformal_mean: float | None = None
    message: str = ""
    warnings: tuple = ()
    files: dict = dataclasses.field(default_factory=dict)

    def row(self):
        """The values of :data:`SUMMARY_COLUMNS`, empty strings for None.

        Examples
        --------
        >>> import nt_toolbox as nt
        >>> nt.BatchRecord(input="pig", output="pig", status="error", method="harmonic",
        ...                message="the mesh is not a disk").row()
        ['pig', 'error', '', '', '', 'harmonic', '', '', 'the mesh is not a disk', 'pig']
        """
        values = dataclasses.asdict(self)
        values["seconds"] = None if self.seconds is None else round(self.seconds, 4)
        return ["" if values[c] is None else values[c] for c in SUMMARY_COLUMNS]


@dataclasses.dataclass(frozen=True)
class _Task:
    """One mesh to do: where it comes from and where its files go."""

    index: int  # its place among the inputs
    input: str  # as given (BatchRecord.input)
    spec: str  # what cli._load_mesh reads: the input, absolute for a Dask worker
    folder: str  # the folder of its files: OUTDIR or a subfolder
    stem: str  # NAME of its files
    output: str  # folder / stem relative to OUTDIR (BatchRecord.output)
    manifest: str
    is_file: bool
    input_sha256: str | None = None
    input_bytes: int = 0  # the size of the mesh file: what the pool and Dask order by

    def absolute(self):
        """The same task with absolute paths, for a Dask worker (which runs in
        a working directory of its own)."""
        spec = os.path.abspath(self.spec) if self.is_file else self.spec
        return dataclasses.replace(self, spec=spec, folder=os.path.abspath(self.folder),
                                   manifest=os.path.abspath(self.manifest))


# --------------------------------------------------------------------------
# The options of one mesh: those of nt-param, parsed by its own parser.


def _namespace(options):
    """``nt-param``'s options as an argparse Namespace, checked as the
    command checks them (choices, types, options that do not go together).

    The keywords are the command's options with dashes as underscores
    (``on_flip="fallback"``, ``geometry_image=64``, ``render=True``).
    """
    parser = cli.build_parser()

    def refuse(message):
        raise cli.OptionError(message)

    parser.error = refuse  # the API raises where the command prints and exits
    defaults = vars(parser.parse_args(["-o", "_"]))
    known = sorted(set(defaults) - _NOT_OPTIONS)
    argv = ["-o", "_"]
    for key, value in options.items():
        if key not in known:
            raise TypeError(f"parameterize_many() got an unexpected option {key!r}; "
                            f"the options are {', '.join(known)}")
        if value is None:
            continue
        flag = "--" + key.replace("_", "-")
        if defaults[key] is False:  # an on/off option
            argv += [flag] if check_bool(value, key) else []
        else:
            argv.append(f"{flag}={os.fspath(value) if isinstance(value, os.PathLike) else value}")
    args = parser.parse_args(argv)
    with _refused():
        cli._resolve(args)
    return args


@contextlib.contextmanager
def _refused():
    """A check made before any work fails as options that cannot run (an
    OptionError, exit status 2), whatever CLIError it raised."""
    try:
        yield
    except cli.OptionError:
        raise
    except cli.CLIError as exc:
        raise cli.OptionError(str(exc)) from None


def _options_digest(base):
    """SHA-256 of what the outputs depend on besides the mesh: the options,
    the texture file's bytes, the package version."""
    from . import __version__

    described = {"options": {k: v for k, v in base.items() if k != "name"},
                 "nt_toolbox": __version__}
    texture = base.get("texture")
    if texture is not None and Path(texture).is_file():
        described["texture_sha256"] = _sha256(texture)
    text = json.dumps(described, sort_keys=True, default=str)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


# --------------------------------------------------------------------------
# Inputs: files, folders, dataset names -> tasks with distinct output names.


def _as_inputs(inputs):
    if isinstance(inputs, (str, bytes, os.PathLike)):
        inputs = [inputs]
    try:
        inputs = [os.fsdecode(i) if isinstance(i, (bytes, os.PathLike)) else i for i in inputs]
    except TypeError:
        raise TypeError(f"inputs must be a path, a dataset name or a list of them; got "
                        f"{type(inputs).__name__}") from None
    for item in inputs:
        if not isinstance(item, str):
            raise TypeError(f"inputs must hold paths or dataset names; got {type(item).__name__}")
    if not inputs:
        raise ValueError("inputs is empty: expected mesh files, folders or dataset names")
    return inputs


def _folder_meshes(folder, outdir):
    """The .off and .obj files under ``folder``, in sorted order of their
    relative paths; hidden entries and OUTDIR itself are left out (a run
    with OUTDIR inside the folder must not take its own OBJ outputs)."""
    skip = os.path.realpath(outdir)
    found = []

    def unreadable(exc):
        raise OSError(exc.errno, f"cannot read the folder {exc.filename}: {exc.strerror}")

    for root, dirs, files in os.walk(folder, onerror=unreadable):
        dirs[:] = sorted(d for d in dirs if not d.startswith(".")
                         and os.path.realpath(os.path.join(root, d)) != skip)
        for name in files:
            if not name.startswith(".") and Path(name).suffix.lower() in MESH_SUFFIXES:
                found.append(Path(root, name).relative_to(folder))
    return sorted(found, key=lambda p: p.as_posix())


def _stem(name):
    """OBJ's mtllib line separates names by spaces: whitespace becomes '_'."""
    return "".join("_" if ch.isspace() else ch for ch in name)


def _sources(inputs, outdir):
    """``[(input, subfolder, stem, is_file)]``: every mesh of the inputs, a
    file given twice (or also through its folder) once."""
    from .datasets import dataset_names

    datasets = dataset_names()["meshes"]
    sources, seen = [], set()
    for spec in inputs:
        path = Path(spec)
        if path.is_dir():
            found = _folder_meshes(path, outdir)
            if not found:
                raise ValueError(f"the folder {spec} holds no .off or .obj file")
            items = [(str(path / rel), rel.parent.as_posix(), rel.stem) for rel in found]
        elif path.is_file():
            items = [(spec, ".", path.stem)]
        elif spec in datasets:
            sources.append((spec, ".", _stem(spec), False))
            continue
        elif path.suffix.lower() in MESH_SUFFIXES or os.sep in spec or (
                os.altsep and os.altsep in spec):
            raise FileNotFoundError(f"no mesh file at {spec}")
        else:
            raise ValueError(f"MESH {spec!r} is neither a file, a folder nor a dataset name; "
                             f"datasets: {', '.join(datasets)}")
        for name, sub, stem in items:
            key = os.path.realpath(name)
            if key not in seen:
                seen.add(key)
                sources.append((name, sub, _stem(stem), True))
    return sources


def _tasks(sources, outdir, name):
    """Tasks with distinct outputs: a name taken already, even by another
    folder's mesh or in another case, gets ``-2``, ``-3``, ... in input order."""
    outdir = Path(outdir)
    taken, tasks = set(), []
    for index, (given, sub, stem, is_file) in enumerate(sources):
        stem = name or stem
        candidate, k = stem, 1
        while (sub, candidate.casefold()) in taken:
            k += 1
            candidate = f"{stem}-{k}"
        taken.add((sub, candidate.casefold()))
        output = candidate if sub == "." else f"{sub}/{candidate}"
        tasks.append(_Task(index=index, input=given, spec=given, folder=str(outdir / sub),
                           stem=candidate, output=output, is_file=is_file,
                           manifest=str(outdir / MANIFESTS / f"{output}.json")))
    return tasks


def _check_tasks(tasks, base):
    """No output is an input (a mesh, the texture): found before any work."""
    inputs = [t.spec for t in tasks if t.is_file]
    if Path(base["texture"]).is_file():
        inputs.append(base["texture"])
    ids = cli._file_ids(inputs)
    for task in tasks:
        args = argparse.Namespace(**base, mesh=task.spec, output=task.folder, name=task.stem)
        cli._check_outputs(cli._output_files(args), ids)


def _with_input(task):
    """The task with the SHA-256 and the size of its mesh file; None and 0
    when it cannot be read now (the run then fails with the reader's own
    message)."""
    try:
        if task.is_file:
            path = task.spec
        else:
            from .datasets import mesh_path

            path = mesh_path(task.spec)
        return dataclasses.replace(task, input_sha256=_sha256(path),
                                   input_bytes=os.path.getsize(path))
    except (OSError, ValueError, RuntimeError):
        return task


# --------------------------------------------------------------------------
# Manifests: written last, after every output of a mesh.


def _up_to_date(task, digest):
    """The record of the run that made the task's outputs, when the input
    file, the options and every output are still the same; else None."""
    if task.input_sha256 is None:
        return None
    try:
        manifest = json.loads(Path(task.manifest).read_text(encoding="utf-8"))
        if (manifest["input_sha256"], manifest["options_sha256"]) != (task.input_sha256, digest):
            return None
        folder = Path(task.folder)
        for rel, sha in manifest["outputs"].items():
            if _sha256(folder / rel) != sha:
                return None
        record = dict(manifest["record"])
        record["files"] = {k: str(folder / rel) for k, rel in record["files"].items()}
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None
    return BatchRecord(input=task.input, output=task.output, status="skipped",
                       message=_UP_TO_DATE, **record)


def _write_manifest(task, digest, record):
    from .mesh_io import atomic_write_files

    folder = Path(task.folder)
    outputs = {os.path.relpath(p, folder): _sha256(p) for p in record.files.values()}
    kept = {k: getattr(record, k) for k in ("seconds", "vertices", "faces", "method", "flipped",
                                            "conformal_mean")}
    kept["files"] = {k: os.path.relpath(p, folder) for k, p in record.files.items()}
    manifest = {"input": task.input, "input_sha256": task.input_sha256,
                "options_sha256": digest, "outputs": outputs, "record": kept}
    path = Path(task.manifest)
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_files([(path, (json.dumps(manifest, indent=1) + "\n").encode("utf-8"))])


def _process(task, base, digest, progress=None):
    """Do one mesh: its files, then its manifest. Returns its BatchRecord;
    a failure is an error record (an interrupt is not caught)."""
    start, start_cpu = time.perf_counter(), time.process_time()
    args = argparse.Namespace(**base, mesh=task.spec, output=task.folder, name=task.stem)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            with cli._downloads_unlogged():
                report = cli._run(args, progress or cli._Progress(True, None))
        except Exception as exc:
            return BatchRecord(input=task.input, output=task.output, status="error",
                               seconds=time.perf_counter() - start,
                               cpu_seconds=time.process_time() - start_cpu, method=base["method"],
                               message=cli._error_message(exc),
                               warnings=_warning_lines(caught))
    lines = _warning_lines(caught)
    measures = report.get("distortion") or {}  # none for a closed remesh
    record = BatchRecord(input=task.input, output=task.output, status="ok",
                         seconds=time.perf_counter() - start,
                         cpu_seconds=time.process_time() - start_cpu, vertices=report["vertices"],
                         faces=report["faces"], method=base["method"],
                         flipped=measures.get("flipped"),
                         conformal_mean=measures.get("conformal", {}).get("mean"),
                         message="; ".join(lines), warnings=lines, files=dict(report["files"]))
    try:
        _write_manifest(task, digest, record)
    except OSError as exc:  # the outputs are written, and done again next time
        return dataclasses.replace(record, status="error", message=cli._error_message(exc))
    return record


def _warning_lines(caught):
    """The first line of each warning caught, as a tuple."""
    return tuple((str(w.message).strip().splitlines() or [w.category.__name__])[0]
                 for w in caught)


# --------------------------------------------------------------------------
# Runners: here, a pool of processes, a Dask cluster. Each calls
# done(task, record) as the meshes finish.


def _run_here(tasks, base, digest, done, steps):
    """One after the other in this process; ``steps()`` is a fresh
    cli._Progress for each mesh (its timings go to that mesh's report)."""
    for task in tasks:
        done(task, _process(task, base, digest, steps()))


def _context():
    import multiprocessing

    if "forkserver" not in multiprocessing.get_all_start_methods():
        return multiprocessing.get_context("spawn")
    ctx = multiprocessing.get_context("forkserver")
    # imported once by the server, so that a worker starts in milliseconds;
    # a fork of a process without threads, unlike a fork of the caller
    # (whose BLAS or Dask threads may hold locks)
    ctx.set_forkserver_preload(["nt_toolbox.batch", "nt_toolbox.plotting", "matplotlib.figure",
                                "matplotlib.backends.backend_agg", "PIL.Image", "pooch",
                                "skimage.io", "skimage.data._fetchers"])
    return ctx


def _peak_mb():
    """The peak resident memory of this process, in MB (None if unknown)."""
    try:
        import resource
    except ImportError:  # (Windows)
        return None
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # KB; bytes on macOS
    return peak / (2**20 if sys.platform == "darwin" else 2**10)


def _child(conn, cwd, work, threads, recycle_mb):
    """A pool process: ``work(task)`` for one mesh at a time, each record
    sent back, until told to stop or until its peak memory passes
    ``recycle_mb`` (then it ends after its mesh, and gives the memory back
    to the system).

    Its BLAS, OpenMP and MKL (PARDISO) run ``threads`` threads, so that
    ``jobs`` processes of a large solve share the cores rather than each
    taking them all. It works in the caller's folder (the forkserver's may
    differ), so that the paths, and the messages that name them, are those
    given. Ctrl-C on a terminal reaches every process of the group; only
    the parent acts on it, and stops the workers with SIGTERM, which
    unwinds the mesh being done (temporary files removed, renames undone)
    as an interrupt would.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _terminated)
    try:
        _limit_threads(threads)
        os.chdir(cwd)
        while (task := conn.recv()) is not None:
            record = work(task)
            peak = _peak_mb()
            retire = peak is None or peak > recycle_mb
            conn.send((record, retire))
            if retire:
                break
    except (KeyboardInterrupt, EOFError):  # stopped, or the parent is gone
        sys.exit(130)
    finally:
        conn.close()


def _limit_threads(threads):
    """At most ``threads`` threads in the BLAS, OpenMP and MKL of this
    process: those loaded already (NumPy's and SciPy's, by the forkserver)
    through threadpoolctl, those loaded later (MKL, when PARDISO first
    solves) through the variables they read then."""
    import threadpoolctl

    for name in _THREAD_VARIABLES:
        os.environ[name] = str(threads)
    threadpoolctl.threadpool_limits(limits=threads)


def _terminated(signum, frame):
    signal.signal(signal.SIGTERM, signal.SIG_IGN)  # the clean-up must not be cut short
    raise KeyboardInterrupt


class _Worker:
    """A pool process and the meshes given to it (``tasks``: the one it
    does, then those queued in its pipe, which it has not read)."""

    def __init__(self, ctx, work, threads, method):
        self.conn, theirs = ctx.Pipe()
        self.process = ctx.Process(target=_child, daemon=True,
                                   args=(theirs, os.getcwd(), work, threads, RECYCLE_MB))
        self.process.start()
        theirs.close()
        self.tasks, self.closed, self.method = collections.deque(), False, method

    def give(self, task):
        self.tasks.append(task)
        self.conn.send(task)

    def poll(self):
        """``(task, record)`` once its mesh is done, or its process died
        (then closed, as after its last mesh); None while it works. The
        meshes queued on a closed worker were not started: ``tasks``."""
        try:
            if self.conn.poll():
                record, retire = self.conn.recv()
                task = self.tasks.popleft()
                if retire:
                    self.close()
                return task, record
        except (EOFError, OSError, pickle.UnpicklingError):
            pass
        else:
            if self.process.is_alive():
                return None
        self.close()
        task = self.tasks.popleft()
        code = self.process.exitcode
        how = f"killed by signal {signal.Signals(-code).name}" if code < 0 else f"exit status {code}"
        hint = " (out of memory?)" if code == -signal.SIGKILL else ""
        return task, BatchRecord(input=task.input, output=task.output, status="error",
                                 method=self.method, message=f"its process died: {how}{hint}")

    def stop(self):
        with contextlib.suppress(OSError):
            self.conn.send(None)
        self.close()

    def close(self):
        self.process.join()
        self.conn.close()
        self.closed = True


def _run_pool(tasks, work, done, jobs, *, method):
    """``jobs`` worker processes, each with its share of the cores for its
    BLAS and solver threads (at least one), doing one mesh at a time with
    the next one queued in its pipe (QUEUED_PER_WORKER), so that it starts
    that one as soon as it ends the first, without waiting for this process
    to hear of it; while fewer meshes are left than workers, they go only
    to a worker with nothing to do, so that the last ones are not queued
    behind a long mesh while another worker waits. ``work(task)`` makes a
    task's record; a process that dies makes an error record of
    ``method``, and the meshes queued on it go back to the others."""
    from multiprocessing.connection import wait

    ctx = _context()
    threads = max(1, _cores() // jobs)
    pending, workers = list(reversed(tasks)), []

    def feed(w):
        while pending and (not w.tasks or (len(w.tasks) <= QUEUED_PER_WORKER
                                           and len(pending) >= jobs)):
            w.give(pending.pop())

    try:
        while pending or workers:
            for w in [w for w in workers if not w.tasks]:
                if pending:
                    feed(w)
                else:
                    w.stop()
                    workers.remove(w)
            for w in workers:
                feed(w)
            while pending and len(workers) < jobs:
                workers.append(_Worker(ctx, work, threads, method))
                feed(workers[-1])
            if not workers:
                break
            wait([h for w in workers for h in (w.conn, w.process.sentinel)])
            for w in list(workers):
                finished = w.poll()
                if finished is not None:
                    done(*finished)
                if w.closed:
                    pending.extend(reversed(w.tasks))  # the next to give, in their order
                    workers.remove(w)
    except BaseException:
        for task, record in _stop(workers):
            done(task, record)
        raise


def _stop(workers):
    """Stop the pool's processes (each cleans up), the stragglers killed
    after STOP_GRACE seconds; returns the ``(task, record)`` of the meshes
    that had finished."""
    finished = []
    with _sigint_ignored():
        for w in workers:
            if w.process.is_alive():
                w.process.terminate()
        deadline = time.monotonic() + STOP_GRACE
        for w in workers:
            w.process.join(max(0.0, deadline - time.monotonic()))
            if w.process.is_alive():
                w.process.kill()
                w.process.join()
            with contextlib.suppress(EOFError, OSError, pickle.UnpicklingError):
                if w.tasks and w.conn.poll():  # (a queued mesh was not started)
                    finished.append((w.tasks[0], w.conn.recv()[0]))
            w.conn.close()
    return finished


@contextlib.contextmanager
def _sigint_ignored():
    try:
        previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    except ValueError:  # not the main thread
        previous = None
    try:
        yield
    finally:
        if previous is not None:
            signal.signal(signal.SIGINT, previous)


def _absolute_texture(texture):
    return os.path.abspath(texture) if Path(texture).is_file() else texture


def _connect(client):
    """A dask.distributed Client from a Client or a scheduler address."""
    if not isinstance(client, str):
        if not all(hasattr(client, a) for a in ("submit", "nthreads", "cancel")):
            raise TypeError(f"client must be a dask.distributed.Client or a scheduler address; "
                            f"got {type(client).__name__}")
        return client, False
    try:
        from dask.distributed import Client
    except ImportError:
        raise ImportError("--scheduler needs dask.distributed: pip install "
                          "'nt_toolbox[dask]'") from None
    try:
        return Client(client, timeout=SCHEDULER_TIMEOUT, set_as_default=False), True
    except Exception as exc:
        text = str(exc).strip().splitlines()
        raise ConnectionError(f"no Dask scheduler answered at {client} within "
                              f"{SCHEDULER_TIMEOUT:g} s" + (f" ({text[0]})" if text else "")) from None


def _run_dask(tasks, work, done, client, *, method):
    """``work(task)`` on the cluster's workers: at most QUEUED_PER_WORKER + 1
    meshes per worker given at a time, so that a worker that ends a mesh
    starts the next one at once, without waiting for this process to hear
    of it and send another; the scheduler places them (the least busy
    worker first; work stealing moves a queued mesh to a worker left idle).
    A one-thread worker runs one task at a time, and a queued task holds
    only the mesh's path, so that each mesh still has the worker's memory
    to itself. A failure of the cluster (a worker that died) makes an error
    record of ``method``."""
    from dask.distributed import as_completed

    pending, futures = list(reversed(tasks)), {}
    finished = as_completed(loop=client.loop)

    def submit():
        """The meshes given out follow the workers (they may come and go)."""
        limit = (QUEUED_PER_WORKER + 1) * max(1, len(client.nthreads()))
        while pending and len(futures) < limit:
            task = pending.pop()
            future = client.submit(work, task, pure=False,
                                   key=f"nt-param-{task.index}-{os.urandom(4).hex()}")
            futures[future] = task
            finished.add(future)

    try:
        submit()
        for future in finished:
            task = futures.pop(future)
            submit()  # before the result's round trip: the worker's queue is refilled first
            try:
                record = future.result()
            except Exception as exc:  # the worker died (KilledWorker), ...
                record = BatchRecord(input=task.input, output=task.output, status="error",
                                     method=method,
                                     message=f"on the Dask cluster: {cli._error_message(exc)}")
            done(task, record)
    except BaseException:
        # what runs goes on to its end on the workers, and writes complete files;
        # a queued mesh is dropped before it starts (or, started meanwhile, also runs on)
        client.cancel(list(futures))
        raise


# --------------------------------------------------------------------------
# Progress on a stream: one mesh's steps, or a bar / a line per mesh.


class _Reporter:
    def __init__(self, stream, total, single):
        self.stream, self.total, self.single = stream, total, single
        self.count, self.bar = 0, None
        if stream is not None and not single and _isatty(stream):
            from tqdm import tqdm

            self.bar = tqdm(total=total, file=stream, unit="mesh", desc=cli.PROG,
                            dynamic_ncols=True)

    def steps(self):
        """The step lines of one mesh run here (silent but for a single mesh)."""
        quiet = self.stream is None or not self.single
        return cli._Progress(quiet, self.stream)

    def record(self, record):
        self.count += 1
        if self.stream is None:
            return
        p = cli.PROG
        if self.single:
            lines = [f"{p}: warning: {w}" for w in record.warnings]
            if record.status == "error":
                lines.append(f"{p}: error: {record.message}")
            elif record.status == "skipped":
                lines.append(f"{p}: {record.input}: {record.message}")
        else:
            lines = [f"{p}: warning: {record.input}: {w}" for w in record.warnings]
            if record.status == "error":
                lines.append(f"{p}: error: {record.input}: {record.message}")
            elif self.bar is None:
                what = ("up to date" if record.status == "skipped" else
                        f"{record.seconds:.2f} s, {record.faces} faces, {record.flipped} flipped")
                lines.append(f"{p}: [{self.count}/{self.total}] {record.input}: {what}")
        if self.bar is not None:
            for line in lines:
                self.bar.write(line, file=self.stream)
            self.bar.update(1)
        else:
            for line in lines:
                print(line, file=self.stream, flush=True)

    def close(self, records, seconds, summary, interrupted=False):
        if self.bar is not None:
            self.bar.close()
        if self.stream is None or self.single:
            return
        counts = {s: sum(r.status == s for r in records) for s in ("ok", "skipped", "error")}
        what = (f"{counts['ok']} done, {counts['skipped']} up to date, {counts['error']} failed "
                f"of {len(records)} meshes in {seconds:.1f} s")
        if interrupted:
            what = f"interrupted: {what}"
        print(f"{cli.PROG}: {what}; summary in {summary}", file=self.stream, flush=True)


def _isatty(stream):
    try:
        return stream.isatty()
    except (AttributeError, ValueError):
        return False


def _write_summary(path, records):
    from .mesh_io import atomic_write_files

    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(SUMMARY_COLUMNS)
    writer.writerows(r.row() for r in records)
    atomic_write_files([(path, buf.getvalue().encode("utf-8"))])


# --------------------------------------------------------------------------


def _plan(inputs, outdir, options):
    """The options of every mesh (a dict of the Namespace's values) and the
    tasks, checked before anything is read or written."""
    args = _namespace(options)
    base = {k: v for k, v in vars(args).items() if k not in _NOT_OPTIONS}
    with _refused():
        cli._check_name(base["name"])
        cli._check_outdir(outdir)
    sources = _sources(inputs, outdir)
    if base["name"] is not None and len(sources) > 1:
        raise cli.OptionError(f"--name applies to a single MESH; got {len(sources)} meshes")
    tasks = _tasks(sources, outdir, base.pop("name"))
    with _refused():
        _check_tasks(tasks, base)
    cli._load_texture(base["texture"])  # a bad texture fails every mesh: say it once, now
    return base, tasks


def _cores():
    if hasattr(os, "sched_getaffinity"):  # the cores this process may use
        return len(os.sched_getaffinity(0))
    return os.cpu_count() or 1


def parameterize_many(inputs, outdir, *, jobs=None, client=None, force=False, progress=False,
                      **options):
    """Parameterize many meshes as ``nt-param`` does one, and tabulate them.

    Every mesh gets the files that ``nt-param MESH -o OUTDIR`` writes
    (``NAME.obj``, ``.mtl``, ``.png``, ``NAME_uv.png``,
    ``NAME_distortion.json``, ...; docs/cli.md lists them) and a row in
    ``OUTDIR/summary.csv``. Every input is done whatever fails; a second
    run skips the meshes whose input file, options and outputs are the
    same (module docstring).

    Parameters
    ----------
    inputs : str, path or list of them
        Mesh files (OFF, OBJ), folders (their ``.off`` and ``.obj`` files,
        recursively, in sorted order, hidden ones left out) and dataset
        names (``nt.dataset_names()["meshes"]``).
    outdir : str or path
        Folder of the results, created if missing. A file gets ``NAME`` =
        its stem; a folder's mesh ``sub/scan.off`` goes to
        ``OUTDIR/sub/scan.*``; a name already taken (by another folder's
        mesh, or ``scan.off`` beside ``scan.obj``) gets ``-2``, ``-3``, ...
        in input order.
    jobs : int, optional
        Meshes done at once, by as many worker processes, one mesh at a
        time each, the largest files first (default: 1 for one mesh, else
        the number of cores). 1 runs them here, one after the other, in
        input order.
    client : dask.distributed.Client or str, optional
        Run on this Dask cluster (or on the one whose scheduler is at this
        address, reached within 5 s) instead of here. Its workers must
        import nt_toolbox and see the input files, the texture and
        ``outdir`` at the same absolute paths; they write the files.
        Each worker is given a mesh to run and the next one to queue, the
        largest files first; start them with one thread each. Workers
        started under :data:`DASK_CONFIG` do each mesh faster (module
        docstring); the cluster is not reconfigured.
    force : bool, default False
        Redo the meshes that are up to date.
    progress : bool or text stream, default False
        Report on ``sys.stderr`` (True) or on the stream given: for a single
        mesh run here, its steps and timings as ``nt-param`` prints them;
        for several, a bar on a terminal, else a line per mesh; and the
        warnings and errors.
    **options
        The options of ``nt-param`` with underscores for dashes, values as
        on the command line: ``method="lscm"``, ``weights="cotan-clamped"``,
        ``clamp=0.05``, ``boundary="circle"``, ``spacing``, ``shift``,
        ``on_flip``, ``texture``, ``geometry_image=64``, ``render=True``,
        ``name`` (one mesh only).

    Returns
    -------
    list of BatchRecord
        One per mesh, in input order (the rows of ``summary.csv``).

    Raises
    ------
    TypeError
        An unknown option, or one of the wrong type.
    ValueError
        Options that ``nt-param`` refuses (``nt_toolbox.cli.OptionError``);
        an input that is neither a file, a folder nor a dataset name, or a
        folder without meshes; ``outdir`` a file; an output that would
        replace an input. Nothing is written then.
    FileNotFoundError
        A mesh file that does not exist (nothing is written).
    ConnectionError
        No Dask scheduler answered at the address ``client``.
    KeyboardInterrupt
        After ``summary.csv`` is written (the meshes not finished are error
        rows): the files of every mesh are either complete, with their
        manifest, or as they were, and the next run resumes.

    See Also
    --------
    nt_toolbox.parameterize : the map of one mesh, in memory.

    Examples
    --------
    >>> import csv
    >>> import nt_toolbox as nt
    >>> records = nt.parameterize_many(["nefertiti", "pig"], "out", method="tutte")  # doctest: +SKIP
    >>> [(r.input, r.status, r.faces, r.flipped) for r in records]  # doctest: +SKIP
    [('nefertiti', 'ok', 562, 0), ('pig', 'ok', 3560, 0)]
    >>> again = nt.parameterize_many(["nefertiti", "pig"], "out", method="tutte")  # doctest: +SKIP
    >>> [r.status for r in again]  # doctest: +SKIP
    ['skipped', 'skipped']
    >>> with open("out/summary.csv", newline="") as fh:  # doctest: +SKIP
    ...     [row["status"] for row in csv.DictReader(fh)]
    ['skipped', 'skipped']

    ``pig`` has seven holes: not a disk, it gets a texture atlas
    (:func:`nt_toolbox.atlas`), as with ``nt-param``.
    """
    started = time.perf_counter()
    inputs = _as_inputs(inputs)
    force = check_bool(force, "force")
    if jobs is not None:
        if isinstance(jobs, bool) or not isinstance(jobs, int):
            raise TypeError(f"jobs must be a positive integer; got {jobs!r}")
        if jobs < 1:
            raise ValueError(f"jobs must be >= 1; got {jobs}")
        if client is not None:
            raise cli.OptionError("--jobs applies to this machine; a Dask cluster runs one "
                                  "mesh per worker (drop --jobs or --scheduler)")
    stream = sys.stderr if progress is True else (progress or None)
    if stream is not None and not hasattr(stream, "write"):
        raise TypeError(f"progress must be True, False or a text stream; got {progress!r}")

    outdir = Path(outdir)
    base, tasks = _plan(inputs, outdir, options)
    client, own_client = _connect(client) if client is not None else (None, False)
    try:
        return _execute(tasks, base, outdir, jobs=jobs, client=client, force=force,
                        stream=stream, started=started)
    finally:
        if own_client:
            client.close()


def _execute(tasks, base, outdir, *, jobs, client, force, stream, started):
    """Skip the tasks up to date, run the others, write summary.csv (also
    when interrupted: the interrupt is raised again after it)."""
    digest = _options_digest(base)
    tasks = [_with_input(t) for t in tasks]
    outdir.mkdir(parents=True, exist_ok=True)
    skipped = {} if force else {t.index: _up_to_date(t, digest) for t in tasks}
    todo = [t for t in tasks if skipped.get(t.index) is None]
    if jobs is None:
        jobs = 1 if len(tasks) == 1 else _cores()
    jobs = min(jobs, max(1, len(todo)))
    if client is not None or jobs > 1:
        # the largest files first (the time of a mesh grows with its size), so
        # that the last meshes, those that one worker ends while the others
        # have nothing left, are small ones
        todo.sort(key=lambda t: -t.input_bytes)
    reporter = _Reporter(stream, len(tasks), single=len(tasks) == 1 and client is None
                         and jobs == 1)
    records = {}

    def done(task, record):
        records[task.index] = record
        reporter.record(record)

    for task in tasks:
        if skipped.get(task.index) is not None:
            done(task, skipped[task.index])
    interrupted, unfinished = False, _INTERRUPTED
    try:
        if client is not None:
            # a worker runs in a working directory of its own
            far = dict(base, texture=_absolute_texture(base["texture"]))
            work = functools.partial(_process, base=far, digest=digest)
            _run_dask([t.absolute() for t in todo], work, done, client, method=base["method"])
        elif jobs == 1:
            _run_here(todo, base, digest, done, reporter.steps)
        else:
            work = functools.partial(_process, base=base, digest=digest)
            _run_pool(todo, work, done, jobs, method=base["method"])
    except KeyboardInterrupt:
        interrupted = True
    except Exception as exc:  # the pool or the cluster itself failed
        unfinished = f"not done: the batch stopped on {cli._error_message(exc)}"
        raise
    finally:
        for task in tasks:
            records.setdefault(task.index, BatchRecord(
                input=task.input, output=task.output, status="error",
                method=base["method"], message=unfinished))
        result = [records[t.index] for t in tasks]
        with _sigint_ignored():
            _write_summary(outdir / SUMMARY, result)
            reporter.close(result, time.perf_counter() - started, outdir / SUMMARY,
                           interrupted)
    if interrupted:
        raise KeyboardInterrupt
    return result
