#pragma once
// Internal: exact first and second derivatives of the inverse dynamics ID(q, qd, a) for the full
// TP's dynamics residual, faster than differentiating models::rnea with nested Jets.
//
// The residual's Hessian dominated the full TP: forward-over-forward Jet<Jet<double, 6>, 6>
// passes through RNEA, with every model constant promoted to a nested Jet. This uses the
// structure ID = M(q) a + c(q, qd) + g(q) + drive(qd, a), c quadratic in qd, drive per joint:
//   (a, a), (a, qd):  zero.
//   (q, a):           d(M(q) w)/dq, one first-order Jet pass of rigid RNEA(q, 0, w).
//   (qd, qd):         c is a quadratic form in qd, so its Hessian is exact by polarization
//                     with double RNEA passes; the Coulomb tanh adds a diagonal.
//   (q, q), (q, qd):  one pass with a second-order Taylor scalar in q that also carries the
//                     first order in qd (the qd^2 terms are truncated, they are not needed).
// The Jacobian is one Jet pass over [q, qd] (d/da = M(q) from the CRBA, drive terms by hand).
// The RNEA here keeps the model constants in double, so a constant times a derivative-carrying
// scalar is a scaling instead of a full AD product.

#include <memory>

#include "sotp/models/robot_model.h"

namespace sotp::recipes::internal {

class InverseDynamicsDerivatives {
 public:
  static constexpr int kMaxDof = 8;
  /// True for models with at most kMaxDof joints.
  static bool Supports(const models::RobotModel& model) { return model.dof() <= kMaxDof; }

  /// @pre Supports(model); `model` outlives this object.
  explicit InverseDynamicsDerivatives(const models::RobotModel& model);
  ~InverseDynamicsDerivatives();
  InverseDynamicsDerivatives(const InverseDynamicsDerivatives&) = delete;
  InverseDynamicsDerivatives& operator=(const InverseDynamicsDerivatives&) = delete;

  /// tau = ID(q, qd, a) (n) and its Jacobian (n x 3n, row-major, columns [q, qd, a]).
  void Jacobian(const double* q, const double* qd, const double* a, double* tau, double* jac) const;
  /// Dense Hessian (3n x 3n, row-major, [q, qd, a]) of w^T ID(q, qd, a).
  void WeightedHessian(const double* q, const double* qd, const double* a, const double* w,
                       double* hess) const;

  class Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace sotp::recipes::internal
