#!/usr/bin/env python3
"""Compares odyn's Magic Formula (odyn_tire_grid) with the independent Python one
(tools/mf_reference.py, written from the book without reading odyn's code) over the grid of
slip, slip angle and load, for each TIR file given: Fx, Fy, Mz must agree to RTOL relative
to the size of the forces at that load (|F| + 1e-6 Fz, so that a force crossing zero is
compared at the load's scale). Usage: check_magic_formula.py ODYN_TIRE_GRID RTOL FILE.tir...
"""
import csv
import io
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REFERENCE = os.path.join(HERE, "..", "..", "tools", "mf_reference.py")


def grid(cmd):
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(io.StringIO(out))]


def main():
    tool, rtol, files = sys.argv[1], float(sys.argv[2]), sys.argv[3:]
    failures = 0
    for path in files:
        ours = grid([tool, path])
        theirs = grid([sys.executable, REFERENCE, path, "--grid"])
        assert len(ours) == len(theirs) == 320, (len(ours), len(theirs))
        worst = {"Fx": 0.0, "Fy": 0.0, "Mz": 0.0}
        for a, b in zip(ours, theirs):
            for key in ("Fz", "kappa", "alpha"):
                assert abs(a[key] - b[key]) <= 1e-12 * max(1.0, abs(b[key])), (key, a, b)
            for key in worst:
                scale = abs(b[key]) + 1e-6 * b["Fz"] * (0.3 if key == "Mz" else 1.0)
                err = abs(a[key] - b[key]) / scale
                worst[key] = max(worst[key], err)
                if err > rtol:
                    failures += 1
                    if failures <= 10:
                        print(f"{os.path.basename(path)}: {key} at Fz {b['Fz']:g}, kappa {b['kappa']:g}, "
                              f"alpha {b['alpha']:g}: odyn {a[key]!r}, reference {b[key]!r}")
        print(f"{os.path.basename(path)}: worst relative difference " +
              ", ".join(f"{k} {v:.2e}" for k, v in worst.items()) + f" (tolerance {rtol:g})")
    if failures:
        print(f"{failures} values outside the tolerance")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
