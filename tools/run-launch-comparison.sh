#!/usr/bin/env bash
# The paper's comparison (Figs 5 to 8): the 20 s wide-open-throttle launch of the coupled car
# with coupling (b) (PECE and IDA) and coupling (a) (PECE), and the powertrain-only model with
# Table 2's data and with the multibody car's mass and rolling radius. Then the maneuvers: step
# steer at 80 km/h, bump at 50 km/h, braking from 80 km/h, speed following to 80 km/h. Results, figures and the metrics table go to OUT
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
$odyn run models/vehicle14_braking.yaml -o "$out/maneuvers" --quiet
$odyn run models/vehicle14_cvt_speed_follow.yaml -o "$out/maneuvers" --quiet
plot="/usr/bin/python3 tools/plot.py"
$plot "$out/maneuvers/vehicle14_step_steer.csv" -c vehicle.yaw_rate -c vehicle.ay -c vehicle.roll -c vehicle.slip_angle \
  -o "$out/maneuvers/step_steer.png" --title "Step steer 0.8 deg at 80 km/h"
$plot "$out/maneuvers/vehicle14_bump.csv" -c tire_fl.Fz -c fl_wheel.z -c vehicle.z -c vehicle.pitch \
  -o "$out/maneuvers/bump.png" --title "30 mm bump at 50 km/h"
$plot "$out/maneuvers/vehicle14_braking.csv" -c vehicle.speed_kmh -c vehicle.ax -c vehicle.pitch -c tire_fl.Fz -c tire_rl.Fz \
  -o "$out/maneuvers/braking.png" --title "Braking from 80 km/h"
$plot "$out/maneuvers/vehicle14_cvt_speed_follow.csv" -c vehicle.speed_kmh -c driver.pedal -c engine.speed_rpm -c cvt.ratio \
  -o "$out/maneuvers/speed_follow.png" --title "Speed following 0 -> 80 km/h (coupled car, PI driver)"
echo "vehicle comparison done: $out"
