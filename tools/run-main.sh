#!/usr/bin/env bash
# Installs the dependencies, builds odyn and runs the main job: the most complete model
# odyn has today, with CSV results and PNG plots written to out/main/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
out=out/main
mkdir -p "$out"
./build/release/apps/odyn check andrews | tee "$out/andrews_check.txt"
./build/release/apps/odyn kinematics slider-crank -o "$out" --t-end 3.14159 --dt 0.01
/usr/bin/python3 tools/plot.py "$out/slider-crank_kinematics.csv" -c slider.x -c slider.vx -c slider.ax \
  -c rod_slider.fy -o "$out/slider-crank_kinematics.png" --title "Driven slider-crank"
echo "main job done: results in $(pwd)/$out"
