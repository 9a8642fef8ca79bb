"""Tests of many meshes at once (nt_toolbox.batch, ``nt-param IN... -o OUTDIR``):
folders, the local pool of processes, a Dask LocalCluster, summary.csv,
resuming, --force, Ctrl-C, and the errors found before anything starts.

Each batch is checked against the single-mesh command run on the same file:
the same OBJ bytes, and for a failure the same message."""

import csv
import io
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from _meshes import grid_disk

import nt_toolbox as nt
from nt_toolbox import batch
from nt_toolbox.cli import OptionError, main

DATA = os.environ.get("NT_TOOLBOX_DATA")
pytestmark = pytest.mark.skipif(not DATA, reason="needs the shared meshes (NT_TOOLBOX_DATA)")


def run(argv):
    err = io.StringIO()
    code = main([str(a) for a in argv], stderr=err)
    return code, err.getvalue()


def summary(outdir):
    with open(Path(outdir) / "summary.csv", newline="") as fh:
        reader = csv.DictReader(fh)
        assert tuple(reader.fieldnames) == batch.SUMMARY_COLUMNS
        return list(reader)


def outputs(outdir):
    """{relative path: bytes} of the files under outdir, summary.csv aside."""
    outdir = Path(outdir)
    return {q.relative_to(outdir).as_posix(): q.read_bytes() for q in sorted(outdir.rglob("*"))
            if q.is_file() and q.name != "summary.csv"}


def mtimes(outdir):
    return {k: (Path(outdir) / k).stat().st_mtime_ns for k in outputs(outdir)}


def write_grid(path, k=5, bump=0.3):
    V, F = grid_disk(k, z=lambda x, y: bump * x * (1 - y))
    nt.write_mesh(path, V, F)
    return path


