// The NLopt backends (S. G. Johnson, The NLopt nonlinear-optimization package), one class for
// every gradient-based NLopt algorithm sotp offers; they differ in the algorithm, whether they
// take equality rows, and their extra options:
//  - nlopt-slsqp: D. Kraft, "Algorithm 733: TOMP - Fortran modules for optimal control
//    calculations", ACM Trans. Math. Software 20(3) (1994) 262-281 (NLOPT_LD_SLSQP). Dense: every
//    iteration solves a least-squares QP with the full m x n constraint Jacobian and a dense
//    quasi-Newton Hessian, so it suits small and medium NLPs.
//  - nlopt-mma: K. Svanberg, "The method of moving asymptotes", Int. J. Numer. Methods Eng. 24
//    (1987) 359-373, in the globally convergent CCSA form of Svanberg, SIAM J. Optim. 12 (2002)
//    555-573 (NLOPT_LD_MMA). Inequality constraints only.
//  - nlopt-ccsaq: the same CCSA scheme with quadratic (instead of MMA's) separable
//    approximations (NLOPT_LD_CCSAQ). Inequality constraints only.
//  - nlopt-auglag: the augmented Lagrangian of A. R. Conn, N. I. M. Gould, P. L. Toint, SIAM J.
//    Numer. Anal. 28 (1991) 545-572 and E. G. Birgin, J. M. Martinez, Optim. Methods Softw. 23
//    (2008) 177-195 (NLOPT_AUGLAG): every constraint row goes into the penalty, and an inner
//    bound-constrained optimizer (option `inner`: slsqp, the default, lbfgs or mma) minimizes each
//    subproblem. Equalities and inequalities.

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "internal/backends.h"
#include "internal/option_parsing.h"
#include "nlopt_problem.h"
#include "sotp/core/errors.h"
#include "sotp/core/nlp.h"

namespace sotp::internal {
namespace {

// A "converged" NLopt point counts as solved only if its violation is within this factor of
// SolverOptions::constraint_tolerance: SLSQP (and the others) can stop at an infeasible point and
// call it success.
constexpr double kFeasibilityFactor = 10.0;

// NLopt's per-row constraint tolerance is constraint_tolerance times this. NLopt returns the
// lowest-objective iterate among those within its tolerance, which favours slightly infeasible
// points (lower objective) from earlier iterations; a tighter tolerance than the one we report
// against removes that bias (on Rosenbrock cut at x0 = 1/2 it moves x from 1.6e-6 to 1e-16).
constexpr double kNloptToleranceFactor = 1e-2;

// nlopt-auglag's inner optimizer stops at SolverOptions::tolerance times this.
constexpr double kInnerToleranceFactor = 1e-2;

// |objective| or |x| beyond this means the run diverged (Ipopt's diverging_iterates_tol).
constexpr double kDivergence = 1e20;

// Backend options: the stopping criteria NLopt offers, by their NLopt names.
// constraint_tol is the per-row tolerance given to NLopt (default constraint_tolerance / 100).
const std::vector<std::string> kStopKeys = {"ftol_rel", "ftol_abs", "xtol_rel", "xtol_abs",
                                            "maxeval",  "maxtime",  "stopval",  "constraint_tol"};

// One NLopt algorithm as an sotp backend.
struct Method {
  std::string name;
  nlopt::algorithm algorithm;
  bool equalities;  // takes equality rows (MMA and CCSAQ do not)
  bool inner;       // has the `inner` option (the augmented Lagrangian's subproblem solver)
  // SolverOptions::tolerance becomes ftol_rel as well as xtol_rel (SLSQP, as before the other
  // methods existed), or xtol_rel alone: MMA, CCSAQ and the augmented Lagrangian take many
  // small steps, and a relative objective change of 1e-8 stops them with x still ~1e-5 off.
  bool ftol_from_tolerance;
};

// The inner optimizers of nlopt-auglag, by option value.
bool InnerAlgorithm(const std::string& value, nlopt::algorithm* algorithm) {
  const std::string v = Trim(value);
  if (v == "lbfgs") *algorithm = nlopt::LD_LBFGS;
  else if (v == "slsqp") *algorithm = nlopt::LD_SLSQP;
  else if (v == "mma") *algorithm = nlopt::LD_MMA;
  else return false;
  return true;
}

std::vector<std::string> Keys(const Method& method) {
  std::vector<std::string> keys = kStopKeys;
  if (method.inner) keys.push_back("inner");
  return keys;
}

std::string Join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

double ObjectiveThunk(unsigned, const double* y, double* grad, void* data) {
  auto* problem = static_cast<NloptProblem*>(data);
  const double f = problem->Objective(y, grad);
  // caught by nlopt.hpp's wrapper
  if (problem->stop_requested() || problem->PollCallerStop()) throw nlopt::forced_stop();
  return f;
}

void EqualityThunk(unsigned, double* result, unsigned, const double* y, double* grad, void* data) {
  auto* problem = static_cast<NloptProblem*>(data);
  problem->Equalities(y, result, grad);
  if (problem->stop_requested()) throw nlopt::forced_stop();
}

void InequalityThunk(unsigned, double* result, unsigned, const double* y, double* grad,
                     void* data) {
  auto* problem = static_cast<NloptProblem*>(data);
  problem->Inequalities(y, result, grad);
  if (problem->stop_requested()) throw nlopt::forced_stop();
}

class NloptSolver final : public NlpSolver {
 public:
  explicit NloptSolver(Method method) : method_(std::move(method)) {}
  std::string name() const override { return method_.name; }
  bool available() const override { return true; }
  bool handles_equality_constraints() const override { return method_.equalities; }

