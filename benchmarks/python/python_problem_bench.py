"""Cost of a problem written in Python against its built-in C++ twin (issue 12).

The brachistochrone and the block move, each solved as the built-in C++ problem (exact AD
derivatives, and the same colored finite differences the Python problem uses) and as the
Python twin of python/tests/twins.py (fd-colored: the NLP's CPR differences; ad: per-function
central differences), with Ipopt and SLSQP. Prints a markdown table: wall time of the solves,
the share of it spent evaluating functions, iterations, and the objective's relative
difference to the C++ (AD) solve. Run: build/benchmarks/python/python_problem_bench [INTERVALS]
"""

import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "python", "tests"))
import sotp  # noqa: E402
import twins  # noqa: E402

intervals = int(sys.argv[1]) if len(sys.argv) > 1 else 30
REPEAT = 3


def timed(run):
    best = None
    for _ in range(REPEAT):
        start = time.perf_counter()
        r = run()
        wall = time.perf_counter() - start
        if best is None or wall < best[1]:
            best = (r, wall)
    return best


print(f"# Python-defined problems vs their C++ twins ({intervals} intervals, "
      f"hermite-simpson, best of {REPEAT})\n")
print("| problem | backend | variant | status | iterations | call wall [s] | solve [s] | "
      "eval share | objective | rel. diff to C++ AD |")
print("|---|---|---|---|---|---|---|---|---|---|")
for name, twin in (("brachistochrone", twins.brachistochrone), ("block-move", twins.block_move)):
    for backend in ("ipopt", "nlopt-slsqp"):
        method = {"transcription": "hermite-simpson", "intervals": intervals,
                  "solver": {"name": backend}}
        variants = [
            ("C++ ad", lambda: sotp.solve(dict(method, problem=name, derivatives="ad"))),
            ("C++ fd-colored",
             lambda: sotp.solve(dict(method, problem=name, derivatives="fd-colored"))),
            ("Python fd-colored", lambda: sotp.solve(method, problem=twin())),
            ("Python ad (per-function FD)",
             lambda: sotp.solve(dict(method, derivatives="ad"), problem=twin())),
        ]
        reference = None
        for label, run in variants:
            r, wall = timed(run)
            s = r.summary
            if reference is None:
                reference = r.objective
            rel = abs(r.objective - reference) / max(abs(reference), 1e-300)
            share = s["eval_time_s"] / s["solve_time_s"] if s["solve_time_s"] > 0 else 0.0
            print(f"| {name} | {backend} | {label} | {r.status} | {s['iterations']} | "
                  f"{wall:.4f} | {s['solve_time_s']:.4f} | {share:.0%} | {r.objective:.10g} | "
                  f"{rel:.1e} |")
