// Acceptance tests of issue 5 (the SOTP recipe): path planning with mesh refinement on the paper's
// ROCR6 circle, trajectory planning along it (limits, rest-to-rest, constant cruise speed, the
// execution check), the closed-form minimum time of a one-joint straight path, full vs reduced TP,
// bad input, and a smoke test of the baselines. Tolerances are the issue's; any deviation is
// stated where it is made.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "sotp/core/errors.h"
#include "sotp/models/builtin_models.h"
#include "sotp/models/kinematics.h"
#include "sotp/models/registry.h"
#include "sotp/models/robot_model.h"
#include "sotp/recipes/baseline.h"
#include "sotp/recipes/execution.h"
#include "sotp/recipes/orientation.h"
#include "sotp/recipes/path.h"
#include "sotp/recipes/path_planning.h"
#include "sotp/recipes/trajectory.h"
#include "sotp/recipes/trajectory_planning.h"

namespace sotp::recipes {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRatioSlack = 1e-6;  // the "ratios <= 1 + 1e-6"

using ModelPtr = std::shared_ptr<const models::RobotModel>;
using PathPtr = std::shared_ptr<const Path>;

std::string Num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

ModelPtr Rocr6() {
  static const ModelPtr model = models::MakeModel("rocr6");
  return model;
}

// The constant orientation of the tool at q.
OrientationProfile OrientationAt(const models::RobotModel& model, const Eigen::VectorXd& q) {
  return OrientationProfile::Constant(models::tool_pose<double>(model, q).R);
}

// The PP settings: δ1 = 1e-3 rad, δ2 = 2e-3 mm, 19 initial intervals, Ipopt tolerances 1e-9
// (what `sotp plan` uses for PP).
PathPlanningOptions PaperPpOptions(int intervals = 19) {
  PathPlanningOptions o;
  o.initial_intervals = intervals;
  o.tol_joint_rad = 1e-3;
  o.tol_cartesian_mm = 2e-3;
  o.qmax = models::Rocr6Qmax();
  o.solver_options.tolerance = 1e-9;
  o.solver_options.constraint_tolerance = 1e-9;
  return o;
}

// The model's limits, with the position range narrowed to |q| <= qmax.
JointLimits ModelLimits(const models::RobotModel& model, const Eigen::VectorXd& qmax) {
  JointLimits l;
  l.position_lower = model.position_lower().cwiseMax(-qmax);
  l.position_upper = model.position_upper().cwiseMin(qmax);
  l.velocity = model.velocity_limit();
  l.acceleration = model.acceleration_limit();
  l.torque = model.torque_limit();
  return l;
}

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// --- The paper's circle, planned once and shared by the tests that need it. -------------------

struct CircleCase {
  PathPtr path;
  std::optional<OrientationProfile> orientation;
  Eigen::VectorXd q0;
  PathPlanningResult pp;
  double pp_wall_s = 0;
};

const CircleCase& Circle() {
  static const CircleCase cached = [] {
    CircleCase c;
    c.path = MakePaperCirclePath();
    c.q0 = models::Rocr6Q0();
    c.orientation = OrientationAt(*Rocr6(), c.q0);
    const auto t0 = std::chrono::steady_clock::now();
    c.pp = PlanPath(Rocr6(), c.path, c.orientation, c.q0, c.q0, PaperPpOptions(), &std::cout);
    c.pp_wall_s = Seconds(t0);
    return c;
  }();
  return cached;
}

struct CircleTp {
  TrajectoryPlanningResult tp;
  JointLimits limits;
};

const CircleTp& CircleReducedTp() {
  static const CircleTp cached = [] {
    const CircleCase& c = Circle();
    CircleTp r;
    r.limits = ModelLimits(*Rocr6(), models::Rocr6Qmax());
    TrajectoryPlanningOptions o;  // the example's settings: time-energy, w = 1, constant speed
    o.formulation = TpFormulation::kReduced;
    o.limits = r.limits;
    if (c.pp.solved) r.tp = PlanTrajectory(Rocr6(), c.path, c.orientation, c.pp, o, &std::cout);
    return r;
  }();
  return cached;
}

// --- 1. PP on the paper's circle. ----------------------------------------------------------

TEST(SotpRecipe, PathPlanningConvergesOnThePaperCircle) {
  const CircleCase& c = Circle();
  const PathPlanningResult& pp = c.pp;
  const double L = c.path->length();
  ASSERT_TRUE(pp.solved) << pp.message;
  EXPECT_TRUE(pp.converged) << pp.message;
  ASSERT_FALSE(pp.iterations.empty());
  const auto& last = pp.iterations.back();
  EXPECT_LE(last.max_joint_error_rad, 1e-3);
  EXPECT_LE(last.max_cartesian_error_mm, 2e-3);
  // The paper's Table 1 ends at 82 key nodes; ours is reported beside it.
  RecordProperty("key_nodes", static_cast<int>(pp.key_s.size()));
  RecordProperty("paper_key_nodes", 82);
  RecordProperty("iterations", static_cast<int>(pp.iterations.size()));
  RecordProperty("pp_wall_s", Num(c.pp_wall_s));
  std::cout << "PP circle: " << pp.iterations.size() << " iterations, " << pp.key_s.size()
            << " key nodes (paper: 82), " << c.pp_wall_s << " s\n";

  // Errors fall at every iteration (strictly).
  for (size_t k = 1; k < pp.iterations.size(); ++k) {
    EXPECT_LT(pp.iterations[k].max_joint_error_rad, pp.iterations[k - 1].max_joint_error_rad)
        << "iteration " << k;
    EXPECT_LT(pp.iterations[k].max_cartesian_error_mm, pp.iterations[k - 1].max_cartesian_error_mm)
        << "iteration " << k;
    EXPECT_GT(pp.iterations[k].nodes, pp.iterations[k - 1].nodes) << "iteration " << k;
  }
  // One error entry per interval, and the maxima are the maxima of those entries.
  for (size_t k = 0; k < pp.iterations.size(); ++k) {
    const auto& it = pp.iterations[k];
    ASSERT_EQ(static_cast<int>(it.s_nodes.size()), it.nodes) << "iteration " << k;
    EXPECT_EQ(it.joint_error.size(), it.s_nodes.size() - 1) << "iteration " << k;
    EXPECT_EQ(it.cartesian_error.size(), it.s_nodes.size() - 1) << "iteration " << k;
    if (!it.joint_error.empty()) {
      EXPECT_DOUBLE_EQ(*std::max_element(it.joint_error.begin(), it.joint_error.end()),
                       it.max_joint_error_rad);
      EXPECT_DOUBLE_EQ(*std::max_element(it.cartesian_error.begin(), it.cartesian_error.end()),
                       it.max_cartesian_error_mm);
    }
  }
  EXPECT_EQ(pp.iterations.front().nodes, 20);

  // Key nodes: s from 0 to L, increasing, on the path, inside qmax.
  const int K = static_cast<int>(pp.key_s.size());
  ASSERT_GE(K, 2);
  ASSERT_EQ(pp.key_q.rows(), K);
  ASSERT_EQ(pp.key_q.cols(), 6);
  EXPECT_EQ(K, last.nodes);
  EXPECT_DOUBLE_EQ(pp.key_s.front(), 0.0);
  EXPECT_NEAR(pp.key_s.back(), L, 1e-9 * L);
  const Eigen::VectorXd qmax = models::Rocr6Qmax();
  for (int k = 0; k < K; ++k) {
    if (k > 0) {
      EXPECT_GT(pp.key_s[k], pp.key_s[k - 1]) << "key node " << k;
    }
    const Eigen::VectorXd q = pp.key_q.row(k).transpose();
    const double off =
        (models::tool_position_mm(*Rocr6(), q) - c.path->position(pp.key_s[k])).norm();
    EXPECT_LE(off, 1e-6) << "key node " << k << " at s = " << pp.key_s[k];
    for (int i = 0; i < 6; ++i) {
      EXPECT_LE(std::abs(q[i]), qmax[i]) << "key node " << k << ", joint " << i + 1;
    }
  }
  // Closed path, qf = q0: the first and last key node are q0 (snapped onto the path).
  EXPECT_LE((pp.key_q.row(0).transpose() - c.q0).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LE((pp.key_q.row(K - 1) - pp.key_q.row(0)).cwiseAbs().maxCoeff(), 1e-9);
}

// --- 2. TP (reduced) along that PP result, and the execution check. ------------------------

TEST(SotpRecipe, ReducedTrajectoryRespectsLimitsAndExecutesWithinAccuracy) {
  const CircleCase& c = Circle();
  ASSERT_TRUE(c.pp.solved) << c.pp.message;
  const CircleTp& r = CircleReducedTp();
  const TrajectoryPlanningResult& tp = r.tp;
  const JointLimits& lim = r.limits;
  ASSERT_TRUE(tp.solved) << tp.status << ": " << tp.message;
  RecordProperty("duration_s", Num(tp.duration_s));
  RecordProperty("tp_solve_s", Num(tp.solve_time_s));
  RecordProperty("cruise_speed_mm_s", Num(tp.cruise_speed_mm_s));
  const PlannedTrajectory& tr = tp.trajectory;
  const int K = tr.samples(), n = 6;
  ASSERT_GE(K, 2);
  ASSERT_EQ(tr.q.rows(), K);
  ASSERT_EQ(tr.qd.rows(), K);
  ASSERT_EQ(tr.tau.rows(), K);
  ASSERT_EQ(tr.s.size(), K);
  EXPECT_NEAR(tp.duration_s, tr.t[K - 1] - tr.t[0], 1e-12);
  EXPECT_DOUBLE_EQ(tr.t[0], 0.0);

  // Every sample within the torque and velocity limits.
  double worst_tau = 0, worst_qd = 0;
  for (int k = 0; k < K; ++k) {
    for (int i = 0; i < n; ++i) {
      worst_tau = std::max(worst_tau, std::abs(tr.tau(k, i)) / lim.torque[i]);
      worst_qd = std::max(worst_qd, std::abs(tr.qd(k, i)) / lim.velocity[i]);
      EXPECT_LE(std::abs(tr.tau(k, i)), lim.torque[i] * (1 + kRatioSlack))
          << "sample " << k << " (t = " << tr.t[k] << "), joint " << i + 1;
      EXPECT_LE(std::abs(tr.qd(k, i)), lim.velocity[i] * (1 + kRatioSlack))
          << "sample " << k << " (t = " << tr.t[k] << "), joint " << i + 1;
    }
  }
  const Eigen::VectorXd qmax = models::Rocr6Qmax();
  for (int k = 0; k < K; ++k) {
    for (int i = 0; i < n; ++i) {
      EXPECT_LE(std::abs(tr.q(k, i)), qmax[i] * (1 + kRatioSlack))
          << "sample " << k << " (t = " << tr.t[k] << "), joint " << i + 1;
    }
  }
  RecordProperty("plan_torque_ratio", Num(worst_tau));
  RecordProperty("plan_velocity_ratio", Num(worst_qd));

  // Rest to rest (eq. 49).
  EXPECT_LE(tr.qd.row(0).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE(tr.qd.row(K - 1).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(tr.s[0], 0.0, 1e-9);
  EXPECT_NEAR(tr.s[K - 1], c.path->length(), 1e-6);

  // Constant arc speed on the cruise phases (eq. 53 with ramps), from s differences.
  ASSERT_EQ(static_cast<int>(tp.key_times.size()), static_cast<int>(c.pp.key_s.size()));
  ASSERT_EQ(tp.phases, static_cast<int>(c.pp.key_s.size()) - 1);
  ASSERT_GE(tp.ramp_phases_start, 1);
  ASSERT_GE(tp.ramp_phases_end, 1);
  ASSERT_LT(tp.ramp_phases_start + tp.ramp_phases_end, tp.phases) << "no cruise phase";
  const double t_a = tp.key_times[tp.ramp_phases_start];
  const double t_d = tp.key_times[tp.phases - tp.ramp_phases_end];
  ASSERT_GT(tp.cruise_speed_mm_s, 0);
  int cruise_pairs = 0;
  double worst_speed_dev = 0;
  for (int k = 0; k + 1 < K; ++k) {
    const double dt = tr.t[k + 1] - tr.t[k];
    // Pairs entirely inside the cruise window; very short steps (a phase's last sample close to
    // the previous one) are skipped because round-off in s dominates their quotient.
    if (tr.t[k] < t_a - 1e-12 || tr.t[k + 1] > t_d + 1e-12 || dt < 1e-4) continue;
    const double v = (tr.s[k + 1] - tr.s[k]) / dt;
    worst_speed_dev = std::max(worst_speed_dev, std::abs(v / tp.cruise_speed_mm_s - 1));
    ++cruise_pairs;
  }
  EXPECT_GT(cruise_pairs, 10);
  EXPECT_LE(worst_speed_dev, 1e-6) << "over " << cruise_pairs << " cruise sample pairs";
  RecordProperty("cruise_speed_rel_dev", Num(worst_speed_dev));

  // The execution check at the controller's 4 ms.
  ExecutionOptions eo;
  eo.servo_period_s = 0.004;
  eo.simulate = false;
  const ExecutionReport ex = CheckExecution(*Rocr6(), *c.path, tr, lim, eo);
  std::cout << "execution: " << ex.OneLine() << "\n";
  RecordProperty("servo_max_deviation_mm", Num(ex.max_cartesian_deviation_mm));
  RecordProperty("servo_torque_ratio", Num(ex.max_torque_ratio));
  RecordProperty("servo_velocity_ratio", Num(ex.max_velocity_ratio));
  EXPECT_LE(ex.max_cartesian_deviation_mm, 0.02);
  EXPECT_LE(ex.max_torque_ratio, 1 + kRatioSlack);
  EXPECT_LE(ex.max_velocity_ratio, 1 + kRatioSlack);
  EXPECT_GT(ex.servo_samples, static_cast<int>(tp.duration_s / 0.004));
  // The acceleration the drive delivers over each servo period (the model's 10 rad/s^2): the
  // TP's a-posteriori limit check tightens the intervals whose interpolant broke it (1.057x with
  // the limits at the collocation points only).
  RecordProperty("servo_mean_acceleration_ratio", Num(ex.max_mean_acceleration_ratio));
  RecordProperty("tp_solves", tp.solves);
  EXPECT_LE(ex.max_mean_acceleration_ratio, 1 + kRatioSlack);
  EXPECT_LE(tp.max_limit_ratio, 1 + kRatioSlack) << tp.max_limit_label;
  EXPECT_GT(tp.solves, 1) << "the circle needs the check (the first solve breaks the limit)";
  EXPECT_LT(tp.limit_scale_min, 1.0);
  EXPECT_GT(tp.limit_scale_min, 0.9);
}

// --- 3. Closed form, one prismatic joint. --------------------------------------------------

// One prismatic joint along the base x axis moving a 1 kg link; the tool at the joint's frame.
// Gravity is along -z, so it loads nothing: only velocity and acceleration limit the motion.
ModelPtr OneJointModel(double v_max, double a_max) {
  models::RobotModelSpec spec;
  spec.name = "slider";
  models::Joint j;
  j.name = "x";
  j.link_name = "carriage";
  j.type = models::JointType::kPrismatic;
  j.axis = Eigen::Vector3d::UnitX();
  j.limits.lower = -10.0;  // m, wide
  j.limits.upper = 10.0;
  j.limits.velocity = v_max;
  j.limits.acceleration = a_max;
  j.inertia.mass = 1.0;
  j.inertia.rotational = 1e-3 * Eigen::Matrix3d::Identity();
  spec.joints.push_back(j);
  return std::make_shared<const models::RobotModel>(std::move(spec));
}

// The one-joint model's TP limits: velocity and acceleration only, a wide position range.
JointLimits OneJointLimits(double v_max, double a_max) {
  JointLimits l;
  l.position_lower = Eigen::VectorXd::Constant(1, -10.0);
  l.position_upper = Eigen::VectorXd::Constant(1, 10.0);
  l.velocity = Eigen::VectorXd::Constant(1, v_max);
  l.acceleration = Eigen::VectorXd::Constant(1, a_max);
  l.torque = Eigen::VectorXd::Constant(1, kInf);
  return l;
}

// T* of REFERENCES.md: L/v + v/a if L >= v^2/a, else 2 sqrt(L/a).
double ClosedFormTime(double L, double v, double a) {
  return L >= v * v / a ? L / v + v / a : 2 * std::sqrt(L / a);
}

struct OneJointRun {
  bool pp_solved = false;
  std::string pp_message;
  TrajectoryPlanningResult tp;
  double T_star = 0;
  double wall_s = 0;
};

// The line of length L_mm (mm) the one-joint tool travels from q = 0 to q = L_mm / 1000 m.
PathPtr OneJointLine(const models::RobotModel& model, double L_mm) {
  const Eigen::Vector3d p0 = models::tool_position_mm(model, Eigen::VectorXd::Zero(1));
  const Eigen::Vector3d p1 =
      models::tool_position_mm(model, Eigen::VectorXd::Constant(1, L_mm / 1000.0));
  // The tool moves along +x, 1 mm per mm of joint travel.
  EXPECT_NEAR((p1 - p0).norm(), L_mm, 1e-9);
  EXPECT_NEAR((p1 - p0).normalized().dot(Eigen::Vector3d::UnitX()), 1.0, 1e-12);
  return MakeLinePath(p0, p1);
}

// The exact PP answer for the one-joint line, q(s) = s / 1000 on a uniform mesh of `intervals`,
// as the Hermite–Simpson interpolant PlanPath would return (see the note at
// OneJointPathPlanningSolves; the closed-form tests keep the exact PP answer so that they test
// the TP stage alone).
PathPlanningResult OneJointExactPp(double L_mm, int intervals) {
  PathPlanningResult pp;
  pp.solved = pp.converged = true;
  const int N = intervals;
  PhaseSolution& ps = pp.solution;
  ps.kind = TranscriptionKind::kHermiteSimpson;
  ps.t0 = 0.0;
  ps.tf = L_mm;
  ps.t = Eigen::VectorXd::LinSpaced(N + 1, 0.0, L_mm);
  ps.x = (ps.t / 1000.0).transpose();
  ps.u = ps.f = Eigen::MatrixXd::Constant(1, N + 1, 1e-3);
  ps.xm.resize(1, N);
  for (int k = 0; k < N; ++k) ps.xm(0, k) = 0.5 * (ps.x(0, k) + ps.x(0, k + 1));
  ps.um = ps.fm = Eigen::MatrixXd::Constant(1, N, 1e-3);
  pp.key_s.assign(ps.t.data(), ps.t.data() + N + 1);
  pp.key_q = ps.x.transpose();
  return pp;
}

// Minimum time along the one-joint line of length L_mm: only velocity and acceleration limits.
OneJointRun RunOneJoint(double L_mm, TpFormulation formulation, int intervals_per_phase,
                        bool warm_start_full = true) {
  const double v = 0.1, a = 0.5;
  const ModelPtr model = OneJointModel(v, a);
  const PathPtr path = OneJointLine(*model, L_mm);
  OneJointRun run;
  const auto t0 = std::chrono::steady_clock::now();
  const PathPlanningResult pp = OneJointExactPp(L_mm, 19);
  run.pp_solved = pp.solved;
  TrajectoryPlanningOptions o;
  o.formulation = formulation;
  o.objective = TpObjective::kTime;
  o.speed_profile = SpeedProfile::kFree;
  o.intervals_per_phase = intervals_per_phase;
  o.warm_start_full = warm_start_full;
  o.limits = OneJointLimits(v, a);
  run.tp = PlanTrajectory(model, path, std::nullopt, pp, o);
  run.wall_s = Seconds(t0);
  run.T_star = ClosedFormTime(L_mm / 1000.0, v, a);
  return run;
}

void ExpectClosedForm(const OneJointRun& run, const char* tag) {
  ASSERT_TRUE(run.pp_solved) << run.pp_message;
  ASSERT_TRUE(run.tp.solved) << run.tp.status << ": " << run.tp.message;
  const double rel = std::abs(run.tp.duration_s - run.T_star) / run.T_star;
  std::cout << tag << ": T = " << run.tp.duration_s << " s, T* = " << run.T_star
            << " s, rel. error " << rel << ", " << run.tp.phases << " phases, " << run.wall_s
            << " s wall\n";
  ::testing::Test::RecordProperty(std::string(tag) + "_T", Num(run.tp.duration_s));
  ::testing::Test::RecordProperty(std::string(tag) + "_T_star", Num(run.T_star));
  ::testing::Test::RecordProperty(std::string(tag) + "_rel_error", Num(rel));
  EXPECT_LE(rel, 0.005) << "T = " << run.tp.duration_s << " s vs T* = " << run.T_star << " s";
}

// Intervals per phase of the reduced form. Measured (19 phases, Release): relative error of T
// 1.4e-5 / 2.2e-6 / 1.0e-6 (10 mm) at N = 3 / 6 / 8. At 200 mm the acceleration switch at
// s = 10 mm falls inside phase 0; with the limits at the collocation points only T came out
// 6.1e-5 *below* T* (the interpolant broke the limit around the switch); with the a-posteriori
// limit check (tp.limit_rounds) the interval holding the switch is tightened and T is 4.7e-4
// above T*, as a plan that respects the limit everywhere must be.
constexpr int kOneJointIntervalsPerPhase = 6;
// The full form at the paper's N = 3 (N = 8: OneJointFullFormulationWithMoreIntervals).
constexpr int kOneJointFullIntervalsPerPhase = 3;

TEST(SotpRecipe, OneJointMinimumTimeMatchesClosedFormWhenCruising) {
  // L = 200 mm >= v^2/a = 20 mm: accelerate, cruise at v, decelerate; T* = 2.2 s.
  const OneJointRun run = RunOneJoint(200.0, TpFormulation::kReduced, kOneJointIntervalsPerPhase);
  ExpectClosedForm(run, "reduced_200mm");
}

TEST(SotpRecipe, OneJointMinimumTimeMatchesClosedFormWithoutCruise) {
  // L = 10 mm < v^2/a = 20 mm: bang-bang, T* = 2 sqrt(L/a) = 0.2828 s.
  const OneJointRun run = RunOneJoint(10.0, TpFormulation::kReduced, kOneJointIntervalsPerPhase);
  ExpectClosedForm(run, "reduced_10mm");
}

TEST(SotpRecipe, OneJointFullFormulationMatchesClosedForm) {
  // Measured: 1.0e-3 (200 mm, T above T*: the limit check tightens the interval holding the
  // acceleration switch) and 1.4e-5 (10 mm) relative error; 3.7e-4 and 1.5e-5 with the
  // whole-interval control limits. At commit 3d324ad the full form failed here with "too few
  // degrees of freedom" already at N = 3.
  const OneJointRun cruise =
      RunOneJoint(200.0, TpFormulation::kFull, kOneJointFullIntervalsPerPhase);
  ExpectClosedForm(cruise, "full_200mm");
  const OneJointRun bang = RunOneJoint(10.0, TpFormulation::kFull, kOneJointFullIntervalsPerPhase);
  ExpectClosedForm(bang, "full_10mm");
}

// The full form's control limits on the whole interval (trajectory_planning.cc,
// SolveWithLimitCheck): its q̈ interpolant is the quadratic through an interval's three points,
// and two linear rows per interval bound all of it. The 1 ms check (an independent sampling of
// the interpolants) is the reference: it must pass to 1 + 1e-6, and a plan that holds the limits
// everywhere cannot be faster than the closed form T* (slack 1e-6 for the solver's tolerances).
// Without the reduced warm start nothing predicts where the rows are needed: the first solve
// breaks the acceleration limit between points, the check catches it and the re-solve imposes
// the limit on those intervals. With it (the default) the rows are in the first solve.
void ExpectLimitsHoldEverywhere(const OneJointRun& run, const char* tag) {
  ExpectClosedForm(run, tag);
  EXPECT_LE(run.tp.max_limit_ratio, 1 + 1e-6) << tag << ": " << run.tp.max_limit_label;
  EXPECT_GE(run.tp.duration_s, run.T_star * (1 - 1e-6)) << tag;
}

TEST(SotpRecipe, FullFormulationPredictsTheWholeIntervalLimitsFromTheReducedPlan) {
  for (double L : {200.0, 10.0}) {
    const OneJointRun run =
        RunOneJoint(L, TpFormulation::kFull, kOneJointFullIntervalsPerPhase, true);
    ASSERT_TRUE(run.tp.solved) << run.tp.message;
    const std::string tag = "full_warm_" + std::to_string(static_cast<int>(L)) + "mm";
    // 10 mm: one solve. 200 mm: the cruise at the velocity limit (a state, not covered by the
    // whole-interval rows) bulges 3e-6 above it between points; one re-solve scales it.
    EXPECT_LE(run.tp.solves, L < 100 ? 1 : 2) << tag;
    ExpectLimitsHoldEverywhere(run, tag.c_str());
  }
}

// The full form at N = 8. Measured: 3.2e-4 (200 mm) and 2.1e-4 (10 mm) relative error with the
// limit check's scaled bounds; 9.1e-5 and 3.8e-3 with the whole-interval control limits (10 mm
// is bang-bang: all 152 interval limits are predicted, the rows are active together with the
// bounds on every flat interval, Ipopt crawls for 257 iterations and stops "acceptable" at
// 0.9989 x the limit; docs/sotp.md, "Speed: the full formulation"). It was disabled while the
// 10 mm case ended locally infeasible; the full form's "acceptable" stop on a stalled objective
// (trajectory_planning.cc) and the limit check's warm re-solves fixed that.
// With the full form's default full dual steps (alpha_for_y full): 9.2e-6 (10 mm, 22 s); the
// 200 mm case ends locally infeasible with them and passes through the retry with the primal
// steps (9.1e-5).
TEST(SotpRecipe, OneJointFullFormulationWithMoreIntervals) {
  const OneJointRun cruise = RunOneJoint(200.0, TpFormulation::kFull, 8);
  ExpectClosedForm(cruise, "full_200mm_N8");
  const OneJointRun bang = RunOneJoint(10.0, TpFormulation::kFull, 8);
  ExpectClosedForm(bang, "full_10mm_N8");
}

// PlanPath itself on the one-joint line (position only). It used to fail with "too few degrees
// of freedom": all 3 position rows at every collocation point for a 1-joint arm (the y and z
// rows are identically 0 = 0). Fixed by projecting the path constraint onto the tool's motion
// directions when the arm has fewer joints than constraint rows (projected_function.h).
TEST(SotpRecipe, OneJointPathPlanningSolves) {
  const ModelPtr model = OneJointModel(0.1, 0.5);
  const double L_mm = 200.0;
  const PathPtr path = OneJointLine(*model, L_mm);
  PathPlanningOptions po;
  po.qmax = Eigen::VectorXd::Constant(1, 10.0);
  po.solver_options.tolerance = 1e-9;
  po.solver_options.constraint_tolerance = 1e-9;
  const PathPlanningResult pp = PlanPath(model, path, std::nullopt, Eigen::VectorXd::Zero(1),
                                         Eigen::VectorXd::Constant(1, L_mm / 1000.0), po);
  ASSERT_TRUE(pp.solved) << pp.message;
  EXPECT_TRUE(pp.converged) << pp.message;
  for (size_t k = 0; k < pp.key_s.size(); ++k) {
    EXPECT_NEAR(pp.key_q(static_cast<int>(k), 0), pp.key_s[k] / 1000.0, 1e-9) << "key node " << k;
  }
}

// PP of the one-joint line from q = 0 to q = L / 1000 rad, solved to 1e-9.
PathPlanningResult OneJointPp(const ModelPtr& model, const PathPtr& path, double L_mm) {
  PathPlanningOptions po;
  po.qmax = Eigen::VectorXd::Constant(1, 10.0);
  po.solver_options.tolerance = 1e-9;
  po.solver_options.constraint_tolerance = 1e-9;
  return PlanPath(model, path, std::nullopt, Eigen::VectorXd::Zero(1),
                  Eigen::VectorXd::Constant(1, L_mm / 1000.0), po);
}

TEST(SotpRecipe, OneJointClosedFormThroughBothStages) {
  // The acceptance end to end: PlanPath, then minimum-time TP (reduced) with only
  // velocity and acceleration limits, against T* = L/v + v/a (L = 200 mm >= v^2/a).
  const double v = 0.1, a = 0.5, L_mm = 200.0;
  const ModelPtr model = OneJointModel(v, a);
  const PathPtr path = OneJointLine(*model, L_mm);
  const PathPlanningResult pp = OneJointPp(model, path, L_mm);
  ASSERT_TRUE(pp.solved) << pp.message;
  TrajectoryPlanningOptions o;
  o.objective = TpObjective::kTime;
  o.speed_profile = SpeedProfile::kFree;
  o.intervals_per_phase = kOneJointIntervalsPerPhase;
  o.limits = OneJointLimits(v, a);
  const TrajectoryPlanningResult tp = PlanTrajectory(model, path, std::nullopt, pp, o);
  ASSERT_TRUE(tp.solved) << tp.message;
  const double T_star = ClosedFormTime(L_mm / 1000.0, v, a);
  RecordProperty("T", Num(tp.duration_s));
  EXPECT_LE(std::abs(tp.duration_s - T_star) / T_star, 0.005)
      << "T = " << tp.duration_s << " s vs T* = " << T_star << " s, " << pp.key_s.size()
      << " key nodes";
}

// --- 4. Full vs reduced on a short ROCR6 line. ---------------------------------------------

struct LineCase {
  PathPtr path;
  std::optional<OrientationProfile> orientation;
  Eigen::VectorXd q0;
  PathPlanningResult pp;
  JointLimits limits;
};

// 60 mm from the circle's start (350, 350, 300) towards (300, 380, 300), orientation of q0 held,
// PP from 6 intervals.
const LineCase& Line() {
  static const LineCase cached = [] {
    LineCase c;
    const Eigen::Vector3d a(350, 350, 300), towards(300, 380, 300);
    c.path = MakeLinePath(a, a + 60.0 * (towards - a).normalized());
    c.q0 = models::Rocr6Q0();
    c.orientation = OrientationAt(*Rocr6(), c.q0);
    c.pp = PlanPath(Rocr6(), c.path, c.orientation, c.q0, std::nullopt, PaperPpOptions(6));
    c.limits = ModelLimits(*Rocr6(), models::Rocr6Qmax());
    return c;
  }();
  return cached;
}

TrajectoryPlanningOptions LineTpOptions(TpFormulation f) {
  TrajectoryPlanningOptions o;  // defaults: time-energy, w = 1, constant speed, N = 3
  o.formulation = f;
  o.limits = Line().limits;
  return o;
}

struct FullVsReduced {
  TrajectoryPlanningResult full, reduced;
  double rel_diff = 0;
};

const FullVsReduced& LineFullVsReduced() {
  static const FullVsReduced cached = [] {
    const LineCase& c = Line();
    FullVsReduced r;
    if (!c.pp.solved) return r;
    r.reduced = PlanTrajectory(Rocr6(), c.path, c.orientation, c.pp,
                               LineTpOptions(TpFormulation::kReduced), &std::cout);
    r.full = PlanTrajectory(Rocr6(), c.path, c.orientation, c.pp,
                            LineTpOptions(TpFormulation::kFull), &std::cout);
    r.rel_diff = std::abs(r.full.duration_s - r.reduced.duration_s) / r.reduced.duration_s;
    std::cout << "line 60 mm, " << c.pp.key_s.size() << " key nodes: full " << r.full.duration_s
              << " s (solve " << r.full.solve_time_s << " s, " << r.full.status << "), reduced "
              << r.reduced.duration_s << " s (solve " << r.reduced.solve_time_s << " s, "
              << r.reduced.status << "), rel. difference " << r.rel_diff << "; TP wall full "
              << r.full.total_time_s << " s, reduced " << r.reduced.total_time_s << " s\n";
    return r;
  }();
  return cached;
}

void RecordFullVsReduced(const FullVsReduced& r) {
  ::testing::Test::RecordProperty("key_nodes", static_cast<int>(Line().pp.key_s.size()));
  ::testing::Test::RecordProperty("full_duration_s", Num(r.full.duration_s));
  ::testing::Test::RecordProperty("reduced_duration_s", Num(r.reduced.duration_s));
  ::testing::Test::RecordProperty("full_solve_s", Num(r.full.solve_time_s));
  ::testing::Test::RecordProperty("reduced_solve_s", Num(r.reduced.solve_time_s));
  ::testing::Test::RecordProperty("full_total_s", Num(r.full.total_time_s));
  ::testing::Test::RecordProperty("reduced_total_s", Num(r.reduced.total_time_s));
  ::testing::Test::RecordProperty("rel_difference", Num(r.rel_diff));
}

TEST(SotpRecipe, FullAndReducedAgreeWithin2PercentAndReducedIsSmaller) {
  ASSERT_TRUE(Line().pp.converged) << Line().pp.message;
  const FullVsReduced& r = LineFullVsReduced();
  RecordFullVsReduced(r);
  ASSERT_TRUE(r.reduced.solved) << r.reduced.status << ": " << r.reduced.message;
  ASSERT_TRUE(r.full.solved) << r.full.status << ": " << r.full.message;
  EXPECT_LE(r.rel_diff, 0.02) << "full " << r.full.duration_s << " s, reduced "
                              << r.reduced.duration_s << " s";
  // Smaller: 2 states per node against 2n + 2. (Wall time is the benchmarks' business: on a
  // loaded machine the full form's one solve on this short line sometimes beat the reduced
  // form's re-solves, and a timed assertion flaked.)
  EXPECT_LT(3 * r.reduced.variables, r.full.variables);
}

// The acceptance: full and reduced TP agree on duration within 0.5 %. Measured on this
// 60 mm line (7 key nodes): 0.355 % at commit 3d324ad (full 0.24935 s, reduced 0.24847 s: the
// ramp time-law families differ, docs/sotp.md; ~1 % on the 98 mm example line), and 5.4e-5 with
// the full form of db21c10 (same time-law family as the reduced form, warm-started from it).
TEST(SotpRecipe, FullAndReducedAgreeOnDuration) {
  ASSERT_TRUE(Line().pp.converged) << Line().pp.message;
  const FullVsReduced& r = LineFullVsReduced();
  RecordFullVsReduced(r);
  ASSERT_TRUE(r.reduced.solved) << r.reduced.status << ": " << r.reduced.message;
  ASSERT_TRUE(r.full.solved) << r.full.status << ": " << r.full.message;
  EXPECT_LE(r.rel_diff, 0.005) << "full " << r.full.duration_s << " s, reduced "
                               << r.reduced.duration_s << " s";
}

// A limit the prediction skipped is caught and enforced: without the reduced warm start (so
// no whole-interval rows in the first solve) the full form's first solve on the 60 mm line
// breaks an acceleration limit between the collocation points; the check finds it, the
// re-solve imposes it on the whole interval, and the 1 ms check then passes to 1 + 1e-6.
TEST(SotpRecipe, FullFormulationCatchesAnUnpredictedExcessAndEnforcesIt) {
  ASSERT_TRUE(Line().pp.converged) << Line().pp.message;
  const LineCase& c = Line();
  TrajectoryPlanningOptions o = LineTpOptions(TpFormulation::kFull);
  o.warm_start_full = false;
  std::ostringstream log;
  const TrajectoryPlanningResult r = PlanTrajectory(Rocr6(), c.path, c.orientation, c.pp, o, &log);
  ASSERT_TRUE(r.solved) << r.status << ": " << r.message << "\n" << log.str();
  EXPECT_GE(r.solves, 2) << log.str();
  EXPECT_NE(log.str().find("x its limit"), std::string::npos) << log.str();
  EXPECT_LE(r.max_limit_ratio, 1 + 1e-6) << r.max_limit_label << "\n" << log.str();
  EXPECT_LE(std::abs(r.duration_s - LineFullVsReduced().reduced.duration_s) /
                LineFullVsReduced().reduced.duration_s,
            0.005);
  // With the warm start (the default) the rows are there from the first solve.
  EXPECT_EQ(LineFullVsReduced().full.solves, 1);
  EXPECT_LE(LineFullVsReduced().full.max_limit_ratio, 1 + 1e-6);
}

// Every derivative of both TP NLPs (Jacobian and Lagrangian Hessian: inverse dynamics in nested
// Jets, the path constraint, the time scaling) against central differences at the guess.
TEST(SotpRecipe, TrajectoryDerivativesMatchFiniteDifferences) {
  ASSERT_TRUE(Line().pp.converged) << Line().pp.message;
  for (TpFormulation f : {TpFormulation::kReduced, TpFormulation::kFull, TpFormulation::kConvex}) {
    TrajectoryPlanningOptions o = LineTpOptions(f);
    o.check_derivatives = true;
    o.warm_start_full = false;
    o.solver_options.max_iterations = 0;
    std::ostringstream log;
    const TrajectoryPlanningResult r =
        PlanTrajectory(Rocr6(), Line().path, Line().orientation, Line().pp, o, &log);
    EXPECT_LT(r.derivative_error, 1e-5) << ToString(f) << "\n" << log.str();
  }
}

// The equality rows of the reduced TP NLP are independent with a fixed process speed and with a
// jerk limit: the cruise's sd and sdd are imposed at its first point only. Fixed at every point
// they left defect rows over fixed variables only (402 equality rows for 331 free variables on
// the 98 mm line with a jerk limit), and Ipopt relaxed every fixed variable's bounds. The full
// form has dependent rows by construction (it keeps the links of q and s between phases, which
// the key nodes fix on both sides, trajectory_full.cc, and its last phase's q rows), and a fixed
// speed must add none.
TEST(SotpRecipe, TrajectoryEqualityRowsAreIndependentWithAFixedSpeedAndJerk) {
  ASSERT_TRUE(Line().pp.converged) << Line().pp.message;
  // The rank deficiency of the equality Jacobian at the guess (-1: no report).
  auto deficiency = [](TpFormulation f, double cruise, bool jerk, std::string* log_out) {
    TrajectoryPlanningOptions o = LineTpOptions(f);
    o.cruise_speed_mm_s = cruise;
    if (jerk) o.limits.jerk = Eigen::VectorXd::Constant(6, 500.0);
    o.check_derivatives = true;
    o.warm_start_full = false;
    o.solver_options.max_iterations = 0;
    std::ostringstream log;
    PlanTrajectory(Rocr6(), Line().path, Line().orientation, Line().pp, o, &log);
    *log_out = log.str();
    const size_t at = log_out->find("TP equality-constraint rank at the guess:");
    if (at == std::string::npos) return -1;
    if (log_out->find(": full rank", at) != std::string::npos) return 0;
    const std::string key = "rank-deficient by ";
    const size_t d = log_out->find(key, at);
    return d == std::string::npos ? -1 : std::stoi(log_out->substr(d + key.size()));
  };
  std::string log;
  for (const auto& [cruise, jerk] : {std::pair{100.0, false}, {0.0, true}, {100.0, true}}) {
    EXPECT_EQ(deficiency(TpFormulation::kReduced, cruise, jerk, &log), 0)
        << "cruise " << cruise << ", jerk " << jerk << "\n"
        << log;
  }
  const int plain = deficiency(TpFormulation::kFull, 0.0, false, &log);
  ASSERT_GT(plain, 0) << log;
  EXPECT_EQ(deficiency(TpFormulation::kFull, 100.0, false, &log), plain) << log;
}

// --- 5. Bad input. -------------------------------------------------------------------------

TEST(SotpRecipe, PathPlanningRejectsQ0OfTheWrongLength) {
  const PathPtr path = MakePaperCirclePath();
  const Eigen::VectorXd q0 = models::Rocr6Q0().head(5);
  try {
    PlanPath(Rocr6(), path, std::nullopt, q0, std::nullopt, PaperPpOptions());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("q0"), std::string::npos) << e.what();
  }
}

TEST(SotpRecipe, PathPlanningRejectsAnUnreachablePath) {
  const Eigen::VectorXd q0 = models::Rocr6Q0();
  const Eigen::Vector3d a = models::tool_position_mm(*Rocr6(), q0);
  const PathPtr path = MakeLinePath(a, a + Eigen::Vector3d(-3000.0, 0.0, 0.0));  // 3 m away
  try {
    PlanPath(Rocr6(), path, OrientationAt(*Rocr6(), q0), q0, std::nullopt, PaperPpOptions());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    std::cout << "unreachable: " << e.what() << "\n";
    EXPECT_NE(std::string(e.what()).find("s ="), std::string::npos) << e.what();
  }
}

TEST(SotpRecipe, PathPlanningRejectsAPathThatLeavesQmax) {
  const CircleCase& c = Circle();  // only for q0 and the path
  PathPlanningOptions o = PaperPpOptions();
  o.qmax = c.q0.cwiseAbs().array() + 0.05;  // q0 inside, the circle needs far more
  try {
    PlanPath(Rocr6(), c.path, c.orientation, c.q0, c.q0, o);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    std::cout << "qmax: " << e.what() << "\n";
    EXPECT_NE(std::string(e.what()).find("joint"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("s ="), std::string::npos) << e.what();
  }
}

TEST(SotpRecipe, TrajectoryPlanningRejectsTorqueLimitsBelowGravity) {
  const CircleCase& c = Circle();
  ASSERT_TRUE(c.pp.solved) << c.pp.message;
  TrajectoryPlanningOptions o;
  o.formulation = TpFormulation::kReduced;
  o.limits = ModelLimits(*Rocr6(), models::Rocr6Qmax());
  o.limits.torque = Eigen::VectorXd::Constant(6, 1e-3);  // N m: far below the arm's weight
  try {
    PlanTrajectory(Rocr6(), c.path, c.orientation, c.pp, o);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    std::cout << "torque: " << e.what() << "\n";
    EXPECT_NE(std::string(e.what()).find("joint"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("s ="), std::string::npos) << e.what();
  }
}

// --- 6. Baselines, smoke. ------------------------------------------------------------------

TEST(SotpRecipe, BaselineRefinesAndSolvesTheUniformMesh) {
  const LineCase& c = Line();
  BaselineOptions bo;
  bo.tp = LineTpOptions(TpFormulation::kReduced);
  bo.qmax = models::Rocr6Qmax();
  const BaselineResult b = RunBaseline(Rocr6(), c.path, c.orientation, c.q0, bo);
  RecordProperty("baseline_nodes", b.nodes);
  RecordProperty("baseline_iterations", static_cast<int>(b.iterations.size()));
  RecordProperty("baseline_total_s", Num(b.total_time_s));
  RecordProperty("baseline_duration_s", Num(b.duration_s));
  EXPECT_TRUE(b.converged) << b.message;
  ASSERT_FALSE(b.iterations.empty());
  EXPECT_EQ(b.iterations.front().nodes, 20);
  for (size_t k = 1; k < b.iterations.size(); ++k) {
    EXPECT_GT(b.iterations[k].nodes, b.iterations[k - 1].nodes) << "iteration " << k;
  }
  EXPECT_EQ(b.nodes, b.iterations.back().nodes);
  EXPECT_LE(b.iterations.back().max_joint_error_rad, bo.tol_joint_rad);
  EXPECT_LE(b.iterations.back().max_cartesian_error_mm, bo.tol_cartesian_mm);
  EXPECT_GT(b.duration_s, 0);
  EXPECT_EQ(b.uniform.nodes, 19);
  EXPECT_GT(b.uniform.duration_s, 0);
}

// The circle needs refinement in the time domain as well (measured: 20 -> 37 nodes in 2 reduced
// TP solves, ~2 s), so the node counts are seen to grow there.
// The baseline on the circle with the reduced TP and the model's limits.
BaselineOptions CircleBaselineOptions() {
  BaselineOptions bo;
  bo.tp.formulation = TpFormulation::kReduced;
  bo.tp.limits = ModelLimits(*Rocr6(), models::Rocr6Qmax());
  bo.qmax = models::Rocr6Qmax();
  return bo;
}

// A TP that fails on a mesh already fine enough cannot be mended by refining: the baseline stops
// there (it used to re-solve the same mesh until its iteration or time budget ran out).
TEST(SotpRecipe, BaselineStopsWhenTpFailsOnAFineEnoughMesh) {
  const CircleCase& c = Circle();
  BaselineOptions bo = CircleBaselineOptions();
  bo.tp.solver_options.max_iterations = 1;  // every TP solve fails
  const BaselineResult b = RunBaseline(Rocr6(), c.path, c.orientation, c.q0, bo);
  EXPECT_FALSE(b.converged);
  EXPECT_NE(b.message.find("meets the path tolerances"), std::string::npos) << b.message;
  EXPECT_LT(b.iterations.size(), static_cast<size_t>(bo.max_iterations)) << b.message;
  EXPECT_EQ(b.iterations.back().tp_status, "max-iterations");
}

TEST(SotpRecipe, BaselineRefinesTheCircleWithGrowingMeshes) {
  const CircleCase& c = Circle();
  const BaselineOptions bo = CircleBaselineOptions();
  const BaselineResult b = RunBaseline(Rocr6(), c.path, c.orientation, c.q0, bo);
  RecordProperty("baseline_nodes", b.nodes);
  RecordProperty("baseline_iterations", static_cast<int>(b.iterations.size()));
  RecordProperty("baseline_total_s", Num(b.total_time_s));
  RecordProperty("uniform_max_cartesian_error_mm", Num(b.uniform.max_cartesian_error_mm));
  EXPECT_TRUE(b.converged) << b.message;
  ASSERT_GE(b.iterations.size(), 2u) << "expected at least one refinement on the circle";
  EXPECT_EQ(b.iterations.front().nodes, 20);
  for (size_t k = 1; k < b.iterations.size(); ++k) {
    EXPECT_GT(b.iterations[k].nodes, b.iterations[k - 1].nodes) << "iteration " << k;
  }
  EXPECT_LE(b.iterations.back().max_cartesian_error_mm, bo.tol_cartesian_mm);
  EXPECT_EQ(b.uniform.nodes, 19);
  // The uniform mesh misses δ2 on the circle (docs/sotp.md: 0.017 mm), which is the paper's point.
  EXPECT_GT(b.uniform.max_cartesian_error_mm, bo.tol_cartesian_mm);
}

// --- 6. The convex (b, a) formulation (issue 9). ---------------------------------------------

// The convex form on the one-joint line: within 1e-3 of T*, never below it (the plan respects
// the limits everywhere, certified every 1 ms).
void ExpectConvexClosedForm(double L_mm, const char* tag) {
  const OneJointRun run = RunOneJoint(L_mm, TpFormulation::kConvex, kOneJointIntervalsPerPhase);
  ExpectClosedForm(run, tag);
  EXPECT_GE(run.tp.duration_s, run.T_star * (1 - 1e-9));
  EXPECT_LE(run.tp.duration_s, run.T_star * (1 + 1e-3));
  EXPECT_LE(run.tp.max_limit_ratio, 1 + kRatioSlack);
}

TEST(SotpRecipe, ConvexMinimumTimeMatchesClosedFormWhenCruising) {
  // T* = L/v + v/a = 2.2 s. The grid's acceleration is linear per segment, so the switch from
  // +a to 0 at s = 10 mm inside a segment costs a little time: measured 1.6e-4 above T*.
  ExpectConvexClosedForm(200.0, "convex_200mm");
}

TEST(SotpRecipe, ConvexMinimumTimeMatchesClosedFormWithoutCruise) {
  // T* = 2 sqrt(L/a) = 0.28284 s (bang-bang); measured 3.1e-5 above T*.
  ExpectConvexClosedForm(10.0, "convex_10mm");
}

// --- Jerk limits (issue 13): the double-S profile. -------------------------------------------

// Duration of the minimum-time rest-to-rest double-S (seven-segment) profile over a distance h
// with limits v, a, j (Biagiotti & Melchiorri, Trajectory Planning for Automatic Machines and
// Robots, 2008, §3.4, eqs. 3.19–3.27 with v0 = v1 = 0, so the profile is symmetric):
//   a reached iff v j >= a^2: Tj = a/j, Ta = Tj + v/a; else Tj = sqrt(v/j), Ta = 2 Tj;
//   Tv = h/v - Ta; if Tv >= 0 the cruise is at v and T = 2 Ta + Tv;
//   otherwise v is not reached: Tj = a/j, Ta = (a^2/j + sqrt(a^4/j^2 + 4 h a)) / (2a), T = 2 Ta
//   if Ta >= 2 Tj, and without a reached either T = 4 (h / (2j))^(1/3).
double DoubleSTime(double h, double v, double a, double j) {
  double Tj = v * j >= a * a ? a / j : std::sqrt(v / j);
  double Ta = v * j >= a * a ? Tj + v / a : 2 * Tj;
  const double Tv = h / v - Ta;
  if (Tv >= 0) return 2 * Ta + Tv;
  Tj = a / j;
  Ta = (a * a / j + std::sqrt(std::pow(a, 4) / (j * j) + 4 * h * a)) / (2 * a);
  if (Ta >= 2 * Tj) return 2 * Ta;
  return 4 * std::cbrt(h / (2 * j));
}

// The reference itself: the profile's distance and duration in the three regimes by direct
// integration of its piecewise-constant jerk.
TEST(SotpRecipe, DoubleSClosedFormIsConsistent) {
  // v, a, j reached (v j = 0.5 >= a^2 = 0.25): 2 (0.1 + 0.2) + (2 - 0.3) = 2.3 s.
  EXPECT_NEAR(DoubleSTime(0.2, 0.1, 0.5, 5.0), 2.3, 1e-12);
  // a not reached (v j = 0.2 < 0.25): Tj = sqrt(0.05), T = 4 Tj + (2 - 2 Tj).
  EXPECT_NEAR(DoubleSTime(0.2, 0.1, 0.5, 2.0), 2.0 + 2 * std::sqrt(0.05), 1e-12);
  // Neither v nor a: pure jerk +j, -j, -j, +j for Tj each: h = 2 j Tj^3, T = 4 Tj.
  const double Tj = 0.05, j = 5.0;
  EXPECT_NEAR(DoubleSTime(2 * j * std::pow(Tj, 3), 10.0, 10.0, j), 4 * Tj, 1e-12);
}

struct JerkRun {
  TrajectoryPlanningResult tp;
  double T_star = 0;
};

// The one-joint line with velocity, acceleration and jerk limits, minimum time, at the default
// settings: the convex form's grid (tp.grid_per_phase 4: 2 segments per spline piece, graded at
// the rest ends), the reduced form's intervals and limit check (states s, sd, sdd, control
// sddd).
JerkRun RunOneJointJerk(double L_mm, double v, double a, double j,
                        TpFormulation formulation = TpFormulation::kConvex) {
  const ModelPtr model = OneJointModel(v, a);
  const PathPtr path = OneJointLine(*model, L_mm);
  TrajectoryPlanningOptions o;
  o.formulation = formulation;
  o.objective = TpObjective::kTime;
  o.speed_profile = SpeedProfile::kFree;
  o.limits = OneJointLimits(v, a);
  o.limits.jerk = Eigen::VectorXd::Constant(1, j);
  JerkRun run;
  run.tp = PlanTrajectory(model, path, std::nullopt, OneJointExactPp(L_mm, 19), o);
  run.T_star = DoubleSTime(L_mm / 1000.0, v, a, j);
  return run;
}

void ExpectDoubleS(const JerkRun& run, const char* tag) {
  ASSERT_TRUE(run.tp.solved) << run.tp.status << ": " << run.tp.message;
  const double rel = (run.tp.duration_s - run.T_star) / run.T_star;
  std::cout << tag << ": T = " << run.tp.duration_s << " s, double-S T* = " << run.T_star
            << " s, rel. " << rel << ", " << run.tp.solves << " solves, limit ratio "
            << run.tp.max_limit_ratio << " (" << run.tp.max_limit_label << ")\n";
  ::testing::Test::RecordProperty(std::string(tag) + "_T", Num(run.tp.duration_s));
  ::testing::Test::RecordProperty(std::string(tag) + "_T_star", Num(run.T_star));
  EXPECT_LE(std::abs(rel), 0.005);
  // A plan within the limits everywhere cannot beat the minimum time.
  EXPECT_GE(run.tp.duration_s, run.T_star * (1 - 1e-6));
  EXPECT_LE(run.tp.max_limit_ratio, 1 + kRatioSlack) << run.tp.max_limit_label;
}

TEST(SotpRecipe, JerkLimitedOneJointMatchesDoubleSWithAllLimitsActive) {
  // v j = 0.5 >= a^2 = 0.25: jerk, acceleration and velocity limits all reached; T* = 2.3 s.
  ExpectDoubleS(RunOneJointJerk(200.0, 0.1, 0.5, 5.0), "double_s_vaj");
}

TEST(SotpRecipe, JerkLimitedOneJointMatchesDoubleSWithoutReachingTheAcceleration) {
  // v j = 0.2 < a^2 = 0.25: the acceleration peaks at sqrt(v j) = 0.447 < a; T* = 2.4472 s.
  ExpectDoubleS(RunOneJointJerk(200.0, 0.1, 0.5, 2.0), "double_s_vj");
}

TEST(SotpRecipe, JerkLimitedOneJointReducedMatchesDoubleS) {
  ExpectDoubleS(RunOneJointJerk(200.0, 0.1, 0.5, 5.0, TpFormulation::kReduced),
                "reduced_double_s_vaj");
  ExpectDoubleS(RunOneJointJerk(200.0, 0.1, 0.5, 2.0, TpFormulation::kReduced),
                "reduced_double_s_vj");
}

// One key-node interval: both ramps are that one phase, and the guess's accelerations do not
// fit (it never decelerates); the time law still starts inside its domain and plans the
// bang-bang motion (a std::bad_alloc from an infinite sample loop before the fix). Within a
// phase a is continuous, so the switch from +a to -a is spread over a segment: measured 1.5 %
// above T* with 4 segments, 0.07 % with 16.
TEST(SotpRecipe, ConvexPlansASingleKeyNodeInterval) {
  const double v = 0.1, a = 0.5, L_mm = 10.0;
  const ModelPtr model = OneJointModel(v, a);
  const PathPtr path = OneJointLine(*model, L_mm);
  const PathPlanningResult pp = OneJointExactPp(L_mm, 1);
  TrajectoryPlanningOptions o;
  o.formulation = TpFormulation::kConvex;
  o.objective = TpObjective::kTime;
  o.limits = OneJointLimits(v, a);
  const TrajectoryPlanningResult r = PlanTrajectory(model, path, std::nullopt, pp, o);
  ASSERT_TRUE(r.solved) << r.status << ": " << r.message;
  const double T_star = ClosedFormTime(L_mm / 1000.0, v, a);
  EXPECT_GE(r.duration_s, T_star * (1 - 1e-9));
  EXPECT_LE(r.duration_s, T_star * 1.02);
  EXPECT_LE(r.max_limit_ratio, 1 + kRatioSlack);
  EXPECT_GT(r.trajectory.samples(), 10);
  o.grid_per_phase = 16;
  const TrajectoryPlanningResult fine = PlanTrajectory(model, path, std::nullopt, pp, o);
  ASSERT_TRUE(fine.solved) << fine.message;
  std::cout << "one interval: T = " << r.duration_s << " s (grid 4), " << fine.duration_s
            << " s (grid 16), T* = " << T_star << " s\n";
  EXPECT_GE(fine.duration_s, T_star * (1 - 1e-9));
  EXPECT_LT(fine.duration_s, r.duration_s);
}

TrajectoryPlanningOptions CircleConvexOptions(int grid_per_phase) {
  TrajectoryPlanningOptions o;  // the example's settings: time-energy, w = 1, constant speed
  o.formulation = TpFormulation::kConvex;
  o.grid_per_phase = grid_per_phase;
  o.limits = ModelLimits(*Rocr6(), models::Rocr6Qmax());
  return o;
}

// The C2 joint path of a jerk limit is held to the PP's tolerances: on the circle (PP within
// 2e-3 mm) the spline's own path errors are measured and reported within them; with a PP result
// that claims a tolerance no joint path can meet (1e-7 mm), the refinement gives up with an
// input error naming the key and the tolerance instead of planning along a path outside it.
TEST(SotpRecipe, JerkLimitedPathIsHeldToThePpTolerances) {
  const CircleCase& c = Circle();
  ASSERT_TRUE(c.pp.converged) << c.pp.message;
  TrajectoryPlanningOptions o = CircleConvexOptions(4);
  o.limits.jerk = Eigen::VectorXd::Constant(6, 500.0);
  const TrajectoryPlanningResult r = PlanTrajectory(Rocr6(), c.path, c.orientation, c.pp, o);
  ASSERT_TRUE(r.solved) << r.message;
  EXPECT_TRUE(r.jerk_path.used);
  EXPECT_LE(r.jerk_path.ratio, 1.0);
  EXPECT_GT(r.jerk_path.cartesian_mm, 0.0);
  EXPECT_LE(r.jerk_path.cartesian_mm, c.pp.tol_cartesian_mm);
  EXPECT_LE(r.jerk_path.joint_rad, c.pp.tol_joint_rad);
  EXPECT_EQ(r.phases, r.jerk_path.pieces);
  PathPlanningResult tight = c.pp;
  tight.tol_cartesian_mm = 1e-7;
  try {
    PlanTrajectory(Rocr6(), c.path, c.orientation, tight, o);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("tp.limits.jerk"), std::string::npos) << m;
    EXPECT_NE(m.find("pp.tol_cartesian_mm = 1e-07 mm"), std::string::npos) << m;
  }
  // Without a jerk limit nothing is measured.
  o.limits.jerk.resize(0);
  EXPECT_FALSE(PlanTrajectory(Rocr6(), c.path, c.orientation, tight, o).jerk_path.used);
}

// Only the limit rows that can bind enter the NLP, at a few points per segment. A limit that is
// not in the first NLP between those points (the circle's joint-3 acceleration, 1.0008 x its
// limit between the points of the first solve) is caught by the dense check and enforced by a
// re-solve; the final plan, sampled every 1 ms here independently of the planner's own check,
// keeps every torque, velocity and mean acceleration within 1 + 1e-6 of its limit.
TEST(SotpRecipe, ConvexEnforcesLimitsTheRowSelectionSkipped) {
  const CircleCase& c = Circle();
  ASSERT_TRUE(c.pp.solved) << c.pp.message;
  TrajectoryPlanningOptions o = CircleConvexOptions(4);
  o.sample_period_s = 0.001;
  const TrajectoryPlanningResult r = PlanTrajectory(Rocr6(), c.path, c.orientation, c.pp, o);
  ASSERT_TRUE(r.solved) << r.status << ": " << r.message;
  const int n = Rocr6()->dof();
  // Far fewer rows than 3n limits at 2-3 points of every segment.
  EXPECT_LT(r.constraints, n * 3 * 2 * 4 * r.phases / 10) << r.constraints;
  EXPECT_GE(r.solves, 2) << "the first solve broke a limit between its points";
  EXPECT_LT(r.limit_scale_min, 1.0) << "the broken limit was backed off";
  EXPECT_GT(r.limit_scale_min, 0.99);
  EXPECT_LE(r.max_limit_ratio, 1 + kRatioSlack) << r.max_limit_label;
  const PlannedTrajectory& t = r.trajectory;
  double worst = 0;
  for (int k = 0; k < t.samples(); ++k) {
    for (int i = 0; i < n; ++i) {
      worst = std::max(worst, std::abs(t.tau(k, i)) / o.limits.torque[i]);
      worst = std::max(worst, std::abs(t.qd(k, i)) / o.limits.velocity[i]);
      const double dt = k ? t.t[k] - t.t[k - 1] : 0.0;
      if (dt > 1e-12) {
        worst =
            std::max(worst, std::abs(t.qd(k, i) - t.qd(k - 1, i)) / dt / o.limits.acceleration[i]);
      }
    }
  }
  EXPECT_LE(worst, 1 + kRatioSlack);
  EXPECT_GT(worst, 0.999) << "the acceleration limit is active on the circle";
  // Without the re-solves the same limit is broken: the check is what enforces it.
  o.limit_rounds = 0;
  const TrajectoryPlanningResult once = PlanTrajectory(Rocr6(), c.path, c.orientation, c.pp, o);
  ASSERT_TRUE(once.solved) << once.message;
  EXPECT_EQ(once.solves, 1);
  EXPECT_GT(once.max_limit_ratio, 1 + 1e-5) << once.max_limit_label;
}

// The grid is a discretization of the continuous time law along q~(s): refining it moves the
// duration toward the refined solve, and the default grid (4) is within 2e-4 of it and agrees
// with the reduced time-domain form within 0.1 %. Measured with the PP of issue 9 (37 key
// nodes): 1.8712, 1.8703, 1.8702, 1.8702 s at 2, 4, 8, 16 segments; with the previous PP (39
// key nodes, rougher q~''), 1.870024, 1.869581, 1.869424 s at 2, 4, 8 (second order).
TEST(SotpRecipe, ConvexGridRefinementConvergesToTheContinuousOptimum) {
  const CircleCase& c = Circle();
  ASSERT_TRUE(c.pp.solved) << c.pp.message;
  std::vector<double> T;
  for (int m : {2, 4, 8, 16}) {
    const TrajectoryPlanningResult r =
        PlanTrajectory(Rocr6(), c.path, c.orientation, c.pp, CircleConvexOptions(m));
    ASSERT_TRUE(r.solved) << m << ": " << r.message;
    EXPECT_LE(r.max_limit_ratio, 1 + kRatioSlack) << m;
    T.push_back(r.duration_s);
    RecordProperty("convex_duration_grid_" + std::to_string(m), Num(r.duration_s));
  }
  // Each refinement is no farther from the finest grid than the one before (up to the 1e-4
  // back-off margin of the limit check, ~1e-5 of the duration).
  for (size_t k = 1; k + 1 < T.size(); ++k) {
    EXPECT_LE(std::abs(T[k] - T[3]), std::abs(T[k - 1] - T[3]) + 1e-5 * T[3]) << k;
  }
  EXPECT_LT(T[3], T[0]);
  EXPECT_LT(std::abs(T[1] - T[3]) / T[3], 2e-4);
  ASSERT_TRUE(CircleReducedTp().tp.solved);
  EXPECT_LT(std::abs(T[1] - CircleReducedTp().tp.duration_s) / T[1], 1e-3);
}

// With viscous and Coulomb friction (the puma560 of Corke's toolbox) the torque rows are not
// linear in b: they are all kept and differentiated exactly. On a 95 mm line (10 key nodes) the
// convex plan holds its limits, agrees with the reduced time-domain plan within 0.5 % (measured
// 0.380774 s vs 0.381645 s; refined, 0.380576 s at grid 16 vs 0.380436 s at 12 intervals per
// phase), and its default grid is within 0.1 % of its refined solve.
TEST(SotpRecipe, ConvexHandlesFriction) {
  const ModelPtr puma = models::MakeModel("puma560");
  const Eigen::VectorXd q0 = (Eigen::VectorXd(6) << 0, 0.5, -0.5, 0, 0.5, 0).finished();
  const Eigen::Vector3d p0 = models::tool_position_mm(*puma, q0);
  const PathPtr path = MakeLinePath(p0, p0 + Eigen::Vector3d(-69.24, 50.05, -38.816));
  const OrientationProfile orientation = OrientationAt(*puma, q0);
  PathPlanningOptions po = PaperPpOptions(9);
  po.qmax = Eigen::VectorXd::Constant(6, 3.0);
  const PathPlanningResult pp = PlanPath(puma, path, orientation, q0, std::nullopt, po);
  ASSERT_TRUE(pp.solved) << pp.message;
  auto plan = [&](TpFormulation f, int grid) {
    TrajectoryPlanningOptions o;
    o.limits = ModelLimits(*puma, po.qmax);
    o.formulation = f;
    o.grid_per_phase = grid;
    const TrajectoryPlanningResult r = PlanTrajectory(puma, path, orientation, pp, o);
    EXPECT_TRUE(r.solved) << ToString(f) << ": " << r.message;
    EXPECT_LE(r.max_limit_ratio, 1 + kRatioSlack) << ToString(f) << " " << r.max_limit_label;
    return r.duration_s;
  };
  const double convex = plan(TpFormulation::kConvex, 4), refined = plan(TpFormulation::kConvex, 16);
  const double reduced = plan(TpFormulation::kReduced, 4);
  std::cout << "convex " << convex << " s (grid 16: " << refined << " s), reduced " << reduced
            << " s\n";
  EXPECT_LT(std::abs(convex - reduced) / reduced, 5e-3);
  EXPECT_LT(refined, convex);
  EXPECT_LT((convex - refined) / refined, 1e-3);
}

// --- Budgets (issue 14). --------------------------------------------------------------------

// A trajectory that would need more samples than TrajectoryPlanningOptions::max_samples ends
// unsolved with status sample-budget, naming the period, in every formulation; the one-joint
// line lasts T* = L/v + v/a = 2.2 s, 550 output samples at 4 ms.
TEST(SotpRecipe, SampleBudgetEndsTpUnsolvedInEveryFormulation) {
  const double v = 0.1, a = 0.5, L_mm = 200.0;
  const ModelPtr model = OneJointModel(v, a);
  const PathPtr path = OneJointLine(*model, L_mm);
  const PathPlanningResult pp = OneJointPp(model, path, L_mm);
  ASSERT_TRUE(pp.solved) << pp.message;
  for (TpFormulation f : {TpFormulation::kConvex, TpFormulation::kReduced, TpFormulation::kFull}) {
    TrajectoryPlanningOptions o;
    o.formulation = f;
    o.objective = TpObjective::kTime;
    o.limits = OneJointLimits(v, a);
    o.check_period_s = 0.004;  // the output grid's 550 samples are the first to exceed
    o.max_samples = 100;
    const TrajectoryPlanningResult tp = PlanTrajectory(model, path, std::nullopt, pp, o);
    EXPECT_FALSE(tp.solved) << ToString(f);
    EXPECT_EQ(tp.status, "sample-budget") << ToString(f) << ": " << tp.message;
    EXPECT_NE(tp.message.find("would need 5"), std::string::npos) << tp.message;
    EXPECT_EQ(tp.trajectory.samples(), 0) << ToString(f);
    o.max_samples = 1e6;
    EXPECT_TRUE(PlanTrajectory(model, path, std::nullopt, pp, o).solved) << ToString(f);
  }
}

// A spent time budget ends PP's solve as max-time (the refinement with it).
TEST(SotpRecipe, PathPlanningStopsAtItsTimeBudget) {
  const ModelPtr model = OneJointModel(0.1, 0.5);
  const PathPtr path = OneJointLine(*model, 200.0);
  PathPlanningOptions po;
  po.qmax = Eigen::VectorXd::Constant(1, 10.0);
  po.initial_intervals = 1500;
  po.max_nodes = 3000;
  po.time_budget_s = 1e-6;
  const PathPlanningResult pp = PlanPath(model, path, std::nullopt, Eigen::VectorXd::Zero(1),
                                         Eigen::VectorXd::Constant(1, 0.2), po);
  EXPECT_FALSE(pp.converged);
  ASSERT_EQ(pp.iterations.size(), 1u) << pp.message;
  EXPECT_EQ(pp.iterations[0].solver_status, "max-time") << pp.message;
}

}  // namespace
}  // namespace sotp::recipes
