"""Run tours headless and write self-contained HTML reports.

``python scripts/report.py [--output-dir DIR] NOTEBOOK...`` executes each
notebook top to bottom in a fresh kernel (in its own folder) and writes
``DIR/NAME.html`` (default DIR: reports). The reports need no network:

* formulas are pre-rendered: the LaTeX of the markdown cells (``$...$``,
  ``$$...$$``) becomes MathML (latex2mathml), which browsers display natively
  (Chromium, Firefox, Safari), instead of MathJax loaded from a CDN;
* no script is loaded from elsewhere: the template's MathJax, require.js,
  mermaid and widget-manager scripts are left out, and the slider shows the
  PNG its cell displays beside the widget;
* each figure has alternative text: a code cell gives it in comments
  ``# alt: ...``, one per figure it draws, in order.

A cell that fails ends the run with one line naming the notebook, the cell
and the error (no traceback in colour codes), and exit status 1.
"""

import argparse
import os
import re
import sys
import tempfile
from pathlib import Path

import nbformat
from jinja2 import DictLoader
from latex2mathml.converter import convert
from nbconvert import HTMLExporter
from nbconvert.preprocessors import CellExecutionError, ExecutePreprocessor
from traitlets.config import Config

# The lab template without the scripts it loads from the network.
TEMPLATE = """{%- extends 'lab/index.html.j2' -%}
{%- block html_head_js -%}{%- endblock html_head_js -%}
{% block jupyter_widgets %}{% endblock jupyter_widgets %}
{%- block html_head_js_mathjax -%}{%- endblock html_head_js_mathjax -%}
{%- block html_head_js_mermaidjs -%}{%- endblock html_head_js_mermaidjs -%}
{% block data_png scoped %}
<div class="jp-RenderedImage jp-OutputArea-output {{ extra_class }}">
<img src="data:image/png;base64,{{ output.data['image/png'] | escape_html }}"
 alt="{{ output.metadata.get('alt', 'No description has been provided for this image') | escape_html }}">
</div>
{% endblock data_png %}
"""
# (the slider's PNG before its widget view, which needs unpkg.com to render)
PRIORITY = ["text/html", "text/markdown", "image/svg+xml", "text/latex", "image/png",
            "image/jpeg", "text/plain"]

# Code spans and fenced blocks keep their dollars; math is $$...$$ or $...$
# (not across a blank line, not after a backslash).
CODE = re.compile(r"(```.*?```|`[^`\n]*`)", re.S)
MATH = re.compile(r"(?<!\\)\$\$(.+?)\$\$|(?<![\\$])\$(?!\s)((?:(?!\n\s*\n).)+?)(?<![\s\\])\$", re.S)
ALT = re.compile(r"^\s*#\s*alt:\s*(.+?)\s*$", re.M)
ANSI = re.compile(r"\x1b\[[0-9;]*[A-Za-z]")


def mathml(markdown):
    """Markdown with its LaTeX formulas replaced by MathML."""

    def render(match):
        display = match.group(1) is not None
        tex = (match.group(1) if display else match.group(2)).strip()
        try:
            return convert(tex, display="block" if display else "inline")
        except Exception as exc:  # a construct latex2mathml does not know
            raise ValueError(f"cannot render the formula {tex!r} as MathML: {exc}") from None

    parts = CODE.split(markdown)
    return "".join(p if i % 2 else MATH.sub(render, p) for i, p in enumerate(parts))


def prepare(nb):
    """Formulas to MathML, alt text on the figures; returns the count of
    figures without alt text."""
    missing = 0
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            cell.source = mathml(cell.source)
        elif cell.cell_type == "code":
            alts = ALT.findall(cell.source)
            figures = [o for o in cell.get("outputs", []) if "image/png" in o.get("data", {})]
            for k, out in enumerate(figures):
                if k < len(alts):
                    out.setdefault("metadata", nbformat.NotebookNode())["alt"] = alts[k]
                else:
                    missing += 1
    return missing


def export(nb, name):
    config = Config({"NbConvertBase": {"display_data_priority": PRIORITY}})
    exporter = HTMLExporter(config=config, template_name="lab",
                            extra_loaders=[DictLoader({"report.html.j2": TEMPLATE})])
    exporter.template_file = "report.html.j2"
    body, _ = exporter.from_notebook_node(nb, resources={"metadata": {"name": name}})
    return body


def run(path, outdir):
    path = Path(path)
    nb = nbformat.read(path, as_version=4)
    nb.metadata.pop("widgets", None)
    with tempfile.TemporaryDirectory() as sockets:
        # Local sockets, not TCP: nothing to eavesdrop on (and no warning
        # from the kernel that says so); Windows has only TCP.
        config = Config() if os.name == "nt" else Config(
            {"KernelManager": {"transport": "ipc", "ip": os.path.join(sockets, "kernel")}})
        # (store_widget_state=False breaks nbclient's Output widgets: the state
        # is kept, then dropped below with the widget scripts)
        ep = ExecutePreprocessor(timeout=600, kernel_name="python3", config=config)
        try:
            ep.preprocess(nb, {"metadata": {"path": str(path.parent)}})
        except CellExecutionError as exc:
            lines = [ANSI.sub("", line) for line in str(exc).strip().splitlines()]
            last = next((line for line in reversed(lines) if line.strip()), "an error")
            raise SystemExit(f"{path}: a cell failed: {last}") from None
    nb.metadata.pop("widgets", None)
    missing = prepare(nb)
    if missing:
        print(f"{path}: {missing} figure(s) without '# alt:' text", file=sys.stderr)
    outdir.mkdir(parents=True, exist_ok=True)
    target = outdir / f"{path.stem}.html"
    target.write_text(export(nb, path.stem), encoding="utf-8")
    return target


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("notebooks", nargs="+", metavar="NOTEBOOK")
    parser.add_argument("--output-dir", default="reports", type=Path)
    args = parser.parse_args(argv)
    written = [run(nb, args.output_dir) for nb in args.notebooks]
    print("Reports written to " + " and ".join(str(p) for p in written))


if __name__ == "__main__":
    main()
