#include "cli/solve_config.h"

#include <string>
#include <vector>

#include "cli/budget.h"
#include "cli/output.h"
#include "cli/problem_source.h"
#include "cli/transcription_choice.h"
#include "sotp/core/errors.h"
#include "sotp/solvers/registry.h"

namespace sotp::cli {
namespace {

const std::vector<std::string> kKnownKeys = {
    "problem", "problem.plugin", "problem.name", "transcription", "transcription.*", "intervals",
    "derivatives", "warm_start",
    "solver", "solver.name", "solver.options.*",
    "mesh_refinement", "mesh_refinement.tolerance", "mesh_refinement.max_iterations",
    "mesh_refinement.max_intervals", "mesh_refinement.max_new_points_per_interval",
    "time_budget_s"};

// Points with their own x and u per mesh interval (an upper bound for the compressed form,
// whose midpoints have u only).
double PointsPerInterval(TranscriptionKind kind, int degree) {
  switch (kind) {
    case TranscriptionKind::kTrapezoidal: return 1;
    case TranscriptionKind::kHermiteSimpson:
    case TranscriptionKind::kHermiteSimpsonCompressed: return 2;
    case TranscriptionKind::kRadau: return degree > 0 ? degree : kDefaultRadauDegree;
  }
  return 2;
}

// The NLP of the largest mesh the run may build (refinement grows up to its max_intervals)
// must fit the memory budget (cli/budget.h).
void CheckSolveBudget(const SolveSetup& s) {
  const OcpSolveOptions& o = s.options;
  const bool refined_larger = o.refine && o.refinement.max_intervals > o.intervals;
  const int intervals = refined_larger ? o.refinement.max_intervals : o.intervals;
  double variables = 0;
  for (const Phase& ph : s.builtin.problem.phases) {
    variables += (intervals + 1.0) * PointsPerInterval(o.transcription, o.transcription_degree) *
                     (ph.nx + ph.nu) + ph.np;
  }
  CheckNlpBudget(refined_larger ? "mesh_refinement.max_intervals" : "intervals", intervals,
                 variables, "the NLP of " + s.builtin.name);
}

}  // namespace


SolveSetup LoadSolveSetup(const Config& cfg, const std::filesystem::path& base_dir) {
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
  o.time_budget_s = LoadTimeBudget(cfg, 0);
  return s;
}


}  // namespace sotp::cli
