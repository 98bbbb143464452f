#!/usr/bin/env python3
"""Checks the files of `odyn linearize models/quarter_car_linear.yaml` (issue 15) against
readers and formulas that are not odyn's:
  - linear.mat, read by SciPy's MAT-file reader, holds the same A, B, C, D as the CSV files;
  - the modes' frequencies and damping ratios are the eigenvalues of the quarter car's
    M, C, K written down from the model file's data;
  - bode.csv is the closed-form transmissibility of the quarter car from road to body and
    to wheel, magnitude and phase;
  - tools/plot_bode.py draws it.
usage: check_linear_files.py DIR SOURCE_DIR   (Debian's /usr/bin/python3: numpy, scipy)
"""
import csv
import os
import subprocess
import sys

import numpy as np
import scipy.io

out, source = sys.argv[1], sys.argv[2]
ms, mu, ks, cs, kt = 300.0, 40.0, 2.0e4, 1500.0, 2.0e5  # models/quarter_car_linear.yaml


def read_csv(name):
    with open(os.path.join(out, name), newline="") as f:
        return list(csv.reader(f))


def matrix(name):
    rows = read_csv(name)
    return np.array([[float(x) for x in r[1:]] for r in rows[1:]]).reshape(len(rows) - 1, len(rows[0]) - 1)


failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


mat = scipy.io.loadmat(os.path.join(out, "linear.mat"))
for name in "ABCD":
    check(np.array_equal(mat[name], matrix(name + ".csv")), f"linear.mat {name} equals {name}.csv")

# Modes: det(K - w^2 M + i w C) = 0 for the two masses in (wheel z, body z).
M = np.diag([mu, ms])
C = np.array([[cs, -cs], [-cs, cs]])
K = np.array([[ks + kt, -ks], [-ks, ks]])
A = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
lam = sorted([v for v in np.linalg.eigvals(A) if v.imag > 0], key=abs)
modes = read_csv("modes.csv")
head = modes[0]
fn = [float(r[head.index("natural_frequency_hz")]) for r in modes[1:]]
zeta = [float(r[head.index("damping_ratio")]) for r in modes[1:]]
check(len(fn) == 2, "two modes")
for k, l in enumerate(lam):
    check(abs(fn[k] / (abs(l) / (2 * np.pi)) - 1) < 1e-6, f"mode {k + 1}: {fn[k]:.6f} Hz = {abs(l) / (2 * np.pi):.6f} Hz")
    check(abs(zeta[k] / (-l.real / abs(l)) - 1) < 1e-6, f"mode {k + 1}: damping ratio {zeta[k]:.6f} = {-l.real / abs(l):.6f}")

# Transmissibility road -> wheel and body: (K + jwC - w^2 M) [zw, zb] = [kt, 0] zr.
bode = read_csv("bode.csv")
head, rows = bode[0], np.array([[float(x) for x in r] for r in bode[1:]])
f = rows[:, 0]
worst = {"body.z/road": 0.0, "wheel.z/road": 0.0}
for k, fk in enumerate(f):
    w = 2 * np.pi * fk
    z = np.linalg.solve(K + 1j * w * C - w * w * M, np.array([kt, 0.0]))
    for pair, h in (("wheel.z/road", z[0]), ("body.z/road", z[1])):
        m = rows[k, head.index(pair + " magnitude")]
        p = rows[k, head.index(pair + " phase_deg")]
        dp = (p - np.degrees(np.angle(h)) + 180) % 360 - 180
        worst[pair] = max(worst[pair], abs(m / abs(h) - 1), abs(np.radians(dp)))
for pair, e in worst.items():
    check(e < 1e-6, f"bode.csv {pair} equals the closed form (worst relative error {e:.2e})")
# The phase is unwrapped: no jump of more than 90 degrees between neighbouring frequencies.
for col in [k for k, h in enumerate(head) if h.endswith("phase_deg")]:
    check(np.max(np.abs(np.diff(rows[:, col]))) < 90, f"{head[col]} is unwrapped")

png = os.path.join(out, "bode.png")
subprocess.run([sys.executable, os.path.join(source, "tools", "plot_bode.py"), os.path.join(out, "bode.csv"), "-o", png,
                "-p", "body.z/road", "-p", "wheel.z/road"], check=True)
check(os.path.getsize(png) > 10000, "tools/plot_bode.py drew bode.png")
sys.exit(1 if failures else 0)