@pytest.fixture(scope="module")
def collection(tmp_path_factory):
    """Two folders of meshes: nefertiti, mannequin, a truncated OFF and a
    closed mesh in the first (one in a subfolder), and a grid also called
    nefertiti.off in the second (its outputs must not replace the first's)."""
    root = tmp_path_factory.mktemp("collection")
    a, b = root / "a", root / "b"
    (a / "closed").mkdir(parents=True)
    b.mkdir()
    shared = Path(DATA)
    shutil.copy(shared / "nefertiti.off", a / "nefertiti.off")
    shutil.copy(shared / "mannequin.off", a / "mannequin.off")
    shutil.copy(shared / "mushroom.off", a / "closed" / "mushroom.off")
    text = (shared / "mannequin.off").read_text()
    (a / "truncated.off").write_text(text[: len(text) // 3])
    write_grid(b / "nefertiti.off")
    (b / "notes.txt").write_text("not a mesh")
    return root


# (input, status, output) of the collection, in input order
EXPECTED = [
    ("a/closed/mushroom.off", "ok", "closed/mushroom"),  # not a disk: an atlas
    ("a/mannequin.off", "error", "mannequin"),  # 4 flipped triangles: --on-flip raise
    ("a/nefertiti.off", "ok", "nefertiti"),
    ("a/truncated.off", "error", "truncated"),
    ("b/nefertiti.off", "ok", "nefertiti-2"),
]


def single_run(tmp_path, mesh, name):
    """What nt-param prints and writes for one mesh: (status, last line, OBJ bytes)."""
    out = tmp_path / "single"
    code, err = run([mesh, "-o", out, "-q", "--name", name])
    obj = out / f"{name}.obj"
    return code, err.splitlines()[-1] if err else "", obj.read_bytes() if obj.exists() else None


def check_batch(tmp_path, collection, out, rows):
    """The rows and files of a batch over the collection agree with the
    single-mesh command on each file, and with an independent measure."""
    assert [(r["input"], r["status"], r["output"]) for r in rows] == [
        (str(collection / i), s, o) for i, s, o in EXPECTED]
    for row in rows:
        code, line, obj = single_run(tmp_path, Path(row["input"]), Path(row["output"]).name)
        if row["status"] == "error":
            assert code == 1 and line == f"nt-param: error: {row['message']}"
            assert not (out / f"{row['output']}.obj").exists()
            assert not (out / ".nt-param" / f"{row['output']}.json").exists()
            continue
        assert code == 0 and (out / f"{row['output']}.obj").read_bytes() == obj
        V0, F0 = nt.read_mesh(row["input"])
        V, F, UV, FUV = nt.read_mesh(out / f"{row['output']}.obj", return_uv=True, per_corner=True)
        np.testing.assert_array_equal(V, V0)
        corners = np.zeros((len(UV), 3))
        corners[FUV] = V[F]  # the surface point of each texture coordinate (seams in an atlas)
        s = nt.distortion(corners, FUV, UV).summary()  # the OBJ's UV are the map itself
        assert (int(row["vertices"]), int(row["faces"])) == (len(V0), len(F0))
        assert int(row["flipped"]) == s["flipped"] and row["method"] == "harmonic"
        assert float(row["conformal_mean"]) == pytest.approx(s["conformal"]["mean"], rel=1e-6)
        assert float(row["seconds"]) > 0
    messages = {r["output"]: r["message"] for r in rows}
    assert "truncated.off, line 2: header announces" in messages["truncated"]


def test_cpu_seconds_is_the_cpu_time_of_the_mesh_not_its_waits(tmp_path, monkeypatch):
    """A mesh that waits 0.3 s and computes for 0.2 s of CPU: ``seconds``
    counts both, ``cpu_seconds`` the computing only, for an error too; a
    skipped mesh has none (summary.csv has no such column)."""
    def run_one(args, progress):
        time.sleep(0.3)
        end = time.process_time() + 0.2
        while time.process_time() < end:
            pass
        if Path(args.mesh).stem == "bad":
            raise ValueError("a bad mesh")
        return {"vertices": 25, "faces": 32, "files": {}, "distortion": None}

    monkeypatch.setattr(batch.cli, "_run", run_one)
    for name in ("good", "bad"):
        write_grid(tmp_path / f"{name}.off")
    meshes, out = [tmp_path / "good.off", tmp_path / "bad.off"], tmp_path / "out"
    records = nt.parameterize_many(meshes, out, jobs=1)
    assert [r.status for r in records] == ["ok", "error"]
    for r in records:
        assert r.seconds >= 0.5 and 0.2 <= r.cpu_seconds < 0.45, r
    again = nt.parameterize_many(meshes, out, jobs=1)
    assert again[0].status == "skipped" and again[0].cpu_seconds is None
    assert "cpu_seconds" not in (out / "summary.csv").read_text().splitlines()[0]


def test_a_batch_on_the_local_pool(tmp_path, collection):
    out = tmp_path / "out"
    code, err = run([collection / "a", collection / "b", "-o", out, "--jobs", "2"])
    assert code == 1  # every input done, two failed (flips, a truncated file)
    check_batch(tmp_path, collection, out, summary(out))
    lines = err.splitlines()
    assert sum(line.startswith("nt-param: error: ") for line in lines) == 2
    assert sum(bool(re.match(r"nt-param: \[\d/5\] .*: [\d.]+ s, \d+ faces, \d+ flipped$", line))
               for line in lines) == 3  # not a TTY: a line per mesh
    assert re.fullmatch(r"nt-param: 3 done, 0 up to date, 2 failed of 5 meshes in [\d.]+ s; "
                        r"summary in .*summary.csv", lines[-1])
    assert not list(out.rglob("*.tmp"))


@pytest.fixture(scope="module")
def cluster():
    """Two one-thread workers under batch.DASK_CONFIG (what docs/cli.md
    recommends), kept set while the cluster runs: a nanny that restarts its
    worker reads it again."""
    distributed = pytest.importorskip("dask.distributed")
    import dask

    with dask.config.set(batch.DASK_CONFIG), distributed.LocalCluster(
            n_workers=2, processes=True, threads_per_worker=1, dashboard_address=":0") as cluster:
        yield cluster


def test_the_same_batch_on_a_local_dask_cluster(tmp_path, collection, cluster):
    out = tmp_path / "out"
    code, err = run([collection / "a", collection / "b", "-o", out, "-q",
                     "--scheduler", cluster.scheduler_address])
    assert code == 1
    assert [line for line in err.splitlines() if "error" in line] == [
        f"nt-param: error: {collection / i}: {r['message']}"
        for (i, s, _), r in zip(EXPECTED, summary(out)) if s == "error"]
    check_batch(tmp_path, collection, out, summary(out))
    # a Client object is used as it is, and left open
    from dask.distributed import Client

    with Client(cluster) as client:
        records = nt.parameterize_many([collection / "b"], tmp_path / "api", client=client)
        assert client.status == "running"
    assert [(r.status, r.vertices, r.output) for r in records] == [("ok", 25, "nefertiti")]


def test_resuming_and_force(tmp_path):
    src = tmp_path / "in"
    src.mkdir()
    for k in (4, 5, 6):
        write_grid(src / f"grid{k}.off", k)
    out = tmp_path / "out"
    assert run([src, "-o", out, "-q", "--jobs", "1"]) == (0, "")
    first = outputs(out)
    assert len(first) == 3 * 6  # 5 files and a manifest each
    for k in (4, 5, 6):  # each report has the timings of its own mesh
        report = json.loads(first[f"grid{k}_distortion.json"])
        assert report["vertices"] == k * k and "save" not in report["seconds"]
    times = mtimes(out)

    def statuses():
        return [r["status"] for r in summary(out)]

    # same inputs, same options: nothing is rewritten
    code, err = run([src, "-o", out, "--jobs", "1"])
    assert code == 0 and statuses() == ["skipped"] * 3 and mtimes(out) == times
    assert "0 done, 3 up to date, 0 failed of 3 meshes" in err
    # the decision is by content: a touched input is still up to date ...
    os.utime(src / "grid4.off", ns=(1, 1))
    assert run([src, "-o", out, "-q", "--jobs", "1"])[0] == 0 and statuses() == ["skipped"] * 3
    # ... a changed input, or an output cut short or deleted, is redone
    write_grid(src / "grid4.off", 4, bump=0.5)
    (out / "grid5_uv.png").write_bytes(first["grid5_uv.png"][:100])
    (out / "grid6.mtl").unlink()
    assert run([src, "-o", out, "-q", "--jobs", "1"])[0] == 0
    assert statuses() == ["ok", "ok", "ok"]
    assert outputs(out)["grid5_uv.png"] == first["grid5_uv.png"]
    assert outputs(out)["grid4.obj"] != first["grid4.obj"]
    times = mtimes(out)
    # other options redo every mesh; the same ones again skip them
    assert run([src, "-o", out, "-q", "--texture", "checkerboard"])[0] == 0
    assert statuses() == ["ok"] * 3
    assert run([src, "-o", out, "-q", "--texture", "checkerboard"])[0] == 0
    assert statuses() == ["skipped"] * 3
    # --force redoes them all
    times = mtimes(out)
    assert run([src, "-o", out, "-q", "--texture", "checkerboard", "--force"])[0] == 0
    assert statuses() == ["ok"] * 3
    assert all(t > times[k] for k, t in mtimes(out).items())


def test_a_texture_file_is_part_of_the_options(tmp_path):
    from PIL import Image

    mesh = write_grid(tmp_path / "g.off")
    tex = tmp_path / "tex.png"
    Image.fromarray(np.zeros((4, 4, 3), np.uint8)).save(tex)
    out = tmp_path / "out"
    argv = [mesh, "-o", out, "-q", "--texture", tex]
    assert run(argv)[0] == 0
    assert run(argv)[0] == 0 and summary(out)[0]["status"] == "skipped"
    Image.fromarray(np.full((4, 4, 3), 255, np.uint8)).save(tex)
    assert run(argv)[0] == 0 and summary(out)[0]["status"] == "ok"


def _env():
    root = Path(nt.__file__).resolve().parent.parent
    paths = [str(root), str(Path(__file__).parent)]
    if os.environ.get("PYTHONPATH"):
        paths.append(os.environ["PYTHONPATH"])
    return dict(os.environ, PYTHONPATH=os.pathsep.join(paths), MPLBACKEND="Agg")


def _many(tmp_path, count):
    src = tmp_path / "in"
    src.mkdir()
    for i in range(count):
        if i % 2:
            shutil.copy(Path(DATA) / "nefertiti.off", src / f"m{i:02d}.off")
        else:
            write_grid(src / f"m{i:02d}.off")
    return src


def _wait_for(predicate, proc, timeout=120):
    deadline = time.monotonic() + timeout
    while not predicate():
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.02)


@pytest.mark.parametrize("jobs", ["1", "2"])  # this process, the pool
def test_ctrl_c_leaves_complete_outputs_and_the_next_run_resumes(tmp_path, jobs):
    src, out = _many(tmp_path, 10), tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "nt_toolbox", str(src), "-o", str(out),
                             "--jobs", jobs], env=_env(), stderr=subprocess.PIPE, text=True)
    _wait_for(lambda: len(list((out / ".nt-param").glob("*.json"))) >= 2, proc)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert err.splitlines()[-1] == "nt-param: interrupted; the same command resumes"
    rows = summary(out)
    # every mesh has its 5 files and their manifest, or its 5 files (stopped
    # before the manifest: done again next time), or nothing; never a part
    done = []
    for r in rows:
        mine = {k for k in outputs(out) if k.startswith(r["output"] + ".")
                or k.startswith(r["output"] + "_")}
        manifest = (out / ".nt-param" / f"{r['output']}.json").exists()
        assert len(mine) in ((5,) if manifest else (0, 5)), (r, mine)
        if manifest:
            done.append(r["output"])  # (the next run checks them against their manifest)
        if r["status"] != "ok":  # (a mesh stopped after its manifest is complete)
            assert r["status"] == "error" and r["message"] == batch._INTERRUPTED
    assert 2 <= len(done) < 10 and {r["output"] for r in rows if r["status"] == "ok"} <= set(done)
    assert not list(out.rglob("*.tmp"))
    code, err = run([src, "-o", out, "-q"])
    assert code == 0, err
    rows = summary(out)
    assert [r["output"] for r in rows if r["status"] == "skipped"] == done
    assert len(rows) == 10 and {r["status"] for r in rows} <= {"ok", "skipped"}


