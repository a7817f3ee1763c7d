#include "cli/plan_output.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "sotp/models/kinematics.h"

namespace sotp::cli {
namespace {

using nlohmann::json;

// A limit vector: +inf (no limit) as null.
json LimitList(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i)
    a.push_back(std::isfinite(v[i]) ? json(v[i]) : json());
  return a;
}

json List(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(JsonNumber(v[i]));
  return a;
}

std::string Header(const std::vector<std::string>& fixed, int n,
                   const std::vector<std::string>& blocks,
                   const std::vector<std::string>& tail = {}) {
  std::string h;
  for (const auto& f : fixed) h += (h.empty() ? "" : ",") + f;
  for (const auto& b : blocks) {
    for (int j = 1; j <= n; ++j) h += (h.empty() ? "" : ",") + b + std::to_string(j);
  }
  for (const auto& t : tail) h += "," + t;
  return h + "\n";
}

void Row(std::ostringstream& os, std::initializer_list<double> head) {
  bool first = true;
  for (double v : head) {
    os << (first ? "" : ",") << FormatNumber(v);
    first = false;
  }
}

void RowBlock(std::ostringstream& os, const Eigen::MatrixXd& m, Eigen::Index k) {
  for (Eigen::Index j = 0; j < m.cols(); ++j) os << "," << FormatNumber(m(k, j));
}

std::string KeyNodesCsv(const recipes::PathPlanningResult& pp, int n) {
  std::ostringstream os;
  os << Header({"s"}, n, {"q"});
  for (size_t k = 0; k < pp.key_s.size(); ++k) {
    Row(os, {pp.key_s[k]});
    RowBlock(os, pp.key_q, static_cast<Eigen::Index>(k));
    os << "\n";
  }
  return os.str();
}

std::string PpIterationsCsv(const recipes::PathPlanningResult& pp) {
  std::ostringstream os;
  os << "iteration,nodes,max_joint_error_rad,max_cartesian_error_mm,solver_iterations,"
        "solve_time_s\n";
  for (const auto& it : pp.iterations) {
    Row(os, {double(it.iteration), double(it.nodes), it.max_joint_error_rad,
             it.max_cartesian_error_mm, double(it.solver_iterations), it.solve_time_s});
    os << "\n";
  }
  return os.str();
}

std::string PpErrorPerIntervalCsv(const recipes::PathPlanningResult& pp) {
  std::ostringstream os;
  os << "iteration,interval,s_start,s_end,joint_error,cartesian_error\n";
  for (const auto& it : pp.iterations) {
    const size_t intervals = it.s_nodes.empty() ? 0 : it.s_nodes.size() - 1;
    for (size_t k = 0; k < intervals; ++k) {
      const double je = k < it.joint_error.size() ? it.joint_error[k] : NAN;
      const double ce = k < it.cartesian_error.size() ? it.cartesian_error[k] : NAN;
      Row(os, {double(it.iteration), double(k), it.s_nodes[k], it.s_nodes[k + 1], je, ce});
      os << "\n";
    }
  }
  return os.str();
}

std::string TrajectoryCsv(const recipes::PlannedTrajectory& tr, int n) {
  std::ostringstream os;
  os << Header({"t", "s"}, n, {"q", "qd", "tau"});
  for (int k = 0; k < tr.samples(); ++k) {
    Row(os, {tr.t[k], k < tr.s.size() ? tr.s[k] : NAN});
    RowBlock(os, tr.q, k);
    RowBlock(os, tr.qd, k);
    RowBlock(os, tr.tau, k);
    os << "\n";
  }
  return os.str();
}

std::string ServoCsv(const models::RobotModel& model, const recipes::ExecutionReport& r) {
  const int n = model.dof();
  std::ostringstream os;
  os << Header({"t"}, n, {"q", "qd", "qdd", "tau"},
               {"deviation_mm", "s_mm", "x_mm", "y_mm", "z_mm", "tool_speed_mm_s"});
  const auto& sv = r.servo;
  for (Eigen::Index k = 0; k < sv.t.size(); ++k) {
    Row(os, {sv.t[k]});
    RowBlock(os, sv.q, k);
    RowBlock(os, sv.qd, k);
    RowBlock(os, sv.qdd, k);
    RowBlock(os, r.servo_tau, k);
    const Eigen::Vector3d p = models::tool_position_mm(model, sv.q.row(k).transpose());
    os << "," << FormatNumber(r.servo_deviation_mm[k]) << "," << FormatNumber(r.servo_s_mm[k])
       << "," << FormatNumber(p.x()) << "," << FormatNumber(p.y()) << "," << FormatNumber(p.z())
       << "," << FormatNumber(r.servo_tool_speed_mm_s[k]) << "\n";
  }
  return os.str();
}

std::string SimulationCsv(const recipes::ExecutionReport& r, int n) {
  std::ostringstream os;
  os << Header({"t"}, n, {"q", "tau"}, {"deviation_mm", "tracking_error_mm"});
  for (Eigen::Index k = 0; k < r.sim_t.size(); ++k) {
    Row(os, {r.sim_t[k]});
    RowBlock(os, r.sim_q, k);
    RowBlock(os, r.sim_tau, k);
    os << "," << FormatNumber(r.sim_deviation_mm[k]) << ","
       << FormatNumber(r.sim_tracking_error_mm[k]) << "\n";
  }
  return os.str();
}

std::string PathCsv(const recipes::Path& path) {
  const int samples = std::clamp(static_cast<int>(std::ceil(path.length())) + 1, 101, 2001);
  std::ostringstream os;
  os << "s,x,y,z\n";
  for (int k = 0; k < samples; ++k) {
    const double s = path.length() * k / (samples - 1);
    const Eigen::Vector3d p = path.position(s);
    Row(os, {s, p.x(), p.y(), p.z()});
    os << "\n";
  }
  return os.str();
}

json PpJson(const PlanSetup& s, const recipes::PathPlanningResult& pp) {
  json its = json::array();
  for (const auto& it : pp.iterations) {
    its.push_back({{"iteration", it.iteration},
                   {"nodes", it.nodes},
                   {"max_joint_error_rad", JsonNumber(it.max_joint_error_rad)},
                   {"max_cartesian_error_mm", JsonNumber(it.max_cartesian_error_mm)},
                   {"solver_status", it.solver_status},
                   {"solver_iterations", it.solver_iterations},
                   {"solve_time_s", it.solve_time_s}});
  }
  json j = {{"converged", pp.converged},
            {"solved", pp.solved},
            {"message", pp.message},
            {"initial_intervals", s.pp.initial_intervals},
            {"guess", s.pp.guess == recipes::PathPlanningOptions::Guess::kIk ? "ik" : "zero"},
            {"tol_joint_rad", s.pp.tol_joint_rad},
            {"tol_cartesian_mm", s.pp.tol_cartesian_mm},
            {"iterations", its},
            {"key_nodes", static_cast<int>(pp.key_s.size())},
            {"solver_iterations", pp.total_solver_iterations},
            {"solve_time_s", pp.solve_time_s},
            {"total_time_s", pp.total_time_s}};
  if (s.paper_case) {
    j["paper_key_nodes"] = kPaperKeyNodes;
    json paper = json::array();
    for (const auto& row : kPaperTable1) {
      paper.push_back({{"nodes", row.nodes}, {"max_joint_error_rad", row.max_joint_error_rad}});
    }
    j["paper_iterations"] = paper;
  }
  return j;
}

json TpJson(const PlanSetup& s, const std::optional<recipes::TrajectoryPlanningResult>& tp) {
  json j = {{"formulation", recipes::ToString(s.tp.formulation)},
            {"objective_kind", recipes::ToString(s.tp.objective)},
            {"energy_weight", s.tp.energy_weight},
            {"speed_profile", recipes::ToString(s.tp.speed_profile)},
            {"intervals_per_phase", s.tp.intervals_per_phase},
            {"grid_per_phase", s.tp.grid_per_phase},
            {"limits",
             {{"torque", LimitList(s.tp.limits.torque)},
              {"velocity", LimitList(s.tp.limits.velocity)},
              {"acceleration", LimitList(s.tp.limits.acceleration)},
              {"jerk", LimitList(s.tp.limits.jerk)},
              {"tool_speed_mm_s", JsonNumber(s.tp.limits.tool_speed_mm_s)},
              {"tool_acceleration_mm_s2", JsonNumber(s.tp.limits.tool_acceleration_mm_s2)}}}};
  if (s.paper_case) j["paper_duration_s"] = kPaperDurationS;
  if (!tp) {
    j["status"] = "not-run";
    return j;
  }
  j["status"] = tp->status;
  j["solved"] = tp->solved;
  j["message"] = tp->message;
  j["duration_s"] = JsonNumber(tp->duration_s);
  j["objective"] = JsonNumber(tp->objective);
  j["energy"] = JsonNumber(tp->energy);
  j["cruise_speed_mm_s"] = JsonNumber(tp->cruise_speed_mm_s);
  j["phases"] = tp->phases;
  j["ramp_phases"] = {tp->ramp_phases_start, tp->ramp_phases_end};
  j["variables"] = tp->variables;
  j["constraints"] = tp->constraints;
  j["jacobian_nonzeros"] = tp->jacobian_nonzeros;  // as the solver sees them (sparsity)
  j["hessian_nonzeros"] = tp->hessian_nonzeros;
  j["iterations"] = tp->iterations;
  j["max_violation"] = JsonNumber(tp->max_violation);
  j["max_violation_label"] = tp->max_violation_label;
  j["limit_check"] = {{"solves", tp->solves},
                      {"check_period_s", tp->check_period_s},
                      {"max_ratio", JsonNumber(tp->max_limit_ratio)},
                      {"where", tp->max_limit_label},
                      {"within_limits", tp->max_limit_ratio <= 1 + kRatioSlack},
                      {"min_bound_factor", JsonNumber(tp->limit_scale_min)}};
  if (tp->jerk_path.used) {
    const recipes::JerkPathReport& jp = tp->jerk_path;
    j["jerk_path"] = {{"pieces", jp.pieces},
                      {"refinements", jp.refinements},
                      {"cartesian_error_mm", JsonNumber(jp.cartesian_mm)},
                      {"joint_error_rad", JsonNumber(jp.joint_rad)},
                      {"first_error_ratio", JsonNumber(jp.first_ratio)},
                      {"error_ratio", JsonNumber(jp.ratio)},
                      {"tol_cartesian_mm", JsonNumber(jp.tol_cartesian_mm)},
                      {"tol_joint_rad", JsonNumber(jp.tol_joint_rad)},
                      {"time_s", jp.time_s}};
  }
  j["solve_time_s"] = tp->solve_time_s;
  j["eval_time_s"] = tp->eval_time_s;
  j["total_time_s"] = tp->total_time_s;
  j["key_times_s"] = tp->key_times;
  return j;
}

json ExecutionJson(const PlanRun& run) {
  const auto& o = run.setup->execution;
  json j = {{"servo_period_s", o.servo_period_s}, {"accuracy_mm", o.accuracy_mm}};
  if (!run.execution) {
    j["ran"] = false;
    return j;
  }
  const auto& r = *run.execution;
  j["ran"] = true;
  j["servo_samples"] = r.servo_samples;
  j["max_cartesian_deviation_mm"] = JsonNumber(r.max_cartesian_deviation_mm);
  j["rms_cartesian_deviation_mm"] = JsonNumber(r.rms_cartesian_deviation_mm);
  j["s_at_max_deviation_mm"] = JsonNumber(r.s_at_max_deviation_mm);
  j["t_at_max_deviation_s"] = JsonNumber(r.t_at_max_deviation_s);
  j["within_accuracy"] = r.within_accuracy;
  j["max_torque_ratio"] = JsonNumber(r.max_torque_ratio);
  j["torque_ratio_joint"] = r.torque_ratio_joint + 1;
  j["max_velocity_ratio"] = JsonNumber(r.max_velocity_ratio);
  j["velocity_ratio_joint"] = r.velocity_ratio_joint + 1;
  j["max_acceleration_ratio"] = JsonNumber(r.max_acceleration_ratio);
  j["acceleration_ratio_joint"] = r.acceleration_ratio_joint + 1;
  j["max_position_ratio"] = JsonNumber(r.max_position_ratio);
  j["position_ratio_joint"] = r.position_ratio_joint + 1;
  j["limits_respected"] = r.within_limits;
  j["max_mean_acceleration_ratio"] = JsonNumber(r.max_mean_acceleration_ratio);
  j["mean_acceleration_ratio_joint"] = r.mean_acceleration_ratio_joint + 1;
  j["acceleration_within_limit"] = r.max_mean_acceleration_ratio <= 1 + kRatioSlack;
  j["max_jerk_rad_s3"] = JsonNumber(r.max_jerk);
  j["jerk_joint"] = r.jerk_joint + 1;
  j["jerk_time_s"] = JsonNumber(r.jerk_time_s);
  j["max_jerk_ratio"] = JsonNumber(r.max_jerk_ratio);
  j["jerk_ratio_joint"] = r.jerk_ratio_joint + 1;
  j["max_acceleration_step_rad_s2"] = JsonNumber(r.max_acceleration_step);
  j["acceleration_step_joint"] = r.acceleration_step_joint + 1;
  j["acceleration_step_time_s"] = JsonNumber(r.acceleration_step_time_s);
  j["max_tool_speed_mm_s"] = JsonNumber(r.max_tool_speed_mm_s);
  j["tool_speed_time_s"] = JsonNumber(r.tool_speed_time_s);
  j["max_tool_speed_ratio"] = JsonNumber(r.max_tool_speed_ratio);
  j["max_tool_acceleration_mm_s2"] = JsonNumber(r.max_tool_acceleration_mm_s2);
  j["tool_acceleration_time_s"] = JsonNumber(r.tool_acceleration_time_s);
  j["max_tool_acceleration_ratio"] = JsonNumber(r.max_tool_acceleration_ratio);
  j["simulated"] = r.simulated;
  if (r.simulated) {
    j["simulation"] = {{"ok", r.simulation_ok},
                       {"message", r.simulation_message},
                       {"rate_hz", o.simulation_rate_hz},
                       {"controller", recipes::ToString(o.controller)},
                       {"natural_frequency_rad_s", o.natural_frequency_rad_s},
                       {"mass_scale", o.mass_scale},
                       {"max_cartesian_deviation_mm", JsonNumber(r.sim_max_cartesian_deviation_mm)},
                       {"max_tracking_error_mm", JsonNumber(r.sim_max_tracking_error_mm)},
                       {"max_joint_error_rad", JsonNumber(r.sim_max_joint_error_rad)},
                       {"max_torque_ratio", JsonNumber(r.sim_max_torque_ratio)},
                       {"torque_ratio_joint", r.sim_torque_ratio_joint + 1}};
  }
  j["time_s"] = run.execution_time_s;
  return j;
}

std::string SummaryJson(const PlanRun& run) {
  const PlanSetup& s = *run.setup;
  json j;
  j["status"] = run.status;
  j["message"] = run.message;
  j["config"] = s.config_file;
  j["model"] = {{"name", s.model->name()}, {"spec", s.model_spec}, {"dof", s.model->dof()}};
  j["path"] = {{"type", s.path_type},
               {"description", s.path->Describe()},
               {"length_mm", s.path->length()},
               {"closed", s.path->closed()}};
  j["orientation"] = s.orientation_type;
  j["q0"] = List(s.q0);
  if (s.qf) j["qf"] = List(*s.qf);
  j["qmax"] = LimitList(s.qmax);
  j["solver"] = s.pp.solver;
  j["sparsity"] = ToString(s.pp.sparsity);
  j["paper_case"] = s.paper_case;
  j["pp"] = PpJson(s, run.pp);
  j["tp"] = TpJson(s, run.tp);
  if (!run.tp && !run.tp_skipped.empty()) j["tp"]["message"] = run.tp_skipped;
  j["execution"] = ExecutionJson(run);
  j["timing"] = {{"pp_s", run.pp.total_time_s},
                 {"tp_s", run.tp ? run.tp->total_time_s : 0.0},
                 {"execution_s", run.execution_time_s},
                 {"total_s", run.total_time_s}};
  j["total_time_s"] = run.total_time_s;
  if (run.tp && run.tp_other) {
    const auto& a = *run.tp;
    const auto& b = *run.tp_other;
    auto brief = [](const recipes::TrajectoryPlanningResult& r) {
      return nlohmann::json{{"formulation", recipes::ToString(r.formulation)},
                            {"status", r.status},
                            {"duration_s", JsonNumber(r.duration_s)},
                            {"objective", JsonNumber(r.objective)},
                            {"iterations", r.iterations},
                            {"solves", r.solves},
                            {"max_limit_ratio", JsonNumber(r.max_limit_ratio)},
                            {"solve_time_s", r.solve_time_s},
                            {"total_time_s", r.total_time_s}};
    };
    // "reduced": the path-parameterized one of the two (convex or reduced), against the full.
    const auto& reduced = a.formulation != recipes::TpFormulation::kFull ? a : b;
    const auto& full = a.formulation != recipes::TpFormulation::kFull ? b : a;
    j["tp_comparison"] = {
        {"plan", brief(a)},
        {"other", brief(b)},
        {"duration_rel_difference",
         JsonNumber(reduced.duration_s > 0
                        ? std::abs(full.duration_s - reduced.duration_s) / reduced.duration_s
                        : 0.0)},
        {"reduced_speedup",
         JsonNumber(reduced.total_time_s > 0 ? full.total_time_s / reduced.total_time_s : 0.0)}};
  }
  if (run.baseline) {
    const recipes::BaselineResult& b = *run.baseline;
    nlohmann::json its = nlohmann::json::array();
    for (const auto& it : b.iterations) {
      its.push_back({{"nodes", it.nodes},
                     {"tp_status", it.tp_status},
                     {"duration_s", it.duration_s},
                     {"tp_time_s", it.tp_time_s},
                     {"max_joint_error_rad", it.max_joint_error_rad},
                     {"max_cartesian_error_mm", it.max_cartesian_error_mm}});
    }
    const double sotp_s = run.pp.total_time_s + (run.tp ? run.tp->total_time_s : 0.0);
    j["baseline"] = {{"converged", b.converged},
                     {"message", b.message},
                     {"total_time_s", b.total_time_s},
                     {"nodes", b.nodes},
                     {"duration_s", b.duration_s},
                     {"iterations", its},
                     {"sotp_pp_plus_tp_s", sotp_s},
                     {"speedup", sotp_s > 0 ? b.total_time_s / sotp_s : 0.0},
                     {"uniform",
                      {{"nodes", b.uniform.nodes},
                       {"tp_status", b.uniform.tp_status},
                       {"duration_s", b.uniform.duration_s},
                       {"time_s", b.uniform_time_s},
                       {"max_joint_error_rad", b.uniform.max_joint_error_rad},
                       {"max_cartesian_error_mm", b.uniform.max_cartesian_error_mm}}}};
  }
  return j.dump(2) + "\n";
}

}  // namespace

