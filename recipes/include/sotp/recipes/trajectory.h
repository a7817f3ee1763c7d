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

/// Joint limits the plan must respect (n each; +inf where there is none).
struct JointLimits {
  Eigen::VectorXd position_lower, position_upper;  ///< rad
  Eigen::VectorXd velocity;                        ///< rad/s, |qd| <= velocity
  Eigen::VectorXd acceleration;                    ///< rad/s^2, |qdd| <= acceleration
  Eigen::VectorXd torque;                          ///< N·m, |tau| <= torque
};

}  // namespace sotp::recipes
