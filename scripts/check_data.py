"""Are the tour's meshes at hand? Checked before anything is installed.

``python3 scripts/check_data.py [TOUR...]``: exit 0 when every mesh of the tours
(default: all of tours/) is in the folder named by NT_TOOLBOX_DATA or in the
cache (the places ``nt.load_mesh`` looks), or, failing that, when their pinned
URLs answer; otherwise print one
message that says what to do, and exit 1. The standard library only, so that
it runs before the virtual environment exists; the URLs are tried at once,
each with a timeout of a few seconds, so that offline it ends in well under
10 seconds. The SHA-256 of the files is checked later, by ``nt.load_mesh``.
"""

import json
import os
import re
import sys
import threading
import time
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

def tour_meshes(tours=()):
    """The datasets the tours load: ``load_mesh("NAME")`` in their jupytext
    pairs ``tours/NAME.py`` (default: every tour)."""
    paths = [ROOT / "tours" / f"{Path(t).stem}.py" for t in tours] or sorted(
        (ROOT / "tours").glob("*.py"))
    found = set()
    for path in paths:
        found |= set(re.findall(r"load_mesh\(\s*[\"']([\w-]+)[\"']", path.read_text(encoding="utf-8")))
    return sorted(found)

TIMEOUT = 4.0  # seconds, for each URL (all tried at once)
DEADLINE = 6.0  # seconds, for all of them


def cache_dir():
    """``nt_toolbox.datasets``' cache: NT_TOOLBOX_CACHE, else
    ``pooch.os_cache("nt_toolbox")`` (platformdirs' user cache folder)."""
    if os.environ.get("NT_TOOLBOX_CACHE"):
        return Path(os.environ["NT_TOOLBOX_CACHE"])
    if sys.platform == "darwin":
        return Path.home() / "Library" / "Caches" / "nt_toolbox"
    if sys.platform == "win32":
        return Path(os.environ.get("LOCALAPPDATA", Path.home())) / "nt_toolbox" / "Cache"
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "nt_toolbox"


def reachable(url):
    try:
        request = urllib.request.Request(url, method="HEAD")
        with urllib.request.urlopen(request, timeout=TIMEOUT) as response:
            return response.status < 400
    except Exception:  # offline, DNS, HTTP errors, timeouts: not reachable
        return False


def reachable_all(urls):
    """``reachable`` for each URL, all at once, within ``DEADLINE`` seconds in
    all: a name lookup that hangs (no DNS server answering) escapes urllib's
    timeout, so each check runs in a daemon thread that is not waited for."""
    answers = [False] * len(urls)

    def check(k):
        answers[k] = reachable(urls[k])

    threads = [threading.Thread(target=check, args=(k,), daemon=True) for k in range(len(urls))]
    for t in threads:
        t.start()
    end = time.monotonic() + DEADLINE
    for t in threads:
        t.join(max(0.0, end - time.monotonic()))
    return [a and not t.is_alive() for a, t in zip(answers, threads)]


def main():
    meshes = json.loads((ROOT / "data" / "registry.json").read_text(encoding="utf-8"))["meshes"]
    entries = [meshes[name] for name in tour_meshes(sys.argv[1:])]
    data = os.environ.get("NT_TOOLBOX_DATA")
    folders = ([Path(data)] if data else []) + [cache_dir()]
    missing = [e for e in entries if not any((f / e["file"]).is_file() for f in folders)]
    if not missing:
        return 0
    answers = reachable_all([e["url"] for e in missing])
    if all(answers):
        return 0  # nt.load_mesh downloads them into the cache
    names = ", ".join(e["file"] for e, ok in zip(missing, answers) if not ok)
    where = f"NT_TOOLBOX_DATA={data}" if data else "NT_TOOLBOX_DATA is not set"
    print(
        f"The tour needs meshes that are neither here nor downloadable: {names} "
        f"({where}; not in the cache {cache_dir()}; their URLs, in data/registry.json, "
        "do not answer). Set NT_TOOLBOX_DATA to a folder holding them, for instance "
        "NT_TOOLBOX_DATA=/path/to/meshes bash scripts/tour.sh, or connect to the network "
        "once to download them into the cache. Nothing was installed.",
        file=sys.stderr,
    )
    return 1


if __name__ == "__main__":
    sys.exit(main())
