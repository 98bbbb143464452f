#!/usr/bin/env bash
# The Python package's tests (issue 14): a virtual environment in the build tree with pytest,
# pandas, Dask and pyarrow from PyPI, `pip install` of this source tree (scikit-build-core
# builds the C++ library and the extension module once, in build/python, reused by later
# runs), then pytest over tests/python.
# usage: run_python_tests.sh SOURCE_DIR BUILD_DIR ODYN_CLI
set -euo pipefail
src=$1 build=$2 cli=$3
venv=$build/python-venv
if [[ ! -x $venv/bin/python ]]; then
  python3 -m venv "$venv" 2>/dev/null || /usr/bin/python3 -m venv "$venv"
fi
pip=("$venv/bin/python" -m pip install --quiet --disable-pip-version-check)
"${pip[@]}" -r "$src/tests/python/requirements.txt"
"${pip[@]}" "$src"
cd "$build"
ODYN_SOURCE_DIR=$src ODYN_CLI=$cli "$venv/bin/python" -m pytest -q -p no:cacheprovider "$src/tests/python"