def test_a_killed_worker_is_an_error_row(tmp_path):
    """A process that dies (the kernel's OOM killer) fails its mesh only."""
    psutil = pytest.importorskip("psutil")
    src, out = _many(tmp_path, 3), tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "nt_toolbox", str(src), "-o", str(out),
                             "--jobs", "2", "-q"], env=_env(), stderr=subprocess.PIPE, text=True)
    parent = psutil.Process(proc.pid)

    def workers():  # the forkserver's children
        return [c for s in parent.children() for c in s.children()]

    _wait_for(workers, proc)
    victim = workers()[0]
    victim.kill()
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 1, err
    rows = summary(out)
    failed = [r for r in rows if r["status"] == "error"]
    assert len(failed) == 1 and failed[0]["message"] == (
        "its process died: killed by signal SIGKILL (out of memory?)")
    assert [r["status"] for r in rows].count("ok") == 2


def _idle(client, timeout=120):
    """Wait until the cluster runs nothing (a task cancelled while it ran
    goes on to its end on its worker) and has its two workers."""
    deadline = time.monotonic() + timeout
    while any(client.processing().values()) or len(client.nthreads()) < 2:
        assert time.monotonic() < deadline, "the cluster did not settle"
        time.sleep(0.1)


def _settled(out, timeout=120):
    """Wait until the meshes still running on the workers after Ctrl-C have
    written their files: no temporary file, and the same files for a second
    (the scheduler forgets a cancelled task at once; its thread goes on)."""
    deadline, before = time.monotonic() + timeout, None
    while True:
        now = sorted(str(p) for p in out.rglob("*"))
        if now == before and not any(p.endswith(".tmp") for p in now):
            return
        assert time.monotonic() < deadline, "the outputs did not settle"
        before = now
        time.sleep(1.0)


