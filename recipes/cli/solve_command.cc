// `sotp solve CONFIG.yaml [--out DIR] [--set key=value ...]`: solve a built-in OCP or one from a
// problem plugin.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/command.h"
#include "cli/config.h"
#include "cli/method_lists.h"
#include "cli/output.h"
#include "cli/problem_source.h"
#include "sotp/core/errors.h"
#include "sotp/core/sparse/derivative_check.h"
#include "sotp/core/sparse/rank.h"
#include "sotp/examples/problems.h"
#include "sotp/recipes/ocp_solve.h"
#include "sotp/solvers/registry.h"

namespace sotp::cli {
namespace {

struct SolveArgs {
  std::string config;
  std::string out = "out/solve";
  std::vector<std::string> sets;
  bool list = false;
  bool list_problems = false;
  bool list_transcriptions = false;
  bool list_solvers = false;
  bool check_derivatives = false;
  bool diagnose = false;
  double check_tolerance = 1e-6;
} args;

const std::vector<std::string> kKnownKeys = {
    "problem", "problem.plugin", "problem.name", "transcription", "intervals", "derivatives", "warm_start",
    "solver", "solver.name", "solver.options.*",
    "mesh_refinement", "mesh_refinement.tolerance", "mesh_refinement.max_iterations",
    "mesh_refinement.max_intervals", "mesh_refinement.max_new_points_per_interval"};

// Everything the run needs, validated before anything is written.
struct SolveSetup {
  examples::BuiltinProblem builtin;
  OcpSolveOptions options;
};

SolveSetup Setup(const Config& cfg, const std::filesystem::path& base_dir) {
  cfg.CheckKnownKeys(kKnownKeys);
  // Sections given as a scalar would otherwise be ignored silently (`solver: nlopt-slsqp`
  // solving with Ipopt, `mesh_refinement: 1e-3` refining to the default tolerance).
  // `mesh_refinement: none` (or off) is the documented way to turn refinement off.
  for (const char* section : {"solver", "mesh_refinement"}) {
    const bool off = std::string(section) == "mesh_refinement" && cfg.IsNone(section);
    if (cfg.Has(section) && !off && !cfg.IsMap(section)) {
      throw InputError(std::string(section) + ": expected a map of keys (docs/framework.md), got '" +
                       cfg.Dump(section) + "'");
    }
  }
  SolveSetup s;
  s.builtin = MakeProblem(ProblemSpecFromConfig(cfg, "problem", base_dir), "problem");
  OcpSolveOptions& o = s.options;
  o.transcription = ParseTranscriptionKind(cfg.GetString("transcription", "hermite-simpson"));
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
  }
  try {
    ValidateOcpSolveOptions(o);
  } catch (const InputError& e) {
    // Intervals and the solver name were checked above; what is left is about the options.
    const std::string msg = e.what();
    if (msg.rfind("solver.", 0) == 0) throw;
    throw InputError("solver.options: " + msg);
  }
  return s;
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
    }
  }
  return csv.str();
}

nlohmann::json Number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(FormatNumber(v));
}

