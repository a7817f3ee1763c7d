"""sotp.plan and sotp.solve: the CLI's `plan` and `solve` commands as functions."""

from __future__ import annotations

import json
import logging
import math
import os
from typing import Any, Callable, Mapping, Optional, Union

import numpy as np

from . import _sotp

_logger = logging.getLogger("sotp")

ConfigLike = Union[str, "os.PathLike[str]", Mapping[str, Any]]


def _yaml(value: Any) -> str:
    """YAML flow text of a config value (dicts, lists, numpy arrays, numbers, strings)."""
    if isinstance(value, Mapping):
        return "{" + ", ".join(json.dumps(str(k)) + ": " + _yaml(v) for k, v in value.items()) + "}"
    if isinstance(value, np.ndarray):
        return _yaml(value.tolist())
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_yaml(v) for v in value) + "]"
    if isinstance(value, np.generic):
        return _yaml(value.item())
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return ".nan"
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        return repr(value)
    if isinstance(value, os.PathLike):
        value = os.fspath(value)
    if isinstance(value, str):
        return json.dumps(value)
    raise _sotp.InputError(f"config: cannot represent {value!r} ({type(value).__name__}) in YAML")


def _source(config: ConfigLike):
    """(text or path, is_path) of a config given as a path or a dict."""
    if isinstance(config, Mapping):
        return _yaml(config), False
    if isinstance(config, (str, os.PathLike)):
        return os.fspath(config), True
    raise _sotp.InputError(
        f"config: expected a YAML file path or a dict, got {type(config).__name__}")


def _sets(overrides: Optional[Mapping[str, Any]]):
    """The CLI's --set arguments ("a.b=value") of a dict of dotted keys."""
    if overrides is None:
        return []
    if not isinstance(overrides, Mapping):
        raise _sotp.InputError(
            "overrides: expected a dict of dotted keys, e.g. {'tp.formulation': 'full'}, got "
            + type(overrides).__name__)
    return [f"{k}={_yaml(v)}" for k, v in overrides.items()]


def _log_sink(log: Optional[Callable[[str], Any]]):
    if log is not None:
        return log
    return lambda line: _logger.info("%s", line)


class PlanResult:
    """What sotp.plan returns.

    Attributes:
        status: "ok" or the first part that failed (pp-failed, pp-not-converged, tp-failed,
            limits-violated, accuracy-exceeded, simulation-failed, execution-failed).
        message: one sentence on the status.
        summary: the dict of summary.json (docs/plan.md).
        key_s: (K,) key-node arc lengths, mm; key_q: (K, n) key-node joint positions, rad.
        trajectory: dict of t (s), s (mm), q, qd, tau (K x n), or None if TP did not run.
        servo: dict of the trajectory at the servo period (t, q, qd, qdd, tau, deviation_mm,
            s_mm, tool_speed_mm_s), or None without an execution check.
        simulation: dict of the tracking simulation (t, q, tau, deviation_mm,
            tracking_error_mm), or None if it did not run.
        model: the sotp.Model the plan used.
    """

    def __init__(self, outcome):
        self._outcome = outcome
        self.status: str = outcome.status
        self.message: str = outcome.message
        self.summary: dict = json.loads(outcome.summary_json)
        self.key_s: np.ndarray = outcome.key_s
        self.key_q: np.ndarray = outcome.key_q
        self.trajectory: Optional[dict] = outcome.trajectory
        self.servo: Optional[dict] = outcome.servo
        self.simulation: Optional[dict] = outcome.simulation
        self.model = outcome.model

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    def save(self, directory: Union[str, "os.PathLike[str]"]) -> list:
        """Writes the files `sotp plan --out DIR` writes; returns their names."""
        return self._outcome.save(os.fspath(directory))

    def __repr__(self):
        tp = self.summary.get("tp") or {}
        return f"PlanResult(status={self.status!r}, duration_s={tp.get('duration_s')})"


class SolveResult:
    """What sotp.solve returns (a failed solve is a result, not an exception).

    Attributes:
        status: "solved", "acceptable", "max-iterations", "max-time", "infeasible",
            "evaluation-error", "failed"; success: solved or acceptable.
        objective: the problem's own objective (maximized value for a maximization).
        summary: the dict of `sotp solve`'s summary.json.
        phases: per phase a dict of t (N+1,), x (N+1, nx), u (N+1, nu), p, t0, tf at the nodes.
        x: the NLP solution vector.
    """

    def __init__(self, outcome):
        self._outcome = outcome
        self.status: str = outcome.status
        self.success: bool = outcome.success
        self.message: str = outcome.message
        self.objective: float = outcome.objective
        self.summary: dict = json.loads(outcome.summary_json)
        self.phases: list = outcome.phases
        self.x: np.ndarray = outcome.x

    def save(self, directory: Union[str, "os.PathLike[str]"]) -> list:
        """Writes solution.csv and summary.json as `sotp solve --out DIR` does."""
        return self._outcome.save(os.fspath(directory))

    def __repr__(self):
        return f"SolveResult(status={self.status!r}, objective={self.objective!r})"


def plan(config: ConfigLike, overrides: Optional[Mapping[str, Any]] = None, *,
         log: Optional[Callable[[str], Any]] = None) -> PlanResult:
    """Runs `sotp plan`: path planning, trajectory planning and the execution check.

    Args:
        config: a YAML file (its folder locates relative file names) or a dict with the same
            keys (relative names are then taken from the current directory). Numpy arrays are
            accepted wherever the YAML has a list, e.g. path waypoints.
        overrides: the CLI's --set keys as a dict of dotted keys, {"tp.formulation": "full"}.
        log: called with each progress line; default: the "sotp" logger at INFO.

    Raises:
        sotp.InputError: a bad key or value (the message names it), before any work; or, for
            input only the plan itself can judge (e.g. a tp.cruise_speed_mm_s the limits do not
            allow on the key nodes path planning found), after path planning.
        KeyboardInterrupt: Ctrl-C during the run (the solve stops at its next iteration).
    """
    source, is_path = _source(config)
    return PlanResult(_sotp._plan(source, is_path, _sets(overrides), _log_sink(log)))


def solve(config: ConfigLike, overrides: Optional[Mapping[str, Any]] = None, *,
          problem=None, log: Optional[Callable[[str], Any]] = None) -> SolveResult:
    """Runs `sotp solve` on a built-in or plugin problem, or on a sotp.Problem.

    Args:
        config: a YAML file or a dict with the `sotp solve` keys (docs/framework.md):
            problem, transcription, intervals, solver {name, options}, derivatives,
            warm_start, mesh_refinement. With `problem`, the config must not name one (it
            may be None) and `derivatives` defaults to fd-colored.
        overrides: --set keys as a dict of dotted keys, {"solver.name": "nlopt-slsqp"}.
        problem: a sotp.Problem written in Python.
        log: called with each progress line; default: the "sotp" logger at INFO.

    Raises:
        sotp.InputError: a bad key or value; KeyboardInterrupt on Ctrl-C; an exception raised
        by one of the problem's functions, after the solver has stopped.
    """
    if problem is None:
        source, is_path = _source(config)
        return SolveResult(_sotp._solve(source, is_path, _sets(overrides), _log_sink(log)))
    from .problem import Problem
    if not isinstance(problem, Problem):
        raise _sotp.InputError(f"problem: expected a sotp.Problem, got {type(problem).__name__}")
    source, is_path = _source({} if config is None else config)
    return SolveResult(_sotp._solve_problem(problem, source, is_path, _sets(overrides),
                                            _log_sink(log)))
