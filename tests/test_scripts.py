"""The scripts a newcomer runs first: scripts/tour.sh without the meshes, the
data check before it installs anything, and the self-contained reports."""

import os
import re
import subprocess
import sys
import time
from html.parser import HTMLParser
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))


def _offline_env(tmp_path):
    """No NT_TOOLBOX_DATA, an empty cache, and every URL refused at once (a
    proxy on a closed port): offline, whatever the machine's network."""
    env = {k: v for k, v in os.environ.items() if k != "NT_TOOLBOX_DATA"}
    (tmp_path / "cache").mkdir()
    env.update(NT_TOOLBOX_CACHE=str(tmp_path / "cache"), HOME=str(tmp_path), XDG_CACHE_HOME=str(tmp_path / "xdg"),
               VENV=str(tmp_path / "venv"), https_proxy="http://127.0.0.1:9",
               HTTPS_PROXY="http://127.0.0.1:9", http_proxy="http://127.0.0.1:9")
    return env


def test_tour_without_data_fails_fast_with_one_message(tmp_path):
    """Before installing anything: under 10 s, exit 1, one message that names
    NT_TOOLBOX_DATA and what to do; no virtual environment made."""
    env = _offline_env(tmp_path)
    start = time.perf_counter()
    done = subprocess.run(["bash", str(ROOT / "scripts" / "tour.sh")], env=env, capture_output=True,
                          text=True, timeout=60)
    seconds = time.perf_counter() - start
    assert done.returncode == 1 and seconds < 10, (seconds, done.stderr)
    assert done.stdout == ""
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1, done.stderr
    assert "nefertiti.off" in lines[0] and "NT_TOOLBOX_DATA is not set" in lines[0]
    assert "Set NT_TOOLBOX_DATA to a folder holding them" in lines[0]
    assert "\x1b[" not in done.stderr and "Traceback" not in done.stderr
    assert not (tmp_path / "venv").exists()  # nothing installed


def test_the_data_check_finds_the_folder_and_the_cache(tmp_path):
    """With the meshes in NT_TOOLBOX_DATA, or in the cache, the check passes
    offline; a folder without them fails and names it."""
    import check_data

    env = _offline_env(tmp_path)
    names = [check_data_file(n) for n in check_data.tour_meshes()]
    assert "nefertiti.off" in names
    check = [sys.executable, str(ROOT / "scripts" / "check_data.py")]
    for name in names:
        (tmp_path / "cache" / name).write_text("OFF\n")  # the check looks, load_mesh hashes
    assert subprocess.run(check, env=env, capture_output=True).returncode == 0
    for name in names:
        (tmp_path / "cache" / name).unlink()
    folder = tmp_path / "meshes"
    folder.mkdir()
    done = subprocess.run(check, env={**env, "NT_TOOLBOX_DATA": str(folder)}, capture_output=True,
                          text=True)
    assert done.returncode == 1 and f"NT_TOOLBOX_DATA={folder}" in done.stderr
    for name in names:
        (folder / name).write_text("OFF\n")
    assert subprocess.run(check, env={**env, "NT_TOOLBOX_DATA": str(folder)}).returncode == 0


def check_data_file(name):
    import json

    return json.loads((ROOT / "data" / "registry.json").read_text())["meshes"][name]["file"]


def test_formulas_become_mathml_and_code_keeps_its_dollars():
    from report import mathml

    out = mathml(r"the map $x \mapsto x^2$ and `cost = $5` and $$ W_{ij} = \cot\alpha $$")
    assert out.count("<math") == 2 and 'display="block"' in out
    assert "`cost = $5`" in out and "\\mapsto" not in out
    assert mathml("no math here: 3 $ and") == "no math here: 3 $ and"


class _Resources(HTMLParser):
    def __init__(self):
        super().__init__()
        self.remote, self.images = [], []

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        for key in ("src", "href"):
            url = attrs.get(key) or ""
            # (links in the text, <a href>, are not loaded)
            if tag != "a" and re.match(r"(https?:)?//", url):
                self.remote.append((tag, url))
        if tag == "img":
            self.images.append(attrs.get("alt"))


def test_a_report_is_self_contained(tmp_path):
    """A notebook with formulas and a figure: the report loads nothing from
    the network, its formulas are MathML and its figure has alt text."""
    pytest.importorskip("ipykernel")
    import nbformat

    nb = nbformat.v4.new_notebook(cells=[
        nbformat.v4.new_markdown_cell(r"Energy $E = \sum_{ij} w_{ij} \|x_i - x_j\|^2$."),
        nbformat.v4.new_code_cell("# alt: a straight line from (0, 0) to (1, 1)\n"
                                  "import matplotlib.pyplot as plt\nplt.plot([0, 1], [0, 1])\n"
                                  "plt.show()"),
    ])
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    path = tmp_path / "tiny.ipynb"
    nbformat.write(nb, path)
    env = {**os.environ, "MPLBACKEND": "module://matplotlib_inline.backend_inline"}
    done = subprocess.run([sys.executable, str(ROOT / "scripts" / "report.py"), "--output-dir",
                           str(tmp_path / "out"), str(path)], env=env, capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "Alternative text is missing" not in done.stderr and "without '# alt:'" not in done.stderr
    page = (tmp_path / "out" / "tiny.html").read_text(encoding="utf-8")
    parser = _Resources()
    parser.feed(page)
    assert parser.remote == []
    assert "mathjax" not in page.lower() and "<math" in page and "\\sum" not in page
    assert parser.images == ["a straight line from (0, 0) to (1, 1)"]


def test_a_hanging_lookup_does_not_hold_the_check(monkeypatch):
    """A name lookup that hangs escapes urllib's timeout: the URLs are
    checked in threads that are not waited for past the deadline."""
    import check_data

    monkeypatch.setattr(check_data, "DEADLINE", 0.5)
    monkeypatch.setattr(check_data, "reachable", lambda url: time.sleep(5) or True)
    start = time.perf_counter()
    assert check_data.reachable_all(["https://a.invalid/x", "https://b.invalid/y"]) == [False, False]
    assert time.perf_counter() - start < 2
    monkeypatch.setattr(check_data, "reachable", lambda url: url.endswith("x"))
    assert check_data.reachable_all(["https://a.invalid/x", "https://b.invalid/y"]) == [True, False]
