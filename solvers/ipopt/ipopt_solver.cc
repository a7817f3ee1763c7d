// The Ipopt backend: A. Waechter and L. T. Biegler, "On the implementation of an interior-point
// filter line-search algorithm for large-scale nonlinear programming", Math. Programming 106
// (2006) 25-57. Sparse exact Jacobian; exact Hessian of the Lagrangian when the NLP has one,
// otherwise Ipopt's limited-memory BFGS.

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include <cstdarg>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "internal/backends.h"
#include "ipopt_options.h"
#include "ipopt_tnlp.h"
#include "sotp/core/errors.h"
#include "sotp/core/nlp.h"
#include "sotp/core/sparse/pattern.h"

namespace sotp::internal {
namespace {

// Ipopt's own words for each outcome (as in its "EXIT:" line).
const char* Describe(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "Optimal Solution Found";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved To Acceptable Level";
    case Ipopt::Infeasible_Problem_Detected: return "Converged to a point of local infeasibility";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search Direction is becoming Too Small";
    case Ipopt::Diverging_Iterates: return "Iterates diverging; problem might be unbounded";
    case Ipopt::User_Requested_Stop: return "Stopping optimization at current point as requested";
    case Ipopt::Feasible_Point_Found: return "Feasible point for square problem found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum Number of Iterations Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration Failed";
    case Ipopt::Error_In_Step_Computation: return "Error in step computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum CPU time exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Problem has too few degrees of freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Problem has inconsistent variable bounds or "
             "constraint sides";
    case Ipopt::Invalid_Option: return "Invalid option encountered";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid number in NLP function or derivative "
             "detected";
    case Ipopt::Unrecoverable_Exception: return "Some uncaught Ipopt exception encountered";
    case Ipopt::NonIpopt_Exception_Thrown: return "Unknown Exception caught in Ipopt";
    case Ipopt::Insufficient_Memory: return "Not enough memory";
    case Ipopt::Internal_Error: return "INTERNAL ERROR: Unknown SolverReturn value";
  }
  return "unknown Ipopt return status";
}

SolveStatus MapStatus(Ipopt::ApplicationReturnStatus status, const NlpTnlp& tnlp) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return SolveStatus::kSolved;
    case Ipopt::Solved_To_Acceptable_Level:
    case Ipopt::Feasible_Point_Found: return SolveStatus::kAcceptable;
    case Ipopt::Infeasible_Problem_Detected: return SolveStatus::kInfeasible;
    case Ipopt::Maximum_Iterations_Exceeded: return SolveStatus::kMaxIterations;
    case Ipopt::Maximum_CpuTime_Exceeded: return SolveStatus::kMaxTime;
    case Ipopt::Invalid_Number_Detected: return SolveStatus::kEvaluationError;
    case Ipopt::User_Requested_Stop:
      if (!tnlp.callback_exception().empty()) return SolveStatus::kEvaluationError;
      return tnlp.time_limit_hit() ? SolveStatus::kMaxTime : SolveStatus::kFailed;
    default:
      // Ipopt cuts the step after a failed evaluation; if it gave up right after one, the
      // callbacks are what it died of.
      return tnlp.last_evaluation_failed() ? SolveStatus::kEvaluationError : SolveStatus::kFailed;
  }
}

// Ipopt 3.11 removes fixed variables (fixed_variable_treatment make_parameter) and returns zero
// bound multipliers for them. Recover them from stationarity, grad f + J^T lambda - z_L + z_U = 0
// in the fixed components, so the returned multipliers satisfy the KKT conditions everywhere.
void FixedVariableMultipliers(Nlp& nlp, SolveResult* r) {
  const int n = nlp.num_variables();
  std::vector<int> fixed;
  for (int j = 0; j < n; ++j) {
    if (nlp.variable_lower()[j] == nlp.variable_upper()[j] && r->z_lower[j] == 0.0 &&
        r->z_upper[j] == 0.0) {
      fixed.push_back(j);
    }
  }
  if (fixed.empty() || r->lambda.size() != nlp.num_constraints()) return;
  // J^T lambda from the functions: the fixed columns are not in jacobian_pattern().
  Eigen::VectorXd residual(n), jtl(n);
  if (!nlp.EvalGradient(r->x.data(), residual.data()) ||
      !nlp.EvalJacobianTransposeProduct(r->x.data(), r->lambda.data(), jtl.data())) {
    return;
  }
  residual += jtl;
  for (int j : fixed) {
    if (residual[j] > 0.0) {
      r->z_lower[j] = residual[j];
    } else {
      r->z_upper[j] = -residual[j];
    }
  }
}

