#include "phase_point_function.h"

namespace sotp::internal {

PhasePointFunction::PhasePointFunction(std::shared_ptr<const NlpFunction> f, double sigma,
                                       bool scale_by_duration)
    : f_(std::move(f)), sigma_(sigma), scale_(scale_by_duration) {
  ny_ = f_->num_inputs() - 1;
  m_ = f_->num_outputs();
  zf_.resize(ny_ + 1);
  fout_.resize(m_);
  fjac_.resize(static_cast<size_t>(m_) * (ny_ + 1));
  fhess_.resize(static_cast<size_t>(ny_ + 1) * (ny_ + 1));
}

void PhasePointFunction::Pack(const double* z) const {
  for (int i = 0; i < ny_; ++i) zf_[i] = z[i];
  const double t0 = z[ny_], tf = z[ny_ + 1];
  zf_[ny_] = t0 + sigma_ * (tf - t0);
}

bool PhasePointFunction::Evaluate(const double* z, double* out) const {
  Pack(z);
  if (!f_->Evaluate(zf_.data(), out)) return false;
  if (scale_) {
    const double d = z[ny_ + 1] - z[ny_];
    for (int i = 0; i < m_; ++i) out[i] *= d;
  }
  return true;
}

bool PhasePointFunction::EvaluateJacobian(const double* z, double* out, double* jac) const {
  Pack(z);
  if (!f_->EvaluateJacobian(zf_.data(), fout_.data(), fjac_.data())) return false;
  const int nf = ny_ + 1, n = ny_ + 2;
  const double d = scale_ ? z[ny_ + 1] - z[ny_] : 1.0;
  for (int i = 0; i < m_; ++i) {
    const double* fr = fjac_.data() + i * nf;
    double* jr = jac + i * n;
    for (int j = 0; j < ny_; ++j) jr[j] = d * fr[j];
    const double ft = fr[ny_];
    // d/dt0 and d/dtf of D^s f(y, t0 + sigma D).
    jr[ny_] = d * ft * (1.0 - sigma_) - (scale_ ? fout_[i] : 0.0);
    jr[ny_ + 1] = d * ft * sigma_ + (scale_ ? fout_[i] : 0.0);
    out[i] = d * fout_[i];
  }
  return true;
}

bool PhasePointFunction::EvaluateHessian(const double* z, const double* w, double* hess) const {
  Pack(z);
  const int nf = ny_ + 1, n = ny_ + 2;
  const double d = scale_ ? z[ny_ + 1] - z[ny_] : 1.0;
  const double a0 = 1.0 - sigma_, af = sigma_;  // dt/dt0, dt/dtf
  if (!f_->EvaluateHessian(zf_.data(), w, fhess_.data())) return false;
  // phi = D^s w^T f.  Hf = Hessian of w^T f over [y, t].
  for (int a = 0; a < ny_; ++a) {
    for (int b = 0; b < ny_; ++b) hess[a * n + b] = d * fhess_[a * nf + b];
  }
  double gt = 0.0;  // w^T f_t
  if (scale_) {
    if (!f_->EvaluateJacobian(zf_.data(), fout_.data(), fjac_.data())) return false;
  }
  for (int a = 0; a < ny_; ++a) {
    const double hyt = fhess_[a * nf + ny_];  // d2(w^T f)/dy_a dt
    double wfy = 0.0;                         // d(w^T f)/dy_a
    if (scale_) {
      for (int i = 0; i < m_; ++i) wfy += w[i] * fjac_[i * nf + a];
    }
    const double s = scale_ ? 1.0 : 0.0;
    const double h0 = d * a0 * hyt - s * wfy;  // d2 phi / dy_a dt0
    const double hf = d * af * hyt + s * wfy;  // d2 phi / dy_a dtf
    hess[a * n + ny_] = hess[ny_ * n + a] = h0;
    hess[a * n + ny_ + 1] = hess[(ny_ + 1) * n + a] = hf;
  }
  if (scale_) {
    for (int i = 0; i < m_; ++i) gt += w[i] * fjac_[i * nf + ny_];
  }
  const double htt = fhess_[ny_ * nf + ny_];
  const double s = scale_ ? 1.0 : 0.0;
  hess[ny_ * n + ny_] = d * a0 * a0 * htt - 2.0 * s * a0 * gt;
  hess[(ny_ + 1) * n + ny_ + 1] = d * af * af * htt + 2.0 * s * af * gt;
  const double h0f = d * a0 * af * htt + s * (a0 - af) * gt;
  hess[ny_ * n + ny_ + 1] = hess[(ny_ + 1) * n + ny_] = h0f;
  return true;
}

std::vector<bool> PhasePointFunction::JacobianStructure() const {
  const std::vector<bool> fs = f_->JacobianStructure();
  const int nf = ny_ + 1, n = ny_ + 2;
  std::vector<bool> s(static_cast<size_t>(m_) * n, true);
  for (int i = 0; i < m_; ++i) {
    for (int j = 0; j < ny_; ++j) s[i * n + j] = fs[i * nf + j];
    // t0 and tf enter through t = t0 + sigma D (weights 1 - sigma, sigma), and through D when
    // scaled.
    const bool dep_t = fs[i * nf + ny_];
    s[i * n + ny_] = (dep_t && sigma_ != 1.0) || scale_;
    s[i * n + ny_ + 1] = (dep_t && sigma_ != 0.0) || scale_;
  }
  return s;
}

std::vector<bool> PhasePointFunction::HessianStructure() const {
  // The nonzero terms of EvaluateHessian's chain rule.
  const std::vector<bool> fs = f_->JacobianStructure(), fh = f_->HessianStructure();
  const int nf = ny_ + 1, n = ny_ + 2, t0 = ny_, tf = ny_ + 1;
  const double a0 = 1.0 - sigma_, af = sigma_;
  std::vector<bool> s(static_cast<size_t>(n) * n, false);
  auto set = [&](int a, int b, bool v) { s[a * n + b] = s[b * n + a] = v; };
  bool dep_t = false;  // some output depends on t
  for (int i = 0; i < m_; ++i) dep_t = dep_t || fs[i * nf + ny_];
  for (int a = 0; a < ny_; ++a) {
    for (int b = 0; b < ny_; ++b) s[a * n + b] = fh[a * nf + b];
    bool dep_y = false;  // some output depends on y_a
    for (int i = 0; i < m_; ++i) dep_y = dep_y || fs[i * nf + a];
    const bool hyt = fh[a * nf + ny_];
    set(a, t0, (hyt && a0 != 0.0) || (scale_ && dep_y));
    set(a, tf, (hyt && af != 0.0) || (scale_ && dep_y));
  }
  const bool htt = fh[ny_ * nf + ny_];
  set(t0, t0, (htt && a0 != 0.0) || (scale_ && dep_t && a0 != 0.0));
  set(tf, tf, (htt && af != 0.0) || (scale_ && dep_t && af != 0.0));
  set(t0, tf, (htt && a0 * af != 0.0) || (scale_ && dep_t && a0 != af));
  return s;
}

}  // namespace sotp::internal
