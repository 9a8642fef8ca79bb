# Sourced by scripts/test.sh and scripts/tour.sh: create the virtual environment
# $VENV (default .venv) from the project's own files and install into it:
# $REQUIREMENTS (default requirements.txt, what the tour needs; test.sh sets
# requirements-test.txt). NT_EXTRAS=fast (say) also installs that extra of
# pyproject.toml.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
VENV=${VENV:-.venv}
REQUIREMENTS=${REQUIREMENTS:-requirements.txt}
if [ ! -x "$VENV/bin/python" ]; then
  python3 -m venv "$VENV"
fi
# (--quiet twice: pip's notices, such as a newer pip or the editable
# install's build messages, are not for the user of the tour)
"$VENV/bin/python" -m pip install --quiet --quiet --disable-pip-version-check \
  -r "$REQUIREMENTS" -e ".${NT_EXTRAS:+[$NT_EXTRAS]}"
