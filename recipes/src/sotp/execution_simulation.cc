/// @file execution_simulation.cc
/// The tracking simulation of the execution check: the plant M(q) q̈ + h(q, q̇) = τ integrated by
/// classical RK4 at the simulation rate, under a computed-torque or PD-plus-feedforward loop on
/// the plan's Hermite interpolant (what the servo interpolator hands the joint controllers).

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "../paths/internal/checks.h"
#include "../paths/internal/hermite.h"
#include "execution_internal.h"
#include "sotp/core/errors.h"
#include "sotp/models/dynamics.h"
#include "sotp/models/kinematics.h"

namespace sotp::recipes::internal {
namespace {

/// A joint error beyond this (rad) means the loop has lost the trajectory: stop and report.
constexpr double kDivergedJointError = 6.283185307179586;

}  // namespace

HermiteReference::HermiteReference(const PlannedTrajectory& plan)
    : t_(plan.t), q_(plan.q), qd_(plan.qd), tau_(plan.tau) {}

Eigen::Index HermiteReference::Interval(double t) const {
  const Eigen::Index K = t_.size();
  // Largest k with t_k <= t: that interval has positive length unless t is at the end.
  const double* begin = t_.data();
  Eigen::Index k = static_cast<Eigen::Index>(std::upper_bound(begin, begin + K, t) - begin) - 1;
  k = std::clamp<Eigen::Index>(k, 0, K - 2);
  while (k > 0 && t_[k + 1] == t_[k]) --k;  // degenerate last interval(s)
  return k;
}

void HermiteReference::Evaluate(double t, Eigen::VectorXd* q, Eigen::VectorXd* qd,
                                Eigen::VectorXd* qdd) const {
  t = std::clamp(t, start_time(), end_time());
  const Eigen::Index k = Interval(t);
  const double h = t_[k + 1] - t_[k];
  const double x = std::clamp((t - t_[k]) / h, 0.0, 1.0);
  double b[4], db[4], ddb[4];
  HermiteBasis(x, b, db, ddb);
  const auto q0 = q_.row(k).transpose(), q1 = q_.row(k + 1).transpose();
  const auto m0 = qd_.row(k).transpose(), m1 = qd_.row(k + 1).transpose();
  *q = b[0] * q0 + b[1] * h * m0 + b[2] * q1 + b[3] * h * m1;
  *qd = (db[0] * q0 + db[2] * q1) / h + db[1] * m0 + db[3] * m1;
  *qdd = (ddb[0] * q0 + ddb[2] * q1) / (h * h) + (ddb[1] * m0 + ddb[3] * m1) / h;
}

bool HermiteReference::Torque(double t, Eigen::VectorXd* tau) const {
  if (tau_.size() == 0) return false;
  t = std::clamp(t, start_time(), end_time());
  const Eigen::Index k = Interval(t);
  const double x = std::clamp((t - t_[k]) / (t_[k + 1] - t_[k]), 0.0, 1.0);
  *tau = ((1.0 - x) * tau_.row(k) + x * tau_.row(k + 1)).transpose();
  return true;
}

models::RobotModel ScaledPlant(const models::RobotModel& model, double mass_scale) {
  models::RobotModelSpec spec = model.ToSpec();
  for (models::Joint& joint : spec.joints) {
    joint.inertia.mass *= mass_scale;
    joint.inertia.rotational *= mass_scale;
  }
  return models::RobotModel(std::move(spec));
}

void SimulateTracking(const models::RobotModel& model, const Path& path,
                      const PlannedTrajectory& plan, const Eigen::VectorXd& torque_limit,
                      const ExecutionOptions& options, ExecutionReport* report) {
  using Controller = ExecutionOptions::Controller;
  const int n = model.dof();
  report->simulated = true;
  report->simulation_ok = true;
  report->simulation_message = "ok";

  std::optional<models::RobotModel> scaled;
  if (options.mass_scale != 1.0) scaled.emplace(ScaledPlant(model, options.mass_scale));
  const models::RobotModel& plant = scaled ? *scaled : model;
  models::RobotData<double> plant_data(plant), control_data(model);
  const HermiteReference reference(plan);

  // Gains: the closed loop of each joint is e'' + 2ζω e' + ω² e = 0 (computed torque) or close to
  // it for the PD, whose gains are scaled by the diagonal of the nominal M(q_0).
  const double w = options.natural_frequency_rad_s, zeta = options.damping_ratio;
  const double kp = w * w, kd = 2.0 * zeta * w;
  Eigen::VectorXd pd_scale = Eigen::VectorXd::Ones(n);
  if (options.controller == Controller::kPd) {
    const Eigen::VectorXd q0 = plan.q.row(0).transpose();
    pd_scale = models::mass_matrix(model, control_data, q0).diagonal();
  }

  Eigen::VectorXd q_ref(n), qd_ref(n), qdd_ref(n), q_next(n), qd_next(n), qdd_next(n);
  Eigen::VectorXd a_cmd(n), tau_ff(n);
  // Commanded torque at time t for the measured (q, qd). With t_next > t (zero-order hold) the
  // feedforward acceleration is the mean reference acceleration over [t, t_next], which a
  // controller with a buffered reference knows, so the held torque does not lag by half a step.
  auto command = [&](double t, double t_next, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                     Eigen::VectorXd* tau) {
    reference.Evaluate(t, &q_ref, &qd_ref, &qdd_ref);
    Eigen::VectorXd a_ff = qdd_ref;
    bool has_tau = reference.Torque(t, &tau_ff);
    if (t_next > t) {
      reference.Evaluate(t_next, &q_next, &qd_next, &qdd_next);
      a_ff = (qd_next - qd_ref) / (t_next - t);
      Eigen::VectorXd tau_next(n);
      if (has_tau && reference.Torque(t_next, &tau_next)) tau_ff = 0.5 * (tau_ff + tau_next);
    }
    if (options.controller == Controller::kComputedTorque) {
      a_cmd = a_ff + kd * (qd_ref - qd) + kp * (q_ref - q);
      models::rnea(model, control_data, q, qd, a_cmd, *tau);
      return;
    }
    if (!has_tau) models::rnea(model, control_data, q_ref, qd_ref, a_ff, tau_ff);
    *tau = tau_ff + pd_scale.cwiseProduct(kp * (q_ref - q) + kd * (qd_ref - qd));
  };

  // Time grid t_0 + k·Δt, with t_end appended when it is off the grid (as the servo resampling).
  const double t0 = reference.start_time(), t_end = reference.end_time();
  const double dt = 1.0 / options.simulation_rate_hz;
  const auto steps = static_cast<Eigen::Index>(std::floor((t_end - t0) / dt + 1e-9));
  std::vector<double> times;
  for (Eigen::Index k = 0; k <= steps; ++k) times.push_back(std::min(t0 + k * dt, t_end));
  if (t_end - times.back() > 1e-9 * dt) times.push_back(t_end);
  else times.back() = t_end;
  const auto S = static_cast<Eigen::Index>(times.size());

  report->sim_t.resize(S);
  report->sim_q.resize(S, n);
  report->sim_tau.resize(S, n);
  report->sim_tracking_error_mm.resize(S);
  Eigen::VectorXd q = plan.q.row(0).transpose(), qd = plan.qd.row(0).transpose();
  Eigen::VectorXd tau(n), k1q, k1v(n), k2q, k2v(n), k3q, k3v(n), k4q, k4v(n), qs, vs;
  const bool continuous = options.torque_update == ExecutionOptions::TorqueUpdate::kContinuous;
  // dx/dt of the plant at (t, q, v); the controller runs at each stage when continuous.
  auto derivative = [&](double t, const Eigen::VectorXd& qq, const Eigen::VectorXd& vv,
                        Eigen::VectorXd* acc) {
    if (continuous) command(t, t, qq, vv, &tau);
    models::forward_dynamics(plant, plant_data, qq, vv, tau, *acc);
  };

  Eigen::Index recorded = 0;
  try {
    for (Eigen::Index k = 0; k < S; ++k) {
      const double t = times[static_cast<size_t>(k)];
      const bool last = k + 1 == S;
      const double t_next = last ? t : times[static_cast<size_t>(k) + 1];
      command(t, continuous ? t : t_next, q, qd, &tau);
      report->sim_t[k] = t;
      report->sim_q.row(k) = q.transpose();
      report->sim_tau.row(k) = tau.transpose();
      reference.Evaluate(t, &q_ref, &qd_ref, &qdd_ref);
      const double joint_error = (q - q_ref).cwiseAbs().maxCoeff();
      report->sim_max_joint_error_rad = std::max(report->sim_max_joint_error_rad, joint_error);
      report->sim_tracking_error_mm[k] =
          (models::tool_position_mm(model, q) - models::tool_position_mm(model, q_ref)).norm();
      recorded = k + 1;
      if (last) break;
      const double h = t_next - t;
      derivative(t, q, qd, &k1v);
      k1q = qd;
      qs = q + 0.5 * h * k1q;
      vs = qd + 0.5 * h * k1v;
      derivative(t + 0.5 * h, qs, vs, &k2v);
      k2q = vs;
      qs = q + 0.5 * h * k2q;
      vs = qd + 0.5 * h * k2v;
      derivative(t + 0.5 * h, qs, vs, &k3v);
      k3q = vs;
      qs = q + h * k3q;
      vs = qd + h * k3v;
      derivative(t_next, qs, vs, &k4v);
      k4q = vs;
      q += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
      qd += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
      if (!q.allFinite() || !qd.allFinite()) {
        report->simulation_ok = false;
        report->simulation_message = "non-finite state at t = " + Num(t_next) + " s";
        break;
      }
      reference.Evaluate(t_next, &q_ref, &qd_ref, &qdd_ref);
      Eigen::Index joint = 0;
      const double e = (q - q_ref).cwiseAbs().maxCoeff(&joint);
      if (e > kDivergedJointError) {
        report->simulation_ok = false;
        report->simulation_message = "diverged at t = " + Num(t_next) + " s: joint " +
                                     std::to_string(joint + 1) + " is " + Num(e) +
                                     " rad off the reference";
        break;
      }
    }
  } catch (const NumericalError& e) {
    report->simulation_ok = false;
    report->simulation_message = std::string("dynamics failed: ") + e.what();
  }

  report->sim_t.conservativeResize(recorded);
  report->sim_q.conservativeResize(recorded, n);
  report->sim_tau.conservativeResize(recorded, n);
  report->sim_tracking_error_mm.conservativeResize(recorded);
  report->sim_max_tracking_error_mm = recorded ? report->sim_tracking_error_mm.maxCoeff() : 0.0;
  for (Eigen::Index k = 0; k < recorded; ++k)
    for (int i = 0; i < n; ++i) {
      if (std::isinf(torque_limit[i])) continue;
      const double r = std::abs(report->sim_tau(k, i)) / torque_limit[i];
      if (r > report->sim_max_torque_ratio) {
        report->sim_max_torque_ratio = r;
        report->sim_torque_ratio_joint = i;
      }
    }
  if (recorded == 0) return;
  const PositionKinematics fk = [&model](const Eigen::VectorXd& x) {
    return models::tool_position_mm(model, x);
  };
  const PathDeviation deviation = ComputePathDeviation(report->sim_q, fk, path);
  report->sim_deviation_mm = deviation.deviation;
  report->sim_max_cartesian_deviation_mm = deviation.max;
}

}  // namespace sotp::recipes::internal
