#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan+UBSan, coverage) and runs each one from its seed
# corpus in tests/fuzz/corpus for a fixed number of executions with a fixed seed, so a run
# is reproducible. Exits non-zero on a finding (crash, leak, undefined behaviour, timeout);
# the reproducer is left in out/fuzz/. Usage: tools/run-fuzz.sh [RUNS (20000)] [JOBS]
# A long run: tools/run-fuzz.sh 1000000
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-20000}
build=build/fuzz
cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DODYN_FUZZ=ON -DODYN_BUILD_TESTS=OFF -DODYN_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j 2
mkdir -p out/fuzz
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp"
status=0 passed=0 failed=0
run_target() {  # target corpus-dir runs [dictionary]
  local target=$1 corpus=$2 n=$3 dict=${4:-}
  local work=out/fuzz/$target
  rm -rf "$work"
  mkdir -p "$work/corpus"
  cp tests/fuzz/corpus/"$corpus"/* "$work/corpus/"
  local args=(-runs="$n" -seed=1 -timeout=10 -rss_limit_mb=2048 -max_len=8192 -artifact_prefix="$work/" -print_final_stats=1)
  [[ -n "$dict" ]] && args+=(-dict="$dict")
  echo "=== $target: $n runs"
  if "$build/tests/fuzz/$target" "${args[@]}" "$work/corpus" >"$work/log.txt" 2>&1; then
    passed=$((passed + 1))
  else
    echo "FINDING in $target:"; tail -40 "$work/log.txt"; status=1; failed=$((failed + 1))
  fi
  grep -E "stat::number_of_executed_units|cov: " "$work/log.txt" | tail -2
}
run_target fuzz_model_file model "$runs" tests/fuzz/model.dict
run_target fuzz_tir_file tir "$runs"
run_target fuzz_urdf urdf "$runs"
run_target fuzz_short_run model "$(( runs / 10 ))" tests/fuzz/model.dict
echo "fuzz: $passed passed, $failed failed"
exit $status
