#pragma once
// Internal: the robot's dynamics along the fixed PP joint path q~(s) at one arc length s,
//   tau = A(s) a + B(s) b + g(s) + friction(q~'(s) sqrt(b)),   a = d2s/dt2, b = (ds/dt)^2,
//   A = (M + armature) q~',  B = M q~'' + C(q~, q~') q~' + armature q~'',  g = gravity,
// with qd = q~' sqrt(b) and qdd = q~'' b + q~' a (Verscheure et al. 2009; Bobrow et al. 1985).

#include <Eigen/Core>

#include <cmath>
#include <vector>

#include <ceres/jet.h>

#include "sotp/models/dynamics.h"
#include "sotp/models/kinematics.h"
#include "sotp/models/robot_data.h"
#include "sotp/models/robot_model.h"
#include "tp_common.h"

namespace sotp::recipes::internal {

/// What the path laws need of a model's drives: each joint's armature, and whether any joint
/// has viscous or Coulomb friction (the torque is then not linear in b).
struct DriveTerms {
  explicit DriveTerms(const models::RobotModel& model);
  std::vector<double> armature;
  bool friction = false;
};

/// A, B, g at joint position q, path slope dq and curvature ddq (any scalar: double here, a
/// Taylor-carrying Jet in the reduced form): three RNEA passes without drive terms, plus the
/// armature on A and B. `zero` is a zero vector of size n; `d` a workspace.
template <typename T>
void PathTorqueCoefficients(const models::RobotModel& model, const DriveTerms& drive,
                            models::RobotData<T>& d, const models::Vec<T>& q,
                            const models::Vec<T>& dq, const models::Vec<T>& ddq,
                            const models::Vec<T>& zero, models::Vec<T>* A, models::Vec<T>* B,
                            models::Vec<T>* g) {
  const models::DynamicsTerms rigid{false, false};
  models::rnea(model, d, q, zero, dq, *A, rigid);
  models::rnea(model, d, q, dq, ddq, *B, rigid);
  models::rnea(model, d, q, zero, zero, *g, models::DynamicsTerms{true, false});
  for (int i = 0; i < model.dof(); ++i) {
    (*A)(i) = (*A)(i) + dq(i) * drive.armature[i];
    (*B)(i) = (*B)(i) + ddq(i) * drive.armature[i];
  }
}

/// The tool point's acceleration w = p' a + p'' b (p = fk(q~(s)) in mm) lies in the plane of
/// p' and p''; in the orthonormal frame e1 = p'/|p'|, e2 along the part of p'' orthogonal to
/// e1 its coordinates are w1 = |p'| a + c1 b and w2 = c2 b with c2 >= 0, so w2 >= 0 for b >= 0.
/// The disc |w| <= a_max on that half plane is replaced by the inscribed polygon with vertices
/// at angles k pi / K (k = 0..K, K = kToolDirections, even: the purely tangential and purely
/// normal directions are vertices, exact), i.e. K linear rows
///   cos(phi_j) w1 + sin(phi_j) w2 <= a_max cos(pi / (2K)),  phi_j = (j + 1/2) pi / K,
/// conservative by at most 1 - cos(pi / 64) = 0.12 % in mixed directions.
constexpr int kToolDirections = 32;
inline double ToolDirectionCos(int j) { return std::cos((j + 0.5) * M_PI / kToolDirections); }
inline double ToolDirectionSin(int j) { return std::sin((j + 0.5) * M_PI / kToolDirections); }
/// The polygon's edge distance as a fraction of a_max.
inline double ToolPolygonFactor() { return std::cos(M_PI / (2 * kToolDirections)); }

struct PathPoint {
  double s = 0;
  Eigen::VectorXd dq, ddq, A, B, g;  // q~', q~'' and the torque coefficients (n each)
  Eigen::VectorXd dddq;              // q~''' (n; constant on a cubic piece)
  /// Tool terms (only when the evaluator computes them): |p'| (mm/mm) and c1, c2 (1/mm) above.
  bool tool = false;
  double tool_t = 0, tool_c1 = 0, tool_c2 = 0;
};

/// Evaluates PathPoints on the PP cubics (three RNEA passes each). Holds a workspace: one
/// instance per thread.
class PathPointEvaluator {
 public:
  PathPointEvaluator(const models::RobotModel& model, const std::vector<PpCubic>& cubics);
  /// True when a joint has viscous or Coulomb friction (the torque is then not linear in b).
  bool friction() const { return drive_.friction; }
  /// The point at arc length s on the cubic of key-node interval `phase`.
  PathPoint At(int phase, double s);
  /// Also compute the tool terms of every point (PathPoint::tool); off by default.
  void EnableTool() { tool_ = true; }

 private:
  const models::RobotModel& model_;
  const std::vector<PpCubic>& cubics_;
  DriveTerms drive_;
  models::RobotData<double> data_;
  Eigen::VectorXd q_, dq_, ddq_, zero_;
  bool tool_ = false;
  models::RobotData<ceres::Jet<double, 1>> jet_data_;
};

/// [tau (n), qd^2 (n), qdd (n)] at a path point for given a and b and, for a point with tool
/// terms, [|v|^2, the K tool-acceleration polygon rows] after them; `speed` = sqrt(b) is read
/// only with friction (null: b is identically zero, so is the friction).
template <typename T>
void JointTerms(const models::RobotModel* friction_model, const PathPoint& p, const T& a,
                const T& b, const T* speed, T* out) {
  const int n = static_cast<int>(p.dq.size());
  for (int i = 0; i < n; ++i) {
    T tau = a * p.A[i] + b * p.B[i] + p.g[i];
    if (friction_model && speed)
      tau += models::friction_torque(*friction_model, i, *speed * p.dq[i]);
    out[i] = tau;
    out[n + i] = b * (p.dq[i] * p.dq[i]);
    out[2 * n + i] = b * p.ddq[i] + a * p.dq[i];
  }
  if (!p.tool) return;
  out[3 * n] = b * (p.tool_t * p.tool_t);
  for (int j = 0; j < kToolDirections; ++j) {
    const double c = ToolDirectionCos(j), si = ToolDirectionSin(j);
    out[3 * n + 1 + j] = a * (c * p.tool_t) + b * (c * p.tool_c1 + si * p.tool_c2);
  }
}

/// The joint jerks d3q/dt3 = q~''' sd^3 + 3 q~'' sd sdd + q~' d3s/dt3 (n) at a path point, for
/// b = sd^2, a = sdd, speed = sd and sjerk = d3s/dt3.
template <typename T>
void JerkTerms(const PathPoint& p, const T& a, const T& b, const T& speed, const T& sjerk, T* out) {
  for (int i = 0; i < static_cast<int>(p.dq.size()); ++i) {
    out[i] = speed * (b * p.dddq[i] + a * (3.0 * p.ddq[i])) + sjerk * p.dq[i];
  }
}

}  // namespace sotp::recipes::internal
