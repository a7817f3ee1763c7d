#pragma once
// Internal: a point function at the midpoint of a compressed Hermite–Simpson interval, whose
// state is not an NLP variable but the interpolation condition (eq. 15) of the node states and
// the node dynamics,
//     x_m = (x_k + x_k+1)/2 + h/8 (F_k - F_k+1),   F = D f(x, u, p, t) at the node,
// as a function of z = [x_k, u_k, x_k+1, u_k+1, u_m, p, t0, tf]:
//     G(z) = g(x_m(z), u_m, p, t0, tf),
// g a phase point function (phase_point_function.h) at the midpoint. Jacobian and Hessian by the
// chain rule from those of g and of the node dynamics.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "sotp/core/nlp_function.h"

namespace sotp::internal {

class MidpointFunction final : public NlpFunction {
 public:
  /// `g`, `fk`, `f1` take [x, u, p, t0, tf] (PhasePointFunction); h the normalized width.
  MidpointFunction(std::shared_ptr<const NlpFunction> g, std::shared_ptr<const NlpFunction> fk,
                   std::shared_ptr<const NlpFunction> f1, double h, int nx, int nu, int np);

  int num_inputs() const override { return nz_; }
  int num_outputs() const override { return g_->num_outputs(); }
  bool HasHessian() const override {
    return g_->HasHessian() && fk_->HasHessian() && f1_->HasHessian();
  }
  bool Evaluate(const double* z, double* out) const override;
  bool EvaluateJacobian(const double* z, double* out, double* jac) const override;
  bool EvaluateHessian(const double* z, const double* w, double* hess) const override;
  std::vector<bool> JacobianStructure() const override;

 private:
  // Inputs of fk / f1 / g (after x_m) gathered from z; fills y_ = [x_m, u_m, p, t0, tf].
  bool Inner(const double* z) const;
  // Jy_ = dy/dz (needs Jk_, J1_).
  void InnerJacobian() const;

  std::shared_ptr<const NlpFunction> g_, fk_, f1_;
  double h_;
  int nx_, nu_, n_, nz_;                    // n_ inputs of g, fk, f1
  std::vector<int> map_k_, map_1_, map_g_;  // their input j -> z index (map_g_ for j >= nx)
  mutable Eigen::VectorXd zk_, z1_, y_, Fk_, F1_;
  mutable Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Jk_, J1_, Jg_, Jy_;
};

/// [x, u, p, t] -> x: a phase's state as a point function (for state bounds at compressed
/// midpoints).
class StateFunction final : public NlpFunction {
 public:
  StateFunction(int nx, int inputs) : nx_(nx), n_(inputs) {}
  int num_inputs() const override { return n_; }
  int num_outputs() const override { return nx_; }
  bool HasHessian() const override { return true; }
  bool Evaluate(const double* z, double* out) const override;
  bool EvaluateJacobian(const double* z, double* out, double* jac) const override;
  bool EvaluateHessian(const double* z, const double* w, double* hess) const override;
  std::vector<bool> JacobianStructure() const override;

 private:
  int nx_, n_;
};

}  // namespace sotp::internal