std::string FormatRefinementTable(const PlanSetup& setup, const recipes::PathPlanningResult& pp) {
  std::ostringstream os;
  char line[200];
  os << "Mesh refinement (the paper's Table 1" << (setup.paper_case ? ", paper's values right" : "")
     << "):\n";
  std::snprintf(line, sizeof(line), "  %4s %6s %20s %20s", "iter", "nodes", "max joint err [rad]",
                "max Cart. err [mm]");
  os << line;
  if (setup.paper_case) {
    std::snprintf(line, sizeof(line), "   | %11s %20s", "paper nodes", "max joint err [rad]");
    os << line;
  }
  os << "\n";
  const size_t paper_rows = setup.paper_case ? std::size(kPaperTable1) : 0;
  for (size_t i = 0; i < std::max(pp.iterations.size(), paper_rows); ++i) {
    if (i < pp.iterations.size()) {
      const auto& it = pp.iterations[i];
      std::snprintf(line, sizeof(line), "  %4d %6d %20.3e %20.3e", it.iteration, it.nodes,
                    it.max_joint_error_rad, it.max_cartesian_error_mm);
    } else {
      std::snprintf(line, sizeof(line), "  %4s %6s %20s %20s", "", "", "", "");
    }
    os << line;
    if (i < paper_rows) {
      std::snprintf(line, sizeof(line), "   | %11d %20.3e", kPaperTable1[i].nodes,
                    kPaperTable1[i].max_joint_error_rad);
      os << line;
    }
    os << "\n";
  }
  std::snprintf(line, sizeof(line), "  tolerances: %.3g rad, %.3g mm; %s with %zu key nodes",
                setup.pp.tol_joint_rad, setup.pp.tol_cartesian_mm,
                pp.converged ? "converged" : "NOT converged", pp.key_s.size());
  os << line;
  if (setup.paper_case) os << " (paper: " << kPaperKeyNodes << ")";
  os << "\n";
  return os.str();
}

