#!/usr/bin/env bash
# Set up a virtual environment and run the tours headless: execute each
# notebook top to bottom in a fresh kernel and write a self-contained HTML
# report with every figure and formula (scripts/report.py).
set -euo pipefail
cd "$(dirname "$0")/.."
# The meshes first, before installing anything: one message and exit 1
# when they are neither here nor downloadable (see scripts/check_data.py).
TOURS="tours/mesh_parameterization.ipynb tours/parameterization_methods.ipynb"
python3 scripts/check_data.py $TOURS
source scripts/_venv.sh
"$VENV/bin/python" scripts/report.py --output-dir reports $TOURS
