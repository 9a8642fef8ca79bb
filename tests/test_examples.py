"""The docstring examples run when pasted into a fresh session: each imports
what it uses (``import nt_toolbox as nt``), none relies on the names of the
module it is written in (``--doctest-modules`` runs them with those). Only the
modules that have examples are parametrized, and each must run some (8 of 21
cases used to pass without running anything); the ``+SKIP`` examples, which
load a dataset or write files, run too when the data is there."""
import doctest
import importlib
import pkgutil

import pytest

import nt_toolbox
import nt_toolbox as nt

FINDER = doctest.DocTestFinder()
WITH_EXAMPLES = [
    m.name for m in pkgutil.iter_modules(nt_toolbox.__path__)
    if any(t.examples for t in FINDER.find(importlib.import_module(f"nt_toolbox.{m.name}"), globs={}))
]


def test_the_modules_with_examples_are_the_expected_ones():
    # a module that loses its last example shows up here instead of passing silently
    assert set(WITH_EXAMPLES) >= {"boundary", "checks", "distortion", "freeboundary", "geometry_image",
                                  "operators", "solve", "texture", "topology", "weights"}


def _run(tests):
    """Run doctests in an empty namespace: (names of the failed ones, examples run)."""
    failed, ran = [], 0
    for test in tests:
        test.globs = {}
        runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
        result = runner.run(test, out=lambda text: None)
        ran += result.attempted
        if result.failed:
            failed.append(test.name)
    return failed, ran


@pytest.mark.parametrize("name", WITH_EXAMPLES)
def test_examples_run_in_an_empty_namespace(name):
    module = importlib.import_module(f"nt_toolbox.{name}")
    failed, ran = _run(t for t in FINDER.find(module, globs={}) if t.examples)
    assert failed == []
    assert ran > 0, f"nt_toolbox.{name}: every example is skipped"


@pytest.mark.parametrize("name", ["export", "mesh_io", "parameterize", "solve", "geometry_image"])
def test_skipped_examples_run_with_the_datasets(name, tmp_path, monkeypatch, nefertiti):
    """The +SKIP examples (they load nefertiti or write files) run too when the
    data is there, in a temporary folder (examples no other test runs)."""
    monkeypatch.chdir(tmp_path)
    module = importlib.import_module(f"nt_toolbox.{name}")
    skipped = [t for t in FINDER.find(module, globs={})
               if any(e.options.get(doctest.SKIP) for e in t.examples)]
    for test in skipped:
        for e in test.examples:
            e.options.pop(doctest.SKIP, None)
    failed, ran = _run(skipped)
    assert failed == [] and ran > 0


# -- documented promises found by a mutation audit (were test_promises_errors.py) --

def _documented_errors_of_examples():
    return [
    ("module_attribute", lambda: nt.nosuch, AttributeError, r"module 'nt_toolbox' has no attribute 'nosuch'"),
    ]


@pytest.mark.parametrize("case", _documented_errors_of_examples(), ids=lambda c: c[0])
def test_documented_error_paths_of_examples(case):
    _, call, error, match = case
    with pytest.raises(error, match=match):
        call()
