#pragma once
// Test helper: an NlpSolveFn for RefineMesh solving with Ipopt at tolerance 1e-10 (counting the
// calls in `calls` if given).
#include "sotp/solvers/registry.h"
#include "sotp/transcription/mesh_refinement.h"

namespace sotp::testing_support {

inline NlpSolveFn IpoptSolve(int* calls = nullptr) {
  return [calls](CollocationProblem& cp) {
    if (calls) ++*calls;
    SolverOptions options;
    options.tolerance = 1e-10;
    const SolveResult r = MakeSolver("ipopt")->Solve(cp.nlp(), options);
    NlpSolveOutcome out;
    out.success = r.success();
    out.x = r.x;
    out.status = ToString(r.status);
    out.iterations = r.iterations;
    out.seconds = r.wall_time_s;
    return out;
  };
}

}  // namespace sotp::testing_support
