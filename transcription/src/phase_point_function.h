#pragma once
// Internal: a phase point function evaluated at a fixed normalized time sigma, as a function of
// the NLP variables [x, u, p, t0, tf]:
//     F(x, u, p, t0, tf) = D^s * f(x, u, p, t0 + sigma * D),   D = tf - t0,  s in {0, 1}.
// With s = 1 this is the dynamics (or Lagrange integrand) scaled to normalized time, which makes
// every collocation defect linear in F. Derivatives follow from the user's f by the chain rule.

#include <memory>
#include <vector>

#include "sotp/core/nlp_function.h"

namespace sotp::internal {

class PhasePointFunction final : public NlpFunction {
 public:
  /// `f` takes z = [x, u, p, t] (ny + 1 inputs, ny = nx + nu + np).
  PhasePointFunction(std::shared_ptr<const NlpFunction> f, double sigma, bool scale_by_duration);

  int num_inputs() const override { return ny_ + 2; }
  int num_outputs() const override { return m_; }
  bool HasHessian() const override { return f_->HasHessian(); }
  bool Evaluate(const double* z, double* out) const override;
  bool EvaluateJacobian(const double* z, double* out, double* jac) const override;
  bool EvaluateHessian(const double* z, const double* w, double* hess) const override;
  std::vector<bool> JacobianStructure() const override;
  std::vector<bool> HessianStructure() const override;

 private:
  void Pack(const double* z) const;  // fills zf_ = [y, t]

  std::shared_ptr<const NlpFunction> f_;
  double sigma_;
  bool scale_;
  int ny_, m_;
  mutable std::vector<double> zf_, fout_, fjac_, fhess_;
};

}  // namespace sotp::internal
