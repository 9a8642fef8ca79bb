#!/usr/bin/env bash
# Set up a virtual environment and run the tour headless: execute the notebook
# top to bottom in a fresh kernel and write an HTML report with every figure.
source "$(dirname "$0")/_venv.sh"
mkdir -p reports
# The 3D views put their standalone HTML (front end and arrays inlined, no
# network, no kernel) in their display data: the report's views turn with the mouse.
export NT_TOOLBOX_VIEW3D_HTML=1
for tour in mesh_parameterization parameterization_methods; do
  # the slider's PNG before its widget view, which needs unpkg.com to render
  "$VENV/bin/python" -m jupyter nbconvert --to html --execute \
    --ExecutePreprocessor.timeout=600 --output-dir reports \
    --NbConvertBase.display_data_priority="['text/html','text/markdown','image/svg+xml','text/latex','image/png','image/jpeg','text/plain']" \
    "tours/$tour.ipynb"
done
echo "Reports written to reports/mesh_parameterization.html and reports/parameterization_methods.html"
