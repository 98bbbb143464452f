#!/usr/bin/env bash
# Installs the dependencies, builds odyn and runs the main job: the most complete models
# odyn has today -- the paper's Table 2 CVT powertrain with its lumped vehicle (a 20 s
# wide-open-throttle launch, the powertrain-only path), Andrews' squeezing mechanism and the
# SUNDIALS slider-crank -- each with both integrators -- and the coupled 14-DOF car with its
# CVT (the paper's Figs 5 to 8, step steer, bump); CSV results, JSON run summaries and PNG
# plots go to out/main/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
out=out/main
mkdir -p "$out/pece" "$out/ida"
odyn=./build/release/apps/odyn
$odyn check andrews | tee "$out/andrews_check.txt"
for integ in pece ida; do
  $odyn run cvt-powertrain -o "$out/$integ" --integrator "$integ" --t-end 20 --dt 0.01 --quiet
  $odyn run andrews -o "$out/$integ" --integrator "$integ" --t-end 0.03 --dt 1e-4 --rtol 1e-10 --atol 1e-10 --quiet
  $odyn run haug-slider-crank -o "$out/$integ" --integrator "$integ" --t-end 10 --dt 0.01 --quiet
done
plot="/usr/bin/python3 tools/plot.py"
$plot "$out/pece/cvt-powertrain.csv" "$out/ida/cvt-powertrain.csv" -c engine.torque -c vehicle.speed_kmh \
  -c engine.speed_rpm -c cvt.ratio -c clutch.slip -c vehicle.acceleration \
  -o "$out/cvt-powertrain.png" --title "Table 2 CVT vehicle, WOT launch (powertrain only)"
$plot "$out/pece/andrews.csv" "$out/ida/andrews.csv" -c b1.wz_body -c b3.wz_body -c E23.fx -c violation.position \
  -o "$out/andrews.png" --title "Andrews' squeezing mechanism: PECE and IDA"
$plot "$out/pece/haug-slider-crank.csv" "$out/ida/haug-slider-crank.csv" -c rod.x -c crank.wz_body -c slider.fy \
  -o "$out/haug-slider-crank.png" --title "Haug slider-crank (SUNDIALS idasSlCrank)"
# The coupled vehicle of issue 5: the paper's launch comparison (Figs 5 to 8) and maneuvers.
bash tools/run-launch-comparison.sh out/main/vehicle
echo "main job done: results in $(pwd)/$out (CSV, *_summary.json, PNG)"
