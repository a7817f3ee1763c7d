"""Built-in problems (examples/problems/*.cc) written again in Python with sotp.Problem, for the
tests and the custom_ocp example: the same equations, bounds and guesses as their C++ twins."""

import math

import numpy as np

import sotp

G = 9.80665
INF = math.inf


def brachistochrone():
    ph = sotp.Phase("brachistochrone", nx=3, nu=1)
    ph.state_names = ["x", "y", "v"]
    ph.control_names = ["theta"]
    ph.dynamics = lambda x, u, p, t: [x[2] * math.sin(u[0]), -x[2] * math.cos(u[0]),
                                      G * math.cos(u[0])]
    ph.mayer = lambda x0, t0, xf, tf, p: tf
    ph.u_lower, ph.u_upper = [0.01 * math.pi / 180], [179.9 * math.pi / 180]
    ph.t0, ph.tf = 0.0, (0.5, 10.0)
    ph.fix_initial_state([0.0, 10.0, 0.0])
    ph.xf_lower, ph.xf_upper = [10.0, 5.0, -INF], [10.0, 5.0, INF]
    ph.xf_guess = [10.0, 5.0, 9.9]
    ph.u_guess = [math.pi / 2]
    ph.tf_guess = 2.0
    return sotp.Problem("brachistochrone-py", [ph], default_intervals=30)


def block_move():
    ph = sotp.Phase("block", nx=2, nu=1)
    ph.dynamics = lambda x, u, p, t: np.array([x[1], u[0]])
    ph.lagrange = lambda x, u, p, t: u[0] ** 2
    ph.t0, ph.tf = 0.0, 1.0
    ph.fix_initial_state([0.0, 0.0])
    ph.fix_final_state([1.0, 0.0])
    return sotp.Problem("block-move-py", [ph])
