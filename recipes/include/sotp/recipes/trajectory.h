#pragma once
/// @file trajectory.h
/// A planned joint trajectory as time samples, the hand-over format between the trajectory-
/// planning stage, the execution check and the output files.

#include <Eigen/Core>

#include <limits>

namespace sotp::recipes {

/// Samples of a planned trajectory (K samples, n joints; one row per sample, as in servo.h).
/// Consecutive samples may share a time (phase boundaries); `t` never decreases.
struct PlannedTrajectory {
  Eigen::VectorXd t;    ///< s, K
  Eigen::VectorXd s;    ///< arc length along the path at each sample, mm, K
  Eigen::MatrixXd q;    ///< rad (or m), K x n
  Eigen::MatrixXd qd;   ///< rad/s, K x n
  Eigen::MatrixXd tau;  ///< N·m, K x n (planned torques)

  int samples() const { return static_cast<int>(t.size()); }
  double duration() const { return t.size() ? t[t.size() - 1] - t[0] : 0.0; }
};

/// A limit counts as respected while value / limit <= 1 + kLimitRatioSlack (the TP limit check,
/// the execution check and the `sotp plan` verdict all use this).
constexpr double kLimitRatioSlack = 1e-6;

/// Limits the plan must respect: per joint (n each, or empty; +inf where there is none) and, at
/// the tool point, Cartesian ones (+inf: none).
struct JointLimits {
  Eigen::VectorXd position_lower, position_upper;  ///< rad
  Eigen::VectorXd velocity;                        ///< rad/s, |qd| <= velocity
  Eigen::VectorXd acceleration;                    ///< rad/s^2, |qdd| <= acceleration
  Eigen::VectorXd torque;                          ///< N·m, |tau| <= torque
  /// rad/s^3, |d3q/dt3| <= jerk (empty or +inf: none). Imposed by the convex TP formulation
  /// (docs/sotp.md, "Jerk limits"); the execution check measures against it.
  Eigen::VectorXd jerk;
  /// Tool-point speed |v| = |J_p(q) qd|, mm/s.
  double tool_speed_mm_s = std::numeric_limits<double>::infinity();
  /// Tool-point acceleration |dv/dt|, mm/s^2.
  double tool_acceleration_mm_s2 = std::numeric_limits<double>::infinity();
};

}  // namespace sotp::recipes