// Ipopt's error messages (an option it refuses at Initialize or at the solve), kept for the
// result's message: without a console journal they would be lost.
class CaptureJournal final : public Ipopt::Journal {
 public:
  CaptureJournal() : Ipopt::Journal("sotp-capture", Ipopt::J_ERROR) {}
  std::string text() const { return text_; }

 protected:
  void PrintImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* str) override {
    if (text_.size() < 2000) text_ += str;
  }
  void PrintfImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* format,
                  va_list ap) override {
    char buf[1024];
    std::vsnprintf(buf, sizeof(buf), format, ap);
    if (text_.size() < 2000) text_ += buf;
  }
  void FlushBufferImpl() override {}

 private:
  std::string text_;
};

// The captured text on one line, and the backend options the run was given.
std::string IpoptSays(const CaptureJournal& journal, const SolverOptions& options) {
  std::string said = journal.text();
  for (char& c : said) {
    if (c == '\n') c = ' ';
  }
  while (!said.empty() && said.back() == ' ') said.pop_back();
  std::string given;
  for (const auto& [k, v] : options.backend_options) {
    given += (given.empty() ? "" : ", ") + k + "=" + v;
  }
  std::string out;
  if (!said.empty()) out += "; Ipopt says: " + said;
  out += given.empty() ? "; no backend options were given" : "; backend options: " + given;
  return out;
}

bool HasKey(const SolverOptions& options, const std::string& key) {
  for (const auto& kv : options.backend_options) {
    if (kv.first == key) return true;
  }
  return false;
}

// "ipopt", or with `lbfgs_preset` "ipopt-lbfgs": the same backend with
// hessian_approximation limited-memory whatever SolverOptions::hessian says.
class IpoptSolver final : public NlpSolver {
 public:
  explicit IpoptSolver(bool lbfgs_preset) : lbfgs_preset_(lbfgs_preset) {}
  std::string name() const override { return lbfgs_preset_ ? "ipopt-lbfgs" : "ipopt"; }
  bool available() const override { return true; }

 protected:
  void DoValidateOptions(const SolverOptions& options) const override {
    if (options.backend_options.empty()) return;
    if (lbfgs_preset_ && HasKey(options, "hessian_approximation")) {
      throw InputError("Ipopt option 'hessian_approximation' is fixed to limited-memory by the "
                       "ipopt-lbfgs preset; use the solver 'ipopt' to choose it");
    }
    // Ipopt's option registry is the same for every application; building one costs ~10 ms,
    // so the registry of one application, made once, serves every validation (read only).
    static const Ipopt::SmartPtr<Ipopt::IpoptApplication> registry =
        new Ipopt::IpoptApplication(false, false);
    for (const auto& [key, value] : options.backend_options) {
      CheckIpoptOption(*registry->RegOptions(), key, value);
    }
  }

  SolveResult DoSolve(Nlp& nlp, const SolverOptions& options) const override;

 private:
  bool lbfgs_preset_;
};

