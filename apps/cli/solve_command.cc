// `sotp solve CONFIG.yaml [--out DIR] [--set key=value ...]`: solve a built-in OCP or one from a
// problem plugin.
#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "cli/budget.h"
#include "cli/command.h"
#include "cli/config.h"
#include "cli/method_lists.h"
#include "cli/output.h"
#include "cli/problem_source.h"
#include "cli/solve_setup.h"
#include "cli/transcription_choice.h"
#include "sotp/core/errors.h"
#include "sotp/core/sparse/derivative_check.h"
#include "sotp/core/sparse/rank.h"
#include "sotp/examples/problems.h"
#include "sotp/solvers/ocp_solve.h"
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
  std::optional<double> max_time;  // --max-time, s, when given
} args;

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
  if (!(args.check_tolerance > 0.0) || !std::isfinite(args.check_tolerance)) {
    throw InputError("--check-tolerance: must be a positive number, got " +
                     FormatNumber(args.check_tolerance));
  }
  const Config cfg = Config::Load(args.config, args.sets);
  SolveSetup s = LoadSolveSetup(cfg, std::filesystem::path(args.config).parent_path());
  s.options.progress = &std::cout;
  s.options.time_budget_s = LoadTimeBudget(cfg, args.max_time);
  const OutputDir out(args.out);
  out.CheckWritable("--out");

  const TranscriptionChoice tc{s.options.transcription, s.options.transcription_degree};
  std::cout << "sotp solve: " << s.builtin.name << ", " << tc.Label() << ", " << s.options.intervals
            << " intervals, solver " << s.options.solver << ", derivatives "
            << ToString(s.options.derivatives) << "\n";
  OcpSolveReport rep = RunSolve(s);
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
    std::cout << "derivative check at the initial guess:\n"
              << at_guess.ToString() << "\n"
              << "derivative check at the solution:\n"
              << at_solution.ToString() << "\n";
    const bool ok = at_guess.passed(dco.tolerance) && at_solution.passed(dco.tolerance);
    std::cout << "derivative check " << (ok ? "passed" : "FAILED") << " (tolerance "
              << dco.tolerance << ")\n";
    exit_code = ok ? kExitOk : kExitSolverFailed;
  }

  out.Write("solution.csv", SolutionCsv(s.builtin, rep.solution));
  out.Write("summary.json", SolveSummaryJson(s, rep));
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
      sub.add_option_function<double>(
          "--max-time", [](const double& v) { args.max_time = v; },
          "wall-time budget of the solve and its refinement, s (default: "
          "time_budget_s, else 3600)");
      sub.add_flag("--diagnose", args.diagnose,
                   "rank of the equality Jacobian and the most violated constraints");
    },
    Run});

}  // namespace
}  // namespace sotp::cli
