#pragma once
// Internal: the robot's dynamics along the fixed PP joint path q~(s) at one arc length s,
//   tau = A(s) a + B(s) b + g(s) + friction(q~'(s) sqrt(b)),   a = d2s/dt2, b = (ds/dt)^2,
//   A = (M + armature) q~',  B = M q~'' + C(q~, q~') q~' + armature q~'',  g = gravity,
// with qd = q~' sqrt(b) and qdd = q~'' b + q~' a (Verscheure et al. 2009; Bobrow et al. 1985).

#include <Eigen/Core>

#include <cmath>
#include <vector>

#include "sotp/models/robot_data.h"
#include "sotp/models/robot_model.h"
#include "tp_common.h"

namespace sotp::recipes::internal {

struct PathPoint {
  double s = 0;
  Eigen::VectorXd dq, ddq, A, B, g;  // q~', q~'' and the torque coefficients (n each)
};

/// Evaluates PathPoints on the PP cubics (three RNEA passes each). Holds a workspace: one
/// instance per thread.
class PathPointEvaluator {
 public:
  PathPointEvaluator(const models::RobotModel& model, const std::vector<PpCubic>& cubics);
  /// True when a joint has viscous or Coulomb friction (the torque is then not linear in b).
  bool friction() const { return friction_; }
  /// The point at arc length s on the cubic of key-node interval `phase`.
  PathPoint At(int phase, double s);

 private:
  const models::RobotModel& model_;
  const std::vector<PpCubic>& cubics_;
  int n_;
  models::RobotData<double> data_;
  Eigen::VectorXd q_, dq_, ddq_, zero_;
  std::vector<double> armature_;
  bool friction_ = false;
};

/// Friction torque of joint i at joint speed qd (viscous + smoothed Coulomb), any scalar.
template <typename T>
T Friction(const models::RobotModel& model, int i, const T& qd) {
  using std::tanh;
  const models::JointDrive& d = model.joint(i).drive;
  return qd * d.viscous + tanh(qd * (1.0 / d.coulomb_smoothing)) * d.coulomb;
}

/// [tau (n), qd^2 (n), qdd (n)] at a path point for given a and b; `speed` = sqrt(b) is read
/// only with friction (null: b is identically zero, so is the friction).
template <typename T>
void JointTerms(const models::RobotModel* friction_model, const PathPoint& p, const T& a,
                const T& b, const T* speed, T* out) {
  const int n = static_cast<int>(p.dq.size());
  for (int i = 0; i < n; ++i) {
    T tau = a * p.A[i] + b * p.B[i] + p.g[i];
    if (friction_model && speed) tau += Friction(*friction_model, i, *speed * p.dq[i]);
    out[i] = tau;
    out[n + i] = b * (p.dq[i] * p.dq[i]);
    out[2 * n + i] = b * p.ddq[i] + a * p.dq[i];
  }
}

}  // namespace sotp::recipes::internal
