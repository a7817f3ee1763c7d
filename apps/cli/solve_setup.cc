// `sotp solve` without the console (solve_setup.h).
#include "cli/solve_setup.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cli/budget.h"
#include "cli/config.h"
#include "cli/output.h"
#include "cli/problem_source.h"
#include "cli/transcription_choice.h"
#include "sotp/core/errors.h"
#include "sotp/solvers/registry.h"

namespace sotp::cli {
namespace {

const std::vector<std::string> kKnownKeys = {"problem",
                                             "problem.plugin",
                                             "problem.name",
                                             "transcription",
                                             "transcription.*",
                                             "intervals",
                                             "derivatives",
                                             "warm_start",
                                             "sparsity",
                                             "solver",
                                             "solver.name",
                                             "solver.options.*",
                                             "mesh_refinement",
                                             "mesh_refinement.tolerance",
                                             "mesh_refinement.max_iterations",
                                             "mesh_refinement.max_intervals",
                                             "mesh_refinement.max_new_points_per_interval",
                                             "mesh_refinement.method",
                                             "mesh_refinement.min_degree",
                                             "mesh_refinement.max_degree",
                                             "time_budget_s"};

// The NLP of the largest mesh the run may build (refinement grows up to its max_intervals)
// must fit the memory budget (cli/budget.h).
void CheckSolveBudget(const SolveSetup& s) {
  const OcpSolveOptions& o = s.options;
  const bool refined_larger = o.refine && o.refinement.max_intervals > o.intervals;
  const int intervals = refined_larger ? o.refinement.max_intervals : o.intervals;
  // hp refinement may raise every interval's degree up to max_degree.
  const bool hp = o.refine && o.refinement.method == RefinementMethod::kHp;
  const int degree =
      hp ? std::max(o.refinement.max_degree, o.transcription_degree) : o.transcription_degree;
  const double variables = OcpVariables(s.builtin.problem, o.transcription, degree, intervals);
  CheckNlpBudget(refined_larger ? "mesh_refinement.max_intervals" : "intervals", intervals,
                 variables, "the NLP of " + s.builtin.name);
}

// mesh_refinement.method / min_degree / max_degree, resolved (default: hp for radau, h for the
// others) and checked against the transcription.
void LoadRefinementMethod(const Config& cfg, OcpSolveOptions* o) {
  MeshRefinementOptions& r = o->refinement;
  if (cfg.Has("mesh_refinement.method")) {
    r.method = ParseRefinementMethod(cfg.GetString("mesh_refinement.method", "hp"));
  }
  const auto transcription = MakeTranscription(o->transcription, o->transcription_degree);
  const std::string tname = ToString(o->transcription);
  if (r.method == RefinementMethod::kHp && !transcription->PerIntervalDegrees()) {
    throw InputError("mesh_refinement.method: 'hp' needs a degree per interval, which only "
                     "radau has (transcription is '" +
                     tname + "'); use h");
  }
  r.method = ResolveRefinementMethod(r.method, *transcription);
  for (const char* key : {"mesh_refinement.min_degree", "mesh_refinement.max_degree"}) {
    if (cfg.Has(key) && r.method != RefinementMethod::kHp) {
      throw InputError(std::string(key) + ": '" + cfg.Dump(key) +
                       "' given, but only hp refinement (radau) has degrees (method is h, "
                       "transcription '" +
                       tname + "')");
    }
  }
  if (r.method != RefinementMethod::kHp) return;
  const int k = transcription->degree();
  r.min_degree = cfg.GetInt("mesh_refinement.min_degree", 3);
  r.max_degree = cfg.GetInt("mesh_refinement.max_degree", std::max(10, k));
  const std::string range = "must be an integer in [1, " + std::to_string(kMaxRadauDegree) + "]";
  if (r.min_degree < 1 || r.min_degree > kMaxRadauDegree) {
    throw InputError("mesh_refinement.min_degree: " + range + ", got " +
                     std::to_string(r.min_degree));
  }
  if (r.max_degree < 1 || r.max_degree > kMaxRadauDegree) {
    throw InputError("mesh_refinement.max_degree: " + range + ", got " +
                     std::to_string(r.max_degree));
  }
  if (r.max_degree < r.min_degree) {
    throw InputError("mesh_refinement.max_degree: " + std::to_string(r.max_degree) +
                     " is below mesh_refinement.min_degree " + std::to_string(r.min_degree));
  }
  if (r.max_degree < k) {
    throw InputError("mesh_refinement.max_degree: " + std::to_string(r.max_degree) +
                     " is below transcription.degree " + std::to_string(k));
  }
}

}  // namespace

const std::vector<std::string>& SolveKnownKeys() { return kKnownKeys; }

SolveSetup LoadSolveSetup(const Config& cfg, const std::filesystem::path& base_dir,
                          examples::BuiltinProblem* given) {
  cfg.CheckKnownKeys(SolveKnownKeys());
  // Sections given as a scalar would otherwise be ignored silently (`solver: nlopt-slsqp`
  // solving with Ipopt, `mesh_refinement: 1e-3` refining to the default tolerance).
  // `mesh_refinement: none` (or off) is the documented way to turn refinement off.
  for (const char* section : {"solver", "mesh_refinement"}) {
    const bool off = std::string(section) == "mesh_refinement" && cfg.IsNone(section);
    if (cfg.Has(section) && !off && !cfg.IsMap(section)) {
      throw InputError(std::string(section) +
                       ": expected a map of keys (docs/framework.md), got '" + cfg.Dump(section) +
                       "'");
    }
  }
  SolveSetup s;
  if (given) {
    if (cfg.Has("problem")) {
      throw InputError("problem: not allowed with a problem given in code (got '" +
                       cfg.Dump("problem") + "')");
    }
    s.builtin = std::move(*given);
  } else {
    s.builtin = MakeProblem(ProblemSpecFromConfig(cfg, "problem", base_dir), "problem");
  }
  OcpSolveOptions& o = s.options;
  const TranscriptionChoice tc = ParseTranscriptionChoice(cfg, "transcription", "hermite-simpson");
  o.transcription = tc.kind;
  o.transcription_degree = tc.degree;
  o.intervals = cfg.GetInt("intervals", s.builtin.default_intervals);
  if (o.intervals < 1) {
    throw InputError("intervals: must be a positive integer, got " + std::to_string(o.intervals));
  }
  // Backend messages name the solver or option but not the config key: add it.
  o.solver = cfg.GetString("solver.name", "ipopt");
  try {
    MakeSolver(o.solver);
  } catch (const InputError& e) {
    throw InputError(std::string("solver.name: ") + e.what());
  }
  const auto option_map = cfg.GetScalarMap("solver.options");
  try {
    o.solver_options = SolverOptionsFromMap(option_map);
  } catch (const InputError& e) {
    throw InputError(std::string("solver.options: ") + e.what());
  }
  o.derivatives = ParseDerivativeMode(cfg.GetString("derivatives", "ad"));
  o.warm_start = ParseWarmStartMode(cfg.GetString("warm_start", "none"));
  o.sparsity = ParseSparsityMode(cfg.GetString("sparsity", "block"));
  if (cfg.Has("mesh_refinement") && !cfg.IsNone("mesh_refinement")) {
    o.refine = true;
    o.refinement.tolerance = cfg.GetDouble("mesh_refinement.tolerance", 1e-6);
    o.refinement.max_iterations = cfg.GetInt("mesh_refinement.max_iterations", 10);
    o.refinement.max_intervals = cfg.GetInt("mesh_refinement.max_intervals", 5000);
    o.refinement.max_new_points_per_interval =
        cfg.GetInt("mesh_refinement.max_new_points_per_interval", 10);
    if (!(o.refinement.tolerance > 0)) {
      throw InputError("mesh_refinement.tolerance: must be positive, got " +
                       FormatNumber(o.refinement.tolerance));
    }
    if (o.refinement.max_iterations < 1) {
      throw InputError("mesh_refinement.max_iterations: must be at least 1");
    }
    if (o.refinement.max_intervals < 1) {
      throw InputError("mesh_refinement.max_intervals: must be a positive integer, got " +
                       std::to_string(o.refinement.max_intervals));
    }
    LoadRefinementMethod(cfg, &o);
  }
  CheckSolveBudget(s);
  try {
    ValidateOcpSolveOptions(o);
  } catch (const InputError& e) {
    // Intervals and the solver name were checked above; what is left is about the options.
    const std::string msg = e.what();
    if (msg.rfind("solver.", 0) == 0) throw;
    throw InputError("solver.options: " + msg);
  }
  o.time_budget_s = LoadTimeBudget(cfg);
  return s;
}

OcpSolveReport RunSolve(const SolveSetup& s) {
  try {
    return SolveOcp(s.builtin.problem, s.options);
  } catch (const InputError& e) {
    // A backend that refuses the problem (nlopt-mma and equality rows) names itself, not the key.
    const std::string msg = e.what();
    if (msg.rfind(s.options.solver + " ", 0) == 0) throw InputError("solver.name: " + msg);
    throw;
  }
}

std::string SolveSummaryJson(const SolveSetup& s, const OcpSolveReport& rep) {
  const SolveResult& r = rep.result;
  double final_time = 0.0;
  for (const auto& ps : rep.solution.phases) final_time = std::max(final_time, ps.tf);
  nlohmann::json j;
  j["problem"] = s.builtin.name;
  j["status"] = ToString(r.status);
  j["success"] = r.success();
  j["message"] = r.message;
  j["objective"] = JsonNumber(rep.objective);
  if (s.builtin.reference) {
    j["reference_objective"] = *s.builtin.reference;
    j["relative_error"] = JsonNumber(std::abs(rep.objective - *s.builtin.reference) /
                                     std::max(1e-300, std::abs(*s.builtin.reference)));
    j["reference_source"] = s.builtin.reference_source;
  }
  j["final_time"] = JsonNumber(final_time);
  j["intervals"] = rep.problem->total_intervals();
  j["transcription"] = ToString(s.options.transcription);
  if (s.options.transcription == TranscriptionKind::kRadau) {
    j["transcription_degree"] = rep.problem->points_per_interval();
    // hp refinement: the final mesh's degree of every interval, per phase.
    nlohmann::json degrees = nlohmann::json::array();
    bool any = false;
    for (const Mesh& m : rep.problem->meshes()) {
      degrees.push_back(m.degree);
      any = any || !m.degree.empty();
    }
    if (any) j["interval_degrees"] = degrees;
  }
  j["solver"] = s.options.solver;
  j["derivatives"] = ToString(s.options.derivatives);
  if (s.options.derivatives == DerivativeMode::kFdColored) j["colors"] = rep.colors;
  j["iterations"] = rep.total_iterations;
  j["solve_time_s"] = rep.total_solve_time_s;
  j["eval_time_s"] = rep.total_eval_time_s;
  j["max_constraint_violation"] = JsonNumber(r.max_violation);
  j["max_violation_label"] = r.max_violation_label;
  j["max_defect"] = JsonNumber(rep.max_defect);
  j["estimated_error"] = JsonNumber(rep.estimated_error);
  j["variables"] = rep.problem->nlp().num_variables();
  j["constraints"] = rep.problem->nlp().num_constraints();
  j["sparsity"] = ToString(s.options.sparsity);
  j["jacobian_nonzeros"] = rep.problem->nlp().jacobian_pattern().nnz();
  // The lower triangle handed to the solver; 0 when no exact Hessian is used (L-BFGS).
  const bool exact_hessian = rep.problem->nlp().has_hessian() &&
                             s.options.derivatives != DerivativeMode::kFdColored &&
                             s.options.solver_options.hessian == SolverOptions::Hessian::kExact;
  j["hessian_nonzeros"] = exact_hessian ? rep.problem->nlp().hessian_pattern().nnz() : 0;
  if (s.options.warm_start == WarmStartMode::kProject) {
    j["warm_start"] = {{"mode", "project"},
                       {"initial_violation", JsonNumber(rep.projection_initial_violation)},
                       {"final_violation", JsonNumber(rep.projection_final_violation)},
                       {"iterations", rep.projection_iterations}};
  }
  if (rep.refined) {
    nlohmann::json its = nlohmann::json::array();
    for (const auto& it : rep.refinement) {
      its.push_back({{"iteration", it.iteration},
                     {"intervals", it.intervals},
                     {"variables", it.variables},
                     {"max_error", JsonNumber(it.max_error)},
                     {"estimated_error", JsonNumber(it.estimated_error)},
                     {"solver_status", it.solver_status},
                     {"solver_iterations", it.solver_iterations}});
      if (it.max_degree > 0) {
        its.back()["min_degree"] = it.min_degree;
        its.back()["max_degree"] = it.max_degree;
      }
    }
    j["mesh_refinement"] = {{"converged", rep.refinement_converged},
                            {"message", rep.refinement_message},
                            {"tolerance", s.options.refinement.tolerance},
                            {"method", ToString(s.options.refinement.method)},
                            {"iterations", its}};
  }
  return j.dump(2) + "\n";
}

std::string SolutionCsv(const examples::BuiltinProblem& b, const Solution& sol) {
  std::ostringstream csv;
  const Phase& ph0 = b.problem.phases.front();
  csv << "t";
  for (int i = 0; i < ph0.nx; ++i) csv << "," << ph0.state_name(i);
  for (int i = 0; i < ph0.nu; ++i) csv << "," << ph0.control_name(i);
  csv << "\n";
  auto row = [&](double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
    csv << FormatNumber(t);
    for (int i = 0; i < x.size(); ++i) csv << "," << FormatNumber(x[i]);
    for (int i = 0; i < u.size(); ++i) csv << "," << FormatNumber(u[i]);
    csv << "\n";
  };
  for (const PhaseSolution& ps : sol.phases) {
    for (int k = 0; k <= ps.intervals(); ++k) {
      row(ps.t[k], ps.x.col(k), ps.u.col(k));
      if (k < ps.intervals() && ps.xm.cols() > 0) {
        row(0.5 * (ps.t[k] + ps.t[k + 1]), ps.xm.col(k), ps.um.col(k));
      }
      // Radau's interior points (each interval its own number under hp refinement).
      const int m = k < ps.intervals() && ps.xc.cols() > 0 ? ps.InteriorCount(k) : 0;
      for (int j = 0; j < m; ++j) {
        const int c = ps.InteriorBegin(k) + j;
        row(ps.t[k] + ps.InteriorOffset(k, j) * (ps.t[k + 1] - ps.t[k]), ps.xc.col(c),
            ps.uc.col(c));
      }
    }
  }
  return csv.str();
}

}  // namespace sotp::cli
