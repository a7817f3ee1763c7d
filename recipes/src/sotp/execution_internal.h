#pragma once
/// @file execution_internal.h
/// Internals of the execution check shared by execution.cc (servo check, input checks) and
/// execution_simulation.cc (tracking simulation).

#include <vector>

#include <Eigen/Core>

#include "sotp/models/robot_model.h"
#include "sotp/recipes/execution.h"

namespace sotp::recipes::internal {

/// The reference motion a controller follows: the plan's cubic Hermite interpolant on (q, q̇),
/// the same one ResampleAtServoRate evaluates, but at any time. At a sample time it uses the
/// interval that starts there (the last interval at the end); zero-length intervals (phase
/// boundaries) are skipped. The planned torque, if any, is interpolated linearly.
class HermiteReference {
 public:
  /// The plan must have passed the input checks of CheckExecution (K ≥ 2, t non-decreasing with
  /// positive duration, consistent sizes).
  explicit HermiteReference(const PlannedTrajectory& plan);

  /// Reference state at time t (clamped to [t_0, t_end]): q (rad), q̇ (rad/s), q̈ (rad/s²).
  void Evaluate(double t, Eigen::VectorXd* q, Eigen::VectorXd* qd, Eigen::VectorXd* qdd) const;
  /// Linearly interpolated planned torque at t (N·m); false (and tau untouched) if the plan has
  /// no torques.
  bool Torque(double t, Eigen::VectorXd* tau) const;

  double start_time() const { return t_[0]; }
  double end_time() const { return t_[t_.size() - 1]; }

 private:
  /// Index k of the interval [t_k, t_{k+1}] (t_{k+1} > t_k) used at time t.
  Eigen::Index Interval(double t) const;

  const Eigen::VectorXd& t_;
  const Eigen::MatrixXd& q_;
  const Eigen::MatrixXd& qd_;
  const Eigen::MatrixXd& tau_;
};

/// Tool-point velocities J_p(q_k) q̇_k at the rows of q, q̇ (K × n), in mm/s (K × 3).
Eigen::MatrixXd ToolVelocitiesMmS(const models::RobotModel& model, const Eigen::MatrixXd& q,
                                  const Eigen::MatrixXd& qd);

/// The plant of the simulation: `model` with every link's mass and rotational inertia multiplied
/// by `mass_scale` (COM positions, armature and friction unchanged).
models::RobotModel ScaledPlant(const models::RobotModel& model, double mass_scale);

/// Runs the tracking simulation of ExecutionOptions and fills the `sim_*` fields, `simulated`,
/// `simulation_ok` and `simulation_message` of `report`. Never throws for a diverging
/// simulation; `torque_limit` has n entries (+inf where there is none).
void SimulateTracking(const models::RobotModel& model, const Path& path,
                      const PlannedTrajectory& plan, const Eigen::VectorXd& torque_limit,
                      const ExecutionOptions& options, ExecutionReport* report);

}  // namespace sotp::recipes::internal
