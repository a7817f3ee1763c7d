"""Child process of test_interrupt.py: starts a long solve, reports KeyboardInterrupt, then shows
the process is still usable by solving a small problem. Usage: builtin | python."""

import sys
import time

import sotp
import twins

kind = sys.argv[1]
print("started", flush=True)
start = time.monotonic()
try:
    if kind == "builtin":
        # Thousands of Ipopt iterations on a large mesh: minutes, unless interrupted.
        sotp.solve({"problem": "cart-pole", "intervals": 3000,
                    "solver": {"options": {"hessian": "limited-memory", "tolerance": 1e-14}}})
    elif kind == "plan":
        import os
        cfg = os.path.join(os.environ["SOTP_SOURCE_DIR"], "examples", "rocr6_circle.yaml")
        sotp.plan(cfg, {"tp.formulation": "full"})  # about 15 s uninterrupted
    else:
        prob = twins.brachistochrone()
        sotp.solve({"intervals": 3000, "solver": {"options": {"tolerance": 1e-14}}}, problem=prob)
    print("finished without interrupt", flush=True)
    sys.exit(3)
except KeyboardInterrupt:
    caught = time.monotonic()  # CLOCK_MONOTONIC: the parent's clock too
    print(f"interrupted after {caught - start:.2f} s at {caught:.6f}", flush=True)
r = sotp.solve({"problem": "block-move", "intervals": 8})
print("after:", r.status, flush=True)
sys.exit(0 if r.success else 4)