SolveResult IpoptSolver::DoSolve(Nlp& nlp, const SolverOptions& options) const {
  const auto start = NlpTnlp::Clock::now();
  SolveResult result;
  std::string notes;

  // Without a console journal Ipopt cannot print at all, which is what verbosity 0 promises;
  // a print_level among the backend options asks for Ipopt's own output explicitly.
  const bool console = options.verbosity >= 2 || HasKey(options, "print_level");
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(console, false);
  Ipopt::SmartPtr<CaptureJournal> journal = new CaptureJournal();
  app->Jnlst()->AddJournal(Ipopt::GetRawPtr(journal));
  Ipopt::OptionsList& list = *app->Options();
  list.SetIntegerValue("print_level", options.verbosity >= 2 ? 5 : 0);
  list.SetStringValue("sb", options.verbosity >= 2 ? "no" : "yes");
  list.SetIntegerValue("max_iter", options.max_iterations);
  list.SetNumericValue("tol", options.tolerance);
  list.SetNumericValue("constr_viol_tol", options.constraint_tolerance);
  list.SetStringValue("linear_solver", "mumps");
  list.SetStringValue(
      "hessian_approximation",
      !lbfgs_preset_ && options.hessian == SolverOptions::Hessian::kExact && nlp.has_hessian()
          ? "exact"
          : "limited-memory");
  // A multiplier guess on the Nlp means a warm start from (initial point, multipliers); the
  // backend options below can still turn it off.
  if (nlp.has_initial_multipliers()) list.SetStringValue("warm_start_init_point", "yes");
  for (const auto& [key, value] : options.backend_options) {
    if (!ApplyIpoptOption(*app, key, value)) {
      throw InputError("Ipopt option '" + key + "' = '" + value + "': rejected by Ipopt");
    }
  }
  std::string hessian;
  list.GetStringValue("hessian_approximation", hessian, "");
  if (hessian == "exact" && !nlp.has_hessian()) {
    list.SetStringValue("hessian_approximation", "limited-memory");
    hessian = "limited-memory";
    notes += " [the NLP has no exact Hessian: used limited-memory]";
  }
  const bool exact = hessian == "exact";

  if (app->Initialize("") != Ipopt::Solve_Succeeded) {
    result.status = SolveStatus::kFailed;
    result.message = "Ipopt failed to initialize" + IpoptSays(*journal, options);
    return result;
  }

  Ipopt::SmartPtr<NlpTnlp> tnlp = new NlpTnlp(
      nlp, exact, options.verbosity, options.max_wall_time_s, start, options.stop_requested);
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  try {
    status = app->OptimizeTNLP(Ipopt::GetRawPtr(tnlp));
  } catch (const std::exception& e) {
    result.status = SolveStatus::kFailed;
    result.message = std::string("exception from Ipopt: ") + e.what();
    return result;
  } catch (...) {
    result.status = SolveStatus::kFailed;
    result.message = "unknown exception from Ipopt";
    return result;
  }

  result.status = MapStatus(status, *tnlp);
  result.message = std::string(Describe(status)) + " (Ipopt status " +
                   std::to_string(static_cast<int>(status)) + ")";
  if (status == Ipopt::Invalid_Option || status == Ipopt::Invalid_Problem_Definition) {
    result.message += IpoptSays(*journal, options);
  }
  if (tnlp->time_limit_hit()) {
    // A limit at the 1 ms floor of WithDeadline is usually a spent run budget, not the limit the
    // user set (review R3).
    result.message += " [wall-time limit of " + std::to_string(options.max_wall_time_s) +
                      " s reached" +
                      (options.max_wall_time_s <= 1e-3
                           ? "; the 1 ms minimum a solve gets once the run's time budget is spent]"
                           : "]");
  }
  if (tnlp->caller_stopped()) result.message += " [stopped by the caller]";
  if (!tnlp->callback_exception().empty()) {
    result.message += " [an evaluation callback threw: " + tnlp->callback_exception() + "]";
  }
  if (tnlp->failed_evaluations() > 0) {
    result.message +=
        " [" + std::to_string(tnlp->failed_evaluations()) + " evaluation(s) returned false]";
  }
  result.message += " [Hessian: " + hessian + "]" + notes;
  result.iterations = tnlp->iterations();
  if (Ipopt::IsValid(app->Statistics())) result.iterations = app->Statistics()->IterationCount();
  if (tnlp->finalized() && tnlp->x().size() == nlp.num_variables()) {
    result.x = tnlp->x();
    result.objective = tnlp->objective();
    result.lambda = tnlp->lambda();
    result.z_lower = tnlp->z_lower();
    result.z_upper = tnlp->z_upper();
    FixedVariableMultipliers(nlp, &result);
  } else {
    result.x = nlp.initial_point();  // Ipopt stopped before it had an iterate.
  }
  if (options.verbosity >= 1) {
    std::printf("%s: %s, objective %.10g, %d iterations\n", name().c_str(), result.message.c_str(),
                result.objective, result.iterations);
    std::fflush(stdout);
  }
  return result;
}

}  // namespace

std::unique_ptr<NlpSolver> MakeIpoptSolver(bool lbfgs_preset) {
  return std::make_unique<IpoptSolver>(lbfgs_preset);
}

}  // namespace sotp::internal
