#!/usr/bin/env bash
# The paper's comparison (Figs 5 to 8): the 20 s wide-open-throttle launch of the coupled car
# with coupling (b) (PECE and IDA) and coupling (a) (PECE), and the powertrain-only model with
# Table 2's data and with the multibody car's mass and rolling radius. Then the step steer at
# 80 km/h and the bump at 50 km/h. Results, figures and the metrics table go to OUT
# (default out/vehicle); needs a release build (cmake --preset release && cmake --build --preset release).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/vehicle}
odyn=./build/release/apps/odyn
mkdir -p "$out/launch/ida" "$out/launch/matched" "$out/maneuvers"
$odyn run models/vehicle14_cvt.yaml -o "$out/launch" --quiet
$odyn run models/vehicle14_cvt_halfshafts.yaml -o "$out/launch" --quiet
$odyn run models/vehicle14_cvt.yaml -o "$out/launch/ida" --integrator ida --quiet
$odyn run models/vehicle14_cvt_halfshafts.yaml -o "$out/launch/ida" --integrator ida --quiet
$odyn run models/cvt_powertrain.yaml -o "$out/launch" --quiet
$odyn run models/cvt_powertrain.yaml -o "$out/launch/matched" --quiet --set vehicle.mass=1430.64 --set vehicle.tire_radius=0.32
/usr/bin/python3 tools/launch_comparison.py "$out/launch"
$odyn run models/vehicle14_step_steer.yaml -o "$out/maneuvers" --quiet
$odyn run models/vehicle14_bump.yaml -o "$out/maneuvers" --quiet
plot="/usr/bin/python3 tools/plot.py"
$plot "$out/maneuvers/vehicle14_step_steer.csv" -c vehicle.yaw_rate -c vehicle.ay -c vehicle.roll -c vehicle.slip_angle \
  -o "$out/maneuvers/step_steer.png" --title "Step steer 0.8 deg at 80 km/h"
$plot "$out/maneuvers/vehicle14_bump.csv" -c tire_fl.Fz -c fl_wheel.z -c vehicle.z -c vehicle.pitch \
  -o "$out/maneuvers/bump.png" --title "30 mm bump at 50 km/h"
echo "vehicle comparison done: $out"
