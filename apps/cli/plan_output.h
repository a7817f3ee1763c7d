#pragma once
/// @file plan_output.h
/// What `sotp plan` prints and writes: the Table-1 analogue and the timing table for the console,
/// and the files of the output directory (docs/plan.md lists their columns and keys).

#include <optional>
#include <string>
#include <vector>

#include "cli/output.h"
#include "cli/plan_config.h"
#include "sotp/recipes/baseline.h"
#include "sotp/recipes/execution.h"
#include "sotp/recipes/path_planning.h"
#include "sotp/recipes/trajectory_planning.h"

namespace sotp::cli {

/// The results of one run; a stage that did not run is empty.
struct PlanRun {
  const PlanSetup* setup = nullptr;
  recipes::PathPlanningResult pp;
  std::optional<recipes::TrajectoryPlanningResult> tp;
  std::optional<recipes::ExecutionReport> execution;
  std::optional<recipes::BaselineResult> baseline;  ///< when `baseline: on`
  /// TP with the other formulation, when `compare_formulations: on`.
  std::optional<recipes::TrajectoryPlanningResult> tp_other;
  double execution_time_s = 0;  ///< wall time of the execution check, s
  double total_time_s = 0;      ///< wall time of the whole run (config to results), s
  /// "ok", or the first part that failed: pp-failed, pp-not-converged, tp-failed,
  /// limits-violated, accuracy-exceeded, simulation-failed.
  std::string status;
  std::string message;  ///< one sentence on the status
  /// Why TP did not run (PP not converged, a resource budget), "" when it ran.
  std::string tp_skipped;
};

/// Slack on a limit ratio (the acceptance: ratios <= 1 + 1e-6).
constexpr double kRatioSlack = recipes::kLimitRatioSlack;

/// The refinement table (iteration, nodes, max joint error, max Cartesian error), with the
/// paper's Table 1 beside it for the paper's case.
std::string FormatRefinementTable(const PlanSetup& setup, const recipes::PathPlanningResult& pp);

/// PP, TP, execution and total wall times (and the NLP solve share of PP and TP).
std::string FormatTimingTable(const PlanRun& run);

/// The content of summary.json (docs/plan.md lists its keys).
std::string PlanSummaryJson(const PlanRun& run);

/// Writes every output file (CSV files first, summary.json last), each atomically, and removes
/// the files of stages that did not run. Returns the names written.
/// @throws std::runtime_error on I/O failure.
std::vector<std::string> WritePlanOutputs(const OutputDir& out, const PlanRun& run);

}  // namespace sotp::cli