 protected:
  void DoValidateOptions(const SolverOptions& options) const override {
    const std::vector<std::string> keys = Keys(method_);
    for (const auto& [key, value] : options.backend_options) {
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
        // A misspelt common field (max_iteration) lands here too: suggest those as well.
        std::vector<std::string> candidates = keys;
        for (const char* common : {"max_iterations", "tolerance", "constraint_tolerance",
                                   "verbosity", "hessian", "max_wall_time_s"}) {
          candidates.push_back(common);
        }
        throw InputError("unknown " + name() + " option '" + key + "' (value '" + value +
                         "'; known options: " + Join(keys) + ")" + SimilarNames(key, candidates));
      }
      const std::string prefix = name() + " option '" + key + "' = '" + value + "': ";
      if (key == "inner") {
        nlopt::algorithm a;
        if (!InnerAlgorithm(value, &a)) throw InputError(prefix + "expected lbfgs, slsqp or mma");
        continue;
      }
      if (key == "maxeval") {
        int v = 0;
        if (!ParseInt(value, &v) || v < 0) {
          throw InputError(prefix + "expected an integer >= 0 (0 = no limit)");
        }
        continue;
      }
      double v = 0.0;
      if (!ParseDouble(value, &v)) throw InputError(prefix + "not a number");
      if (key == "maxtime" && !(v > 0.0)) throw InputError(prefix + "expected seconds > 0");
      if (key == "constraint_tol" && !(v > 0.0 && std::isfinite(v))) {
        throw InputError(prefix + "expected a finite number > 0");
      }
      if (key != "maxtime" && key != "stopval" && key != "constraint_tol" &&
          !(v >= 0.0 && std::isfinite(v))) {
        throw InputError(prefix + "expected a finite number >= 0 (0 = criterion off)");
      }
    }
  }

  SolveResult DoSolve(Nlp& nlp, const SolverOptions& options) const override;

