"""sotp from Python: robot models, SOTP path-following plans and optimal-control solves.

    import sotp
    m = sotp.Model.load("rocr6")
    p_mm, R = m.fk([0, 0.5, 1.0, 0, -1.5, 0])
    r = sotp.plan("examples/rocr6_circle.yaml", {"tp.formulation": "full"})
    print(r.summary["tp"]["duration_s"]); r.save("out/circle")

Configs are those of the CLI (docs/plan.md, docs/framework.md), given as a YAML path or a dict;
overrides are the CLI's ``--set`` keys as a dict of dotted keys, ``{"pp.intervals": 29}``.
Bad input raises sotp.InputError (a ValueError) with the CLI's message, which names the key; a
solver that fails returns a result whose ``status`` says how. Progress lines go to the
``logging`` logger "sotp" (level INFO), or to ``log=callable``. See docs/python.md.
"""

from ._sotp import InputError, NumericalError, Model, IkResult, problems
from ._api import plan, solve, PlanResult, SolveResult
from .problem import Problem, Phase, PathConstraint, BoundaryConstraint

__all__ = [
    "InputError", "NumericalError", "Model", "IkResult", "problems",
    "plan", "solve", "PlanResult", "SolveResult",
    "Problem", "Phase", "PathConstraint", "BoundaryConstraint",
]