std::string FormatTimingTable(const PlanRun& run) {
  std::ostringstream os;
  char line[160];
  std::snprintf(line, sizeof(line), "Timing: %-12s %10s %14s\n", "stage", "wall [s]",
                "NLP solve [s]");
  os << line;
  auto row = [&](const char* name, double wall, double solve) {
    if (solve >= 0) {
      std::snprintf(line, sizeof(line), "        %-12s %10.3f %14.3f\n", name, wall, solve);
    } else {
      std::snprintf(line, sizeof(line), "        %-12s %10.3f %14s\n", name, wall, "");
    }
    os << line;
  };
  row("PP", run.pp.total_time_s, run.pp.solve_time_s);
  if (run.tp) {
    row("TP", run.tp->total_time_s, run.tp->solve_time_s);
  } else {
    row("TP", 0.0, -1);
  }
  row("execution", run.execution_time_s, -1);
  row("total", run.total_time_s, -1);
  if (run.tp_other) {
    const std::string name = "TP " + recipes::ToString(run.tp_other->formulation);
    row(name.c_str(), run.tp_other->total_time_s, run.tp_other->solve_time_s);
  }
  if (run.baseline) row("baseline (a)", run.baseline->total_time_s, -1);
  return os.str();
}

std::string PlanSummaryJson(const PlanRun& run) { return SummaryJson(run); }

