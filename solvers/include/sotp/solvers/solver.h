#pragma once
/// @file solver.h
/// The one interface every NLP solver backend implements, its options and its result.
///
/// A backend is a class derived from NlpSolver. Callers use the non-virtual NlpSolver::Solve,
/// which validates the options, times the run and fills the common parts of the result; the
/// backend implements only DoValidateOptions and DoSolve (the pattern of Drake's SolverBase).
/// Make solvers by name with MakeSolver (registry.h). No backend header leaks into this file.
///
/// Multiplier sign convention (that of Ipopt): at a KKT point of
///   min f(x)  s.t.  g_l <= g(x) <= g_u,  x_l <= x <= x_u
/// the result satisfies
///   grad f(x) + J(x)^T lambda - z_lower + z_upper = 0,   z_lower >= 0,  z_upper >= 0,
/// so lambda_r > 0 when the upper bound of row r is active and < 0 when its lower bound is.

#include <Eigen/Core>

#include <chrono>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace sotp {

class Nlp;

/// How a solve ended. Every backend maps its own return codes onto these.
enum class SolveStatus {
  kSolved,           ///< converged to the requested tolerances
  kAcceptable,       ///< converged to looser ("acceptable") tolerances; usually usable
  kMaxIterations,    ///< iteration (or evaluation) limit reached
  kMaxTime,          ///< wall-time (or CPU-time) limit reached
  kInfeasible,       ///< the backend concluded the constraints are (locally) infeasible
  kEvaluationError,  ///< the problem's callbacks failed (NaN, out of domain) and the run died of it
  kFailed,           ///< any other failure (restoration failed, tiny steps, internal error, ...)
  kNotAvailable,     ///< the backend was not compiled into this build
};

/// Lower-case, hyphenated name of a status, e.g. "solved", "max-iterations".
std::string ToString(SolveStatus status);
/// Inverse of ToString. Returns false (and leaves `status` alone) for an unknown name.
bool ParseSolveStatus(const std::string& name, SolveStatus* status);

/// Options common to all backends. Each backend documents how it maps them.
struct SolverOptions {
  /// Iteration limit (count, default 3000). Ipopt: `max_iter`. NLopt backends: the limit on
  /// objective evaluations (`maxeval`), which is a few times the number of SQP iterations. Lower
  /// values bound the run time; too low stops before convergence with kMaxIterations.
  int max_iterations = 3000;

  /// Optimality tolerance (dimensionless, default 1e-8, > 0). Ipopt: `tol` (scaled KKT error).
  /// SLSQP: both `ftol_rel` (relative change of the objective between iterations) and
  /// `xtol_rel` (relative step); the other NLopt backends (auglag, mma, ccsaq): `xtol_rel` only.
  /// Tighter costs iterations; looser ends early.
  double tolerance = 1e-8;

  /// Absolute constraint-violation tolerance (units of the constraints, default 1e-8, > 0).
  /// Ipopt: `constr_viol_tol` (Ipopt also relaxes inequality bounds by its bound_relax_factor,
  /// 1e-8 relative, so an active inequality can end violated by about 1e-8 x |bound|). SLSQP: a
  /// "converged" point must be within 10x this to be reported as solved, and NLopt's own per-row
  /// feasibility tolerance is 1/100 of it (tighter, because NLopt returns the best objective among
  /// points it deems feasible, which otherwise favours slightly infeasible iterates). Tighter costs
  /// iterations; looser accepts larger defects.
  double constraint_tolerance = 1e-8;

  /// Printing to stdout (default 0): 0 silent, 1 one summary line per iteration (SLSQP: per
  /// gradient evaluation) and a final line, 2+ the backend's own full print (Ipopt print_level 5;
  /// NLopt has none, so as 1). The library never prints at 0, except that an Ipopt print_level
  /// given in backend_options is honoured.
  int verbosity = 0;

  /// Second-order information (default exact). kExact uses Nlp::EvalHessian when the problem
  /// has_hessian() and falls back to a limited-memory quasi-Newton approximation otherwise;
  /// kLimitedMemory always uses the approximation (cheaper per iteration, more iterations).
  /// SLSQP always uses its own dense BFGS update and ignores this field.
  enum class Hessian { kExact, kLimitedMemory } hessian = Hessian::kExact;

  /// Wall-time limit in seconds (default +inf = none, > 0). Checked between iterations, so a
  /// run can exceed it by one iteration; a hit ends with kMaxTime.
  double max_wall_time_s = std::numeric_limits<double>::infinity();

  /// Raw backend options as (key, value) strings, applied after (and overriding) the mapped
  /// fields above, e.g. {"mu_strategy", "adaptive"} for Ipopt. Keys and value types are checked
  /// against the backend by NlpSolver::ValidateOptions; an unknown key is an InputError.
  std::vector<std::pair<std::string, std::string>> backend_options;

  /// Polled by the backend between iterations (Ipopt: each iteration; NLopt: each objective
  /// evaluation); once it returns true the run stops and ends with kFailed, its message saying
  /// "stopped by the caller". Empty (the default): never. The Python bindings use it for Ctrl-C.
  std::function<bool()> stop_requested;

  /// Returns "" if the options are consistent, otherwise a message naming the field and value.
  std::string Validate() const;
};

