/// @file execution.cc
/// The execution check: input checks, the servo-rate resampling with the Cartesian deviation and
/// the limit ratios along it, and the dispatch to the tracking simulation
/// (execution_simulation.cc).

#include "sotp/recipes/execution.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "../paths/internal/checks.h"
#include "execution_internal.h"
#include "sotp/core/errors.h"
#include "sotp/models/dynamics.h"
#include "sotp/models/kinematics.h"

namespace sotp::recipes {
namespace {

using internal::Num;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string Size(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}

void CheckMatrix(const std::string& field, const Eigen::MatrixXd& m, Eigen::Index rows,
                 Eigen::Index cols) {
  if (m.rows() != rows || m.cols() != cols)
    throw InputError(field + ": expected " + std::to_string(rows) + "x" + std::to_string(cols) +
                     " (samples x joints), got " + Size(m));
  for (Eigen::Index k = 0; k < rows; ++k)
    for (Eigen::Index i = 0; i < cols; ++i)
      if (!std::isfinite(m(k, i)))
        internal::Fail(field + "(" + std::to_string(k) + ", " + std::to_string(i) + ")",
                       Num(m(k, i)), "must be finite");
}

void CheckPlan(const PlannedTrajectory& plan, int n) {
  const Eigen::Index K = plan.t.size();
  if (K < 2) internal::Fail("plan.t", std::to_string(K) + " samples", "need at least 2");
  for (Eigen::Index k = 0; k < K; ++k) {
    internal::RequireFinite("plan.t[" + std::to_string(k) + "]", plan.t[k]);
    if (k > 0 && plan.t[k] < plan.t[k - 1])
      internal::Fail("plan.t[" + std::to_string(k) + "]", Num(plan.t[k]),
                     "times must not decrease (plan.t[" + std::to_string(k - 1) +
                         "] = " + Num(plan.t[k - 1]) + ")");
  }
  if (!(plan.t[K - 1] > plan.t[0]))
    internal::Fail("plan.t", "[" + Num(plan.t[0]) + ", " + Num(plan.t[K - 1]) + "]",
                   "the trajectory must have positive duration");
  if (plan.s.size() != 0 && plan.s.size() != K)
    throw InputError("plan.s: expected " + std::to_string(K) + " entries or none, got " +
                     std::to_string(plan.s.size()));
  CheckMatrix("plan.q", plan.q, K, n);
  CheckMatrix("plan.qd", plan.qd, K, n);
  if (plan.tau.size() != 0) CheckMatrix("plan.tau", plan.tau, K, n);
}

/// The limit vector, or n copies of `none` when it is empty.
Eigen::VectorXd CheckLimit(const std::string& field, const Eigen::VectorXd& v, int n, double none,
                           bool positive) {
  if (v.size() == 0) return Eigen::VectorXd::Constant(n, none);
  if (v.size() != n)
    throw InputError(field + ": expected " + std::to_string(n) +
                     " entries (one per joint) or "
                     "none, got " +
                     std::to_string(v.size()));
  for (int i = 0; i < n; ++i) {
    const std::string name = field + "[" + std::to_string(i) + "]";
    if (std::isnan(v[i])) internal::Fail(name, Num(v[i]), "must be a number");
    if (positive && !(v[i] > 0.0)) internal::Fail(name, Num(v[i]), "must be > 0 (or +inf)");
  }
  return v;
}

/// Largest |x_ki| / limit_i with its joint and sample; a limit of +inf contributes 0.
struct RatioMax {
  double ratio = 0.0;
  int joint = 0;
  Eigen::Index sample = 0;
};

RatioMax MaxRatio(const Eigen::MatrixXd& x, const Eigen::VectorXd& limit) {
  RatioMax best;
  for (Eigen::Index k = 0; k < x.rows(); ++k)
    for (int i = 0; i < static_cast<int>(x.cols()); ++i) {
      if (std::isinf(limit[i])) continue;
      const double r = std::abs(x(k, i)) / limit[i];
      if (r > best.ratio) best = {r, i, k};
    }
  return best;
}

/// Position ratio of q against [lower, upper] (see ExecutionReport::max_position_ratio).
double PositionRatio(double q, double lower, double upper) {
  if (lower <= 0.0 && upper >= 0.0) {
    const double bound = q > 0.0 ? upper : -lower;
    if (q == 0.0 || std::isinf(bound)) return 0.0;
    return bound > 0.0 ? std::abs(q) / bound : kInf;
  }
  if (std::isinf(lower) || std::isinf(upper)) {  // one-sided range that excludes 0
    const double bound = std::isinf(upper) ? lower : upper;
    const bool inside = q >= lower && q <= upper;
    return inside ? 0.0 : 1.0 + std::abs(q - bound) / std::max(std::abs(bound), 1.0);
  }
  const double c = 0.5 * (lower + upper), r = 0.5 * (upper - lower);
  return r > 0.0 ? std::abs(q - c) / r : (q == c ? 0.0 : kInf);
}

// The jerk between the mean accelerations of consecutive servo periods and the largest step
// between them (ExecutionReport::max_jerk); at an end where the plan is at rest the arm's
// acceleration outside the plan is 0.
void MeasureJerk(const ServoTrajectory& servo, const Eigen::VectorXd& j_max,
                 ExecutionReport* report) {
  const Eigen::Index J = servo.t.size();
  const int n = static_cast<int>(servo.qd.cols());
  // Mean accelerations per period with their midpoint times, padded by 0 at an end at rest.
  std::vector<double> mid;
  std::vector<Eigen::VectorXd> mean;
  std::vector<double> start;  // start time of each period
  const bool rest0 = servo.qd.row(0).isZero(0.0), rest1 = servo.qd.row(J - 1).isZero(0.0);
  const double period = J > 1 ? servo.t[1] - servo.t[0] : 0.0;
  if (rest0) {
    mid.push_back(servo.t[0] - 0.5 * period);
    mean.push_back(Eigen::VectorXd::Zero(n));
    start.push_back(servo.t[0] - period);
  }
  for (Eigen::Index j = 0; j + 1 < J; ++j) {
    const double dt = servo.t[j + 1] - servo.t[j];
    if (!(dt > 0)) continue;
    mid.push_back(0.5 * (servo.t[j] + servo.t[j + 1]));
    mean.push_back((servo.qd.row(j + 1) - servo.qd.row(j)).transpose() / dt);
    start.push_back(servo.t[j]);
  }
  if (rest1) {
    mid.push_back(servo.t[J - 1] + 0.5 * period);
    mean.push_back(Eigen::VectorXd::Zero(n));
    start.push_back(servo.t[J - 1]);
  }
  for (size_t k = 1; k < mean.size(); ++k) {
    const double dt = mid[k] - mid[k - 1];
    if (!(dt > 0)) continue;
    for (int i = 0; i < n; ++i) {
      const double step = std::abs(mean[k][i] - mean[k - 1][i]);
      if (step > report->max_acceleration_step) {
        report->max_acceleration_step = step;
        report->acceleration_step_joint = i;
        report->acceleration_step_time_s = start[k];
      }
      const double jerk = step / dt;
      if (jerk > report->max_jerk) {
        report->max_jerk = jerk;
        report->jerk_joint = i;
        report->jerk_time_s = start[k];
      }
      if (std::isfinite(j_max[i]) && jerk / j_max[i] > report->max_jerk_ratio) {
        report->max_jerk_ratio = jerk / j_max[i];
        report->jerk_ratio_joint = i;
      }
    }
  }
}

// Tool-point speed |J_p(q) qd| at the servo samples and the mean tool acceleration over each
// period, mm/s and mm/s^2, with their ratios to the Cartesian limits.
void MeasureTool(const models::RobotModel& model, const ServoTrajectory& servo,
                 const JointLimits& limits, ExecutionReport* report) {
  const Eigen::Index J = servo.t.size();
  const Eigen::MatrixXd v = internal::ToolVelocitiesMmS(model, servo.q, servo.qd);
  report->servo_tool_speed_mm_s.resize(J);
  for (Eigen::Index j = 0; j < J; ++j) {
    const double speed = v.row(j).norm();
    report->servo_tool_speed_mm_s[j] = speed;
    if (speed > report->max_tool_speed_mm_s) {
      report->max_tool_speed_mm_s = speed;
      report->tool_speed_time_s = servo.t[j];
    }
  }
  for (Eigen::Index j = 0; j + 1 < J; ++j) {
    const double dt = servo.t[j + 1] - servo.t[j];
    if (!(dt > 0)) continue;
    const double acc = (v.row(j + 1) - v.row(j)).norm() / dt;
    if (acc > report->max_tool_acceleration_mm_s2) {
      report->max_tool_acceleration_mm_s2 = acc;
      report->tool_acceleration_time_s = servo.t[j];
    }
  }
  if (std::isfinite(limits.tool_speed_mm_s))
    report->max_tool_speed_ratio = report->max_tool_speed_mm_s / limits.tool_speed_mm_s;
  if (std::isfinite(limits.tool_acceleration_mm_s2))
    report->max_tool_acceleration_ratio =
        report->max_tool_acceleration_mm_s2 / limits.tool_acceleration_mm_s2;
}

}  // namespace

namespace internal {
Eigen::MatrixXd ToolVelocitiesMmS(const models::RobotModel& model, const Eigen::MatrixXd& q,
                                  const Eigen::MatrixXd& qd) {
  models::RobotData<double> data(model);
  Eigen::Matrix<double, 6, Eigen::Dynamic> jac;
  Eigen::MatrixXd v(q.rows(), 3);
  for (Eigen::Index k = 0; k < q.rows(); ++k) {
    const Eigen::VectorXd qk = q.row(k).transpose();
    models::tool_jacobian(model, data, qk, jac);
    v.row(k) = 1000.0 * (jac.topRows<3>() * qd.row(k).transpose()).transpose();
  }
  return v;
}
}  // namespace internal

std::string ExecutionOptions::Validate() const {
  auto positive = [](const char* name, double v) -> std::string {
    if (std::isfinite(v) && v > 0.0) return "";
    return std::string(name) + " = " + Num(v) + ": must be a finite number > 0";
  };
  for (const std::string& m :
       {positive("servo_period_s", servo_period_s),
        positive("simulation_rate_hz", simulation_rate_hz),
        positive("natural_frequency_rad_s", natural_frequency_rad_s),
        positive("damping_ratio", damping_ratio), positive("mass_scale", mass_scale),
        positive("accuracy_mm", accuracy_mm)})
    if (!m.empty()) return m;
  return "";
}

std::string ToString(ExecutionOptions::Controller controller) {
  return controller == ExecutionOptions::Controller::kPd ? "pd" : "computed-torque";
}

ExecutionOptions::Controller ControllerFromString(const std::string& value) {
  if (value == "computed-torque") return ExecutionOptions::Controller::kComputedTorque;
  if (value == "pd") return ExecutionOptions::Controller::kPd;
  throw InputError("controller = '" + value + "': expected computed-torque or pd");
}

std::string ToString(ExecutionOptions::TorqueUpdate update) {
  return update == ExecutionOptions::TorqueUpdate::kContinuous ? "continuous" : "zero-order-hold";
}

ExecutionOptions::TorqueUpdate TorqueUpdateFromString(const std::string& value) {
  if (value == "zero-order-hold") return ExecutionOptions::TorqueUpdate::kZeroOrderHold;
  if (value == "continuous") return ExecutionOptions::TorqueUpdate::kContinuous;
  throw InputError("torque_update = '" + value + "': expected zero-order-hold or continuous");
}

std::string ExecutionReport::OneLine() const {
  std::ostringstream os;
  os.precision(4);
  os << "servo: " << servo_samples << " samples, max deviation " << max_cartesian_deviation_mm
     << " mm (rms " << rms_cartesian_deviation_mm << ", at s = " << s_at_max_deviation_mm
     << " mm), ratios torque " << max_torque_ratio << " (joint " << torque_ratio_joint + 1
     << "), velocity " << max_velocity_ratio << " (joint " << velocity_ratio_joint + 1
     << "), acceleration " << max_mean_acceleration_ratio << " per servo period ("
     << max_acceleration_ratio << " Hermite peak), position " << max_position_ratio;
  os << "; jerk " << max_jerk << " rad/s^3 (joint " << jerk_joint + 1 << ")";
  if (max_jerk_ratio > 0) os << ", ratio " << max_jerk_ratio;
  os << "; tool speed " << max_tool_speed_mm_s << " mm/s";
  if (max_tool_speed_ratio > 0) os << " (ratio " << max_tool_speed_ratio << ")";
  os << ", tool acceleration " << max_tool_acceleration_mm_s2 << " mm/s^2";
  if (max_tool_acceleration_ratio > 0) os << " (ratio " << max_tool_acceleration_ratio << ")";
  if (simulated) {
    os << "; simulation: ";
    if (!simulation_ok) os << "FAILED (" << simulation_message << "), ";
    os << "tracking error " << sim_max_tracking_error_mm << " mm, path deviation "
       << sim_max_cartesian_deviation_mm << " mm, torque ratio " << sim_max_torque_ratio;
  }
  return os.str();
}

ExecutionReport CheckExecution(const models::RobotModel& model, const Path& path,
                               const PlannedTrajectory& plan, const JointLimits& limits,
                               const ExecutionOptions& options) {
  const std::string invalid = options.Validate();
  if (!invalid.empty()) throw InputError("execution options: " + invalid);
  const int n = model.dof();
  CheckPlan(plan, n);
  const Eigen::VectorXd lo =
      CheckLimit("limits.position_lower", limits.position_lower, n, -kInf, false);
  const Eigen::VectorXd up =
      CheckLimit("limits.position_upper", limits.position_upper, n, kInf, false);
  const Eigen::VectorXd v_max = CheckLimit("limits.velocity", limits.velocity, n, kInf, true);
  const Eigen::VectorXd a_max =
      CheckLimit("limits.acceleration", limits.acceleration, n, kInf, true);
  const Eigen::VectorXd tau_max = CheckLimit("limits.torque", limits.torque, n, kInf, true);
  const Eigen::VectorXd j_max = CheckLimit("limits.jerk", limits.jerk, n, kInf, true);
  if (!(limits.tool_speed_mm_s > 0.0))
    internal::Fail("limits.tool_speed_mm_s", Num(limits.tool_speed_mm_s), "must be > 0 (or +inf)");
  if (!(limits.tool_acceleration_mm_s2 > 0.0))
    internal::Fail("limits.tool_acceleration_mm_s2", Num(limits.tool_acceleration_mm_s2),
                   "must be > 0 (or +inf)");
  for (int i = 0; i < n; ++i)
    if (lo[i] > up[i])
      internal::Fail("limits.position_lower[" + std::to_string(i) + "]", Num(lo[i]),
                     "exceeds position_upper = " + Num(up[i]));

  ExecutionReport report;
  const Eigen::MatrixXd* tau = plan.tau.size() ? &plan.tau : nullptr;
  report.servo = ResampleAtServoRate(plan.t, plan.q, plan.qd, options.servo_period_s, tau);
  const ServoTrajectory& servo = report.servo;
  const Eigen::Index J = servo.t.size();
  report.servo_samples = static_cast<int>(J);

  // The torque the drives need to follow the interpolated motion, with the model's full dynamics.
  models::RobotData<double> data(model);
  report.servo_tau.resize(J, n);
  Eigen::VectorXd q(n), qd(n), qdd(n), tau_k(n);
  for (Eigen::Index j = 0; j < J; ++j) {
    q = servo.q.row(j).transpose();
    qd = servo.qd.row(j).transpose();
    qdd = servo.qdd.row(j).transpose();
    models::rnea(model, data, q, qd, qdd, tau_k);
    report.servo_tau.row(j) = tau_k.transpose();
  }

  const PositionKinematics fk = [&model](const Eigen::VectorXd& x) {
    return models::tool_position_mm(model, x);
  };
  const PathDeviation deviation = ComputePathDeviation(servo, fk, path);
  report.servo_deviation_mm = deviation.deviation;
  report.servo_s_mm = deviation.s;
  report.max_cartesian_deviation_mm = deviation.max;
  report.rms_cartesian_deviation_mm = deviation.rms;
  report.s_at_max_deviation_mm = deviation.s_at_max;
  report.t_at_max_deviation_s = servo.t[deviation.index_at_max];
  report.within_accuracy = deviation.max <= options.accuracy_mm;

  const RatioMax torque = MaxRatio(report.servo_tau, tau_max);
  report.max_torque_ratio = torque.ratio;
  report.torque_ratio_joint = torque.joint;
  report.torque_ratio_time_s = servo.t[torque.sample];
  const RatioMax velocity = MaxRatio(servo.qd, v_max);
  report.max_velocity_ratio = velocity.ratio;
  report.velocity_ratio_joint = velocity.joint;
  report.velocity_ratio_time_s = servo.t[velocity.sample];
  const RatioMax acceleration = MaxRatio(servo.qdd, a_max);
  report.max_acceleration_ratio = acceleration.ratio;
  report.acceleration_ratio_joint = acceleration.joint;
  report.acceleration_ratio_time_s = servo.t[acceleration.sample];
  for (Eigen::Index j = 0; j + 1 < J; ++j) {
    const double dt = servo.t[j + 1] - servo.t[j];
    if (!(dt > 0)) continue;
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(a_max[i])) continue;
      const double r = std::abs(servo.qd(j + 1, i) - servo.qd(j, i)) / dt / a_max[i];
      if (r > report.max_mean_acceleration_ratio) {
        report.max_mean_acceleration_ratio = r;
        report.mean_acceleration_ratio_joint = i;
      }
    }
  }
  for (Eigen::Index j = 0; j < J; ++j)
    for (int i = 0; i < n; ++i) {
      const double r = PositionRatio(servo.q(j, i), lo[i], up[i]);
      if (r > report.max_position_ratio) {
        report.max_position_ratio = r;
        report.position_ratio_joint = i;
        report.position_ratio_time_s = servo.t[j];
      }
    }
  MeasureJerk(servo, j_max, &report);
  MeasureTool(model, servo, limits, &report);
  constexpr double kSlack = 1.0 + kLimitRatioSlack;
  report.within_limits = report.max_torque_ratio <= kSlack && report.max_velocity_ratio <= kSlack &&
                         report.max_mean_acceleration_ratio <= kSlack &&
                         report.max_position_ratio <= kSlack && report.max_jerk_ratio <= kSlack &&
                         report.max_tool_speed_ratio <= kSlack &&
                         report.max_tool_acceleration_ratio <= kSlack;

  if (options.simulate) internal::SimulateTracking(model, path, plan, tau_max, options, &report);
  return report;
}

}  // namespace sotp::recipes
