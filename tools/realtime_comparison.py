"""Prints the table of tools/run-realtime-comparison.sh: each fixed-step run's step timing
(from its summary) and its errors against the reference run (the first folder)."""
import json
import os
import sys

import numpy as np


def load(folder):
    csv = [f for f in os.listdir(folder) if f.endswith(".csv")][0]
    path = os.path.join(folder, csv)
    names = [h.split(" [")[0] for h in open(path).readline().strip().split(",")]
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    summary = json.load(open(path[:-4] + "_summary.json"))
    return names, data, summary


def lock_time(summary):
    times = [e["t"] for e in summary["events"] if e["name"].startswith("clutch")]
    return times[0] if times else float("nan")


ref_names, ref, ref_summary = load(sys.argv[1])
print("| run | completed | wall [s] | mean step [us] | p99 [us] | max [us] | over deadline | "
      "speed error max / at end [m/s] | engine speed error max [rad/s] | clutch lock [s] |")
print("|---|---|---|---|---|---|---|---|---|---|")
print("| PECE (reference) | %s | %.2f | | | | | | | %.4f |"
      % (ref_summary["completed"], ref_summary["wall_seconds"], lock_time(ref_summary)))
for folder in sys.argv[2:]:
    names, data, s = load(folder)
    n = min(len(data), len(ref))
    err = {}
    for c in ("vehicle.speed", "engine.speed"):
        if c in names and c in ref_names:
            err[c] = data[:n, names.index(c)] - ref[:n, ref_names.index(c)]
    timing = s.get("step_timing", {})
    speed = err.get("vehicle.speed", np.zeros(1))
    print("| %s | %s (t = %.2f s) | %.2f | %.0f | %.0f | %.0f | %d of %d | %.3g / %.3g | %.3g | %.4f |"
          % (os.path.basename(folder), s["completed"], s["t_reached"], s["wall_seconds"],
             1e6 * timing.get("mean_seconds", 0), 1e6 * timing.get("p99_seconds", 0), 1e6 * timing.get("max_seconds", 0),
             timing.get("over_deadline", 0), timing.get("steps", 0), np.abs(speed).max(), speed[-1],
             np.abs(err.get("engine.speed", np.zeros(1))).max(), lock_time(s)))
