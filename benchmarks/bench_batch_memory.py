"""Peak memory of ``nt-param`` over a large mesh among small ones, per process.

nefertiti-dense subdivided ``--level`` times (4: 1.15M vertices; the
subdivision of bench_harmonic.py) is written to a temporary folder and run
with nefertiti and mannequin by ``nt-param BIG.off nefertiti mannequin -o
OUT --jobs 2``. Every 0.05 s this script reads the peak resident memory that
the kernel keeps for each process of the command's tree (``VmHWM`` in
``/proc/PID/status``; Linux only), and the sum of their resident memory now.
``/usr/bin/time -v`` would see only the command's own process: the workers
are children of the forkserver.

    NT_TOOLBOX_DATA=/path/to/meshes python benchmarks/bench_batch_memory.py
    python benchmarks/bench_batch_memory.py --level 2 --jobs 1    # a quick look
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import psutil

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
sys.path.insert(0, str(HERE))

import nt_toolbox as nt  # noqa: E402
from bench_harmonic import mesh  # noqa: E402


def peak_rss(pid):
    """The peak resident memory of a process, in bytes (VmHWM)."""
    with open(f"/proc/{pid}/status") as fh:
        for line in fh:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) * 1024
    return 0


def watch(argv, env, every=0.05):
    """Run argv; return its exit status, ``{pid: (peak, command)}`` and the
    peak of the sum of the tree's resident memory."""
    proc = subprocess.Popen(argv, env=env)
    root = psutil.Process(proc.pid)
    peaks, tree_peak = {}, 0
    while proc.poll() is None:
        tree = 0
        try:
            processes = [root, *root.children(recursive=True)]
        except psutil.Error:  # the command ended meanwhile
            break
        for p in processes:
            try:
                tree += p.memory_info().rss
                seen = peaks.get(p.pid, (0, " ".join(p.cmdline())[:70]))
                peaks[p.pid] = (max(seen[0], peak_rss(p.pid)), seen[1])
            except (psutil.Error, OSError):  # it ended meanwhile
                continue
        tree_peak = max(tree_peak, tree)
        time.sleep(every)
    return proc.returncode, peaks, tree_peak


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--level", type=int, default=4,
                        help="subdivisions of nefertiti-dense (4 = 1.15M vertices)")
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        V, F = mesh(args.level)
        big = Path(tmp, "big.off")
        nt.write_mesh(big, V, F)
        print(f"big.off: {len(V):,} vertices, {len(F):,} faces, "
              f"{big.stat().st_size / 1e6:.0f} MB")
        del V, F
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(
            [str(HERE.parent), os.environ.get("PYTHONPATH", "")]), MPLBACKEND="Agg")
        command = [sys.executable, "-m", "nt_toolbox", str(big), "nefertiti", "mannequin",
                   "-o", str(Path(tmp, "out")), "--jobs", str(args.jobs)]
        code, peaks, tree_peak = watch(command, env)
        print(f"exit status {code}")
        for pid, (peak, what) in sorted(peaks.items()):
            print(f"  pid {pid}: peak {peak / 2**20:8.0f} MB  {what}")
        print(f"  the tree, at its peak: {tree_peak / 2**20:.0f} MB")
        return code


if __name__ == "__main__":
    sys.exit(main())
