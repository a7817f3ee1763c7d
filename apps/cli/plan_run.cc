// The `sotp plan` pipeline (plan_run.h): PP, TP, execution check, comparison, baseline, status.
#include "cli/plan_run.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <ostream>
#include <string>

#include "cli/budget.h"
#include "sotp/core/errors.h"
#include "sotp/recipes/baseline.h"
#include "sotp/recipes/execution.h"
#include "sotp/recipes/path_planning.h"
#include "sotp/recipes/trajectory_planning.h"

namespace sotp::cli {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

std::string TpLine(const PlanSetup& s, const recipes::TrajectoryPlanningResult& tp) {
  char line[320];
  std::snprintf(line, sizeof(line),
                "TP result: %s, duration %.4f s%s, objective %.6g, energy %.4g (N m)^2 s, "
                "cruise speed %.4g mm/s, %d phases",
                tp.solved ? "solved" : "FAILED", tp.duration_s,
                s.paper_case ? " (paper: 5.494 s)" : "", tp.objective, tp.energy,
                tp.cruise_speed_mm_s, tp.phases);
  std::string out = line;
  if (!tp.solved) out += "; " + tp.message;
  return out;
}

// First failing part wins: an unconverged PP makes every later verdict moot.
void SetStatus(PlanRun* run) {
  const auto& pp = run->pp;
  auto set = [&](const char* status, const std::string& message) {
    if (run->status.empty() || run->status == "ok") {
      run->status = status;
      run->message = message;
    }
  };
  run->status.clear();
  if (!pp.solved) set("pp-failed", "path planning: " + pp.message);
  if (!pp.converged) set("pp-not-converged", "path planning: " + pp.message);
  if (run->tp && !run->tp->solved) set("tp-failed", "trajectory planning: " + run->tp->message);
  if (!run->tp && run->status.empty()) {
    set("tp-failed", run->tp_skipped.empty() ? "trajectory planning did not run"
                                             : "trajectory planning: " + run->tp_skipped);
  }
  if (run->execution) {
    const auto& e = *run->execution;
    if (!e.within_limits) set("limits-violated", "execution check: " + e.OneLine());
    if (!e.within_accuracy) {
      set("accuracy-exceeded", "execution check: max deviation " +
                                   FormatNumber(e.max_cartesian_deviation_mm) + " mm > accuracy " +
                                   FormatNumber(run->setup->execution.accuracy_mm) + " mm");
    }
    if (e.simulated && !e.simulation_ok) {
      set("simulation-failed", "tracking simulation: " + e.simulation_message);
    }
  }
  if (run->status.empty()) set("ok", "PP converged, TP solved, limits respected, within accuracy");
}

// Why TP must not run on these key nodes (its NLP or its sampled trajectories above the
// budgets of cli/budget.h), or "". The duration is bounded below by each key-node step of the
// slowest joint at its velocity limit and by the path at the tool-speed limit.
std::string TpBudgetMessage(const PlanSetup& s, const recipes::PathPlanningResult& pp,
                            recipes::TpFormulation formulation) {
  const int phases = static_cast<int>(pp.key_s.size()) - 1;
  try {
    // The PP's tolerances and node cap set the key-node count; name them, not a key of that name.
    CheckNlpBudget("the PP's key nodes (pp.tol_joint_rad, pp.tol_cartesian_mm, pp.max_nodes)",
                   phases + 1, TpVariables(s, formulation, phases),
                   "the " + recipes::ToString(formulation) + " trajectory-planning NLP on the " +
                       std::to_string(phases) + " PP phases");
  } catch (const InputError& e) {
    return e.what();
  }
  double t_min = s.path->length() / s.tp.limits.tool_speed_mm_s;
  double t_joints = 0;
  for (int k = 0; k < phases; ++k) {
    const Eigen::VectorXd dq = (pp.key_q.row(k + 1) - pp.key_q.row(k)).transpose().cwiseAbs();
    t_joints += dq.cwiseQuotient(s.tp.limits.velocity).maxCoeff();
  }
  t_min = std::max(t_min, t_joints);
  std::string why = SampleBudgetMessage("tp.check_period_s", s.tp.check_period_s, t_min,
                                        t_min / s.tp.check_period_s);
  if (why.empty()) {
    why = SampleBudgetMessage("execution.servo_period_s", s.execution.servo_period_s, t_min,
                              t_min / s.execution.servo_period_s);
  }
  if (why.empty() && s.execution.simulate) {
    why = SampleBudgetMessage("execution.simulation_rate_hz", s.execution.simulation_rate_hz, t_min,
                              t_min * s.execution.simulation_rate_hz);
  }
  if (why.empty()) return "";
  return why + "; the duration is at least " + FormatNumber(t_min) +
         " s by tp.limits.velocity (and tool_speed_mm_s) along the PP key nodes";
}

// Why the execution check must not run on a trajectory of `duration_s`, or "".
std::string ExecutionBudgetMessage(const PlanSetup& s, double duration_s) {
  const double servo = duration_s / s.execution.servo_period_s;
  if (servo < kMinServoSamples) {
    return "execution.servo_period_s = " + FormatNumber(s.execution.servo_period_s) + ": gives " +
           FormatNumber(std::floor(servo) + 1) + " samples of the " + FormatNumber(duration_s) +
           " s trajectory; the servo check needs at least " + FormatNumber(kMinServoSamples) +
           " to show anything between the key nodes";
  }
  std::string why = SampleBudgetMessage("execution.servo_period_s", s.execution.servo_period_s,
                                        duration_s, servo);
  if (why.empty() && s.execution.simulate) {
    why = SampleBudgetMessage("execution.simulation_rate_hz", s.execution.simulation_rate_hz,
                              duration_s, duration_s * s.execution.simulation_rate_hz);
  }
  return why;
}

}  // namespace