def test_ctrl_c_on_the_dask_path_and_the_next_run_resumes(tmp_path, cluster):
    from dask.distributed import Client

    src, out = _many(tmp_path, 10), tmp_path / "out"
    argv = [str(src), "-o", str(out), "--scheduler", cluster.scheduler_address]
    proc = subprocess.Popen([sys.executable, "-m", "nt_toolbox", *argv], env=_env(),
                            stderr=subprocess.PIPE, text=True)
    _wait_for(lambda: len(list((out / ".nt-param").glob("*.json"))) >= 2, proc)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert err.splitlines()[-1] == "nt-param: interrupted; the same command resumes"
    rows = summary(out)
    assert len(rows) == 10 and {r["status"] for r in rows} <= {"ok", "error"}
    assert all(r["message"] == batch._INTERRUPTED for r in rows if r["status"] == "error")
    with Client(cluster) as client:
        _idle(client)
    _settled(out)
    # every mesh has its 5 files and their manifest, or nothing: never a part
    done = []
    for r in rows:
        mine = {k for k in outputs(out) if k.startswith(r["output"] + ".")
                or k.startswith(r["output"] + "_")}
        manifest = (out / ".nt-param" / f"{r['output']}.json").exists()
        assert len(mine) == (5 if manifest else 0), (r, mine)
        if manifest:
            done.append(r["output"])
    assert 2 <= len(done) < 10 and {r["output"] for r in rows if r["status"] == "ok"} <= set(done)
    assert not list(out.rglob("*.tmp"))
    code, err = run([*argv, "-q"])
    assert code == 0, err
    rows = summary(out)
    assert [r["output"] for r in rows if r["status"] == "skipped"] == done
    assert {r["status"] for r in rows} <= {"ok", "skipped"}


