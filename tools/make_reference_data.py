#!/usr/bin/env python3
"""Writes tests/data/*_reference.csv from published, independent reference values
(docs/references.md): the IFToMM A01 pendulum's closed-form solution, the SUNDIALS
idasSlCrank_dns printed output (Haug's slider-crank), and the exact elliptic solution of the
ADAMS Revolute_Case01 pendulum. Angles are converted to the Euler parameters odyn writes
(rotation about z: e0 = cos(a/2), e3 = sin(a/2); about y: e0 = cos(a/2), e2 = sin(a/2)).
Standard library only. Run from the repository root: python3 tools/make_reference_data.py
"""
import math
import os

OUT = os.path.join(os.path.dirname(__file__), "..", "tests", "data")

# A01, x0 = +1: t, x, y (references.md, closed form).
A01 = [(0.5, 0.391048791550546, -0.920369948785192), (1, -0.986291751131875, -0.165010853125541),
       (2, 0.793566195343322, -0.608483930443792), (5, 0.942305435043757, -0.334754338414001),
       (9.99, 0.316436469913031, -0.948613704575777), (10, 0.275087462576117, -0.961419205099125)]

# idasSlCrank_dns.out: t, q (crank angle), x (rod end), p (rod angle), 5 significant digits.
SLCRANK = [(0.40, 1.5299, 0.88672, -0.52312), (0.80, 1.4072, 0.95128, -0.51591), (1.20, 1.2039, 1.0638, -0.48559),
           (1.60, 0.92524, 1.2176, -0.41084), (2.00, 0.57904, 1.3803, -0.27714), (2.40, 0.17783, 1.4882, -0.088565),
           (2.80, -0.24460, 1.4778, 0.12138), (3.20, -0.63618, 1.3570, 0.30161), (3.60, -0.96169, 1.1981, 0.42254),
           (4.00, -1.2064, 1.0623, 0.48609), (4.40, -1.3632, 0.97518, 0.51125), (4.80, -1.4300, 0.93903, 0.51789),
           (5.20, -1.4081, 0.95081, 0.51599), (5.60, -1.2995, 1.0103, 0.50261), (6.00, -1.1080, 1.1176, 0.46386),
           (6.40, -0.84049, 1.2616, 0.38168), (6.80, -0.50621, 1.4075, 0.24487), (7.20, -0.12091, 1.4945, 0.060346),
           (7.60, 0.27894, 1.4712, -0.13811), (8.00, 0.64422, 1.3536, -0.30500), (8.40, 0.94289, 1.2082, -0.41657),
           (8.80, 1.1604, 1.0882, -0.47630), (9.20, 1.2895, 1.0159, -0.50105), (9.60, 1.3276, 0.99477, -0.50669),
           (10.00, 1.2757, 1.0236, -0.49881)]

# Revolute_Case01 exact elliptic solution (references.md 4.3): t, CoM x, CoM z.
REVOLUTE = [(1.0, -0.89238149, -1.7898758), (5.0, -1.9996839, -0.035558748)]


def write(name, header, rows):
    with open(os.path.join(OUT, name), "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(repr(float(v)) for v in r) + "\n")


write("simple_pendulum_reference.csv", ["time [s]", "bob.x [m]", "bob.y [m]"], A01)
write("haug_slider_crank_reference.csv",
      ["time [s]", "crank.e0 [-]", "crank.e3 [-]", "rod.x [m]", "rod.e0 [-]", "rod.e3 [-]"],
      [(t, math.cos(q / 2), math.sin(q / 2), x, math.cos(p / 2), math.sin(p / 2)) for t, q, x, p in SLCRANK])
write("revolute_pendulum_reference.csv", ["time [s]", "pendulum.x [m]", "pendulum.z [m]"], REVOLUTE)
print("wrote reference files to", os.path.normpath(OUT))
