// Tests of the execution check (recipes/execution.h): servo-rate deviation and limit ratios against
// hand-computed values, the tracking simulation with a perfect and a mismatched plant, and the
// input checks.

#include "sotp/recipes/execution.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "sotp/core/errors.h"
#include "sotp/models/builtin_models.h"
#include "sotp/models/dynamics.h"
#include "sotp/models/ik.h"
#include "sotp/models/kinematics.h"

namespace sotp::recipes {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kG = 9.81;

// A pendulum swinging about world y: link mass 2 kg with its COM 0.3 m out, tool 0.5 m out, so
// the tool moves on a circle of radius 500 mm in the x-z plane and the static torque is m g l cos
// q.
models::RobotModel Pendulum() {
  models::RobotModelSpec spec;
  spec.name = "pendulum";
  models::Joint joint;
  joint.name = "j1";
  joint.link_name = "l1";
  joint.axis = Eigen::Vector3d::UnitY();
  joint.inertia.mass = 2.0;
  joint.inertia.com = Eigen::Vector3d(0.3, 0.0, 0.0);
  joint.inertia.rotational = 0.01 * Eigen::Matrix3d::Identity();
  spec.joints.push_back(joint);
  spec.tool.p = Eigen::Vector3d(0.5, 0.0, 0.0);
  spec.gravity = Eigen::Vector3d(0.0, 0.0, -kG);
  return models::RobotModel(std::move(spec));
}

// q = w t on [0, T] sampled at K knots: exactly on the arc, constant speed.
PlannedTrajectory PendulumPlan(double w, double T, int K) {
  PlannedTrajectory plan;
  plan.t = Eigen::VectorXd::LinSpaced(K, 0.0, T);
  plan.s = 500.0 * w * plan.t;
  plan.q = (w * plan.t).eval();
  plan.qd = Eigen::MatrixXd::Constant(K, 1, w);
  return plan;
}

// The ROCR6 along a straight line with the tool orientation of q0 held, s(t) given by `law`
// (returns s, ds/dt, d2s/dt2 in mm, mm/s, mm/s^2). q by IK, qd = J^-1 [t ds/dt; 0] (J in m), the
// planned torque by inverse dynamics with qdd from central differences of qd.
struct LinePlan {
  std::unique_ptr<Path> path;
  PlannedTrajectory plan;
};

template <typename Law>
LinePlan Rocr6Line(double T, int K, Law law) {
  const models::RobotModel m = models::MakeRocr6();
  const Eigen::VectorXd q0 = models::Rocr6Q0();
  const Eigen::Vector3d a = models::tool_position_mm(m, q0);
  const Eigen::Vector3d b = a + Eigen::Vector3d(-100.0, 0.0, 0.0);
  LinePlan out;
  out.path = MakeLinePath(a, b);
  const Eigen::Vector3d tangent = (b - a).normalized();
  const Eigen::Matrix3d R0 = models::tool_pose(m, q0).R;
  std::vector<double> s(static_cast<size_t>(K)), sd(s.size());
  PlannedTrajectory& p = out.plan;
  p.t = Eigen::VectorXd::LinSpaced(K, 0.0, T);
  p.s.resize(K);
  for (int k = 0; k < K; ++k) {
    const Eigen::Vector3d v = law(p.t[k]);
    s[static_cast<size_t>(k)] = p.s[k] = v[0];
    sd[static_cast<size_t>(k)] = v[1];
  }
  const Path& path = *out.path;
  auto pose = [&](double si) { return models::Pose<double>{path.position(si) / 1000.0, R0}; };
  const std::vector<Eigen::VectorXd> q = models::FollowPath(m, pose, s, q0);
  p.q.resize(K, 6);
  p.qd.resize(K, 6);
  for (int k = 0; k < K; ++k) {
    p.q.row(k) = q[static_cast<size_t>(k)].transpose();
    Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();
    twist.head<3>() = tangent * sd[static_cast<size_t>(k)] / 1000.0;
    p.qd.row(k) =
        models::tool_jacobian(m, q[static_cast<size_t>(k)]).partialPivLu().solve(twist).transpose();
  }
  p.tau.resize(K, 6);
  for (int k = 0; k < K; ++k) {
    const int lo = std::max(k - 1, 0), hi = std::min(k + 1, K - 1);
    const Eigen::VectorXd qdd = (p.qd.row(hi) - p.qd.row(lo)).transpose() / (p.t[hi] - p.t[lo]);
    const Eigen::VectorXd qk = p.q.row(k).transpose(), qdk = p.qd.row(k).transpose();
    p.tau.row(k) = models::inverse_dynamics<double>(m, qk, qdk, qdd).transpose();
  }
  return out;
}

// Rest-to-rest quintic along 100 mm in T seconds.
LinePlan SmoothRocr6Line(double T = 1.0, int K = 101) {
  return Rocr6Line(T, K, [T](double t) {
    const double x = t / T, L = 100.0;
    return Eigen::Vector3d(L * (10 * std::pow(x, 3) - 15 * std::pow(x, 4) + 6 * std::pow(x, 5)),
                           L / T * (30 * x * x - 60 * std::pow(x, 3) + 30 * std::pow(x, 4)),
                           L / (T * T) * (60 * x - 180 * x * x + 120 * std::pow(x, 3)));
  });
}

JointLimits NoLimits() { return {}; }

TEST(Execution, PendulumRatiosMatchHandComputedValues) {
  const models::RobotModel m = Pendulum();
  const auto path = MakeArcPath(Eigen::Vector3d::Zero(), 500.0, Eigen::Vector3d::UnitY(), 0.0, 1.0);
  const PlannedTrajectory plan = PendulumPlan(0.5, 2.0, 11);
  JointLimits limits;
  limits.velocity = Eigen::VectorXd::Constant(1, 1.0);      // |qd| = 0.5 -> 0.5
  limits.acceleration = Eigen::VectorXd::Constant(1, 1.0);  // qdd = 0
  limits.torque = Eigen::VectorXd::Constant(1, 20.0);       // m g l = 5.886 N m at q = 0
  limits.position_lower = Eigen::VectorXd::Constant(1, -4.0);
  limits.position_upper = Eigen::VectorXd::Constant(1, 2.0);  // q_end = 1 -> 0.5
  ExecutionOptions options;
  options.torque_update = ExecutionOptions::TorqueUpdate::kContinuous;
  const ExecutionReport r = CheckExecution(m, *path, plan, limits, options);
  EXPECT_EQ(r.servo_samples, 501);
  EXPECT_LT(r.max_cartesian_deviation_mm, 1e-9);
  EXPECT_TRUE(r.within_accuracy);
  EXPECT_NEAR(r.max_velocity_ratio, 0.5, 1e-12);
  EXPECT_LT(r.max_acceleration_ratio, 1e-9);
  EXPECT_NEAR(r.max_torque_ratio, 2.0 * kG * 0.3 / 20.0, 1e-9);
  EXPECT_EQ(r.torque_ratio_joint, 0);
  EXPECT_NEAR(r.torque_ratio_time_s, 0.0, 1e-12);
  EXPECT_NEAR(r.max_position_ratio, 0.5, 1e-12);
  EXPECT_NEAR(r.position_ratio_time_s, 2.0, 1e-12);
  EXPECT_TRUE(r.within_limits);
  EXPECT_NEAR(r.servo_s_mm[r.servo_samples - 1], 500.0, 1e-6);
  ASSERT_TRUE(r.simulated);
  EXPECT_TRUE(r.simulation_ok) << r.simulation_message;
  EXPECT_LT(r.sim_max_tracking_error_mm, 1e-6);
  EXPECT_NEAR(r.sim_max_torque_ratio, r.max_torque_ratio, 1e-6);

  // A limit of +inf gives ratio 0; a tighter one scales the ratio.
  limits.velocity[0] = kInf;
  limits.torque[0] = 2.0 * kG * 0.3;
  options.simulate = false;
  const ExecutionReport r2 = CheckExecution(m, *path, plan, limits, options);
  EXPECT_EQ(r2.max_velocity_ratio, 0.0);
  EXPECT_NEAR(r2.max_torque_ratio, 1.0, 1e-9);
  EXPECT_FALSE(r2.simulated);
}

TEST(Execution, Rocr6ConstantSpeedLineDeviatesOnlyByInterpolationError) {
  const LinePlan line = Rocr6Line(1.0, 51, [](double t) {
    return Eigen::Vector3d(100.0 * t, 100.0, 0.0);  // 100 mm/s, knots every 2 mm
  });
  const models::RobotModel m = models::MakeRocr6();
  JointLimits limits;
  limits.velocity = 2.0 * line.plan.qd.cwiseAbs().colwise().maxCoeff().transpose();
  ExecutionOptions options;
  options.simulate = false;
  const ExecutionReport r = CheckExecution(m, *line.path, line.plan, limits, options);
  EXPECT_EQ(r.servo_samples, 251);
  // Cubic Hermite on 2 mm knots: the error is O(h^4) and far below the arm's 0.02 mm.
  EXPECT_LT(r.max_cartesian_deviation_mm, 1e-3);
  EXPECT_GT(r.max_cartesian_deviation_mm, 0.0);
  // At the knots (every 5th servo sample) the motion is exactly on the line.
  for (int j = 0; j < r.servo_samples; j += 5) EXPECT_LT(r.servo_deviation_mm[j], 1e-8) << j;
  EXPECT_NEAR(r.max_velocity_ratio, 0.5, 1e-3);
  EXPECT_NEAR(r.servo_s_mm[r.servo_samples - 1], 100.0, 1e-6);
  std::cout << r.OneLine() << "\n";
}

TEST(Execution, TorqueRatioAgreesWithIndependentInverseDynamics) {
  const LinePlan line = SmoothRocr6Line();
  const models::RobotModel m = models::MakeRocr6();
  JointLimits limits;
  limits.torque = m.torque_limit();
  ExecutionOptions options;
  options.simulate = false;
  const ExecutionReport r = CheckExecution(m, *line.path, line.plan, limits, options);
  const ServoTrajectory servo = ResampleAtServoRate(line.plan.t, line.plan.q, line.plan.qd, 0.004);
  ASSERT_EQ(servo.t.size(), r.servo_samples);
  double best = 0.0;
  for (int j = 0; j < r.servo_samples; ++j) {
    const Eigen::VectorXd q = servo.q.row(j).transpose(), qd = servo.qd.row(j).transpose(),
                          qdd = servo.qdd.row(j).transpose();
    const Eigen::VectorXd tau = models::inverse_dynamics<double>(m, q, qd, qdd);
    if (j == 137) {
      EXPECT_LT((tau.transpose() - r.servo_tau.row(j)).cwiseAbs().maxCoeff(), 1e-10);
    }
    best = std::max(best, tau.cwiseAbs().cwiseQuotient(limits.torque).maxCoeff());
  }
  EXPECT_NEAR(r.max_torque_ratio, best, 1e-12);
  EXPECT_GT(r.max_torque_ratio, 0.0);
  const int j = static_cast<int>(std::lround(r.torque_ratio_time_s / 0.004));
  const int i = r.torque_ratio_joint;
  EXPECT_NEAR(std::abs(r.servo_tau(j, i)) / limits.torque[i], r.max_torque_ratio, 1e-12);
}

TEST(Execution, ComputedTorqueTracksAndDegradesGracefullyWithModelError) {
  const LinePlan line = SmoothRocr6Line();
  const models::RobotModel m = models::MakeRocr6();
  JointLimits limits;
  limits.torque = m.torque_limit();
  ExecutionOptions options;
  options.torque_update = ExecutionOptions::TorqueUpdate::kContinuous;
  const ExecutionReport ideal = CheckExecution(m, *line.path, line.plan, limits, options);
  ASSERT_TRUE(ideal.simulated);
  ASSERT_TRUE(ideal.simulation_ok) << ideal.simulation_message;
  EXPECT_EQ(ideal.sim_t.size(), 1001);
  EXPECT_LT(ideal.sim_max_tracking_error_mm, 1e-4);
  EXPECT_NEAR(ideal.sim_max_cartesian_deviation_mm, ideal.max_cartesian_deviation_mm, 1e-4);

  options.torque_update = ExecutionOptions::TorqueUpdate::kZeroOrderHold;
  const ExecutionReport held = CheckExecution(m, *line.path, line.plan, limits, options);
  ASSERT_TRUE(held.simulation_ok) << held.simulation_message;
  // The held torque misses the torque change within a step: an error of order dt, ~1 um here.
  EXPECT_LT(held.sim_max_tracking_error_mm, 5e-3);
  EXPECT_GT(held.sim_max_tracking_error_mm, ideal.sim_max_tracking_error_mm);
  options.simulation_rate_hz = 4000.0;
  const ExecutionReport fast = CheckExecution(m, *line.path, line.plan, limits, options);
  ASSERT_TRUE(fast.simulation_ok) << fast.simulation_message;
  EXPECT_LT(fast.sim_max_tracking_error_mm, 0.5 * held.sim_max_tracking_error_mm);
  options.simulation_rate_hz = 1000.0;

  // +20 % link masses in the plant: the nominal model under-compensates gravity and inertia, and
  // without integral action the loop settles at an offset of about dtau / (M w^2), ~1 mm here.
  options.mass_scale = 1.2;
  const ExecutionReport heavy = CheckExecution(m, *line.path, line.plan, limits, options);
  ASSERT_TRUE(heavy.simulation_ok) << heavy.simulation_message;
  EXPECT_GT(heavy.sim_max_tracking_error_mm, 10.0 * held.sim_max_tracking_error_mm);
  EXPECT_LT(heavy.sim_max_tracking_error_mm, 5.0);
  EXPECT_GT(heavy.sim_max_torque_ratio, held.sim_max_torque_ratio);
  // A stiffer loop shrinks the offset roughly as 1/w^2.
  options.natural_frequency_rad_s = 80.0;
  const ExecutionReport stiff = CheckExecution(m, *line.path, line.plan, limits, options);
  ASSERT_TRUE(stiff.simulation_ok) << stiff.simulation_message;
  EXPECT_LT(stiff.sim_max_tracking_error_mm, 0.5 * heavy.sim_max_tracking_error_mm);
  std::cout << "continuous: " << ideal.OneLine() << "\nheld: " << held.OneLine()
            << "\nmass x1.2: " << heavy.OneLine() << "\n4 kHz: " << fast.OneLine()
            << "\nmass x1.2, w = 80: " << stiff.OneLine() << "\n";
}

TEST(Execution, PdWithPlannedFeedforwardTracksAndUnstableGainsAreReported) {
  const LinePlan line = SmoothRocr6Line();
  const models::RobotModel m = models::MakeRocr6();
  ExecutionOptions options;
  options.controller = ExecutionOptions::Controller::kPd;
  const ExecutionReport pd = CheckExecution(m, *line.path, line.plan, NoLimits(), options);
  ASSERT_TRUE(pd.simulation_ok) << pd.simulation_message;
  EXPECT_LT(pd.sim_max_tracking_error_mm, 0.5);
  std::cout << "pd: " << pd.OneLine() << "\n";

  options.controller = ExecutionOptions::Controller::kComputedTorque;
  options.natural_frequency_rad_s = 3000.0;  // omega * dt = 3: the sampled loop is unstable
  ExecutionReport bad;
  EXPECT_NO_THROW(bad = CheckExecution(m, *line.path, line.plan, NoLimits(), options));
  EXPECT_TRUE(bad.simulated);
  EXPECT_FALSE(bad.simulation_ok);
  EXPECT_FALSE(bad.simulation_message.empty());
  EXPECT_LT(bad.sim_t.size(), 1001);
  EXPECT_EQ(bad.sim_q.rows(), bad.sim_t.size());
}

void ExpectInputError(const std::function<void()>& f, const std::string& field) {
  try {
    f();
    ADD_FAILURE() << "expected InputError naming " << field;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

// q = c t^n / n! (n = 2: constant acceleration c from rest; n = 3: constant jerk c), sampled
// every 4 ms (the servo grid, so the servo samples are the plan's: the controller's cubic
// Hermite reproduces a cubic exactly).
PlannedTrajectory PendulumPower(double c, int n, double T, int K) {
  PlannedTrajectory plan;
  plan.t = Eigen::VectorXd::LinSpaced(K, 0.0, T);
  plan.q.resize(K, 1);
  plan.qd.resize(K, 1);
  for (int k = 0; k < K; ++k) {
    const double t = plan.t[k];
    plan.q(k, 0) = n == 2 ? c * t * t / 2 : c * t * t * t / 6;
    plan.qd(k, 0) = n == 2 ? c * t : c * t * t / 2;
  }
  return plan;
}

// Issue 13, item 3: jerk over the servo periods, the acceleration step, tool speed and tool
// acceleration against closed forms.
TEST(Execution, JerkAndToolMeasuresMatchClosedForms) {
  const models::RobotModel m = Pendulum();
  const auto path = MakeArcPath(Eigen::Vector3d::Zero(), 500.0, Eigen::Vector3d::UnitY(), 0.0, 1.0);
  ExecutionOptions options;
  options.simulate = false;
  const double j = 50.0, T = 0.4, period = 0.004;
  const PlannedTrajectory cubic = PendulumPower(j, 3, T, 101);
  JointLimits limits;
  limits.jerk = Eigen::VectorXd::Constant(1, 2 * j);
  limits.tool_speed_mm_s = 100.0;
  limits.tool_acceleration_mm_s2 = 1000.0;
  const ExecutionReport r = CheckExecution(m, *path, cubic, limits, options);
  // Mean accelerations of consecutive periods differ by j * period exactly; from rest the first
  // period's mean is j period / 2 above the 0 before the plan.
  EXPECT_NEAR(r.max_jerk, j, 1e-9 * j);
  EXPECT_NEAR(r.max_jerk_ratio, 0.5, 1e-9);
  EXPECT_NEAR(r.max_acceleration_step, j * period, 1e-9);
  // Tool on the 500 mm circle: |v| = 500 qd, largest at the end; the mean acceleration over a
  // period from the exact velocities v = 500 qd (-sin q, -cos q).
  const double v_end = 500.0 * j * T * T / 2;
  EXPECT_NEAR(r.max_tool_speed_mm_s, v_end, 1e-9 * v_end);
  EXPECT_NEAR(r.max_tool_speed_ratio, v_end / 100.0, 1e-9);
  double acc = 0.0;
  for (int k = 0; k + 1 < cubic.samples(); ++k) {
    auto v = [&](int i) {
      const double q = cubic.q(i, 0), w = cubic.qd(i, 0);
      return Eigen::Vector2d(-500.0 * w * std::sin(q), -500.0 * w * std::cos(q));
    };
    acc = std::max(acc, (v(k + 1) - v(k)).norm() / period);
  }
  EXPECT_NEAR(r.max_tool_acceleration_mm_s2, acc, 1e-8 * acc);
  EXPECT_NEAR(r.max_tool_acceleration_ratio, acc / 1000.0, 1e-9);
  EXPECT_GT(r.max_tool_speed_ratio, 1.0);
  EXPECT_FALSE(r.within_limits);  // the tool-speed ratio counts in the verdict

  // Constant acceleration from rest: one step of c at t = 0 (the arm rested before), no jerk
  // after it; without a jerk limit the ratio is 0.
  const double c = 2.0;
  const ExecutionReport s =
      CheckExecution(m, *path, PendulumPower(c, 2, T, 101), NoLimits(), options);
  EXPECT_NEAR(s.max_acceleration_step, c, 1e-9);
  EXPECT_NEAR(s.acceleration_step_time_s, 0.0, 1e-12);
  EXPECT_NEAR(s.max_jerk, c / period, 1e-6);
  EXPECT_EQ(s.max_jerk_ratio, 0.0);
  EXPECT_TRUE(s.within_limits);
}

TEST(Execution, BadInputsThrowNamingTheField) {
  const models::RobotModel m = Pendulum();
  const auto path = MakeArcPath(Eigen::Vector3d::Zero(), 500.0, Eigen::Vector3d::UnitY(), 0.0, 1.0);
  const PlannedTrajectory good = PendulumPlan(0.5, 2.0, 11);
  ExecutionOptions options;
  options.simulate = false;
  auto run = [&](const PlannedTrajectory& p, const JointLimits& l, const ExecutionOptions& o) {
    return [&m, &path, p, l, o] { CheckExecution(m, *path, p, l, o); };
  };
  PlannedTrajectory p = good;
  p.qd = Eigen::MatrixXd::Zero(11, 2);
  ExpectInputError(run(p, {}, options), "plan.qd");
  ExpectInputError(run(PlannedTrajectory{}, {}, options), "plan.t");
  p = good;
  p.t[3] = p.t[2] - 0.1;
  ExpectInputError(run(p, {}, options), "plan.t[3]");
  p = good;
  p.q(4, 0) = std::nan("");
  ExpectInputError(run(p, {}, options), "plan.q(4, 0)");
  p = good;
  p.tau = Eigen::MatrixXd::Zero(10, 1);
  ExpectInputError(run(p, {}, options), "plan.tau");
  JointLimits l;
  l.torque = Eigen::VectorXd::Ones(2);
  ExpectInputError(run(good, l, options), "limits.torque");
  l = {};
  l.velocity = Eigen::VectorXd::Zero(1);
  ExpectInputError(run(good, l, options), "limits.velocity[0]");
  l = {};
  l.jerk = Eigen::VectorXd::Constant(1, -1.0);
  ExpectInputError(run(good, l, options), "limits.jerk[0]");
  l = {};
  l.tool_speed_mm_s = 0.0;
  ExpectInputError(run(good, l, options), "limits.tool_speed_mm_s");
  ExecutionOptions o = options;
  o.servo_period_s = 0.0;
  ExpectInputError(run(good, {}, o), "servo_period_s");
  o = options;
  o.mass_scale = -1.0;
  ExpectInputError(run(good, {}, o), "mass_scale");
  EXPECT_TRUE(ExecutionOptions{}.Validate().empty());
  EXPECT_EQ(ControllerFromString(ToString(ExecutionOptions::Controller::kPd)),
            ExecutionOptions::Controller::kPd);
  EXPECT_EQ(TorqueUpdateFromString("continuous"), ExecutionOptions::TorqueUpdate::kContinuous);
  EXPECT_THROW(ControllerFromString("lqr"), InputError);
}

}  // namespace
}  // namespace sotp::recipes
