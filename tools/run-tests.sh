#!/usr/bin/env bash
# Installs the dependencies, builds odyn (release and ASan+UBSan) and runs the whole test
# suite through CTest in both, then the libFuzzer targets for a bounded, seeded run. Exits
# non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
for preset in release asan; do
  echo "=== $preset: configure and build"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset"
  echo "=== $preset: ctest"
  if [[ $preset == asan ]]; then
    ctest --preset "$preset" -j2 -LE slow  # the whole-car regressions run in release only
  else
    ctest --preset "$preset" -j2 -LE packaging  # `pip install .` builds the C++ again: on demand
  fi
done
echo "=== fuzz: libFuzzer targets, fixed seed and run count (docs/reliability.md)"
bash tools/run-fuzz.sh 20000
