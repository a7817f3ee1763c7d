// The `sotp plan` pipeline (plan_run.h): PP, TP, execution check, comparison, baseline, status.
#include "cli/plan_run.h"

#include <cstdio>
#include <exception>
#include <ostream>
#include <string>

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
  if (!run->tp && run->status.empty()) set("tp-failed", "trajectory planning did not run");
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

}  // namespace

PlanRun RunPlan(const PlanSetup& setup, std::ostream& log, Clock::time_point start) {
  PlanRun run;
  run.setup = &setup;
  run.pp = recipes::PlanPath(setup.model, setup.path, setup.orientation, setup.q0, setup.qf,
                             setup.pp, &log);
  log << FormatRefinementTable(setup, run.pp) << std::flush;

  if (run.pp.solved && run.pp.key_s.size() >= 2) {
    run.tp = recipes::PlanTrajectory(setup.model, setup.path, setup.orientation, run.pp, setup.tp,
                                     &log);
    log << TpLine(setup, *run.tp) << "\n" << std::flush;
  } else {
    log << "TP skipped: path planning failed\n";
  }

  std::string execution_error;
  if (run.tp && run.tp->solved) {
    const auto exec_start = Clock::now();
    try {
      run.execution = recipes::CheckExecution(*setup.model, *setup.path, run.tp->trajectory,
                                              setup.execution_limits, setup.execution);
      log << "execution: " << run.execution->OneLine() << "\n";
      if (run.execution->max_mean_acceleration_ratio > 1 + kRatioSlack) {
        log << "note: acceleration exceeds its limit between TP collocation points: "
                  << FormatNumber(run.execution->max_mean_acceleration_ratio)
                  << " x the limit (joint " << run.execution->mean_acceleration_ratio_joint + 1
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
  if (setup.compare_formulations && run.tp) {
    recipes::TrajectoryPlanningOptions other = setup.tp;
    // The paper's full form against the plan's path-parameterized one, or the default
    // (convex) against a full plan.
    other.formulation = setup.tp.formulation != recipes::TpFormulation::kFull
                            ? recipes::TpFormulation::kFull
                            : recipes::TpFormulation::kConvex;
    log << "comparison: TP again with the " << recipes::ToString(other.formulation)
              << " formulation\n";
    run.tp_other = recipes::PlanTrajectory(setup.model, setup.path, setup.orientation, run.pp,
                                           other, &log);
    for (const auto* r : {&*run.tp, &*run.tp_other}) {
      log << "comparison: " << recipes::ToString(r->formulation) << " " << r->status
                << ", duration " << FormatNumber(r->duration_s) << " s, objective "
                << FormatNumber(r->objective) << ", TP " << FormatNumber(r->total_time_s) << " s ("
                << r->solves << " solves, " << r->iterations << " iterations)\n";
    }
  }
  if (setup.baseline) {
    recipes::BaselineOptions bo;
    bo.initial_nodes = setup.pp.initial_intervals + 1;
    bo.tol_joint_rad = setup.pp.tol_joint_rad;
    bo.tol_cartesian_mm = setup.pp.tol_cartesian_mm;
    bo.error_samples = setup.pp.error_samples;  // the same error definition as PP
    bo.tp = setup.tp;
    bo.qmax = setup.qmax;
    log << "baseline: time-domain mesh refinement, re-solving TP (" 
              << recipes::ToString(setup.tp.formulation) << ") every iteration\n";
    run.baseline = recipes::RunBaseline(setup.model, setup.path, setup.orientation, setup.q0, bo,
                                        &log);
    const double sotp_s = run.pp.total_time_s + (run.tp ? run.tp->total_time_s : 0.0);
    log << "baseline (a): " << run.baseline->message << ", " << run.baseline->nodes
              << " nodes, " << FormatNumber(run.baseline->total_time_s) << " s vs SOTP PP+TP "
              << FormatNumber(sotp_s) << " s (ratio "
              << FormatNumber(sotp_s > 0 ? run.baseline->total_time_s / sotp_s : 0.0) << ")\n"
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
