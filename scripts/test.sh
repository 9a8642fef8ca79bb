#!/usr/bin/env bash
# Set up a virtual environment from the project's own files and run every test:
# the unit tests, the examples of the docstrings and the notebooks through nbval.
source "$(dirname "$0")/_venv.sh"
export MPLBACKEND=Agg
exec "$VENV/bin/python" -m pytest tests nt_toolbox --doctest-modules \
  tours/mesh_parameterization.ipynb tours/parameterization_methods.ipynb \
  --nbval --nbval-sanitize-with tours/nbval_sanitize.cfg --nbval-current-env "$@"
