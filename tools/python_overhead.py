#!/usr/bin/env python3
"""Measures the Python path against the command line, side by side (issue 14):
  1. the same run (models/vehicle14_cvt.yaml, 2.5 s: about 1 s of wall time) as
     `odyn run` (a process, CSV written) and as odyn.load(...).run() in this interpreter,
     interleaved, N times each; and
  2. a 4x4 study of the CVT powertrain with 1 and 2 Dask workers and in-process.
usage: python_overhead.py ODYN_CLI SOURCE_DIR [N]   (a Python with the odyn package)
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

import odyn


def main():
    cli, source = sys.argv[1], sys.argv[2]
    n = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    car = os.path.join(source, "models", "vehicle14_cvt.yaml")
    cvt = os.path.join(source, "models", "cvt_powertrain.yaml")

    cli_times, py_times = [], []
    with tempfile.TemporaryDirectory() as out:
        for _ in range(n):
            t0 = time.perf_counter()
            subprocess.run([cli, "run", car, "-o", out, "--t-end", "2.5", "--quiet"], check=True, capture_output=True)
            cli_times.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            r = odyn.load(car).run(t_end=2.5)
            py_times.append(time.perf_counter() - t0)
            assert r.completed
    c, p = statistics.median(cli_times), statistics.median(py_times)
    print(f"one run, vehicle14_cvt 2.5 s, median of {n}: odyn run {c:.3f} s, odyn.load().run() {p:.3f} s, "
          f"Python / CLI = {p / c:.3f}")

    design = odyn.grid({"clutch.mu": [0.065, 0.073, 0.081, 0.089], "driver.pedal": [0.4, 0.6, 0.8, 1.0]})
    outputs = {"lock_time": odyn.time_to_reach("clutch.mode", 1), "v20": odyn.value_at("vehicle.speed_kmh", 20.0)}
    for workers in (0, 1, 2):
        t0 = time.perf_counter()
        table = odyn.study(cvt, design, outputs, workers=workers, run={"t_end": 20})
        wall = time.perf_counter() - t0
        print(f"study 4x4 cvt_powertrain 20 s, workers={workers}: {wall:.2f} s wall, sum of run times "
              f"{table['wall_seconds'].sum():.2f} s, {int((table['status'] == 'ok').sum())}/16 ok")


if __name__ == "__main__":  # Dask's worker processes import this file
    main()
