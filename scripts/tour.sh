#!/usr/bin/env bash
# Set up a virtual environment and run the tours headless: execute each
# notebook top to bottom in a fresh kernel and write a self-contained HTML
# report with every figure and formula (scripts/report.py).
set -euo pipefail
cd "$(dirname "$0")/.."
# The meshes first, before installing anything: one message and exit 1
# when they are neither here nor downloadable (see scripts/check_data.py).
TOURS="tours/mesh_parameterization.ipynb tours/parameterization_methods.ipynb tours/any_surface.ipynb"
python3 scripts/check_data.py $TOURS
source scripts/_venv.sh
# The 3D views put their standalone HTML (front end and arrays inlined, no
# network, no kernel) in their display data: the report's views turn with the mouse.
export NT_TOOLBOX_VIEW3D_HTML=1
"$VENV/bin/python" scripts/report.py --output-dir reports $TOURS
