#!/usr/bin/env python3
"""An optimal-control problem written in Python: Bryson and Denham's state-constrained double
integrator (Bryson, Denham and Dreyfus 1963; Bryson and Ho 1975, §3.11),

    min 1/2 int_0^1 u^2 dt,  x' = v, v' = u,  x(0) = x(1) = 0, v(0) = -v(1) = 1,  x <= l,

whose optimum for l = 1/9 is 4 / (9 l) = 4. Solved with two transcriptions and two backends,
printing a comparison table against the analytic optimum.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/custom_ocp.py
"""

import time

import numpy as np

import sotp

L = 1.0 / 9.0
OPTIMUM = 4.0 / (9.0 * L)


def bryson_denham():
    ph = sotp.Phase("bryson-denham", nx=2, nu=1)
    ph.state_names, ph.control_names = ["x", "v"], ["u"]
    ph.dynamics = lambda x, u, p, t: np.array([x[1], u[0]])
    ph.lagrange = lambda x, u, p, t: 0.5 * u[0] ** 2
    ph.t0, ph.tf = 0.0, 1.0
    ph.x_upper = [L, np.inf]
    ph.fix_initial_state([0.0, 1.0])
    ph.fix_final_state([0.0, -1.0])
    return sotp.Problem("bryson-denham-py", [ph])


print(f"Bryson-Denham (l = 1/9) written in Python; analytic optimum {OPTIMUM}\n")
print(f"{'transcription':<17} {'backend':<12} {'intervals':>9} {'status':<15} {'objective':>14} "
      f"{'rel. error':>10} {'iter':>5} {'time [s]':>9}")
for transcription in ("hermite-simpson", "radau"):
    for backend in ("ipopt", "nlopt-slsqp"):
        config = {"transcription": transcription, "intervals": 30, "solver": {"name": backend}}
        start = time.perf_counter()
        r = bryson_denham().solve(config)
        wall = time.perf_counter() - start
        rel = abs(r.objective - OPTIMUM) / OPTIMUM
        print(f"{transcription:<17} {backend:<12} {30:>9} {r.status:<15} {r.objective:>14.8f} "
              f"{rel:>10.2e} {r.summary['iterations']:>5} {wall:>9.3f}")
