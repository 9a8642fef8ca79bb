"""The docstring examples run when pasted into a fresh session: each imports
what it uses (``import nt_toolbox as nt``), none relies on the names of the
module it is written in (``--doctest-modules`` runs them with those)."""

import doctest
import importlib
import pkgutil

import pytest

import nt_toolbox

MODULES = [m.name for m in pkgutil.iter_modules(nt_toolbox.__path__)]


@pytest.mark.parametrize("name", MODULES)
def test_examples_run_in_an_empty_namespace(name):
    module = importlib.import_module(f"nt_toolbox.{name}")
    failed = []
    for test in doctest.DocTestFinder().find(module, globs={}):
        if not test.examples:
            continue
        test.globs = {}
        runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
        if runner.run(test, out=lambda text: None).failed:
            failed.append(test.name)
    assert failed == []
