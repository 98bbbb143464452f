#!/usr/bin/env bash
# The FMU tests' importer: FMPy from PyPI, pinned, in a virtual environment inside the build
# tree (made once, reused by later runs). The interpreter first on PATH, else Debian's.
set -euo pipefail
venv=$1
fmpy_version=0.3.32
if "$venv/bin/python" -c "import fmpy, sys; sys.exit(fmpy.__version__ != '$fmpy_version')" 2>/dev/null; then
  echo "fmpy $fmpy_version present in $venv"
  exit 0
fi
rm -rf "$venv"
python3 -m venv "$venv" 2>/dev/null || /usr/bin/python3 -m venv "$venv"
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check "fmpy==$fmpy_version"
"$venv/bin/python" -c "import fmpy; print('fmpy', fmpy.__version__, 'installed in $venv')"