int Run() {
  if (args.list || args.list_problems || args.list_transcriptions || args.list_solvers) {
    const bool all = args.list;
    if (all) std::cout << "problems:\n";
    if (all || args.list_problems) PrintProblems(std::cout);
    if (all) std::cout << "transcriptions:\n";
    if (all || args.list_transcriptions) PrintTranscriptions(std::cout);
    if (all) std::cout << "solvers:\n";
    if (all || args.list_solvers) PrintSolvers(std::cout);
    return kExitOk;
  }
  if (args.config.empty()) throw InputError("solve: a CONFIG.yaml argument is required");
  const Config cfg = Config::Load(args.config, args.sets);
  SolveSetup s = Setup(cfg, std::filesystem::path(args.config).parent_path());
  s.options.progress = &std::cout;

  std::cout << "sotp solve: " << s.builtin.name << ", " << ToString(s.options.transcription)
            << ", " << s.options.intervals << " intervals, solver " << s.options.solver
            << ", derivatives " << ToString(s.options.derivatives) << "\n";
  OcpSolveReport rep;
  try {
    rep = SolveOcp(s.builtin.problem, s.options);
  } catch (const InputError& e) {
    // A backend that refuses the problem (nlopt-mma and equality rows) names itself, not the key.
    const std::string msg = e.what();
    if (msg.rfind(s.options.solver + " ", 0) == 0) throw InputError("solver.name: " + msg);
    throw;
  }
  const SolveResult& r = rep.result;
  std::cout << r.BriefReport() << "\n";
  if (rep.refined) {
    std::cout << "refinement " << (rep.refinement_converged ? "converged" : "NOT converged")
              << " (tolerance " << s.options.refinement.tolerance << ", estimated error "
              << rep.estimated_error << "): " << rep.refinement_message << "\n";
  }

  int exit_code = r.success() ? kExitOk : kExitSolverFailed;
  if (!r.success()) {
    std::cout << r.FullReport() << "\n";
    if (args.diagnose) std::cout << sparse::DiagnosticReport(rep.problem->nlp(), rep.x) << "\n";
  }
  if (args.diagnose) {
    std::cout << "diagnostics at the initial guess:\n"
              << sparse::DiagnosticReport(rep.problem->nlp(), rep.problem->nlp().initial_point())
              << "\n";
  }
  if (args.check_derivatives) {
    sparse::DerivativeCheckOptions dco;
    dco.tolerance = args.check_tolerance;
    Nlp& nlp = rep.problem->nlp();
    const auto at_guess = sparse::CheckDerivatives(nlp, nlp.initial_point(), dco);
    const auto at_solution = sparse::CheckDerivatives(nlp, rep.x, dco);
    std::cout << "derivative check at the initial guess:\n" << at_guess.ToString() << "\n"
              << "derivative check at the solution:\n" << at_solution.ToString() << "\n";
    const bool ok = at_guess.passed(dco.tolerance) && at_solution.passed(dco.tolerance);
    std::cout << "derivative check " << (ok ? "passed" : "FAILED") << " (tolerance "
              << dco.tolerance << ")\n";
    exit_code = ok ? kExitOk : kExitSolverFailed;
  }

  double final_time = 0.0;
  for (const auto& ps : rep.solution.phases) final_time = std::max(final_time, ps.tf);
  nlohmann::json j;
  j["problem"] = s.builtin.name;
  j["status"] = ToString(r.status);
  j["success"] = r.success();
  j["message"] = r.message;
  j["objective"] = Number(rep.objective);
  if (s.builtin.reference) {
    j["reference_objective"] = *s.builtin.reference;
    j["relative_error"] = Number(std::abs(rep.objective - *s.builtin.reference) /
                                 std::max(1e-300, std::abs(*s.builtin.reference)));
    j["reference_source"] = s.builtin.reference_source;
  }
  j["final_time"] = Number(final_time);
  j["intervals"] = rep.problem->total_intervals();
  j["transcription"] = ToString(s.options.transcription);
  j["solver"] = s.options.solver;
  j["derivatives"] = ToString(s.options.derivatives);
  if (s.options.derivatives == DerivativeMode::kFdColored) j["colors"] = rep.colors;
  j["iterations"] = rep.total_iterations;
  j["solve_time_s"] = rep.total_solve_time_s;
  j["eval_time_s"] = rep.total_eval_time_s;
  j["max_constraint_violation"] = Number(r.max_violation);
  j["max_violation_label"] = r.max_violation_label;
  j["max_defect"] = Number(rep.max_defect);
  j["estimated_error"] = Number(rep.estimated_error);
  j["variables"] = rep.problem->nlp().num_variables();
  j["constraints"] = rep.problem->nlp().num_constraints();
  j["jacobian_nonzeros"] = rep.problem->nlp().jacobian_pattern().nnz();
  // The lower triangle handed to the solver; 0 when no exact Hessian is used (L-BFGS).
  const bool exact_hessian = rep.problem->nlp().has_hessian() &&
                             s.options.derivatives != DerivativeMode::kFdColored &&
                             s.options.solver_options.hessian == SolverOptions::Hessian::kExact;
  j["hessian_nonzeros"] = exact_hessian ? rep.problem->nlp().hessian_pattern().nnz() : 0;
  if (s.options.warm_start == WarmStartMode::kProject) {
    j["warm_start"] = {{"mode", "project"},
                       {"initial_violation", Number(rep.projection_initial_violation)},
                       {"final_violation", Number(rep.projection_final_violation)},
                       {"iterations", rep.projection_iterations}};
  }
  if (rep.refined) {
    nlohmann::json its = nlohmann::json::array();
    for (const auto& it : rep.refinement) {
      its.push_back({{"iteration", it.iteration}, {"intervals", it.intervals},
                     {"max_error", Number(it.max_error)},
                     {"estimated_error", Number(it.estimated_error)},
                     {"solver_status", it.solver_status},
                     {"solver_iterations", it.solver_iterations}});
    }
    j["mesh_refinement"] = {{"converged", rep.refinement_converged},
                            {"message", rep.refinement_message},
                            {"tolerance", s.options.refinement.tolerance},
                            {"iterations", its}};
  }
  const OutputDir out(args.out);
  out.Write("solution.csv", SolutionCsv(s.builtin, rep.solution));
  out.Write("summary.json", j.dump(2) + "\n");
  std::cout << "wrote " << out.File("summary.json") << " and " << out.File("solution.csv") << "\n";
  return exit_code;
}

const CommandRegistrar kRegistrar(Command{
    "solve", "solve an optimal-control problem (built-in or from a plugin) from a YAML config",
    [](CLI::App& sub) {
      sub.add_option("config", args.config, "YAML config (keys: problem, transcription, ...)");
      sub.add_option("--out", args.out, "output directory (default out/solve)");
      sub.add_option("--set", args.sets, "override a config key: key.path=value")
          ->allow_extra_args(false);
      sub.add_flag("--list", args.list,
                   "list the built-in problems, the transcriptions and the solvers, and exit");
      sub.add_flag("--list-problems", args.list_problems, "list the built-in problems and exit");
      sub.add_flag("--list-transcriptions", args.list_transcriptions,
                   "list the transcriptions and exit");
      sub.add_flag("--list-solvers", args.list_solvers, "list the solver backends and exit");
      sub.add_flag("--check-derivatives", args.check_derivatives,
                   "compare derivatives with central differences at the guess and the solution");
      sub.add_option("--check-tolerance", args.check_tolerance,
                     "relative tolerance of --check-derivatives (default 1e-6)");
      sub.add_flag("--diagnose", args.diagnose,
                   "rank of the equality Jacobian and the most violated constraints");
    },
    Run});

}  // namespace
}  // namespace sotp::cli
