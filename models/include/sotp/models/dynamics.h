#pragma once
/// @file dynamics.h
/// Rigid-body dynamics of a serial chain, templated on the scalar (double, ceres::Jet, nested
/// Jets):
///
///   tau = M(q) qdd + C(q, qd) qd + g(q) + tau_drive(qd, qdd)
///
/// with tau_drive = armature * qdd + viscous * qd + coulomb * tanh(qd / smoothing) per joint
/// (JointDrive). Inverse dynamics is the recursive Newton-Euler algorithm in body frames (Luh,
/// Walker and Paul 1980; Featherstone, "Rigid Body Dynamics Algorithms", 2008, ch. 5); the mass
/// matrix is the composite-rigid-body algorithm (Walker and Orin 1982; Featherstone ch. 6); forward
/// dynamics is a Cholesky solve with M. The mass matrix includes the armature on its diagonal so
/// that `inverse_dynamics(q, qd, qdd) == M qdd + nonlinear_effects(q, qd)` holds exactly.
///
/// Units: q rad (m for prismatic joints), qd rad/s, qdd rad/s², tau N·m (N), M kg·m².
/// Every function throws sotp::InputError when a vector does not have dof() entries.

#include "sotp/models/kinematics.h"
#include "sotp/models/robot_data.h"
#include "sotp/models/robot_model.h"
#include "sotp/models/scalar.h"

namespace sotp::models {

/// Which terms the recursive Newton-Euler pass includes.
struct DynamicsTerms {
  bool gravity = true;  ///< include g(q)
  bool drive = true;    ///< include armature and friction
};

/// Recursive Newton-Euler inverse dynamics into `tau` (resized to n), with workspace `d`.
template <typename T>
void rnea(const RobotModel& model, RobotData<T>& d, const Vec<T>& q, const Vec<T>& qd,
          const Vec<T>& qdd, Vec<T>& tau, const DynamicsTerms& terms = {}) {
  using internal::Cross;
  using internal::Dot;
  using V3 = internal::V3<T>;
  CheckSize(model, qd.size(), "qd");
  CheckSize(model, qdd.size(), "qdd");
  update_kinematics(model, d, q);
  const int n = d.dof;
  // Gravity enters as an upward acceleration of the base (Luh-Walker-Paul).
  internal::propagate_motion(d, qd, qdd, terms.gravity ? V3(-d.gravity) : V3::Zero());
  tau.resize(n);
  for (int i = n - 1; i >= 0; --i) {
    const V3& w = d.w[i];
    const V3& c = d.com[i];
    const V3 a_com = d.acc[i] + Cross(d.dw[i], c) + Cross(w, Cross(w, c));
    const V3 F = d.mass[i] * a_com;
    V3 f = F;
    V3 nm = d.inertia_com[i] * d.dw[i] + Cross(w, d.inertia_com[i] * w) + Cross(c, F);
    if (i + 1 < n) {
      const V3 f_child = d.rel_R[i + 1] * d.force[i + 1];
      f += f_child;
      nm += d.rel_R[i + 1] * d.moment[i + 1] + Cross(d.rel_p[i + 1], f_child);
    }
    d.force[i] = f;
    d.moment[i] = nm;
    tau(i) = Dot(d.revolute[i] ? nm : f, d.axis[i]);
    if (terms.drive) {
      using std::tanh;
      tau(i) += d.armature[i] * qdd(i) + d.viscous[i] * qd(i) +
                d.coulomb[i] * tanh(qd(i) / d.coulomb_smoothing[i]);
    }
  }
}

/// Joint-space mass matrix (composite rigid body) at q into d.M (row-major n x n, armature on the
/// diagonal).
template <typename T>
void crba(const RobotModel& model, RobotData<T>& d, const Vec<T>& q) {
  using internal::Cross;
  using internal::Dot;
  using M3 = internal::M3<T>;
  using V3 = internal::V3<T>;
  update_kinematics(model, d, q);
  const int n = d.dof;
  for (int i = 0; i < n; ++i) {  // each link about its own origin
    const V3& c = d.com[i];
    const T m = d.mass[i];
    d.comp_mass[i] = m;
    d.comp_h[i] = m * c;
    M3 I = d.inertia_com[i];
    const T cc = Dot(c, c);
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) I(r, k) -= m * c[r] * c[k];
      I(r, r) += m * cc;
    }
    d.comp_I[i] = I;
  }
  for (int i = n - 1; i > 0; --i) {  // fold link i's composite into its parent
    const M3& R = d.rel_R[i];
    const V3& p = d.rel_p[i];
    const T m = d.comp_mass[i];
    const V3 h = R * d.comp_h[i];
    M3 I = R * d.comp_I[i] * internal::Transpose(R);
    const T pp = Dot(p, p), ph = Dot(p, h);
    const T two = Const<T>(2.0);
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) I(r, k) -= m * p[r] * p[k] + p[r] * h[k] + h[r] * p[k];
      I(r, r) += m * pp + two * ph;
    }
    d.comp_mass[i - 1] += m;
    d.comp_h[i - 1] += h + m * p;
    d.comp_I[i - 1] = d.comp_I[i - 1] + I;
  }
  for (int i = 0; i < n; ++i) {
    const V3& s = d.axis[i];
    V3 f, nm;
    if (d.revolute[i]) {
      f = Cross(s, d.comp_h[i]);
      nm = d.comp_I[i] * s;
    } else {
      f = d.comp_mass[i] * s;
      nm = Cross(d.comp_h[i], s);
    }
    d.M[i * n + i] = Dot(d.revolute[i] ? nm : f, s) + d.armature[i];
    for (int j = i - 1; j >= 0; --j) {  // carry the force down to joint j
      f = d.rel_R[j + 1] * f;
      nm = d.rel_R[j + 1] * nm + Cross(d.rel_p[j + 1], f);
      const T mij = Dot(d.revolute[j] ? nm : f, d.axis[j]);
      d.M[j * n + i] = mij;
      d.M[i * n + j] = mij;
    }
  }
}