def test_a_killed_dask_worker_does_not_stop_the_batch(tmp_path, cluster):
    """Dask gives the mesh of a worker that dies to another (its nanny starts
    a new one): the batch goes on, every mesh done once, the same files."""
    psutil = pytest.importorskip("psutil")
    from dask.distributed import Client

    src, out = _many(tmp_path, 6), tmp_path / "out"
    argv = [str(src), "-o", str(out), "-q", "--scheduler", cluster.scheduler_address]
    with Client(cluster) as client:
        _idle(client)
        pids = client.run(os.getpid)
        proc = subprocess.Popen([sys.executable, "-m", "nt_toolbox", *argv], env=_env(),
                                stderr=subprocess.PIPE, text=True)
        busy = []
        _wait_for(lambda: busy.extend(a for a, keys in client.processing().items()
                                      if keys and a in pids) or busy, proc)
        psutil.Process(pids[busy[0]]).kill()
        _, err = proc.communicate(timeout=180)
        assert proc.returncode == 0, err
        rows = summary(out)
        assert [r["status"] for r in rows] == ["ok"] * 6
        _idle(client)
    for r in rows:  # the same files as a run on this machine
        code, _, obj = single_run(tmp_path, src / f"{r['output']}.off", r["output"])
        assert code == 0 and (out / f"{r['output']}.obj").read_bytes() == obj
    assert not list(out.rglob("*.tmp"))


def _observed(task):
    """A task that reports what its Dask worker holds while it runs: the
    tasks running there, and those queued behind them."""
    from dask.distributed import get_worker

    time.sleep(0.3)
    state = get_worker().state
    return len(state.executing), len(state.ready)


def test_each_dask_worker_runs_one_mesh_with_the_next_one_queued(cluster):
    """Two meshes per worker given at a time: each worker runs one, and the
    next waits on the worker itself, not in this process."""
    from dask.distributed import Client

    tasks = [batch._Task(index=i, input=f"m{i}", spec="", folder="", stem="", output=f"m{i}",
                         manifest="", is_file=False) for i in range(8)]
    seen = {}
    with Client(cluster) as client:
        _idle(client)
        batch._run_dask(tasks, _observed, lambda t, r: seen.__setitem__(t.index, r), client,
                        method="harmonic")
    assert sorted(seen) == list(range(8))
    assert [running for running, _ in seen.values()] == [1] * 8
    queued = [seen[i][1] for i in range(8)]
    # the first four are given together: one runs on each worker, one waits behind it
    assert queued[:2] == [1, 1] and set(queued) <= {0, 1}, queued


@pytest.mark.parametrize("how", ["here", "pool", "dask"])
def test_the_pool_and_dask_start_with_the_largest_files(tmp_path, monkeypatch, how):
    """So that the meshes left for the end, when a worker has nothing more
    to do, are small; this process does them in input order. The records
    are in input order."""
    src = tmp_path / "in"
    src.mkdir()
    for name, k in [("a", 4), ("b", 7), ("c", 5), ("d", 7)]:
        write_grid(src / f"{name}.off", k)
    given = []
    runner = {"here": "_run_here", "pool": "_run_pool", "dask": "_run_dask"}[how]

    def in_order(tasks, work_or_base, *args, **kwargs):
        given.extend(Path(t.spec).stem for t in tasks)
        if how == "here":
            return real(tasks, work_or_base, *args, **kwargs)
        done = args[0]
        for t in tasks:  # the work of a pool process or a Dask worker, done here
            done(t, work_or_base(t))

    class Cluster:  # what parameterize_many checks of a Client (its runner is replaced)
        submit = nthreads = cancel = None

    real = getattr(batch, runner)
    monkeypatch.setattr(batch, runner, in_order)
    kwargs = {"client": Cluster()} if how == "dask" else {"jobs": 1 if how == "here" else 2}
    records = nt.parameterize_many(src, tmp_path / "out", **kwargs)
    assert given == (["a", "b", "c", "d"] if how == "here" else ["b", "d", "c", "a"])
    assert [(r.output, r.status, r.vertices) for r in records] == [
        ("a", "ok", 16), ("b", "ok", 49), ("c", "ok", 25), ("d", "ok", 49)]


