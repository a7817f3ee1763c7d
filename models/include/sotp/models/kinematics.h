#pragma once
/// @file kinematics.h
/// Forward kinematics and the geometric tool Jacobian of a serial chain, templated on the scalar
/// (double, ceres::Jet, nested Jets). Positions in metres, angles in radians; the `_mm` helpers
/// are for printing.

#include <vector>

#include "sotp/models/robot_data.h"
#include "sotp/models/robot_model.h"
#include "sotp/models/scalar.h"

namespace sotp::models {

/// Poses of every moving link frame M_1..M_n and of the tool frame, in the base frame.
template <typename T>
struct LinkPoses {
  std::vector<Pose<T>> link;  ///< n entries
  Pose<T> tool;
};

/// Fills `d.rel_*`, `d.world_*` and `d.tool_world_*` for joint positions q (n; rad or m).
/// @throws sotp::InputError if q has the wrong size.
template <typename T>
void update_kinematics(const RobotModel& model, RobotData<T>& d, const Vec<T>& q) {
  CheckSize(model, q.size(), "q");
  using M3 = internal::M3<T>;
  using V3 = internal::V3<T>;
  M3 R = M3::Identity();
  V3 p = V3::Zero();
  for (int i = 0; i < d.dof; ++i) {
    if (d.revolute[i]) {
      d.rel_R[i] = d.origin_R[i] * internal::AxisRotation(d.axis_K[i], d.axis_K2[i], q(i));
      d.rel_p[i] = d.origin_p[i];
    } else {
      d.rel_R[i] = d.origin_R[i];
      d.rel_p[i] = d.origin_p[i] + d.origin_R[i] * (q(i) * d.axis[i]);
    }
    p = p + R * d.rel_p[i];
    R = R * d.rel_R[i];
    d.world_R[i] = R;
    d.world_p[i] = p;
  }
  d.tool_world_p = p + R * d.tool_p;
  d.tool_world_R = R * d.tool_R;
}

/// Tool pose for q (n), with a caller-owned workspace (no allocation).
template <typename T>
Pose<T> tool_pose(const RobotModel& model, RobotData<T>& d, const Vec<T>& q) {
  update_kinematics(model, d, q);
  Pose<T> pose;
  internal::ToEigen(d.tool_world_p, pose.p);
  internal::ToEigen(d.tool_world_R, pose.R);
  return pose;
}

/// Tool pose (position in m, orientation) for joint positions q (n; rad or m).
/// @throws sotp::InputError if q has the wrong size.
template <typename T>
Pose<T> tool_pose(const RobotModel& model, const Vec<T>& q) {
  RobotData<T> d(model);
  return tool_pose(model, d, q);
}

/// Poses of all link frames and the tool for q (n).
template <typename T>
LinkPoses<T> forward_kinematics(const RobotModel& model, const Vec<T>& q) {
  RobotData<T> d(model);
  update_kinematics(model, d, q);
  LinkPoses<T> out;
  out.link.resize(static_cast<size_t>(model.dof()));
  for (int i = 0; i < model.dof(); ++i) {
    internal::ToEigen(d.world_p[i], out.link[i].p);
    internal::ToEigen(d.world_R[i], out.link[i].R);
  }
  internal::ToEigen(d.tool_world_p, out.tool.p);
  internal::ToEigen(d.tool_world_R, out.tool.R);
  return out;
}

/// Geometric Jacobian of the tool frame at q (n): rows 0-2 map qd to the linear velocity of the
/// tool origin (m/s), rows 3-5 to the angular velocity (rad/s), both in the base frame. J is
/// resized to 6 x n. Uses and updates the kinematics in `d`.
template <typename T>
void tool_jacobian(const RobotModel& model, RobotData<T>& d, const Vec<T>& q,
                   Eigen::Matrix<T, 6, Eigen::Dynamic>& J) {
  update_kinematics(model, d, q);
  J.resize(6, d.dof);
  const T zero = Const<T>(0.0);
  for (int i = 0; i < d.dof; ++i) {
    // The axis is the same in J_i and M_i; express it in the base frame.
    const internal::V3<T> z = d.world_R[i] * d.axis[i];
    if (d.revolute[i]) {
      const internal::V3<T> v = internal::Cross(z, d.tool_world_p - d.world_p[i]);
      for (int r = 0; r < 3; ++r) {
        J(r, i) = v[r];
        J(3 + r, i) = z[r];
      }
    } else {
      for (int r = 0; r < 3; ++r) {
        J(r, i) = z[r];
        J(3 + r, i) = zero;
      }
    }
  }
}

namespace internal {
/// The forward pass of the recursive Newton-Euler algorithm after update_kinematics(d, q): the
/// angular velocity d.w, angular acceleration d.dw and linear acceleration d.acc of the origin of
/// every link frame M_i, in M_i, for joint velocities qd and accelerations qdd, with the base
/// accelerating linearly by `a_base` (rnea passes gravity as an upward acceleration).
template <typename T>
void propagate_motion(RobotData<T>& d, const Vec<T>& qd, const Vec<T>& qdd, const V3<T>& a_base) {
  V3<T> w_prev = V3<T>::Zero(), dw_prev = V3<T>::Zero(), a_prev = a_base;
  const T two = Const<T>(2.0);
  for (int i = 0; i < d.dof; ++i) {
    const V3<T>& p = d.rel_p[i];
    const V3<T> a_at_p = a_prev + Cross(dw_prev, p) + Cross(w_prev, Cross(w_prev, p));
    V3<T> w = TransposeTimes(d.rel_R[i], w_prev);
    V3<T> dw = TransposeTimes(d.rel_R[i], dw_prev);
    V3<T> a = TransposeTimes(d.rel_R[i], a_at_p);
    const V3<T> s_qd = qd(i) * d.axis[i];
    if (d.revolute[i]) {
      dw += Cross(w, s_qd) + qdd(i) * d.axis[i];
      w += s_qd;
    } else {
      a += two * Cross(w, s_qd) + qdd(i) * d.axis[i];
    }
    d.w[i] = w;
    d.dw[i] = dw;
    d.acc[i] = a;
    w_prev = w;
    dw_prev = dw;
    a_prev = a;
  }
}
}  // namespace internal

/// Linear acceleration of the tool origin (m/s^2, base frame) for joint positions q, velocities
/// qd and accelerations qdd (n each): J_p(q) qdd + (dJ_p/dt) qd, by the forward pass of
/// Newton-Euler without gravity. Uses and updates the kinematics and motion buffers in `d`.
/// @throws sotp::InputError if a vector has the wrong size.
template <typename T>
void tool_acceleration(const RobotModel& model, RobotData<T>& d, const Vec<T>& q, const Vec<T>& qd,
                       const Vec<T>& qdd, Eigen::Matrix<T, 3, 1>& a) {
  using internal::Cross;
  CheckSize(model, qd.size(), "qd");
  CheckSize(model, qdd.size(), "qdd");
  update_kinematics(model, d, q);
  internal::propagate_motion(d, qd, qdd, internal::V3<T>::Zero());
  const int e = d.dof - 1;
  const internal::V3<T> a_tool =
      d.acc[e] + Cross(d.dw[e], d.tool_p) + Cross(d.w[e], Cross(d.w[e], d.tool_p));
  internal::ToEigen(d.world_R[e] * a_tool, a);
}

/// Geometric tool Jacobian (6 x n, linear rows first, base frame) at q (n) in double.
/// @throws sotp::InputError if q has the wrong size.
Eigen::Matrix<double, 6, Eigen::Dynamic> tool_jacobian(const RobotModel& model,
                                                       const Eigen::VectorXd& q);

/// Tool-origin acceleration (m/s^2, base frame) for (q, qd, qdd) in double.
/// @throws sotp::InputError if a vector has the wrong size.
Eigen::Vector3d tool_acceleration(const RobotModel& model, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd);

/// Tool position in millimetres (for printing and the paper's mm-based paths).
Eigen::Vector3d tool_position_mm(const RobotModel& model, const Eigen::VectorXd& q);

}  // namespace sotp::models