/// Solves M x = b in place (b becomes x) with the Cholesky factor of the row-major SPD matrix M
/// (overwritten). @throws sotp::NumericalError if M is not positive definite.
template <typename T>
void cholesky_solve_in_place(int n, std::vector<T>& M, std::vector<T>& b);

/// Inverse dynamics tau(q, qd, qdd) (n), including gravity and drive terms.
template <typename T>
Vec<T> inverse_dynamics(const RobotModel& model, const Vec<T>& q, const Vec<T>& qd,
                        const Vec<T>& qdd) {
  RobotData<T> d(model);
  Vec<T> tau;
  rnea(model, d, q, qd, qdd, tau);
  return tau;
}

/// Mass matrix M(q) (n x n, kg·m², armature on the diagonal).
template <typename T>
Mat<T> mass_matrix(const RobotModel& model, RobotData<T>& d, const Vec<T>& q) {
  crba(model, d, q);
  const int n = d.dof;
  Mat<T> M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = d.M[i * n + j];
  return M;
}

template <typename T>
Mat<T> mass_matrix(const RobotModel& model, const Vec<T>& q) {
  RobotData<T> d(model);
  return mass_matrix(model, d, q);
}

/// A zero vector of size n in T.
template <typename T>
Vec<T> zero_vector(int n) {
  Vec<T> v(n);
  for (int i = 0; i < n; ++i) v(i) = Const<T>(0.0);
  return v;
}

namespace internal {
/// RNEA at zero acceleration with the chosen terms: the building block of the three below.
template <typename T>
Vec<T> rnea_zero_acceleration(const RobotModel& model, const Vec<T>& q, const Vec<T>& qd,
                              const DynamicsTerms& terms) {
  RobotData<T> d(model);
  Vec<T> tau;
  rnea(model, d, q, qd, zero_vector<T>(model.dof()), tau, terms);
  return tau;
}
}  // namespace internal

/// Gravity torques g(q) (n, N·m).
template <typename T>
Vec<T> gravity_torques(const RobotModel& model, const Vec<T>& q) {
  return internal::rnea_zero_acceleration(model, q, zero_vector<T>(model.dof()),
                                          DynamicsTerms{true, false});
}

/// Coriolis and centrifugal torques C(q, qd) qd (n, N·m), without gravity and friction.
template <typename T>
Vec<T> coriolis_torques(const RobotModel& model, const Vec<T>& q, const Vec<T>& qd) {
  return internal::rnea_zero_acceleration(model, q, qd, DynamicsTerms{false, false});
}

/// Bias h(q, qd) = C(q, qd) qd + g(q) + friction(qd) (n, N·m): the torque at qdd = 0.
template <typename T>
Vec<T> nonlinear_effects(const RobotModel& model, const Vec<T>& q, const Vec<T>& qd) {
  return internal::rnea_zero_acceleration(model, q, qd, DynamicsTerms{});
}

/// Friction torque of joint i at joint speed qd: viscous * qd + coulomb * tanh(qd / smoothing)
/// (N·m).
template <typename T>
T friction_torque(const RobotModel& model, int i, const T& qd) {
  using std::tanh;
  const JointDrive& dr = model.joint(i).drive;
  return Const<T>(dr.viscous) * qd +
         Const<T>(dr.coulomb) * tanh(qd / Const<T>(dr.coulomb_smoothing));
}

/// Friction torques of all joints (n, N·m), friction_torque per joint.
template <typename T>
Vec<T> friction_torques(const RobotModel& model, const Vec<T>& qd) {
  CheckSize(model, qd.size(), "qd");
  Vec<T> tau(model.dof());
  for (int i = 0; i < model.dof(); ++i) tau(i) = friction_torque(model, i, qd(i));
  return tau;
}

/// Forward dynamics qdd = M(q)^-1 (tau - h(q, qd)) into `qdd` (n), with workspace `d`.
/// @throws sotp::NumericalError if M is not positive definite (e.g. massless distal links).
template <typename T>
void forward_dynamics(const RobotModel& model, RobotData<T>& d, const Vec<T>& q, const Vec<T>& qd,
                      const Vec<T>& tau, Vec<T>& qdd) {
  CheckSize(model, tau.size(), "tau");
  const int n = d.dof;
  rnea(model, d, q, qd, d.zeros, d.bias);
  crba(model, d, q);
  for (int i = 0; i < n; ++i) d.b[i] = tau(i) - d.bias(i);
  qdd.resize(n);
  cholesky_solve_in_place(n, d.M, d.b);
  for (int i = 0; i < n; ++i) qdd(i) = d.b[i];
}

/// Forward dynamics qdd (n, rad/s²) for joint torques tau (n, N·m).
template <typename T>
Vec<T> forward_dynamics(const RobotModel& model, const Vec<T>& q, const Vec<T>& qd,
                        const Vec<T>& tau) {
  RobotData<T> d(model);
  Vec<T> qdd;
  forward_dynamics(model, d, q, qd, tau, qdd);
  return qdd;
}

}  // namespace sotp::models

#include "sotp/models/internal/cholesky.h"
