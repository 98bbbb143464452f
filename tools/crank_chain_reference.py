#!/usr/bin/env python3
"""Reference solution of the parallel-crank chain (IFToMM A02 type) in its minimal coordinate.

N + 1 unit cranks (1 kg, pinned at one end) and N unit couplers (1 kg) move as a
parallelogram: with theta the crank angle from the horizontal,
    M theta'' = -G cos(theta),  M = (N + 1)/3 + N,  G = g ((N + 1)/2 + N),
theta(0) = pi/2, theta'(0) = -1 rad/s, g = 9.81 m/s^2 (models::parallelCrankChain).
Integrated with SciPy's DOP853 at rtol = atol = 1e-12 and written every 0.01 s to 20 s for
N = 2 and N = 10. Run with Debian's interpreter, which has SciPy:
    /usr/bin/python3 tools/crank_chain_reference.py > tests/data/crank_chain_reference.csv
"""
import sys

import numpy as np
from scipy.integrate import solve_ivp


def solve(n, times):
    m = (n + 1) / 3.0 + n
    g = 9.81 * ((n + 1) / 2.0 + n)

    def rhs(_t, y):
        return [y[1], -g * np.cos(y[0]) / m]

    sol = solve_ivp(rhs, (times[0], times[-1]), [np.pi / 2, -1.0], method="DOP853", rtol=1e-12, atol=1e-12,
                    t_eval=times, dense_output=False)
    if not sol.success:
        raise RuntimeError(sol.message)
    return sol.y[0], sol.y[1]


def main():
    times = np.round(np.arange(0, 2001) * 0.01, 10)
    th2, w2 = solve(2, times)
    th10, w10 = solve(10, times)
    out = sys.stdout
    out.write("# parallel-crank chain, minimal coordinate, SciPy DOP853 rtol=atol=1e-12 "
              "(tools/crank_chain_reference.py)\n")
    out.write("t,theta_n2,omega_n2,theta_n10,omega_n10\n")
    for k, t in enumerate(times):
        out.write(f"{t:.2f},{th2[k]:.15e},{w2[k]:.15e},{th10[k]:.15e},{w10[k]:.15e}\n")


if __name__ == "__main__":
    main()
