"""Optimal-control problems written in Python, mirroring the C++ model (sotp/core/ocp.h).

A phase has states x (nx), controls u (nu) and static parameters p (np) on [t0, tf]. Its
functions are Python callables on numpy arrays:

    dynamics(x, u, p, t) -> xdot (nx)            lagrange(x, u, p, t) -> integrand (scalar)
    mayer(x0, t0, xf, tf, p) -> scalar           path constraint: f(x, u, p, t) -> (m,)
    boundary constraint: f(x0, t0, xf, tf, p) -> (m,)

Jacobians: by default (derivatives "fd-colored") the NLP's colored finite differences, a
handful of evaluations per Jacobian on the sparsity the transcription knows; with derivatives
"ad", each function's own Jacobian: the `*_jacobian` / `jacobian` callable when given (same
arguments, returns the (m, inputs) matrix with columns in the order (x, u, p, t) for point
functions and (x0, t0, xf, tf, p) for event functions), else central differences. The Hessian
is the backend's quasi-Newton (limited-memory) approximation.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, List, Optional, Sequence, Tuple, Union

import numpy as np

Bounds = Union[None, float, Sequence[float], np.ndarray]
Time = Union[float, Tuple[float, float]]


@dataclass
class _Constraint:
    name: str
    function: Callable
    lower: Sequence[float]
    upper: Sequence[float]
    jacobian: Optional[Callable] = None


class PathConstraint(_Constraint):
    """lower <= function(x, u, p, t) <= upper at every collocation point."""


class BoundaryConstraint(_Constraint):
    """lower <= function(x0, t0, xf, tf, p) <= upper."""


@dataclass
class Phase:
    """One phase. Bounds left None are unbounded; t0/tf: a number (fixed) or (lo, hi) (free).

    Guesses default to the fixed ends (x0, xf), zero controls and parameters, and the middle
    of a free time's range; the transcription interpolates x linearly from x0_guess to
    xf_guess.
    """
    name: str
    nx: int
    nu: int
    np: int = 0
    dynamics: Optional[Callable] = None
    lagrange: Optional[Callable] = None
    mayer: Optional[Callable] = None
    dynamics_jacobian: Optional[Callable] = None
    lagrange_jacobian: Optional[Callable] = None
    mayer_jacobian: Optional[Callable] = None
    path: List[PathConstraint] = field(default_factory=list)
    boundary: List[BoundaryConstraint] = field(default_factory=list)
    t0: Time = 0.0
    tf: Time = 1.0
    x_lower: Bounds = None
    x_upper: Bounds = None
    u_lower: Bounds = None
    u_upper: Bounds = None
    p_lower: Bounds = None
    p_upper: Bounds = None
    x0_lower: Bounds = None
    x0_upper: Bounds = None
    xf_lower: Bounds = None
    xf_upper: Bounds = None
    x0_guess: Bounds = None
    xf_guess: Bounds = None
    u_guess: Bounds = None
    p_guess: Bounds = None
    t0_guess: Optional[float] = None
    tf_guess: Optional[float] = None
    #: Samples (t (K,), x (K, nx), u (K, nu)) interpolated linearly onto the mesh; overrides the
    #: linear x0_guess -> xf_guess default.
    guess: Optional[Tuple[np.ndarray, np.ndarray, np.ndarray]] = None
    state_names: Optional[List[str]] = None
    control_names: Optional[List[str]] = None
    parameter_names: Optional[List[str]] = None

    def fix_initial_state(self, x0: Sequence[float]) -> None:
        """x(t0) = x0 (bounds and guess)."""
        self.x0_lower = self.x0_upper = self.x0_guess = np.asarray(x0, dtype=float)

    def fix_final_state(self, xf: Sequence[float]) -> None:
        """x(tf) = xf (bounds and guess)."""
        self.xf_lower = self.xf_upper = self.xf_guess = np.asarray(xf, dtype=float)


@dataclass
class Problem:
    """Phases (consecutive ones are linked by continuity of x and t) and the objective sense."""
    name: str = "python-problem"
    phases: List[Phase] = field(default_factory=list)
    maximize: bool = False
    default_intervals: int = 20

    def solve(self, config=None, overrides=None, *, log=None):
        """sotp.solve(config, overrides, problem=self, log=log)."""
        from ._api import solve
        return solve(config, overrides, problem=self, log=log)
