// `sotp plan CONFIG.yaml [--out DIR] [--set key=value ...] [--no-plots]`: the two-stage SOTP
// scheme (path planning with mesh refinement, trajectory planning, execution check) on one
// path, with the paper's Table 1 beside ours for the ROCR6 circle. Config and outputs:
// docs/plan.md.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/budget.h"
#include "cli/command.h"
#include "cli/config.h"
#include "cli/output.h"
#include "cli/plan_config.h"
#include "cli/plan_output.h"
#include "cli/plan_run.h"
#include "cli/plot_runner.h"
#include "sotp/core/errors.h"
#include "sotp/recipes/execution.h"
#include "sotp/recipes/path_planning.h"
#include "sotp/recipes/trajectory_planning.h"

namespace sotp::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct PlanArgs {
  std::string config;
  std::string out = "out/plan";
  std::vector<std::string> sets;
  bool no_plots = false;
  std::optional<double> max_time;  // --max-time, s, when given
} args;

std::string HeaderLine(const PlanSetup& s) {
  std::ostringstream os;
  os.precision(4);
  os << "sotp plan: " << s.model->name() << " (" << s.model->dof() << " joints) on "
     << s.path->Describe() << ", L = " << s.path->length() << " mm"
     << (s.path->closed() ? " (closed)" : "") << ", orientation " << s.orientation_type << "; PP "
     << s.pp.initial_intervals << " intervals, tol " << s.pp.tol_joint_rad << " rad / "
     << s.pp.tol_cartesian_mm << " mm, guess "
     << (s.pp.guess == recipes::PathPlanningOptions::Guess::kIk ? "ik" : "zero") << "; TP "
     << recipes::ToString(s.tp.formulation) << ", " << recipes::ToString(s.tp.objective);
  if (s.tp.objective == recipes::TpObjective::kTimeEnergy)
    os << " (w = " << s.tp.energy_weight << ")";
  os << ", speed " << recipes::ToString(s.tp.speed_profile) << "; solver " << s.pp.solver;
  return os.str();
}

int Run() {
  const auto start = Clock::now();
  if (args.config.empty()) throw InputError("plan: a CONFIG.yaml argument is required");
  const Config cfg = Config::Load(args.config, args.sets);
  const PlanSetup setup = LoadPlanSetup(cfg, args.config);
  const double budget = LoadTimeBudget(cfg, args.max_time);
  const OutputDir out(args.out);
  out.CheckWritable("--out");
  std::cout << HeaderLine(setup) << "\n" << std::flush;

  const PlanRun run = RunPlan(setup, std::cout, start, budget);
  std::cout << FormatTimingTable(run);

  const std::vector<std::string> written = WritePlanOutputs(out, run);
  std::cout << "status: " << run.status << " (" << run.message << ")\nwrote " << out.path() << "/{";
  for (size_t i = 0; i < written.size(); ++i) std::cout << (i ? ", " : "") << written[i];
  std::cout << "}\n";
  if (!args.no_plots) RunPlotScript("plan", "plot_plan.py", {out.path()});
  return run.status == "ok" ? kExitOk : kExitSolverFailed;
}

const CommandRegistrar kRegistrar(Command{
    "plan",
    "plan a path-following trajectory (SOTP: path planning, trajectory planning, "
    "execution check) from a YAML config",
    [](CLI::App& sub) {
      sub.add_option("config", args.config, "YAML config (docs/plan.md)");
      sub.add_option("--out", args.out, "output directory (default out/plan)");
      sub.add_option("--set", args.sets, "override a config key: key.path=value")
          ->allow_extra_args(false);
      sub.add_flag("--no-plots", args.no_plots, "do not run the plotting script");
      sub.add_option_function<double>(
          "--max-time", [](const double& v) { args.max_time = v; },
          "wall-time budget of the run, s (default: time_budget_s, else 3600)");
    },
    Run});

}  // namespace
}  // namespace sotp::cli
