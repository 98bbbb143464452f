#!/usr/bin/python3
"""Reference histories of the coupled vehicle for the CTest regression (issue 5).

Usage:
  tools/make_vehicle_references.py ODYN_BINARY [WORKDIR]

There is no published history for this reconstructed car, so the references are computed,
and they are accepted only when two different methods agree: each maneuver is run with the
Adams PECE integrator (coordinate partitioning) and with IDA (BDF on the stabilised index-2
DAE) at rtol = atol = 1e-9, and every channel written must agree between the two within a
tenth of its regression tolerance; otherwise nothing is written. The physics of the same runs
is checked independently elsewhere: the step steer against the linear bicycle model
(test_vehicle_maneuvers), the launch against the powertrain-only model (docs/vehicle.md).

Writes tests/data/vehicle14_step_steer_reference.csv and
tests/data/vehicle14_cvt_launch_reference.csv (the first 10 s of the coupled launch with the
monolithic coupling: flare, dip, clutch lock at 3.65 s and the ratio change that follows).
"""
import csv
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# model, t_end, output interval, {channel: regression tolerance}
CASES = {
    "vehicle14_step_steer": ("vehicle14_step_steer.yaml", 4.0, 0.05, {
        "vehicle.speed": 1e-4, "vehicle.yaw_rate": 2e-5, "vehicle.ay": 2e-4, "vehicle.roll": 3.49e-6,
        "vehicle.slip_angle": 3.49e-6, "tire_fl.Fz": 0.2, "tire_fr.Fz": 0.2, "tire_fl.Fy": 0.2, "tire_rl.Fy": 0.2}),
    "vehicle14_cvt_launch": ("vehicle14_cvt.yaml", 10.0, 0.05, {
        "engine.speed_rpm": 0.5, "engine.torque": 0.05, "clutch.locked": 0.0, "cvt.ratio": 1e-4,
        "vehicle.speed": 1e-4, "vehicle.ax": 2e-3, "vehicle.pitch": 3.49e-6, "tire_fl.Fz": 0.5, "tire_rl.Fz": 0.5,
        "tire_fl.slip_ratio": 2e-5}),
}


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = [h.split(" [")[0] for h in rows[0]]
    return rows[0], names, [[float(x) for x in r] for r in rows[1:]]


def main(argv):
    if not argv:
        raise SystemExit(__doc__)
    odyn = argv[0]
    work = argv[1] if len(argv) > 1 else "/tmp/odyn_vehicle_references"
    for name, (model, t_end, dt, channels) in CASES.items():
        runs = {}
        for integ in ("pece", "ida"):
            out = os.path.join(work, name, integ)
            subprocess.run([odyn, "run", os.path.join(ROOT, "models", model), "-o", out, "--integrator", integ,
                            "--t-end", str(t_end), "--dt", str(dt), "--rtol", "1e-9", "--atol", "1e-9", "--quiet"],
                           check=True)
            stem = os.path.splitext(model)[0]
            runs[integ] = read(os.path.join(out, stem + ".csv"))
        header, names, pece = runs["pece"]
        _, _, ida = runs["ida"]
        if len(pece) != len(ida):
            raise SystemExit(f"{name}: PECE and IDA wrote {len(pece)} and {len(ida)} rows")
        cols = [names.index("time")] + [names.index(c) for c in channels]
        for c, tol in channels.items():
            k = names.index(c)
            worst = max(abs(a[k] - b[k]) for a, b in zip(pece, ida))
            limit = max(tol / 10, 1e-12)
            print(f"{name}: {c}: |PECE - IDA| <= {worst:.3g} (limit {limit:.3g})")
            if worst > limit:
                raise SystemExit(f"{name}: {c}: PECE and IDA disagree by {worst:.3g} > {limit:.3g}; reference not written")
        path = os.path.join(ROOT, "tests", "data", name + "_reference.csv")
        with open(path, "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")
            w.writerow([header[k] for k in cols])
            for a, b in zip(pece, ida):
                w.writerow([f"{0.5 * (a[k] + b[k]):.12g}" for k in cols])
        print(f"wrote {path}")


if __name__ == "__main__":
    main(sys.argv[1:])