PlanRun RunPlan(const PlanSetup& setup, std::ostream& log, Clock::time_point start,
                double time_budget_s) {
  // What is left of the run's wall-time budget (at least 1 ms: a spent budget ends the next
  // solve as max-time rather than skipping it).
  auto remaining = [&] { return std::max(1e-3, time_budget_s - Seconds(start)); };
  // The caller's stop hook (the Python bindings' Ctrl-C): once it fires, the stages after the
  // current one are skipped rather than run with solves that stop at once.
  const auto& stop_hook = setup.tp.solver_options.stop_requested;
  auto stopped = [&] { return stop_hook && stop_hook(); };
  PlanRun run;
  run.setup = &setup;
  recipes::PathPlanningOptions pp_options = setup.pp;
  pp_options.time_budget_s = remaining();
  run.pp = recipes::PlanPath(setup.model, setup.path, setup.orientation, setup.q0, setup.qf,
                             pp_options, &log);
  log << FormatRefinementTable(setup, run.pp) << std::flush;

  if (stopped()) {
    run.tp_skipped = "stopped by the caller";  // the summary's status says why
    log << "TP skipped: " << run.tp_skipped << "\n";
  } else if (!run.pp.solved || run.pp.key_s.size() < 2) {
    log << "TP skipped: path planning failed\n";
  } else if (!run.pp.converged) {
    // Key nodes of an unconverged refinement are no plan to follow, and their number can be
    // anything up to pp.max_nodes (a path that doubles back: 1532 phases, minutes of TP).
    run.tp_skipped =
        "path planning did not converge (" + run.pp.message + "); TP is not run on its key nodes";
    log << "TP skipped: " << run.tp_skipped << "\n";
  } else if (run.tp_skipped = TpBudgetMessage(setup, run.pp, setup.tp.formulation);
             !run.tp_skipped.empty()) {
    log << "TP skipped: " << run.tp_skipped << "\n";
  } else {
    recipes::TrajectoryPlanningOptions tp_options = setup.tp;
    tp_options.time_budget_s = remaining();
    run.tp = recipes::PlanTrajectory(setup.model, setup.path, setup.orientation, run.pp, tp_options,
                                     &log);
    log << TpLine(setup, *run.tp) << "\n" << std::flush;
  }

  std::string execution_error;
  if (run.tp && run.tp->solved && stopped()) {
    log << "execution check skipped: stopped by the caller\n";
  } else if (run.tp && run.tp->solved &&
             !(execution_error = ExecutionBudgetMessage(setup, run.tp->duration_s)).empty()) {
    log << "execution check skipped: " << execution_error << "\n";
  } else if (run.tp && run.tp->solved) {
    const auto exec_start = Clock::now();
    try {
      run.execution = recipes::CheckExecution(*setup.model, *setup.path, run.tp->trajectory,
                                              setup.execution_limits, setup.execution);
      log << "execution: " << run.execution->OneLine() << "\n";
      if (run.execution->max_mean_acceleration_ratio > 1 + kRatioSlack) {
        log << "note: acceleration exceeds its limit between TP collocation points: "
            << FormatNumber(run.execution->max_mean_acceleration_ratio) << " x the limit (joint "
            << run.execution->mean_acceleration_ratio_joint + 1
            << ", mean over a servo period) after " << run.tp->solves
            << " TP solve(s) of the a-posteriori limit check (raise tp.limit_rounds or "
               "tp.intervals_per_phase; docs/plan.md)\n";
      }
    } catch (const std::exception& e) {
      execution_error = e.what();
      log << "execution check failed: " << execution_error << "\n";
    }
    run.execution_time_s = Seconds(exec_start);
  } else {
    log << "execution check skipped: no solved trajectory\n";
  }
  run.total_time_s = Seconds(start);
  if (setup.compare_formulations && run.tp && !stopped()) {
    recipes::TrajectoryPlanningOptions other = setup.tp;
    other.time_budget_s = remaining();
    // The paper's full form against the plan's path-parameterized one, or the default
    // (convex) against a full plan.
    other.formulation = ComparisonFormulation(setup);
    if (const std::string why = TpBudgetMessage(setup, run.pp, other.formulation); !why.empty()) {
      log << "comparison skipped: " << why << "\n";
    } else {
      log << "comparison: TP again with the " << recipes::ToString(other.formulation)
          << " formulation\n";
      run.tp_other =
          recipes::PlanTrajectory(setup.model, setup.path, setup.orientation, run.pp, other, &log);
    }
    using Result = const recipes::TrajectoryPlanningResult*;
    for (Result r : {Result(&*run.tp), run.tp_other ? Result(&*run.tp_other) : nullptr}) {
      if (!r) continue;
      log << "comparison: " << recipes::ToString(r->formulation) << " " << r->status
          << ", duration " << FormatNumber(r->duration_s) << " s, objective "
          << FormatNumber(r->objective) << ", TP " << FormatNumber(r->total_time_s) << " s ("
          << r->solves << " solves, " << r->iterations << " iterations)\n";
    }
  }
  if (setup.baseline && !stopped()) {
    recipes::BaselineOptions bo;
    bo.initial_nodes = setup.pp.initial_intervals + 1;
    bo.tol_joint_rad = setup.pp.tol_joint_rad;
    bo.tol_cartesian_mm = setup.pp.tol_cartesian_mm;
    bo.error_samples = setup.pp.error_samples;  // the same error definition as PP
    bo.tp = setup.tp;
    bo.tp.time_budget_s = remaining();  // for the whole baseline, both of its variants
    bo.max_nodes = setup.pp.max_nodes;
    bo.qmax = setup.qmax;
    log << "baseline: time-domain mesh refinement, re-solving TP ("
        << recipes::ToString(setup.tp.formulation) << ") every iteration\n";
    run.baseline =
        recipes::RunBaseline(setup.model, setup.path, setup.orientation, setup.q0, bo, &log);
    const double sotp_s = run.pp.total_time_s + (run.tp ? run.tp->total_time_s : 0.0);
    log << "baseline (a): " << run.baseline->message << ", " << run.baseline->nodes << " nodes, "
        << FormatNumber(run.baseline->total_time_s) << " s vs SOTP PP+TP " << FormatNumber(sotp_s)
        << " s (ratio " << FormatNumber(sotp_s > 0 ? run.baseline->total_time_s / sotp_s : 0.0)
        << ")\n"
        << "baseline (b): uniform " << run.baseline->uniform.nodes << " nodes, duration "
        << FormatNumber(run.baseline->uniform.duration_s) << " s, max Cartesian error "
        << FormatNumber(run.baseline->uniform.max_cartesian_error_mm) << " mm (tolerance "
        << FormatNumber(setup.pp.tol_cartesian_mm) << ")\n";
  }
  SetStatus(&run);
  if (!execution_error.empty() && run.status == "ok") {
    run.status = "execution-failed";
    run.message = "execution check: " + execution_error;
  }
  return run;
}

}  // namespace sotp::cli