@pytest.mark.parametrize("recycle_mb, workers", [(batch.RECYCLE_MB, 2), (0, 4)])
def test_workers_do_one_mesh_at_a_time_and_are_replaced_past_the_memory_limit(
        tmp_path, monkeypatch, recycle_mb, workers):
    """Two workers share four meshes; a worker past RECYCLE_MB ends after its
    mesh (each mesh then has a fresh process), and the results are the same."""
    src = tmp_path / "in"
    src.mkdir()
    for k in range(4):
        write_grid(src / f"g{k}.off", 4 + k)
    started = []
    real = batch._Worker.__init__

    def counted(self, *args):
        real(self, *args)
        started.append(self.process.pid)

    monkeypatch.setattr(batch._Worker, "__init__", counted)
    monkeypatch.setattr(batch, "RECYCLE_MB", recycle_mb)
    records = nt.parameterize_many(src, tmp_path / "out", jobs=2)
    assert [r.status for r in records] == ["ok"] * 4
    assert [r.vertices for r in records] == [16, 25, 36, 49]
    assert len(set(started)) == workers


def _slow(task):
    """A pool task that takes 0.2 s, or kills its own process."""
    if getattr(task, "input", None) == "die":
        os.kill(os.getpid(), signal.SIGKILL)
    time.sleep(0.2)
    return os.getpid(), getattr(task, "input", task)


def test_each_pool_worker_has_the_next_mesh_queued_but_the_last_ones(monkeypatch):
    """As on Dask: each worker is given the mesh after its own, so that it
    does not wait for this process between two; no more than one waits, and
    with fewer left than workers a mesh goes to a worker with nothing to do.
    Each worker does its meshes in the order given."""
    given = []
    real = batch._Worker.give

    def give(self, task):
        real(self, task)
        given.append((self.process.pid, task, len(self.tasks)))

    monkeypatch.setattr(batch._Worker, "give", give)
    records = {}
    batch._run_pool(list(range(7)), _slow, lambda t, r: records.__setitem__(t, r), 2,
                    method="harmonic")
    assert sorted(records) == list(range(7)) and [r[1] for r in records.values()] == list(
        records)
    assert [q for _, _, q in given[:4]] == [1, 2, 1, 2]  # two workers, each with one queued
    assert max(q for _, _, q in given) == 2 and given[-1][2] == 1
    for pid in {p for p, _, _ in given}:
        assert [t for p, t, _ in given if p == pid] == [t for t, r in sorted(
            records.items(), key=lambda kv: kv[0]) if r[0] == pid]


def test_the_mesh_queued_on_a_pool_worker_that_dies_goes_to_another():
    tasks = [batch._Task(index=i, input=name, spec="", folder="", stem="", output=name,
                         manifest="", is_file=False)
             for i, name in enumerate(["die", "a", "b", "c"])]
    records = {}  # "die" and "a" go to the first worker, "a" queued behind "die"
    batch._run_pool(tasks, _slow, lambda t, r: records.__setitem__(t.input, r), 2,
                    method="harmonic")
    assert records["die"].status == "error" and records["die"].message == (
        "its process died: killed by signal SIGKILL (out of memory?)")
    assert sorted(records) == ["a", "b", "c", "die"]
    assert {records[t][1] for t in "abc"} == set("abc")


def _threads(task):
    """A task that reports the threads of the BLAS, OpenMP and MKL of the
    process that runs it, MKL loaded now (after the limit) as by PARDISO's
    first solve."""
    import threadpoolctl

    if task == "mkl":
        import pypardiso
        import scipy.sparse

        pypardiso.spsolve(scipy.sparse.eye(3, format="csr") * 2.0, np.ones(3))
    return {i["internal_api"]: i["num_threads"] for i in threadpoolctl.threadpool_info()}


