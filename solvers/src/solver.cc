// NlpSolver's non-virtual entry points and SolveResult's reports.

#include "sotp/solvers/solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <limits>
#include <sstream>
#include <string>

#include "sotp/core/errors.h"
#include "sotp/core/nlp.h"

namespace sotp {
namespace {

double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::string Format(const char* format, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, v);
  return buffer;
}

}  // namespace

bool SolveResult::success() const {
  return status == SolveStatus::kSolved || status == SolveStatus::kAcceptable;
}

std::string SolveResult::BriefReport() const {
  std::ostringstream os;
  os << (solver.empty() ? "solver" : solver) << ": " << ToString(status) << ", objective "
     << Format("%.10g", objective) << (maximized ? " (maximized)" : "") << ", " << iterations
     << " iterations, " << Format("%.3f", wall_time_s) << " s, max violation "
     << Format("%.2e", max_violation);
  if (!std::isnan(estimated_error)) os << ", estimated error " << Format("%.2e", estimated_error);
  return os.str();
}

std::string SolveResult::FullReport() const {
  std::ostringstream os;
  os << "Solver:            " << (solver.empty() ? "(unknown)" : solver) << "\n"
     << "Status:            " << ToString(status) << (success() ? "" : " (not a success)") << "\n"
     << "Message:           " << message << "\n"
     << "Objective:         " << Format("%.16g", objective) << (maximized ? " (maximized)" : "")
     << "\n"
     << "Iterations:        " << iterations << "\n"
     << "Variables:         " << x.size() << "\n"
     << "Multipliers:       "
     << (lambda.size() + z_lower.size() > 0
             ? std::to_string(lambda.size()) + " constraint, " +
                   std::to_string(z_lower.size() + z_upper.size()) + " bound"
             : std::string("none (the backend does not provide them)"))
     << "\n"
     << "Wall time:         " << Format("%.6f", wall_time_s) << " s (CPU "
     << Format("%.6f", cpu_time_s) << " s)\n"
     << "  evaluations:     " << Format("%.6f", eval_time_s) << " s ("
     << Format("%.1f", wall_time_s > 0 ? 100.0 * eval_time_s / wall_time_s : 0.0) << "%)\n"
     << "  solver:          " << Format("%.6f", solver_time_s) << " s\n"
     << "Max violation:     " << Format("%.3e", max_violation);
  if (!max_violation_label.empty()) os << " at " << max_violation_label;
  os << "\n";
  if (!std::isnan(estimated_error)) {
    os << "Estimated error:   " << Format("%.3e", estimated_error) << " (discretization)\n";
  }
  return os.str();
}

void NlpSolver::ValidateOptions(const SolverOptions& options) const {
  const std::string problem = options.Validate();
  if (!problem.empty()) throw InputError(problem);
  DoValidateOptions(options);
}

SolveResult NlpSolver::Solve(Nlp& nlp, const SolverOptions& options) const {
  ValidateOptions(options);
  if (!nlp.finalized()) {
    throw InputError("NlpSolver::Solve (" + name() +
                     "): the Nlp is not finalized; call Nlp::Finalize() before solving");
  }
  nlp.stats().Reset();
  nlp.clear_evaluation_failure();
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = CpuSeconds();

  SolveResult result;
  try {
    result = DoSolve(nlp, options);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    // A backend is supposed to turn its own failures into a status; this is the safety net
    // that keeps "a solver that ran and failed is not an exception" true.
    result = SolveResult{};
    result.status = SolveStatus::kFailed;
    result.message = std::string("unexpected exception in the backend: ") + e.what();
  }

  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.cpu_time_s = std::max(0.0, CpuSeconds() - cpu_start);
  result.eval_time_s = nlp.stats().seconds;
  result.solver_time_s = std::max(0.0, result.wall_time_s - result.eval_time_s);
  result.solver = name();
  result.maximized = nlp.maximization();
  if (!result.success() && !nlp.evaluation_failure().empty()) {
    result.message += (result.message.empty() ? "" : "; ") +
                      std::string("first failed evaluation: ") + nlp.evaluation_failure();
  }

  if (result.status == SolveStatus::kNotAvailable) return result;
  result.objective = std::numeric_limits<double>::quiet_NaN();
  result.max_violation = std::numeric_limits<double>::infinity();
  result.max_violation_label = "(no final point)";
  if (result.x.size() == nlp.num_variables()) {
    // The objective is re-evaluated at x rather than taken from the backend, which may report a
    // stale or meaningless value when it stopped on a failed evaluation. A user callback that
    // throws here must not turn a finished solve into an exception.
    try {
      const Nlp::Violation v = nlp.MaxViolation(result.x.data());
      result.max_violation = v.max;
      result.max_violation_label = v.label;
      double f = 0.0;
      if (nlp.EvalObjective(result.x.data(), &f)) result.objective = nlp.maximization() ? -f : f;
    } catch (const std::exception& e) {
      result.max_violation_label = std::string("(evaluation at x threw: ") + e.what() + ")";
    }
  }
  return result;
}

}  // namespace sotp
