// `sotp plan` as a user runs it: the built binary in a child process. Checked: the paper's circle
// runs and writes every output file with the documented columns and summary keys; --set
// overrides; bad input exits 2 with a message naming the key and writes nothing; a solver
// failure (infeasible torque limits) exits 1 with a summary that says why.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include "cli_runner.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using sotp::testing::ReadFile;
using sotp::testing::RunResult;
using sotp::testing::RunSotp;

std::string FirstLine(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string Example(const std::string& name) {
  return (fs::path(SOTP_SOURCE_DIR) / "examples" / name).string();
}

// The circle of the paper without the simulation, the smallest complete run.
const char* kCircle = R"(model: rocr6
path: {type: circle, center: [250, 350, 300], radius: 100, start: [350, 350, 300]}
q0: [-2.61, 0.47, 0.96, 0.14, -1.57, -2.61]
qmax: [3.12, 2.55, 2.55, 3.12, 3.12, 3.12]
pp: {intervals: 19, tol_joint_rad: 1.0e-3, tol_cartesian_mm: 2.0e-3}
)";

class PlanCli : public sotp::testing::CliTest {
 protected:
  // Exit 2, the message contains `needle`, and no output directory was created.
  void ExpectBadInput(const std::string& config, const std::string& needle,
                      std::vector<std::string> extra = {}) {
    std::vector<std::string> a = {"plan", WriteConfig(config), "--out", Out(), "--no-plots"};
    a.insert(a.end(), extra.begin(), extra.end());
    const RunResult r = RunSotp(a);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(needle), std::string::npos) << "expected '" << needle << "' in:\n"
                                                        << r.output;
    EXPECT_FALSE(fs::exists(Out())) << "bad input must not write anything";
  }
  // summary.json of the 98 mm example line planned with tp.formulation `formulation` and the
  // `--set` overrides `sets` (no simulation), into a fresh --out.
  nlohmann::json PlanLine(const std::string& formulation, std::vector<std::string> sets) {
    return PlanExample("rocr6_line.yaml", formulation, std::move(sets));
  }
  // `example` with `formulation` and the `sets`, without simulation: its summary.json.
  nlohmann::json PlanExample(const std::string& example, const std::string& formulation,
                             std::vector<std::string> sets) {
    fs::remove_all(Out());
    std::vector<std::string> a = {"plan",
                                  Example(example),
                                  "--out",
                                  Out(),
                                  "--no-plots",
                                  "--set",
                                  "execution.simulate=false",
                                  "--set",
                                  "tp.formulation=" + formulation};
    for (const std::string& kv : sets) {
      a.push_back("--set");
      a.push_back(kv);
    }
    const RunResult r = RunSotp(a);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return Summary();
  }
};

