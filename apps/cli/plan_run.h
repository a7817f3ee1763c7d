#pragma once
/// @file plan_run.h
/// The `sotp plan` pipeline without its console framing: path planning, trajectory planning, the
/// execution check, the optional formulation comparison and baseline, and the run's status. Used
/// by the CLI and by the Python bindings (python/), so both run exactly the same stages.

#include <chrono>
#include <iosfwd>

#include "cli/plan_config.h"
#include "cli/plan_output.h"

namespace sotp::cli {

/// Runs every stage `setup` asks for. Progress lines (the refinement table, the TP line, the
/// execution line, comparison and baseline lines) go to `log`. `start` is when the run began
/// (config reading included), for PlanRun::total_time_s. The returned run points at `setup`.
/// `time_budget_s` is the run's wall-time budget counted from `start` (LoadTimeBudget,
/// cli/budget.h): each solve gets what is left of it. TP is not run on the key nodes of an
/// unconverged PP, nor when its NLP or its sampled trajectories would exceed the budgets of
/// cli/budget.h (PlanRun::tp_skipped says why); the execution check likewise.
/// @throws sotp::InputError for input the setup could not check up front.
PlanRun RunPlan(const PlanSetup& setup, std::ostream& log,
                std::chrono::steady_clock::time_point start, double time_budget_s);

}  // namespace sotp::cli