@pytest.mark.parametrize("task", ["blas", "mkl"])
def test_pool_workers_share_the_cores_among_their_threads(monkeypatch, task):
    """jobs workers on c cores: c // jobs threads each (at least 1), for the
    libraries loaded before the limit and for those loaded after it."""
    threadpoolctl = pytest.importorskip("threadpoolctl")
    if task == "mkl":
        pytest.importorskip("pypardiso")
    # (the most threads of each kind: cvxopt's bundled OpenBLAS, loaded by an
    # earlier solve, runs one thread beside NumPy's)
    default = {}
    for i in threadpoolctl.threadpool_info():
        default[i["internal_api"]] = max(default.get(i["internal_api"], 0), i["num_threads"])
    assert default and max(default.values()) > 1 or os.cpu_count() == 1
    found = []
    for cores, jobs, expected in [(2, 2, 1), (4, 2, 2), (2, 3, 1)]:
        monkeypatch.setattr(batch, "_cores", lambda cores=cores: cores)
        records = []
        batch._run_pool([task] * jobs, _threads, lambda t, r: records.append(r), jobs,
                        method="harmonic")
        assert len(records) == jobs
        for threads in records:
            assert "openblas" in threads and set(threads.values()) == {min(expected, max(
                default.values()))}, (cores, jobs, threads)
        found.append(records[0])
    assert task != "mkl" or all("mkl" in f for f in found)


def _malloc_variables():
    return {k: v for k, v in os.environ.items() if k.startswith("MALLOC_")}


def _worker_tick_ms(dask_worker):
    return dask_worker.periodic_callbacks["tick"].callback_time


def _scheduler_tick_ms(dask_scheduler):
    return dask_scheduler.periodic_callbacks["tick"].callback_time


def test_dask_workers_run_one_thread_each(cluster):
    """What the docs say of Dask: its nanny starts each worker with
    OMP/OPENBLAS/MKL_NUM_THREADS=1 (``distributed.nanny.pre-spawn-environ``);
    under DASK_CONFIG, without MALLOC_TRIM_THRESHOLD_ (glibc's own malloc
    thresholds), without the sampling profiler, and with the event loops'
    health check every second (Dask's default: 20 ms)."""
    pytest.importorskip("threadpoolctl")
    from dask.distributed import Client

    with Client(cluster) as client:
        found = client.submit(_threads, "mkl" if _has("pypardiso") else "blas", pure=False)
        assert set(found.result().values()) == {1}
        assert list(client.run(_malloc_variables).values()) == [{}, {}]
        # a profiler would take 110 samples, and end a cycle of 1 s (whose
        # samples client.profile() returns)
        client.submit(time.sleep, 1.1, pure=False).result()
        assert client.profile()["count"] == 0
        assert list(client.run(_worker_tick_ms).values()) == [1000, 1000]
        assert client.run_on_scheduler(_scheduler_tick_ms) == 1000


def _has(module):
    import importlib.util

    return importlib.util.find_spec(module) is not None


def test_progress_bar_on_a_terminal(tmp_path):
    pytest.importorskip("tqdm")

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    src = tmp_path / "in"
    src.mkdir()
    write_grid(src / "g1.off")
    write_grid(src / "g2.off", 4)
    (src / "bad.off").write_text("OFF\n3 1\n")
    stream = Terminal()
    records = nt.parameterize_many(src, tmp_path / "out", jobs=1, progress=stream)
    text = stream.getvalue()
    assert "3/3" in text and "mesh" in text and "\r" in text  # tqdm's bar, redrawn
    assert f"nt-param: error: {src / 'bad.off'}: {records[0].message}" in text
    assert "] " not in text  # no per-mesh lines under the bar


def test_python_api(tmp_path):
    mesh = write_grid(tmp_path / "grid.off")
    records = nt.parameterize_many(mesh, tmp_path / "out", jobs=1, method="lscm", render=True,
                                   name="flat")
    (r,) = records
    assert isinstance(r, nt.BatchRecord) and r.status == "ok" and r.output == "flat"
    assert r.files["render"] == str(tmp_path / "out" / "flat_render.png")
    assert Path(r.files["render"]).is_file() and r.method == "lscm" and r.message == ""
    assert summary(tmp_path / "out")[0] == dict(zip(batch.SUMMARY_COLUMNS, map(str, r.row())))
    # the options are the command's: its names, its choices, its checks
    again = nt.parameterize_many([str(mesh)], tmp_path / "out", method="lscm", render=True,
                                 name="flat")
    assert again[0].status == "skipped" and again[0].files == r.files
    geo = nt.parameterize_many(mesh, tmp_path / "geo", geometry_image=8, on_flip="fallback",
                               weights="cotan-clamped", clamp=0.1)
    assert geo[0].status == "ok" and np.load(geo[0].files["geometry_image"]).shape == (8, 8, 3)