TEST_F(PlanCli, PaperCircleWritesEveryFile) {
  const RunResult r = RunSotp({"plan", Example("rocr6_circle.yaml"), "--out", Out(), "--no-plots",
                               "--set", "tp.formulation=reduced"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("paper nodes"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Timing"), std::string::npos) << r.output;
  const fs::path out = Out();
  EXPECT_EQ(FirstLine(out / "key_nodes.csv"), "s,q1,q2,q3,q4,q5,q6");
  EXPECT_EQ(FirstLine(out / "trajectory.csv"),
            "t,s,q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,tau1,tau2,tau3,tau4,tau5,tau6");
  const std::string servo = FirstLine(out / "servo.csv");
  for (const char* col : {"t,q1,", ",qd6,", ",deviation_mm,", ",x_mm,y_mm,z_mm"}) {
    EXPECT_NE(servo.find(col), std::string::npos) << servo;
  }
  EXPECT_EQ(FirstLine(out / "path.csv"), "s,x,y,z");
  EXPECT_EQ(FirstLine(out / "pp_iterations.csv")
                .rfind("iteration,nodes,max_joint_error_rad,max_cartesian_error_mm", 0),
            0u);
  EXPECT_EQ(FirstLine(out / "pp_error_per_interval.csv")
                .rfind("iteration,interval,s_start,s_end,joint_error", 0),
            0u);

  const auto j = Summary();
  EXPECT_EQ(j["status"], "ok");
  ASSERT_TRUE(j["pp"]["iterations"].is_array());
  ASSERT_GE(j["pp"]["iterations"].size(), 2u);
  double previous = 1e300;
  for (const auto& it : j["pp"]["iterations"]) {
    for (const char* k : {"nodes", "max_joint_error_rad", "max_cartesian_error_mm"}) {
      EXPECT_TRUE(it.contains(k)) << k;
    }
    const double e = it["max_joint_error_rad"];
    EXPECT_LT(e, previous) << "the joint error must fall at every iteration";
    previous = e;
  }
  EXPECT_EQ(j["pp"]["iterations"][0]["nodes"], 20);
  EXPECT_TRUE(j["pp"]["converged"]);
  EXPECT_LE(previous, 1e-3);
  EXPECT_EQ(j["pp"]["key_nodes"], j["pp"]["iterations"].back()["nodes"]);
  EXPECT_EQ(j["pp"]["paper_key_nodes"], 82);
  for (const char* k : {"solve_time_s", "total_time_s"}) EXPECT_TRUE(j["pp"][k].is_number()) << k;
  EXPECT_EQ(j["tp"]["formulation"], "reduced");
  EXPECT_EQ(j["tp"]["status"], "solved");
  for (const char* k :
       {"duration_s", "objective", "energy", "cruise_speed_mm_s", "solve_time_s", "total_time_s"}) {
    EXPECT_TRUE(j["tp"][k].is_number()) << k;
  }
  EXPECT_GT(j["tp"]["duration_s"].get<double>(), 0.0);
  for (const char* k : {"torque", "velocity", "acceleration"}) {
    EXPECT_EQ(j["tp"]["limits"][k].size(), 6u) << k;
  }
  const auto& e = j["execution"];
  for (const char* k : {"max_cartesian_deviation_mm", "max_torque_ratio", "max_velocity_ratio",
                        "max_acceleration_ratio"}) {
    EXPECT_TRUE(e[k].is_number()) << k;
  }
  EXPECT_LE(e["max_cartesian_deviation_mm"].get<double>(), 0.02);
  EXPECT_LE(e["max_torque_ratio"].get<double>(), 1 + 1e-6);
  EXPECT_LE(e["max_velocity_ratio"].get<double>(), 1 + 1e-6);
  EXPECT_LE(e["max_mean_acceleration_ratio"].get<double>(), 1 + 1e-6);
  EXPECT_TRUE(e["acceleration_within_limit"]);
  const auto& lc = j["tp"]["limit_check"];
  EXPECT_TRUE(lc["within_limits"]) << lc.dump();
  EXPECT_GE(lc["solves"].get<int>(), 1);
  EXPECT_LE(lc["max_ratio"].get<double>(), 1 + 1e-6);
  EXPECT_DOUBLE_EQ(lc["check_period_s"].get<double>(), 0.001);
  EXPECT_TRUE(e["simulated"]);
  EXPECT_TRUE(e["simulation"]["max_tracking_error_mm"].is_number());
  EXPECT_TRUE(j["total_time_s"].is_number());
  EXPECT_FALSE(j.contains("baseline"));
}

TEST_F(PlanCli, UnknownTopLevelKey) {
  ExpectBadInput(std::string(kCircle) + "colour: red\n", "unknown key 'colour'");
}

TEST_F(PlanCli, UnknownNestedKey) {
  ExpectBadInput(std::string(kCircle) + "tp: {intervalz_per_phase: 3}\n",
                 "unknown key 'tp.intervalz_per_phase'");
}

TEST_F(PlanCli, UnknownPathKey) {
  ExpectBadInput(
      "model: rocr6\npath: {type: circle, center: [250, 350, 300], radius: 100, colour: 1}\n",
      "colour");
}

TEST_F(PlanCli, MalformedYaml) { ExpectBadInput("model: rocr6\npath: [1, 2\n", "malformed YAML"); }

TEST_F(PlanCli, WrongQ0Length) {
  ExpectBadInput(std::string(kCircle) + "qf: [0, 0, 0]\n", "qf");
  ExpectBadInput("model: rocr6\npath: {type: circle, center: [250, 350, 300], radius: 100}\n"
                 "q0: [-2.61, 0.47, 0.96, 0.14, -1.57]\n",
                 "q0: expected a list of 6");
}

TEST_F(PlanCli, UnknownModel) {
  ExpectBadInput("model: no-such-robot\npath: {type: line, start: [0, 0, 0], end: [1, 0, 0]}\n",
                 "no-such-robot");
}

TEST_F(PlanCli, UnreachablePathNamesS) {
  // A 2 m circle through the start point: the arm cannot reach most of it.
  ExpectBadInput(
      "model: rocr6\npath: {type: circle, center: [-1650, 350, 300], start: [350, 350, 300]}\n",
      "s = ");
}

TEST_F(PlanCli, StartOffTheBigCircle) {
  // Radius 2000 mm around the paper's centre: q0's tool point is 1.9 m off the path start.
  ExpectBadInput("model: rocr6\npath: {type: circle, center: [250, 350, 300], radius: 2000}\n",
                 "from the path at s = 0");
}

TEST_F(PlanCli, PathLeavingQmaxNamesJoint) {
  ExpectBadInput(kCircle, "joint 6", {"--set", "qmax=[3.12, 2.55, 2.55, 3.12, 3.12, 2.0]"});
}

TEST_F(PlanCli, BadValuesNameTheKey) {
  ExpectBadInput(kCircle, "tp.formulation", {"--set", "tp.formulation=fast"});
  ExpectBadInput(kCircle, "tp.grid_per_phase", {"--set", "tp.grid_per_phase=0"});
  ExpectBadInput(kCircle, "tp.limit_points_between", {"--set", "tp.limit_points_between=1"});
  ExpectBadInput(kCircle, "tp.limits.torque", {"--set", "tp.limits.torque=[1, 2]"});
  ExpectBadInput(kCircle, "pp.guess", {"--set", "pp.guess=random"});
  ExpectBadInput(kCircle, "qmax[0]", {"--set", "qmax=-1"});
  ExpectBadInput(kCircle, "solver.name", {"--set", "solver.name=cplex"});
  ExpectBadInput(kCircle, "pp: expected a map", {"--set", "pp=3"});
  ExpectBadInput(kCircle, "path.radius", {"--set", "path.radius=0"});
}

// `compare_formulations: on` solves TP again with the other formulation and reports both; on a
// short line they agree on the duration within the issue's 0.5 %.
TEST_F(PlanCli, CompareFormulationsReportsBoth) {
  const std::string line = R"(model: rocr6
path: {type: line, start: [350, 350, 300], end: [320, 365, 300]}
q0: [-2.61, 0.47, 0.96, 0.14, -1.57, -2.61]
pp: {intervals: 4}
execution: {simulate: false}
compare_formulations: on
)";
  const RunResult r = RunSotp({"plan", WriteConfig(line), "--out", Out(), "--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("comparison: full"), std::string::npos) << r.output;
  const auto j = Summary();
  ASSERT_TRUE(j.contains("tp_comparison")) << j.dump(2);
  const auto& c = j["tp_comparison"];
  EXPECT_EQ(c["plan"]["formulation"], "convex");
  EXPECT_EQ(c["other"]["formulation"], "full");
  for (const char* k : {"plan", "other"}) {
    const std::string status = c[k]["status"];
    EXPECT_TRUE(status == "solved" || status == "acceptable") << k << ": " << status;
    EXPECT_LE(c[k]["max_limit_ratio"].get<double>(), 1 + 1e-6) << k;
  }
  EXPECT_LE(c["duration_rel_difference"].get<double>(), 0.005);
  EXPECT_GT(c["reduced_speedup"].get<double>(), 1.0);
}

// When a limit-check re-solve fails, the previous plan (a solution of the problem as posed) is
// kept and the message says so.
// The full form's control limits hold on whole intervals from the first solve, so a re-solve
// here comes from a velocity limit (a state: its bounds are scaled) set low enough to bind; the
// re-solves start at mu = 1e-6 without their multipliers (warm_start_init_point no overrides
// the limit check's primal-dual warm start), which fails within 150 iterations on the second.
// (The limit is 0.38 rad/s: at 0.4 the re-solve converges in 21 iterations since the NLP holds
// only structural nonzeros, issue 15. With the full form's default full dual steps the re-solve
// converges as well, so the test keeps Ipopt's primal ones; and it keeps MUMPS's automatic
// ordering: with the reduced warm start's AMD default the first solve already fails here.)
TEST_F(PlanCli, FailedLimitCheckResolveKeepsThePreviousPlan) {
  const std::string line = R"(model: rocr6
path: {type: line, start: [350, 350, 300], end: [325, 362, 300]}
q0: [-2.61, 0.47, 0.96, 0.14, -1.57, -2.61]
pp: {intervals: 4}
tp: {formulation: full, limits: {velocity: [0.38, 0.38, 0.38, 0.38, 0.38, 0.38]}}
execution: {simulate: false}
solver: {name: ipopt, options: {max_iterations: 150, mu_init: 1.0e-6, bound_push: 1.0e-6,
                                bound_frac: 1.0e-6, warm_start_init_point: "no",
                                alpha_for_y: "primal", mumps_pivot_order: 7}}
)";
  const RunResult r = RunSotp({"plan", WriteConfig(line), "--out", Out(), "--no-plots"});
  EXPECT_NE(r.output.find("keeping the previous plan"), std::string::npos) << r.output;
  const auto j = Summary();
  EXPECT_TRUE(j["tp"]["solved"]) << j["tp"].dump(2);
  EXPECT_NE(j["tp"]["message"].get<std::string>().find("previous plan kept"), std::string::npos)
      << j["tp"]["message"];
  EXPECT_GE(j["tp"]["limit_check"]["solves"].get<int>(), 2);
}

// The plan is sampled on the controller's grid (execution.servo_period_s), so the servo samples
// are the plan's own and the mean acceleration per servo period stays within the limit.
TEST_F(PlanCli, TrajectoryIsSampledOnTheServoGrid) {
  const std::string line = R"(model: rocr6
path: {type: line, start: [350, 350, 300], end: [320, 365, 300]}
q0: [-2.61, 0.47, 0.96, 0.14, -1.57, -2.61]
pp: {intervals: 4}
execution: {simulate: false, servo_period_s: 0.002}
)";
  const RunResult r = RunSotp({"plan", WriteConfig(line), "--out", Out(), "--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(fs::path(Out()) / "trajectory.csv");
  std::string header, row0, row1;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  EXPECT_DOUBLE_EQ(std::stod(row1.substr(0, row1.find(','))), 0.002) << row1;
  const auto j = Summary();
  EXPECT_LE(j["execution"]["max_mean_acceleration_ratio"].get<double>(), 1 + 1e-6);
}

TEST_F(PlanCli, CompareFormulationsValueIsChecked) {
  ExpectBadInput(kCircle, "compare_formulations", {"--set", "compare_formulations=maybe"});
}

TEST_F(PlanCli, BaselineValueIsChecked) {
  ExpectBadInput(kCircle, "baseline", {"--set", "baseline=maybe"});
}

TEST_F(PlanCli, TorqueLimitBelowGravityNamesJointAndS) {
  // No time law can hold the arm with 0.001 N m: rejected before any TP solve, naming both.
  ExpectBadInput(kCircle,
                 "hold the arm against gravity at s = ", {"--set", "tp.limits.torque=0.001"});
  ExpectBadInput(kCircle, "joint 2", {"--set", "tp.limits.torque=0.001"});
}

// Issue 13: the Cartesian limits at the tool point and a fixed process speed (convex TP).
// tp.limits.tool_speed_mm_s: 200 holds on the TP's 1 ms check and at the servo samples; the
// execution check reports the new measures.
TEST_F(PlanCli, ToolSpeedLimitHolds) {
  const RunResult r =
      RunSotp({"plan", WriteConfig(kCircle), "--out", Out(), "--no-plots", "--set",
               "execution.simulate=false", "--set", "tp.limits.tool_speed_mm_s=200"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = Summary();
  EXPECT_EQ(j["tp"]["limits"]["tool_speed_mm_s"].get<double>(), 200.0);
  EXPECT_LE(j["tp"]["limit_check"]["max_ratio"].get<double>(), 1 + 1e-6);
  const auto& e = j["execution"];
  EXPECT_LE(e["max_tool_speed_ratio"].get<double>(), 1 + 1e-6);
  EXPECT_GE(e["max_tool_speed_ratio"].get<double>(), 1 - 1e-3);  // the limit binds
  EXPECT_NEAR(e["max_tool_speed_mm_s"].get<double>(),
              200.0 * e["max_tool_speed_ratio"].get<double>(), 1e-9);
  for (const char* k : {"max_jerk_rad_s3", "max_jerk_ratio", "max_acceleration_step_rad_s2",
                        "max_tool_acceleration_mm_s2", "max_tool_acceleration_ratio"}) {
    EXPECT_TRUE(e.contains(k)) << k;
  }
  EXPECT_NE(FirstLine(fs::path(Out()) / "servo.csv").find(",tool_speed_mm_s"), std::string::npos);
}

// sparsity: exact hands the solvers fewer nonzeros and gives the same plan.
TEST_F(PlanCli, ExactSparsityGivesTheSamePlan) {
  nlohmann::json s[2];
  for (int k = 0; k < 2; ++k) {
    const RunResult r = RunSotp({"plan", WriteConfig(kCircle), "--out", Out(), "--no-plots",
                                 "--set", "execution.simulate=false", "--set",
                                 std::string("sparsity=") + (k ? "exact" : "block")});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    s[k] = Summary();
  }
  EXPECT_EQ(s[0]["sparsity"], "block");
  EXPECT_EQ(s[1]["sparsity"], "exact");
  EXPECT_NEAR(s[1]["tp"]["duration_s"].get<double>(), s[0]["tp"]["duration_s"].get<double>(),
              1e-6 * s[0]["tp"]["duration_s"].get<double>());
  EXPECT_EQ(s[1]["tp"]["variables"], s[0]["tp"]["variables"]);
  EXPECT_LT(s[1]["tp"]["jacobian_nonzeros"].get<int>(), s[0]["tp"]["jacobian_nonzeros"].get<int>());
  EXPECT_LE(s[1]["tp"]["hessian_nonzeros"].get<int>(), s[0]["tp"]["hessian_nonzeros"].get<int>());
  const RunResult bad = RunSotp({"plan", WriteConfig(kCircle), "--out", Out() + "-bad",
                                 "--no-plots", "--set", "sparsity=sparse"});
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("sparsity: unknown value 'sparse'"), std::string::npos) << bad.output;
}

// tp.cruise_speed_mm_s: 100: the arc speed of the cruise phases is 100 mm/s (the trajectory's s
// advances 0.4 mm per 4 ms sample there), the ramps never exceed it.
TEST_F(PlanCli, FixedCruiseSpeedIsHeld) {
  const RunResult r = RunSotp({"plan", WriteConfig(kCircle), "--out", Out(), "--no-plots", "--set",
                               "execution.simulate=false", "--set", "tp.cruise_speed_mm_s=100"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = Summary();
  EXPECT_NEAR(j["tp"]["cruise_speed_mm_s"].get<double>(), 100.0, 1e-6 * 100.0);
  std::ifstream in(fs::path(Out()) / "trajectory.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::pair<double, double>> ts;
  while (std::getline(in, line)) {
    const double t = std::stod(line);
    const double s = std::stod(line.substr(line.find(',') + 1));
    ts.push_back({t, s});
  }
  const double L = 200 * M_PI;
  int cruise = 0;
  double top = 0.0;
  for (size_t k = 1; k < ts.size(); ++k) {
    const double dt = ts[k].first - ts[k - 1].first;
    if (!(dt > 1e-9)) continue;
    const double v = (ts[k].second - ts[k - 1].second) / dt;
    top = std::max(top, v);
    if (ts[k - 1].second > 0.15 * L && ts[k].second < 0.85 * L) {  // inside the cruise
      EXPECT_NEAR(v, 100.0, 1e-6 * 100.0) << "t = " << ts[k].first;
      ++cruise;
    }
  }
  EXPECT_GT(cruise, 1000);
  EXPECT_LE(top, 100.0 * (1 + 1e-6));
  EXPECT_NEAR(j["execution"]["max_tool_speed_mm_s"].get<double>(), 100.0, 1e-3 * 100.0);
}

// tp.limits.jerk: 500 on the paper's circle (issue 13's acceptance): the servo-period jerk within
// the limit (1 + 1e-3), the acceleration continuous (its largest step between servo periods
// within limit x period), the path within 0.02 mm, every other ratio within 1 + 1e-6.
TEST_F(PlanCli, JerkLimitedCircle) {
  const RunResult r = RunSotp({"plan", WriteConfig(kCircle), "--out", Out(), "--no-plots", "--set",
                               "execution.simulate=false", "--set", "tp.limits.jerk=500"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = Summary();
  const auto& e = j["execution"];
  EXPECT_LE(e["max_jerk_ratio"].get<double>(), 1 + 1e-3);
  EXPECT_GE(e["max_jerk_ratio"].get<double>(), 0.9);  // the limit shapes the plan
  EXPECT_LE(e["max_acceleration_step_rad_s2"].get<double>(), 500 * 0.004 * (1 + 1e-3));
  EXPECT_LE(e["max_cartesian_deviation_mm"].get<double>(), 0.02);
  for (const char* k : {"max_torque_ratio", "max_velocity_ratio", "max_mean_acceleration_ratio",
                        "max_position_ratio"}) {
    EXPECT_LE(e[k].get<double>(), 1 + 1e-6) << k;
  }
  EXPECT_LE(j["tp"]["limit_check"]["max_ratio"].get<double>(), 1 + 1e-6)
      << j["tp"]["limit_check"]["where"];
  EXPECT_EQ(j["tp"]["limits"]["jerk"][2].get<double>(), 500.0);
  EXPECT_EQ(j["status"], "ok");
}

// The C2 joint path a jerk limit plans along keeps the PP's path-error guarantee. On the 98 mm
// line with an orientation whose pitch kinks at s = 50 mm the PP's joint error is 7.11e-4 rad
// on its worst interval; with pp.tol_joint_rad = 7.25e-4 the PP meets it, the spline through its
// key nodes and midpoints does not (7.37e-4 rad, ratio 1.017), and TP adds knots there until
// the spline's own errors (the PP's definitions) are within both tolerances.
TEST_F(PlanCli, JerkLimitedPathKeepsThePathTolerances) {
  const std::string config = R"(model: rocr6
path: {type: line, start: [350, 350, 300], end: [260, 390, 300]}
orientation:
  type: slerp
  keyframes: [{s: 0, rpy: [3.14131, -0.00109, 1.5708]}, {s: 50, rpy: [3.14131, 0.2, 1.5708]},
              {s: 98.4, rpy: [3.14131, 0.2, 1.5708]}]
pp: {intervals: 10, tol_joint_rad: 7.25e-4, tol_cartesian_mm: 2.0e-3}
)";
  const RunResult r = RunSotp({"plan", WriteConfig(config), "--out", Out(), "--no-plots", "--set",
                               "execution.simulate=false", "--set", "tp.limits.jerk=500"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = Summary();
  ASSERT_TRUE(j["pp"]["converged"].get<bool>());
  const auto& jp = j["tp"]["jerk_path"];
  EXPECT_GT(jp["first_error_ratio"].get<double>(), 1.0) << "the case must need the refinement";
  EXPECT_GE(jp["refinements"].get<int>(), 1);
  EXPECT_GT(jp["pieces"].get<int>(), 2 * (j["pp"]["key_nodes"].get<int>() - 1));
  EXPECT_LE(jp["error_ratio"].get<double>(), 1.0);
  EXPECT_LE(jp["joint_error_rad"].get<double>(), 7.25e-4);
  EXPECT_LE(jp["cartesian_error_mm"].get<double>(), 2e-3);
  EXPECT_EQ(jp["tol_joint_rad"].get<double>(), 7.25e-4);
  // The executed motion (servo samples, against the path itself) within δ2 as well.
  EXPECT_LE(j["execution"]["max_cartesian_deviation_mm"].get<double>(), 2e-3);
  EXPECT_LE(j["execution"]["max_jerk_ratio"].get<double>(), 1 + 1e-3);
  EXPECT_EQ(j["status"], "ok");
}

// tp.cruise_speed_mm_s and tp.limits.tool_speed_mm_s in the reduced formulation (bounds on sd
// on the whole of every Hermite–Simpson interval) against the convex one on the 98 mm example
// line: the fixed speed held exactly on the cruise, the tool speed within its limit at every
// servo sample, the durations of the two forms within their discretization (measured 0.11 % and
// 0.54 % apart; the convex tool-speed plan cruises 0.2 % below the limit after its back-off).
TEST_F(PlanCli, ReducedHoldsTheToolSpeedAndTheFixedCruiseSpeed) {
  const auto reduced_cruise = PlanLine("reduced", {"tp.cruise_speed_mm_s=100"});
  const auto convex_cruise = PlanLine("convex", {"tp.cruise_speed_mm_s=100"});
  EXPECT_EQ(reduced_cruise["status"], "ok");
  EXPECT_NEAR(reduced_cruise["tp"]["cruise_speed_mm_s"].get<double>(), 100.0, 1e-9);
  // The tool speed is |p'| sd, |p'| = 1 within the PP's path-error slope.
  EXPECT_LE(reduced_cruise["execution"]["max_tool_speed_mm_s"].get<double>(), 100.0 * (1 + 2e-4));
  const double tr = reduced_cruise["tp"]["duration_s"].get<double>();
  const double tc = convex_cruise["tp"]["duration_s"].get<double>();
  EXPECT_NEAR(tr, tc, 5e-3 * tc);

  const auto reduced_tool = PlanLine("reduced", {"tp.limits.tool_speed_mm_s=150"});
  const auto convex_tool = PlanLine("convex", {"tp.limits.tool_speed_mm_s=150"});
  EXPECT_EQ(reduced_tool["status"], "ok");
  EXPECT_LE(reduced_tool["execution"]["max_tool_speed_ratio"].get<double>(), 1 + 1e-6);
  EXPECT_GE(reduced_tool["execution"]["max_tool_speed_ratio"].get<double>(), 0.99);  // binds
  const double vr = reduced_tool["tp"]["duration_s"].get<double>();
  const double vc = convex_tool["tp"]["duration_s"].get<double>();
  EXPECT_NEAR(vr, vc, 1e-2 * vc);
  EXPECT_GT(vr, 98.4 / 150.0);  // no faster than the whole line at the limit
}

// tp.limits.jerk in the reduced formulation (states s, sd, sdd, control sddd, on the C2 joint
// path) on the 98 mm example line, against the convex form: both within the jerk limit at
// every servo period (1 + 1e-3), the acceleration continuous, the durations within their
// discretizations of each other.
TEST_F(PlanCli, ReducedHoldsTheJerkLimit) {
  auto run = [&](const char* formulation, const char* extra) {
    return PlanLine(formulation, {"tp.limits.jerk=500", extra});
  };
  const auto reduced = run("reduced", "tp.speed_profile=constant");
  const auto convex = run("convex", "tp.speed_profile=constant");
  // With a tool-speed limit too: the arc-speed caps on the scaled jerk-form states.
  const auto capped = run("reduced", "tp.limits.tool_speed_mm_s=150");
  EXPECT_LE(capped["execution"]["max_tool_speed_ratio"].get<double>(), 1 + 1e-6);
  EXPECT_GE(capped["execution"]["max_tool_speed_ratio"].get<double>(), 0.99);  // binds
  for (const auto* j : {&reduced, &convex, &capped}) {
    const auto& e = (*j)["execution"];
    EXPECT_EQ((*j)["status"], "ok") << (*j)["tp"]["formulation"];
    EXPECT_LE(e["max_jerk_ratio"].get<double>(), 1 + 1e-3);
    EXPECT_GE(e["max_jerk_ratio"].get<double>(), 0.9);  // the limit shapes the plan
    EXPECT_LE(e["max_acceleration_step_rad_s2"].get<double>(), 500 * 0.004 * (1 + 1e-3));
    EXPECT_LE((*j)["tp"]["limit_check"]["max_ratio"].get<double>(), 1 + 1e-6);
  }
  EXPECT_EQ(reduced["tp"]["formulation"], "reduced");
  const double tr = reduced["tp"]["duration_s"].get<double>();
  const double tc = convex["tp"]["duration_s"].get<double>();
  std::cout << "line, jerk 500: reduced " << tr << " s, convex " << tc << " s\n";
  EXPECT_NEAR(tr, tc, 1e-2 * tc);
}

// The paper's formulation on the paper's example: the full form on the circle. With Ipopt's
// default (primal-scaled) dual steps its end game crawled to the 3000-iteration limit
// (`tp-failed`); with the full form's full dual steps it is acceptable in about 110 iterations.
// The duration is the convex plan's within 0.5 % (the two time-law families differ).
TEST_F(PlanCli, FullSolvesThePaperCircle) {
  const auto full = PlanExample("rocr6_circle.yaml", "full", {});
  EXPECT_EQ(full["status"], "ok");
  EXPECT_EQ(full["tp"]["limit_check"]["solves"].get<int>(), 1);
  EXPECT_LE(full["tp"]["iterations"].get<int>(), 500);
  EXPECT_LE(full["tp"]["limit_check"]["max_ratio"].get<double>(), 1 + 1e-6);
  const auto convex = PlanExample("rocr6_circle.yaml", "convex", {});
  const double tf = full["tp"]["duration_s"].get<double>();
  const double tc = convex["tp"]["duration_s"].get<double>();
  std::cout << "circle: full " << tf << " s in " << full["tp"]["iterations"]
            << " iterations, convex " << tc << " s\n";
  EXPECT_NEAR(tf, tc, 5e-3 * tc);
}

// The full formulation: a fixed process speed (sd fixed on the cruise, capped on the ramps) and
// the tool-speed limit as the path constraint |J_p(q) qd| <= limit with the limit check's
// re-solves, on the 98 mm example line: the fixed-speed durations of the full and reduced forms
// 0.26 % apart, the tool speed within its limit at every servo sample (the full plan 0.75 %
// slower than the reduced one, whose sd caps are conservative by |p'| - 1 only).
TEST_F(PlanCli, FullHoldsTheToolSpeedAndTheFixedCruiseSpeed) {
  const auto full_cruise = PlanLine("full", {"tp.cruise_speed_mm_s=100"});
  const auto reduced_cruise = PlanLine("reduced", {"tp.cruise_speed_mm_s=100"});
  EXPECT_EQ(full_cruise["status"], "ok");
  EXPECT_EQ(full_cruise["tp"]["formulation"], "full");
  EXPECT_NEAR(full_cruise["tp"]["cruise_speed_mm_s"].get<double>(), 100.0, 1e-9);
  const double tf = full_cruise["tp"]["duration_s"].get<double>();
  const double tr = reduced_cruise["tp"]["duration_s"].get<double>();
  EXPECT_NEAR(tf, tr, 5e-3 * tr);

  const auto full_tool = PlanLine("full", {"tp.limits.tool_speed_mm_s=150"});
  EXPECT_EQ(full_tool["status"], "ok");
  EXPECT_LE(full_tool["execution"]["max_tool_speed_ratio"].get<double>(), 1 + 1e-6);
  EXPECT_GE(full_tool["execution"]["max_tool_speed_ratio"].get<double>(), 0.99);  // binds
  EXPECT_LE(full_tool["tp"]["limit_check"]["max_ratio"].get<double>(), 1 + 1e-6)
      << full_tool["tp"]["limit_check"]["where"];
  EXPECT_GT(full_tool["tp"]["duration_s"].get<double>(), 98.4 / 150.0);
}

// tp.limits.tool_acceleration_mm_s2 in the reduced form (|p'(s) sdd + p''(s) sd^2| bounded at the
// collocation points, the limit check's rows between them): on the circle, where 1000 mm/s^2
// binds on the ramps and as the centripetal v^2 / r on the cruise, within the limit at every
// servo period and within 0.5 % of the convex plan's duration; on the line with a jerk limit too
// (the tool row then follows the jerk rows).
TEST_F(PlanCli, ReducedHoldsTheToolAcceleration) {
  const std::string limit = "tp.limits.tool_acceleration_mm_s2=1000";
  const auto reduced = PlanExample("rocr6_circle.yaml", "reduced", {limit});
  const auto convex = PlanExample("rocr6_circle.yaml", "convex", {limit});
  const auto jerk = PlanLine("reduced", {limit, "tp.limits.jerk=500"});
  for (const auto* j : {&reduced, &convex, &jerk}) {
    const auto& e = (*j)["execution"];
    EXPECT_EQ((*j)["status"], "ok");
    EXPECT_LE(e["max_tool_acceleration_ratio"].get<double>(), 1 + 1e-6);
    EXPECT_GE(e["max_tool_acceleration_ratio"].get<double>(), 0.99);  // the limit binds
  }
  EXPECT_LE(reduced["tp"]["limit_check"]["max_ratio"].get<double>(), 1 + 1e-6)
      << reduced["tp"]["limit_check"]["where"];
  EXPECT_LE(jerk["execution"]["max_jerk_ratio"].get<double>(), 1 + 1e-3);
  const double tr = reduced["tp"]["duration_s"].get<double>();
  const double tc = convex["tp"]["duration_s"].get<double>();
  std::cout << "circle, tool acceleration 1000 mm/s^2: reduced " << tr << " s, convex " << tc
            << " s\n";
  EXPECT_NEAR(tr, tc, 5e-3 * tc);
}

// The reduced form's limit check on the circle at a fixed 100 mm/s: the last interval, coming
// to rest, exceeds the qdd3 limit between its points by 2.9 %, and scaling its point bounds
// shrank that by only a third per round (1.0032 after 6 solves, `limits-violated`); the rows
// between the points that a persisting excess gets bring it within the limit.
TEST_F(PlanCli, ReducedLimitCheckCuresAPersistingExcess) {
  const RunResult r = RunSotp({"plan", Example("rocr6_circle.yaml"), "--out", Out(), "--no-plots",
                               "--set", "execution.simulate=false", "--set",
                               "tp.formulation=reduced", "--set", "tp.cruise_speed_mm_s=100"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = Summary();
  EXPECT_EQ(j["status"], "ok");
  EXPECT_LE(j["tp"]["limit_check"]["max_ratio"].get<double>(), 1 + 1e-6)
      << j["tp"]["limit_check"]["where"];
  EXPECT_LE(j["execution"]["max_mean_acceleration_ratio"].get<double>(), 1 + 1e-6);
  EXPECT_NE(r.output.find("persist and get rows between the points"), std::string::npos)
      << "the case must need the rows";
}

TEST_F(PlanCli, BadProcessLimitsNameTheKey) {
  ExpectBadInput(kCircle, "tp.limits.jerk[0]", {"--set", "tp.limits.jerk=-1"});
  ExpectBadInput(kCircle, "tp.limits.jerk[2]",
                 {"--set", "tp.limits.jerk=[500, 500, 0, 500, 500, 500]"});
  ExpectBadInput(kCircle, "tp.limits.tool_speed_mm_s", {"--set", "tp.limits.tool_speed_mm_s=0"});
  ExpectBadInput(kCircle, "tp.limits.tool_acceleration_mm_s2",
                 {"--set", "tp.limits.tool_acceleration_mm_s2=-5"});
  ExpectBadInput(kCircle, "tp.cruise_speed_mm_s", {"--set", "tp.cruise_speed_mm_s=-1"});
  // A tool-speed limit below the fixed cruise speed: refused before any solve.
  ExpectBadInput(kCircle, "tp.limits.tool_speed_mm_s",
                 {"--set", "tp.cruise_speed_mm_s=100", "--set", "tp.limits.tool_speed_mm_s=90"});
  // Above what the acceleration limit of joint 3 allows on the cruise (365 mm/s): names the
  // key, the joint and s.
  for (const char* needle : {"tp.cruise_speed_mm_s", "joint 3", "at s = "}) {
    ExpectBadInput(kCircle, needle, {"--set", "tp.cruise_speed_mm_s=400"});
  }
  // Allowed on the cruise but not reachable from rest within 3 mm ramps (one key-node interval).
  ExpectBadInput(kCircle, "cannot be reached from rest within the ramps",
                 {"--set", "tp.cruise_speed_mm_s=360", "--set", "tp.ramp_length_mm=3"});
  ExpectBadInput(kCircle, "tp.speed_profile: constant",
                 {"--set", "tp.cruise_speed_mm_s=100", "--set", "tp.speed_profile=free"});
  ExpectBadInput(kCircle, "convex and reduced only",
                 {"--set", "tp.limits.jerk=500", "--set", "tp.formulation=full"});
  // The comparison's formulation (full, against the default convex plan) cannot take a jerk
  // limit: refused before any solve, naming both keys.
  for (const char* needle : {"compare_formulations", "tp.limits.jerk"}) {
    ExpectBadInput(kCircle, needle,
                   {"--set", "tp.limits.jerk=500", "--set", "compare_formulations=on"});
  }
  // The reduced and full forms vet a fixed speed on the cruise as the convex form does.
  for (const char* formulation : {"tp.formulation=reduced", "tp.formulation=full"}) {
    for (const char* needle : {"tp.cruise_speed_mm_s", "joint 3", "at s = "}) {
      ExpectBadInput(kCircle, needle, {"--set", "tp.cruise_speed_mm_s=400", "--set", formulation});
    }
  }
  // The tool acceleration with a fixed speed beyond it on the circle's cruise (the centripetal
  // v^2 / r = 100 mm/s^2 at 100 mm/s): refused before the solve, as in the convex form.
  for (const char* needle : {"tp.cruise_speed_mm_s", "tp.limits.tool_acceleration_mm_s2"}) {
    ExpectBadInput(kCircle, needle,
                   {"--set", "tp.cruise_speed_mm_s=100", "--set",
                    "tp.limits.tool_acceleration_mm_s2=50", "--set", "tp.formulation=reduced"});
  }
  // The full form refuses the tool acceleration (its two constructions tried: docs/sotp.md).
  ExpectBadInput(
      kCircle, "convex and reduced only",
      {"--set", "tp.limits.tool_acceleration_mm_s2=1000", "--set", "tp.formulation=full"});
}

// One Ipopt iteration is too few for the PP's first solve (it needs 2 from the IK guess).
TEST_F(PlanCli, SolverFailureWritesSummaryAndExitsOne) {
  const RunResult r =
      RunSotp({"plan", WriteConfig(kCircle), "--out", Out(), "--no-plots", "--set",
               "execution.simulate=false", "--set", "solver.options.max_iterations=1"});
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const auto j = Summary();
  EXPECT_EQ(j["status"], "pp-failed");
  EXPECT_NE(j["message"].get<std::string>().find("worst constraint"), std::string::npos)
      << j["message"];
}

}  // namespace

namespace {

// Hardening (issue 14): a YAML alias to its own anchor used to overflow the stack in the key
// checker (SIGSEGV); a key given twice kept the first value silently. Both are exit 2 now.
TEST_F(PlanCli, SelfReferencingAliasesAndDuplicateKeysAreInputErrors) {
  const std::string circle = kCircle;
  std::string pp_alias = circle;
  pp_alias.replace(pp_alias.find("pp: {"), 5, "pp: &p {foo: *p, ");
  ExpectBadInput(pp_alias, "key 'pp.foo' refers to a map that encloses it");
  std::string path_alias = circle;
  path_alias.replace(path_alias.find("path: {"), 7, "path: &a {again: *a, ");
  ExpectBadInput(path_alias, "key 'path.again' refers to a map that encloses it");
  ExpectBadInput(circle + "model: rocr6\n", "duplicate key 'model'");
  ExpectBadInput(circle + "tp: {objective: time-energy, objective: time}\n",
                 "duplicate key 'tp.objective'");
  // A negative ramp length used to be taken as the default.
  ExpectBadInput(circle, "tp.ramp_length_mm: must be >= 0", {"--set", "tp.ramp_length_mm=-5"});
}

}  // namespace
