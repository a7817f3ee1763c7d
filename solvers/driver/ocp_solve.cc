#include "sotp/solvers/ocp_solve.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "sotp/core/errors.h"
#include "sotp/core/sparse/colored_fd.h"
#include "sotp/core/sparse/projection.h"
#include "sotp/solvers/registry.h"
#include "sotp/transcription/error_estimate.h"

namespace sotp {

std::string ToString(DerivativeMode mode) {
  return mode == DerivativeMode::kAd ? "ad" : "fd-colored";
}

DerivativeMode ParseDerivativeMode(const std::string& name) {
  if (name == "ad") return DerivativeMode::kAd;
  if (name == "fd-colored") return DerivativeMode::kFdColored;
  throw InputError("derivatives: unknown value '" + name + "' (expected 'ad' or 'fd-colored')");
}

std::string ToString(WarmStartMode mode) {
  return mode == WarmStartMode::kNone ? "none" : "project";
}

WarmStartMode ParseWarmStartMode(const std::string& name) {
  if (name == "none" || name == "off") return WarmStartMode::kNone;
  if (name == "project") return WarmStartMode::kProject;
  throw InputError("warm_start: unknown value '" + name + "' (expected 'none' or 'project')");
}

void ValidateOcpSolveOptions(const OcpSolveOptions& options) {
  if (options.meshes.empty() && options.intervals < 1) {
    throw InputError("intervals: must be a positive integer, got " +
                     std::to_string(options.intervals));
  }
  auto solver = MakeSolver(options.solver);
  if (!solver->available()) {
    throw InputError("solver.name: '" + options.solver + "' was not built into this sotp");
  }
  SolverOptions so = options.solver_options;
  if (options.derivatives == DerivativeMode::kFdColored) {
    so.hessian = SolverOptions::Hessian::kLimitedMemory;
  }
  solver->ValidateOptions(so);
  if (!(options.time_budget_s > 0)) {
    throw InputError("time_budget_s: must be > 0 (or inf), got " +
                     std::to_string(options.time_budget_s));
  }
  // Each interval is split into at most this many pieces per refinement iteration.
  constexpr int kMaxNewPoints = 1000;
  const int new_points = options.refinement.max_new_points_per_interval;
  if (options.refine && (new_points < 1 || new_points > kMaxNewPoints)) {
    throw InputError("mesh_refinement.max_new_points_per_interval: must be in [1, " +
                     std::to_string(kMaxNewPoints) + "], got " + std::to_string(new_points));
  }
}

OcpSolveReport SolveOcp(const Problem& problem, const OcpSolveOptions& options) {
  ValidateOcpSolveOptions(options);
  problem.Validate();
  const auto solver = MakeSolver(options.solver);
  const auto transcription = MakeTranscription(options.transcription, options.transcription_degree);
  std::vector<Mesh> meshes = options.meshes;
  if (meshes.empty()) meshes.assign(problem.phases.size(), Mesh::Uniform(options.intervals));

  const auto start = std::chrono::steady_clock::now();
  OcpSolveReport report;
  SolverOptions so = options.solver_options;
  if (options.derivatives == DerivativeMode::kFdColored) {
    // Colored differences give the Jacobian only; second derivatives come from L-BFGS.
    so.hessian = SolverOptions::Hessian::kLimitedMemory;
  }

  NlpSolveFn solve = [&](CollocationProblem& cp) {
    Nlp& nlp = cp.nlp();
    nlp.SetSparsity(options.sparsity, options.sparsity);  // before the coloring reads the pattern
    if (options.derivatives == DerivativeMode::kFdColored) {
      report.colors = sparse::EnableColoredFiniteDifferences(nlp);
    }
    if (options.warm_start == WarmStartMode::kProject) {
      const sparse::ProjectionResult pr = sparse::ProjectOntoEqualities(nlp, nlp.initial_point());
      report.projection_initial_violation = pr.initial_violation;
      report.projection_final_violation = pr.final_violation;
      report.projection_iterations += pr.iterations;
      nlp.set_initial_point(pr.x);
    }
    report.result = solver->Solve(nlp, WithDeadline(so, options.time_budget_s, start));
    report.total_iterations += report.result.iterations;
    report.total_solve_time_s += report.result.wall_time_s;
    report.total_eval_time_s += report.result.eval_time_s;
    NlpSolveOutcome out;
    out.success = report.result.success();
    out.x = report.result.x.size() == nlp.num_variables() ? report.result.x : nlp.initial_point();
    out.status = ToString(report.result.status);
    out.iterations = report.result.iterations;
    out.seconds = report.result.wall_time_s;
    return out;
  };

  if (options.refine) {
    MeshRefinementResult mr = RefineMesh(problem, *transcription, meshes, solve, options.refinement,
                                         nullptr, options.progress, options.initial_solution);
    report.refined = true;
    report.refinement_converged = mr.converged;
    report.refinement_message = mr.message;
    report.refinement = std::move(mr.iterations);
    report.problem = std::move(mr.problem);
    report.x = std::move(mr.x);
    report.solution = std::move(mr.solution);
  } else {
    report.problem = transcription->Build(problem, meshes, options.initial_solution);
    const NlpSolveOutcome out = solve(*report.problem);
    report.x = out.x;
    report.solution = report.problem->Reconstruct(report.x);
  }
  report.objective = report.problem->Objective(report.x);
  report.solution.objective = report.objective;
  report.max_defect = report.problem->MaxDefect(report.x);
  report.estimated_error =
      EstimateDiscretizationError(problem, report.solution, *transcription).estimate;
  report.result.estimated_error = report.estimated_error;
  return report;
}

}  // namespace sotp
