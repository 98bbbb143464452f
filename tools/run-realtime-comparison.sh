#!/usr/bin/env bash
# The real-time mode against the variable-step reference, side by side in one run (issue 13):
# MODEL (default the coupled car) for T s (default 20) with PECE (the reference) and with the
# fixed-step integrator at the given steps and Jacobian refresh intervals. Prints per run the
# wall time, the per-step figures and the errors against PECE (vehicle speed, engine speed,
# clutch lock time). Needs a release build.
set -euo pipefail
cd "$(dirname "$0")/.."
model=${1:-models/vehicle14_cvt.yaml}
t_end=${2:-20}
out=${3:-out/realtime}
odyn=./build/release/apps/odyn
mkdir -p "$out"
$odyn run "$model" -o "$out/pece" --t-end "$t_end" --quiet > /dev/null
runs=()
for setting in "1e-3 10" "1e-3 40" "5e-4 10" "2e-3 10"; do
  read -r h k <<< "$setting"
  dir="$out/fixed_${h}_$k"
  $odyn run "$model" -o "$dir" --t-end "$t_end" --fixed-step "$h" --jacobian-refresh "$k" --quiet > /dev/null || true
  runs+=("$dir")
done
/usr/bin/python3 tools/realtime_comparison.py "$out/pece" "${runs[@]}"