 private:
  Method method_;
};

SolveResult NloptSolver::DoSolve(Nlp& nlp, const SolverOptions& options) const {
  const auto start = std::chrono::steady_clock::now();
  SolveResult result;
  NloptProblem problem(nlp, options.verbosity);
  problem.set_caller_stop(options.stop_requested);
  if (!method_.equalities && problem.num_equalities() > 0) {
    throw InputError(name() + " handles inequality constraints only, and this problem has " +
                     std::to_string(problem.num_equalities()) + " equality row(s) (the first: '" +
                     nlp.constraint_label(problem.equality_row(0)) +
                     "'); use nlopt-auglag (or nlopt-slsqp, ipopt) instead");
  }
  const double tol_ok = kFeasibilityFactor * options.constraint_tolerance;
  std::string notes = " [iterations = objective evaluations]";
  if (problem.num_fixed() > 0) {
    notes += " [" + std::to_string(problem.num_fixed()) + " fixed variable(s) eliminated]";
  }
  if (problem.num_dropped_rows() > 0) {
    notes += " [" + std::to_string(problem.num_dropped_rows()) +
             " constraint row(s) depend only on fixed variables]";
  }

  if (problem.num_free() == 0) {
    // Nothing to optimize: the point is determined by the bounds.
    result.x = problem.Expand(nullptr);
    result.status = nlp.MaxViolation(result.x.data()).max <= tol_ok ? SolveStatus::kSolved
                                                                    : SolveStatus::kInfeasible;
    result.message = "all variables are fixed by their bounds; no optimization needed" + notes;
    return result;
  }

  double nlopt_tol = kNloptToleranceFactor * options.constraint_tolerance;
  for (const auto& [key, value] : options.backend_options) {
    if (key == "constraint_tol") ParseDouble(value, &nlopt_tol);
  }
  std::vector<double> y = problem.start();
  double f = HUGE_VAL;
  std::string outcome;
  nlopt::result code = nlopt::FAILURE;
  bool threw = false;
  try {
    const unsigned n = static_cast<unsigned>(problem.num_free());
    nlopt::opt opt(method_.algorithm, n);
    if (method_.inner) {
      nlopt::algorithm inner = nlopt::LD_SLSQP;
      for (const auto& [key, value] : options.backend_options) {
        if (key == "inner") InnerAlgorithm(value, &inner);
      }
      // The subproblems are solved 100x tighter than the outer iteration needs.
      nlopt::opt local(inner, n);
      local.set_ftol_rel(kInnerToleranceFactor * options.tolerance);
      local.set_xtol_rel(kInnerToleranceFactor * options.tolerance);
      opt.set_local_optimizer(local);
    }
    opt.set_lower_bounds(problem.lower());
    opt.set_upper_bounds(problem.upper());
    opt.set_min_objective(ObjectiveThunk, &problem);
    if (problem.num_equalities() > 0) {
      opt.add_equality_mconstraint(EqualityThunk, &problem,
                                   std::vector<double>(problem.num_equalities(), nlopt_tol));
    }
    if (problem.num_inequalities() > 0) {
      opt.add_inequality_mconstraint(InequalityThunk, &problem,
                                     std::vector<double>(problem.num_inequalities(), nlopt_tol));
    }
    // NLopt reads maxeval 0 as "no limit"; max_iterations 0 means "evaluate the start only".
    opt.set_maxeval(options.max_iterations > 0 ? options.max_iterations : 1);
    if (method_.ftol_from_tolerance) opt.set_ftol_rel(options.tolerance);
    opt.set_xtol_rel(options.tolerance);
    if (std::isfinite(options.max_wall_time_s)) {
      const double used =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      opt.set_maxtime(std::max(1e-3, options.max_wall_time_s - used));
    }
    for (const auto& [key, value] : options.backend_options) {
      double v = 0.0;
      int iv = 0;
      if (key == "maxeval" && ParseInt(value, &iv)) opt.set_maxeval(iv);
      if (key == "maxeval" || !ParseDouble(value, &v)) continue;
      if (key == "ftol_rel") opt.set_ftol_rel(v);
      if (key == "ftol_abs") opt.set_ftol_abs(v);
      if (key == "xtol_rel") opt.set_xtol_rel(v);
      if (key == "xtol_abs") opt.set_xtol_abs(v);
      if (key == "maxtime") opt.set_maxtime(std::isfinite(v) ? v : 0.0);
      if (key == "stopval") opt.set_stopval(v);
    }
    code = opt.optimize(y, f);
  } catch (const nlopt::roundoff_limited&) {
    code = nlopt::ROUNDOFF_LIMITED;
    outcome = "NLopt: halted because roundoff errors limited progress";
    threw = true;
  } catch (const nlopt::forced_stop&) {
    code = nlopt::FORCED_STOP;
    outcome = "NLopt: forced stop";
    threw = true;
  } catch (const std::bad_alloc&) {
    code = nlopt::OUT_OF_MEMORY;
    outcome = "NLopt: out of memory (n and m may be too large for a dense method)";
    threw = true;
  } catch (const std::invalid_argument& e) {
    code = nlopt::INVALID_ARGS;
    outcome = std::string("NLopt: invalid arguments: ") + e.what();
    threw = true;
  } catch (const std::exception& e) {
    code = nlopt::FAILURE;
    outcome = std::string("NLopt: failure: ") + e.what();
    threw = true;
  }
  if (!threw) {
    switch (code) {
      case nlopt::SUCCESS: outcome = "NLopt: success"; break;
      case nlopt::STOPVAL_REACHED: outcome = "NLopt: stopval reached"; break;
      case nlopt::FTOL_REACHED: outcome = "NLopt: ftol_rel or ftol_abs reached"; break;
      case nlopt::XTOL_REACHED: outcome = "NLopt: xtol_rel or xtol_abs reached"; break;
      case nlopt::MAXEVAL_REACHED: outcome = "NLopt: maxeval reached"; break;
      case nlopt::MAXTIME_REACHED: outcome = "NLopt: maxtime reached"; break;
      default: outcome = "NLopt: result code " + std::to_string(static_cast<int>(code)); break;
    }
  }

  // A callback that threw or failed at the start stops the run through nlopt::forced_stop; the
  // augmented Lagrangian's inner optimizer reports that to the outer one as a generic failure.
  if (problem.stop_requested() && code != nlopt::FORCED_STOP) {
    code = nlopt::FORCED_STOP;
    outcome = "NLopt: forced stop";
  }

  // NLopt leaves its best point in y even when it throws.
  result.x = problem.Expand(y.data());
  if (std::isfinite(f)) result.objective = f;
  result.iterations = problem.objective_evaluations();
  const Nlp::Violation v = nlp.MaxViolation(result.x.data());
  const bool feasible = v.max <= tol_ok;
  char feasibility[160];
  std::snprintf(feasibility, sizeof(feasibility),
                " [max violation %.3e %s %.1e = 10 x "
                "constraint_tolerance]",
                v.max, feasible ? "<=" : ">", tol_ok);

  // Like Ipopt's diverging_iterates_tol: NLopt on an unbounded problem stops "roundoff limited"
  // (or even converged) at an enormous point, which must not pass for a solution.
  const bool diverged =
      !(std::abs(f) < kDivergence) || !(result.x.lpNorm<Eigen::Infinity>() < kDivergence);
  switch (code) {
    case nlopt::SUCCESS:
    case nlopt::STOPVAL_REACHED:
    case nlopt::FTOL_REACHED:
    case nlopt::XTOL_REACHED:
      result.status = feasible ? SolveStatus::kSolved : SolveStatus::kFailed;
      if (!feasible) outcome += ", but the point is infeasible: not counted as solved";
      break;
    case nlopt::ROUNDOFF_LIMITED:
      // NLopt's documentation: "the optimization still typically returns a useful result".
      result.status = feasible ? SolveStatus::kAcceptable : SolveStatus::kFailed;
      break;
    case nlopt::MAXEVAL_REACHED: result.status = SolveStatus::kMaxIterations; break;
    case nlopt::MAXTIME_REACHED: result.status = SolveStatus::kMaxTime; break;
    case nlopt::FORCED_STOP:
      result.status =
          problem.stop_requested() ? SolveStatus::kEvaluationError : SolveStatus::kFailed;
      if (problem.stop_requested()) outcome += ": " + problem.stop_reason();
      if (problem.caller_stopped()) outcome += ": stopped by the caller";
      break;
    default:
      result.status = SolveStatus::kFailed;
      if (!feasible) outcome += " (the linearized constraints may be inconsistent)";
      break;
  }
  if (diverged && result.success()) {
    result.status = SolveStatus::kFailed;
    outcome += ", but the iterates diverged (|f| or |x| > 1e20): the problem may be unbounded";
  }
  if (problem.failed_evaluations() > 0) {
    notes += " [" + std::to_string(problem.failed_evaluations()) + " evaluation(s) failed]";
    if (result.status == SolveStatus::kFailed) result.status = SolveStatus::kEvaluationError;
  }
  result.message = outcome + feasibility + notes;
  if (options.verbosity >= 1) {
    std::printf("%s: %s\n", name().c_str(), result.message.c_str());
    std::fflush(stdout);
  }
  return result;
}

}  // namespace

std::unique_ptr<NlpSolver> MakeNloptSlsqpSolver() {
  return std::make_unique<NloptSolver>(Method{"nlopt-slsqp", nlopt::LD_SLSQP, /*equalities=*/true,
                                              /*inner=*/false,
                                              /*ftol_from_tolerance=*/true});
}
std::unique_ptr<NlpSolver> MakeNloptAuglagSolver() {
  return std::make_unique<NloptSolver>(Method{"nlopt-auglag", nlopt::AUGLAG, /*equalities=*/true,
                                              /*inner=*/true,
                                              /*ftol_from_tolerance=*/false});
}
std::unique_ptr<NlpSolver> MakeNloptMmaSolver() {
  return std::make_unique<NloptSolver>(Method{"nlopt-mma", nlopt::LD_MMA, /*equalities=*/false,
                                              /*inner=*/false,
                                              /*ftol_from_tolerance=*/false});
}
std::unique_ptr<NlpSolver> MakeNloptCcsaqSolver() {
  return std::make_unique<NloptSolver>(Method{"nlopt-ccsaq", nlopt::LD_CCSAQ, /*equalities=*/false,
                                              /*inner=*/false,
                                              /*ftol_from_tolerance=*/false});
}

}  // namespace sotp::internal
