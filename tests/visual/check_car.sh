#!/usr/bin/env bash
# The coupled car seen by real clients: `odyn run --animation` of models/vehicle14_cvt.yaml
# (2 s: settle, then the wide-open-throttle launch), checked by the Khronos glTF validator
# and rendered by three.js in headless Chromium; `odyn animate` must give the same bytes
# from the results; `odyn report` of the run folder must load in Chromium with no console
# error and its player must draw the car.
#
#   tests/visual/check_car.sh ODYN CACHE_DIR WORK_DIR
set -euo pipefail
if [[ $# -ne 3 ]]; then
  echo "usage: $0 ODYN CACHE_DIR WORK_DIR" >&2
  exit 2
fi
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
odyn="$1" deps="$2" work="$3"
rm -rf "$work"
mkdir -p "$work"
model="$here/../../models/vehicle14_cvt.yaml"

"$odyn" run "$model" -o "$work/run" --t-end 2 --quiet --animation "$work/car.glb"
node "$here/validate_gltf.mjs" "$work/car.glb" --deps "$deps"
node "$here/render_gltf.mjs" "$work/car.glb" "$work/car.png" --deps "$deps"

"$odyn" animate "$work/run/vehicle14_cvt.csv" -o "$work/car_again.glb"
cmp "$work/car.glb" "$work/car_again.glb" || { echo "check_car: odyn animate differs from run --animation" >&2; exit 1; }

"$odyn" report "$work/run"
grep -q 'id="odyn-view"' "$work/run/report.html" || { echo "check_report: the page has no player canvas" >&2; exit 1; }
node "$here/check_report.mjs" "$work/run/report.html" --out "$work/report.png" --deps "$deps"
echo "check_car: PASS"
