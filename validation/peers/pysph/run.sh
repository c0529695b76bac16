#!/usr/bin/env bash
# Side-by-side comparison with PySPH: installs PySPH 1.0b2 and VTK in a venv
# (a few minutes the first time), builds seawall, and prints the table of compare.py.
# Usage: validation/peers/pysph/run.sh [--dx 0.03 0.02 0.01] [--threads 1 2]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
venv=$here/.venv
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
fi
"$venv/bin/pip" install --quiet --disable-pip-version-check "pysph==1.0b2" vtk
(cd "$root" && cargo build --release --quiet -p seawall-cli)
cd "$root"
"$venv/bin/python" "$here/compare.py" "$@"