/// `options` with max_wall_time_s cut to what is left of a run-wide budget of `budget_s` seconds
/// counted from `start`, at least 1 ms (a spent budget still ends in a kMaxTime result).
SolverOptions WithDeadline(const SolverOptions& options, double budget_s,
                           std::chrono::steady_clock::time_point start);

/// "exact" or "limited-memory".
std::string ToString(SolverOptions::Hessian hessian);
/// Inverse of ToString(Hessian). Returns false for an unknown name.
bool ParseHessian(const std::string& name, SolverOptions::Hessian* hessian);

/// Builds options from a string map (the YAML `solver.options` block). The keys
/// max_iterations, tolerance, constraint_tolerance, verbosity, hessian (exact | limited-memory)
/// and max_wall_time_s (a number, or inf / none) set the fields; every other key is appended to
/// backend_options in order (it is checked later, against a backend).
/// @throws sotp::InputError naming the key and the value when a value does not parse or is out
///         of range.
SolverOptions SolverOptionsFromMap(const std::vector<std::pair<std::string, std::string>>& kv);

/// What a solve returns, whatever the backend.
struct SolveResult {
  SolveStatus status = SolveStatus::kFailed;
  std::string message;  ///< the backend's own words on how it ended, plus our notes
  std::string solver;   ///< name of the backend that produced this result
  /// The problem's own objective at x, evaluated by Solve (for a maximization, Nlp::
  /// maximization(), the maximized value, not the minimized negative); NaN if it cannot be
  /// evaluated.
  double objective = std::numeric_limits<double>::quiet_NaN();
  bool maximized = false;  ///< the objective was maximized (reports say so)
  /// Estimated discretization error of the trajectory behind x, relative (see
  /// sotp/transcription/error_estimate.h); NaN when the NLP is not a transcription, set by
  /// SolveOcp.
  double estimated_error = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd x;           ///< final point, size num_variables (empty if the run never started)
  Eigen::VectorXd lambda;      ///< constraint multipliers, size num_constraints (empty if none)
  Eigen::VectorXd z_lower;     ///< lower-bound multipliers, >= 0, size num_variables (or empty)
  Eigen::VectorXd z_upper;     ///< upper-bound multipliers, >= 0, size num_variables (or empty)
  int iterations = 0;          ///< backend iterations (SLSQP: objective evaluations, see message)
  double wall_time_s = 0.0;    ///< wall-clock time of the whole solve, seconds
  double cpu_time_s = 0.0;     ///< process CPU time of the whole solve, seconds
  double eval_time_s = 0.0;    ///< wall time inside the Nlp's Eval* callbacks, seconds
  double solver_time_s = 0.0;  ///< wall_time_s - eval_time_s: the backend's own work, seconds
  double max_violation =
      0.0;  ///< largest bound violation at x (Nlp::MaxViolation), constraint units
  std::string max_violation_label;  ///< label of the row or variable with that violation

  /// True for kSolved and kAcceptable.
  bool success() const;
  /// One line: solver, status, objective, iterations, time, violation.
  std::string BriefReport() const;
  /// Several lines: everything in BriefReport plus message, timing split and worst row.
  std::string FullReport() const;
};

/// An NLP solver backend. Instances hold no per-solve state: Solve is const and one object can
/// solve many problems (not concurrently on the same Nlp, whose evaluation is not thread-safe).
class NlpSolver {
 public:
  virtual ~NlpSolver() = default;

  /// Registry name, e.g. "ipopt".
  virtual std::string name() const = 0;
  /// False if the backend was not compiled in; Solve then returns kNotAvailable.
  virtual bool available() const = 0;
  /// False for a backend that takes inequality rows only (nlopt-mma, nlopt-ccsaq): Solve then
  /// refuses an NLP with an equality row (lower == upper) with an InputError that names a
  /// backend which takes it.
  virtual bool handles_equality_constraints() const { return true; }

  /// Solves `nlp` from nlp.initial_point(). Validates the options, checks that the NLP is
  /// finalized, times the run (wall and CPU), calls DoSolve, and fills the timing split (from
  /// nlp.stats().seconds, which it resets first), the objective and the maximum violation at
  /// the final x (two evaluations after the timed part).
  /// @throws sotp::InputError for invalid options (naming the key), a non-finalized NLP, or an
  ///         NLP with equality rows given to a backend without handles_equality_constraints().
  /// A solver that ran and failed does not throw: the result carries the status.
  SolveResult Solve(Nlp& nlp, const SolverOptions& options) const;

  /// Checks the common fields (SolverOptions::Validate) and the backend_options against this
  /// backend: unknown keys, unparsable values, values that could abort the process.
  /// Public so a command-line tool can reject a configuration before doing any work.
  /// @throws sotp::InputError naming the key (and value).
  void ValidateOptions(const SolverOptions& options) const;

 protected:
  /// Backend part of ValidateOptions; `options` has already passed SolverOptions::Validate.
  virtual void DoValidateOptions(const SolverOptions& options) const = 0;
  /// Runs the backend. Fills status, message, objective, x, multipliers, iterations; the
  /// caller fills the timing and violation fields. Must not throw for a run that failed.
  virtual SolveResult DoSolve(Nlp& nlp, const SolverOptions& options) const = 0;
};

}  // namespace sotp
