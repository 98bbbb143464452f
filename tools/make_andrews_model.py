#!/usr/bin/env python3
"""Writes models/andrews.yaml, Andrews' squeezing mechanism in absolute coordinates, from the
published parameters and consistent initial angles of the Bari test set (Mazzia & Magherini;
Hairer & Wanner VII.7), with the geometry of docs/references.md section 1.4: body frames at
the centres of mass, rotated by the absolute body angles. Standard library only.
Run from the repository root: python3 tools/make_andrews_model.py
"""
import math
import os

m = [.04325, .00365, .02373, .00706, .07050, .00706, .05498]
I = [2.194e-6, 4.410e-7, 5.255e-6, 5.667e-7, 1.169e-5, 5.667e-7, 1.912e-5]
xa, ya, xb, yb, xc, yc = -.06934, -.00227, -.03635, .03273, .014, .072
d, da, e, ea, rr, ra = .028, .0115, .02, .01421, .007, .00092
ss, sa, sb, sc, sd, ta, tb = .035, .01874, .01043, .018, .02, .02308, .00916
u, ua, ub, zf, zt, fa = .04, .01228, .00449, .02, .04, .01421
c0, l0, mom = 4530, .07785, .033
beta, Theta, gam, Phi, delta, Omega, eps = (-0.0617138900142764496358948458001, 0.0,
    0.455279819163070380255912382449, 0.222668390165885884674473185609, 0.487364979543842550225598953530,
    -0.222668390165885884674473185609, 1.23054744454982119249735015568)
ang = [beta, beta + Theta, gam, Phi + delta, delta, Omega + eps, eps]


def ev(a): return (math.cos(a), math.sin(a))
def nv(a): return (math.sin(a), -math.cos(a))
def add(*vs): return tuple(sum(c) for c in zip(*vs))
def mul(k, v): return tuple(k * c for c in v)


A, B, C = (xa, ya), (xb, yb), (xc, yc)
F = mul(rr, ev(ang[0]))
G = add(A, mul(zt, ev(ang[4])))
H = add(A, mul(u, nv(ang[6])))
com = [mul(ra, ev(ang[0])), add(F, mul(-da, ev(ang[1]))), add(B, mul(sa, ev(ang[2])), mul(sb, nv(ang[2]))),
       add(G, mul(e - ea, nv(ang[3]))), add(A, mul(ta, ev(ang[4])), mul(tb, nv(ang[4]))),
       add(H, mul(zf - fa, ev(ang[5]))), add(A, mul(ua, ev(ang[6])), mul(ub, nv(ang[6])))]
# Body-frame points (x along e(angle), n = -y).
markers = {1: {"O": (-ra, 0), "F": (rr - ra, 0)}, 2: {"F": (da, 0), "E": (da - d, 0)},
           3: {"B": (-sa, sb), "E": (-sa, sb - ss), "D": (sd - sa, sb - sc)}, 4: {"G": (0, e - ea), "E": (0, -ea)},
           5: {"A": (-ta, tb), "G": (zt - ta, tb)}, 6: {"H": (fa - zf, 0), "E": (fa, 0)},
           7: {"A": (-ua, ub), "H": (-ua, ub - u)}}
f = lambda x: repr(float(x))
out = ["# Andrews' squeezing mechanism (Hairer & Wanner; Mazzia & Magherini test set) in absolute",
       "# coordinates: 7 planar bodies, 10 revolutes about z, the spring C-D and the driving torque.",
       "# Written by tools/make_andrews_model.py from the published parameters and q(0).",
       "odyn: 1", "name: andrews", "ground:", "  markers:",
       f"    - {{name: O, point: [0, 0, 0]}}", f"    - {{name: A, point: [{f(xa)}, {f(ya)}, 0]}}",
       f"    - {{name: B, point: [{f(xb)}, {f(yb)}, 0]}}", f"    - {{name: C, point: [{f(xc)}, {f(yc)}, 0]}}", "bodies:"]
for k in range(7):
    out += [f"  - name: b{k + 1}", f"    mass: {f(m[k])}", f"    inertia: [{f(I[k])}, {f(I[k])}, {f(I[k])}]",
            f"    position: [{f(com[k][0])}, {f(com[k][1])}, 0]", f"    orientation: {{axis: [0, 0, 1], angle: {f(ang[k])}}}",
            "    markers:"]
    out += [f"      - {{name: {n}, point: [{f(p[0])}, {f(p[1])}, 0]}}" for n, p in markers[k + 1].items()]
joints = [("O1", "ground.O", "b1.O"), ("F12", "b1.F", "b2.F"), ("B3", "ground.B", "b3.B"), ("A5", "ground.A", "b5.A"),
          ("G45", "b5.G", "b4.G"), ("A7", "ground.A", "b7.A"), ("H67", "b7.H", "b6.H"),
          ("E23", "b3.E", "b2.E"), ("E24", "b4.E", "b2.E"), ("E26", "b6.E", "b2.E")]
out += ["joints:"] + [f"  - {{name: {n}, type: revolute, i: {i}, j: {j}}}" for n, i, j in joints]
out += ["forces:", f"  - {{name: spring, type: spring_damper, i: ground.C, j: b3.D, stiffness: {c0}, free_length: {l0}}}",
        f"  - {{name: drive, type: point_torque, marker: b1.O, direction: [0, 0, 1], magnitude: {mom}}}",
        "simulation:", "  t_end: 0.03", "  output_interval: 0.0001", "  rtol: 1.0e-10", "  atol: 1.0e-10"]
path = os.path.join(os.path.dirname(__file__), "..", "models", "andrews.yaml")
open(path, "w").write("\n".join(out) + "\n")

# Reference at t = 0.03 from the published solution: absolute body angles (references.md 1.6)
# as Euler parameters about z (b1 turns 2.5 times: e0, e3 follow the continuous angle).
body = [15.8107711962990, 0.0544001364561, 0.0408222401307, -0.0103201504422, 0.5244099658805,
        1.5828108573650, 1.0480807410423]
ref = os.path.join(os.path.dirname(__file__), "..", "tests", "data", "andrews_reference.csv")
hdr = ["time [s]"] + [f"b{k + 1}.{c} [-]" for k in range(7) for c in ("e0", "e3")]
row = [0.03] + [v for a in body for v in (math.cos(a / 2), math.sin(a / 2))]
open(ref, "w").write(",".join(hdr) + "\n" + ",".join(repr(x) for x in row) + "\n")
print("wrote", os.path.normpath(path), "and", os.path.normpath(ref))