def test_a_folder_inside_outdir_or_outdir_inside_a_folder(tmp_path):
    """OUTDIR inside the input folder: its OBJ outputs are not inputs next time."""
    src = tmp_path / "in"
    src.mkdir()
    write_grid(src / "g.off")
    assert run([src, "-o", src / "out", "-q"])[0] == 0
    assert run([src, "-o", src / "out", "-q"])[0] == 0
    assert [(r["input"], r["status"]) for r in summary(src / "out")] == [(str(src / "g.off"), "skipped")]


def test_same_file_twice_and_names_that_clash(tmp_path):
    src = tmp_path / "in"
    src.mkdir()
    write_grid(src / "scan.off")
    write_grid(src / "scan.obj", 4)
    write_grid(src / "Scan 1.off", 6)
    records = nt.parameterize_many([src, src / "scan.off", str(src)], tmp_path / "out", jobs=1)
    assert [(Path(r.input).name, r.output) for r in records] == [
        ("Scan 1.off", "Scan_1"), ("scan.obj", "scan"), ("scan.off", "scan-2")]


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.parametrize("case", ["missing", "outdir-file", "scheduler", "jobs", "empty-folder",
                                  "name", "replace", "jobs-and-scheduler"])
def test_clear_errors_before_anything_starts(tmp_path, case):
    """Found before any mesh is read: one line, nothing written, in seconds."""
    mesh = write_grid(tmp_path / "g.off")
    write_grid(tmp_path / "h.off")
    nt.write_mesh(tmp_path / "g.obj", *nt.read_mesh(mesh))
    (tmp_path / "afile").write_text("x")
    (tmp_path / "empty").mkdir()
    out = tmp_path / "out"
    address = f"tcp://127.0.0.1:{_free_port()}"  # nothing listens there
    argv, code, match = {
        "missing": ([mesh, tmp_path / "nope.off", "-o", out], 1, "no mesh file at "),
        "outdir-file": ([mesh, "-o", tmp_path / "afile"], 2, "exists and is not a folder"),
        "scheduler": ([mesh, "-o", out, "--scheduler", address], 1,
                      f"no Dask scheduler answered at {address} within 5 s"),
        "jobs": ([mesh, "-o", out, "--jobs", "0"], 2, "expected an integer >= 1"),
        "empty-folder": ([mesh, tmp_path / "empty", "-o", out], 1, "holds no .off or .obj file"),
        "name": ([mesh, tmp_path / "h.off", "-o", out, "--name", "x"], 2,
                 "--name applies to a single MESH; got 2 meshes"),
        # OUTDIR/g.obj, the output of g.off, would be the input g.obj
        "replace": ([tmp_path / "g.obj", mesh, "-o", tmp_path], 2, "would replace the input"),
        "jobs-and-scheduler": ([mesh, "-o", out, "--jobs", "2", "--scheduler", address], 2,
                               "--jobs applies to this machine"),
    }[case]
    before = outputs(tmp_path)
    start = time.monotonic()
    got, err = run(argv)
    assert time.monotonic() - start < 15
    assert got == code and err.count("\n") == 1 and match in err, err
    assert err.startswith("nt-param: error: ")
    assert outputs(tmp_path) == before and not out.exists()  # nothing written


def test_api_errors(tmp_path):
    mesh = write_grid(tmp_path / "g.off")
    out = tmp_path / "out"
    with pytest.raises(TypeError, match="unexpected option 'colour'"):
        nt.parameterize_many(mesh, out, colour="red")
    with pytest.raises(TypeError, match="render must be True or False"):
        nt.parameterize_many(mesh, out, render="yes")
    with pytest.raises(OptionError, match="invalid choice: 'nope'"):
        nt.parameterize_many(mesh, out, method="nope")
    with pytest.raises(ValueError, match="--shift does not apply to --method lscm"):
        nt.parameterize_many(mesh, out, method="lscm", shift=2)
    with pytest.raises(ValueError, match="jobs must be >= 1"):
        nt.parameterize_many(mesh, out, jobs=0)
    with pytest.raises(TypeError, match="jobs must be a positive integer"):
        nt.parameterize_many(mesh, out, jobs=2.0)
    with pytest.raises(ValueError, match="inputs is empty"):
        nt.parameterize_many([], out)
    with pytest.raises(TypeError, match="inputs must hold paths"):
        nt.parameterize_many([mesh, 3], out)
    with pytest.raises(TypeError, match="client must be a dask.distributed.Client"):
        nt.parameterize_many(mesh, out, client=42)
    with pytest.raises(TypeError, match="progress must be True, False"):
        nt.parameterize_many(mesh, out, progress=3)
    assert not out.exists()
