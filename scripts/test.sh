#!/usr/bin/env bash
# Set up a virtual environment from the project's own files (the tour's
# requirements and the tests', requirements-test.txt) and run every test: the
# unit tests, the examples of the docstrings and the notebooks through nbval.
# Without the meshes, the tests that need them skip (tests/conftest.py).
REQUIREMENTS=requirements-test.txt
source "$(dirname "$0")/_venv.sh"
export MPLBACKEND=Agg
exec "$VENV/bin/python" -m pytest tests nt_toolbox --doctest-modules \
  tours/mesh_parameterization.ipynb tours/parameterization_methods.ipynb tours/any_surface.ipynb \
  --nbval --nbval-sanitize-with tours/nbval_sanitize.cfg --nbval-current-env "$@"