std::vector<std::string> WritePlanOutputs(const OutputDir& out, const PlanRun& run) {
  const PlanSetup& s = *run.setup;
  const int n = s.model->dof();
  // A stage that did not run this time must not leave an earlier run's file behind.
  for (const char* name : {"trajectory.csv", "servo.csv", "simulation.csv"}) {
    std::error_code ec;
    std::filesystem::remove(out.File(name), ec);
  }
  std::vector<std::string> written;
  auto write = [&](const std::string& name, const std::string& content) {
    out.Write(name, content);
    written.push_back(name);
  };
  write("path.csv", PathCsv(*s.path));
  write("pp_iterations.csv", PpIterationsCsv(run.pp));
  write("pp_error_per_interval.csv", PpErrorPerIntervalCsv(run.pp));
  write("key_nodes.csv", KeyNodesCsv(run.pp, n));
  if (run.tp) write("trajectory.csv", TrajectoryCsv(run.tp->trajectory, n));
  if (run.execution) {
    write("servo.csv", ServoCsv(*s.model, *run.execution));
    if (run.execution->simulated && run.execution->sim_t.size() > 0) {
      write("simulation.csv", SimulationCsv(*run.execution, n));
    }
  }
  write("summary.json", SummaryJson(run));
  return written;
}

}  // namespace sotp::cli
