#!/usr/bin/env bash
# Proves that every visual check passes on a good sample and fails on broken
# ones, using the Python samples only (no odyn binary needed).
#
#   tests/visual/selftest.sh CACHE_DIR WORK_DIR
#
# CACHE_DIR is where setup.sh installed the packages; WORK_DIR receives the
# samples, pictures and logs (one .log per case). Ends with "N passed, N failed"
# and exits 1 if any case did not end as expected.
set -uo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: $0 CACHE_DIR WORK_DIR" >&2
  exit 2
fi
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
deps="$1"
work="$2"
mkdir -p "$work"
python=/usr/bin/python3
player="$here/../../src/io/report/player.js"
passed=0
failed=0

# expect pass|fail NAME COMMAND...: runs the command, logs it to WORK_DIR/NAME.log.
expect() {
  local want="$1" name="$2"
  shift 2
  local got=pass
  "$@" >"$work/$name.log" 2>&1 || got=fail
  if [[ "$got" == "$want" ]]; then
    passed=$((passed + 1))
    echo "selftest: ok   $name ($want as expected): $(grep -m1 'FAIL' "$work/$name.log" || tail -n1 "$work/$name.log")"
  else
    failed=$((failed + 1))
    echo "selftest: WRONG $name: expected $want, got $got; log $work/$name.log:"
    sed 's/^/    /' "$work/$name.log"
  fi
}

for v in car empty no-anim bad-accessor bad-bounds white reversed; do
  "$python" "$here/make_sample_glb.py" "$work/$v.glb" --variant "$v" >/dev/null || { echo "selftest: cannot make $v.glb" >&2; exit 1; }
done
for v in good throws bad-glb missing-file no-player; do
  "$python" "$here/make_sample_report.py" "$work/car.glb" "$player" "$work/report-$v.html" --variant "$v" >/dev/null ||
    { echo "selftest: cannot make report-$v.html" >&2; exit 1; }
done
"$python" "$here/make_sample_report.py" "$work/empty.glb" "$player" "$work/report-empty-glb.html" >/dev/null ||
  { echo "selftest: cannot make report-empty-glb.html" >&2; exit 1; }

expect pass png_selftest node --test "$here/png_selftest.mjs"

expect pass validate_car          node "$here/validate_gltf.mjs" "$work/car.glb" --deps "$deps"
for v in empty no-anim bad-accessor bad-bounds reversed; do
  expect fail "validate_$v"       node "$here/validate_gltf.mjs" "$work/$v.glb" --deps "$deps"
done

expect pass render_car            node "$here/render_gltf.mjs" "$work/car.glb" "$work/car.png" --deps "$deps"
for v in empty bad-accessor bad-bounds white; do
  expect fail "render_$v"         node "$here/render_gltf.mjs" "$work/$v.glb" "$work/$v.png" --deps "$deps"
done

expect pass report_good           node "$here/check_report.mjs" "$work/report-good.html" --out "$work/report-good.png" --deps "$deps"
for v in throws bad-glb missing-file empty-glb; do
  expect fail "report_$v"         node "$here/check_report.mjs" "$work/report-$v.html" --deps "$deps"
done
expect fail report_no-player      node "$here/check_report.mjs" "$work/report-no-player.html" --wait 3 --deps "$deps"

echo "selftest: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
