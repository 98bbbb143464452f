#!/usr/bin/env bash
# The Python package's tests (issue 14): a virtual environment in the build tree with pytest,
# pandas, Dask and pyarrow from PyPI, then pytest over tests/python.
# usage: run_python_tests.sh SOURCE_DIR BUILD_DIR ODYN_CLI [PACKAGE_DIR PYTHON]
# With PACKAGE_DIR (the package staged by the CMake build, its module linked against the
# library the rest of the suite tests) and the interpreter it was built for, the tests import
# that: one build of the C++. Without, `pip install` of the source tree (scikit-build-core
# builds the library and the module in build/python), which is what a user does.
set -euo pipefail
src=$1 build=$2 cli=$3 pkg=${4:-} py=${5:-}
venv=$build/python-venv
if [[ ! -x $venv/bin/python ]]; then
  if [[ -n $py ]]; then
    "$py" -m venv "$venv"
  else
    python3 -m venv "$venv" 2>/dev/null || /usr/bin/python3 -m venv "$venv"
  fi
fi
pip=("$venv/bin/python" -m pip install --quiet --disable-pip-version-check)
"${pip[@]}" -r "$src/tests/python/requirements.txt"
cd "$build"
if [[ -n $pkg ]]; then
  export PYTHONPATH=$pkg${PYTHONPATH:+:$PYTHONPATH}
  "$venv/bin/python" -c "import odyn, os, sys; assert os.path.dirname(odyn.__file__) == os.path.join(sys.argv[1], 'odyn'), odyn.__file__" "$pkg"
else
  "${pip[@]}" "$src"
fi
ODYN_SOURCE_DIR=$src ODYN_CLI=$cli "$venv/bin/python" -m pytest -q -p no:cacheprovider "$src/tests/python"
