#include "pose_constraint.h"

#include <algorithm>

#include "pose_geometry.h"

namespace sotp::recipes::internal {
namespace {
constexpr double kOrientationStep = 1e-3;  // mm, central differences of Rd(s)
}

PoseConstraint::PoseConstraint(std::shared_ptr<const models::RobotModel> model,
                               std::shared_ptr<const Path> path,
                               std::optional<OrientationProfile> orientation, int num_inputs,
                               std::shared_ptr<const ArcLengthMap> arc_length)
    : model_(std::move(model)), path_(std::move(path)), orientation_(std::move(orientation)),
      s_map_(std::move(arc_length)), n_(model_->dof()), ni_(num_inputs) {
  features_ = MakeAnalyticPoseFeatures(model_);
  phi_.resize(12);
  phi_jac_.resize(12 * n_);
  phi_hess_.resize(n_ * n_);
  omega_.resize(12);
  grad_s_.resize(ni_);
}

void PoseConstraint::OrientationMap(double s, double L[3][9]) const {
  // e = 1/2 [M21 - M12, M02 - M20, M10 - M01], M = Rd^T R, M_ij = sum_k Rd(k,i) R(k,j).
  const Eigen::Matrix3d Rd = orientation_->rotation(s);
  for (int a = 0; a < 3; ++a) std::fill(L[a], L[a] + 9, 0.0);
  auto add = [&](int row, int i, int j, double sign) {
    for (int k = 0; k < 3; ++k) L[row][3 * k + j] += 0.5 * sign * Rd(k, i);
  };
  add(0, 2, 1, 1.0);
  add(0, 1, 2, -1.0);
  add(1, 0, 2, 1.0);
  add(1, 2, 0, -1.0);
  add(2, 1, 0, 1.0);
  add(2, 0, 1, -1.0);
}

void PoseConstraint::Residual(const double* phi, double s, double* out) const {
  const Eigen::Vector3d r = path_->position(s);
  for (int i = 0; i < 3; ++i) out[i] = phi[i] - r[i];
  if (!orientation_) return;
  double L[3][9];
  OrientationMap(s, L);
  for (int a = 0; a < 3; ++a) {
    out[3 + a] = 0.0;
    for (int k = 0; k < 9; ++k) out[3 + a] += L[a][k] * phi[3 + k];
  }
}

void PoseConstraint::SDerivatives(const double* phi, double s, double* dc, double* ddc) const {
  const PathPoint pt = path_->Evaluate(s);
  for (int i = 0; i < 3; ++i) {
    dc[i] = -pt.d_position[i];
    ddc[i] = -pt.dd_position[i];
  }
  if (!orientation_) return;
  if (orientation_->is_constant()) {
    std::fill(dc + 3, dc + 6, 0.0);
    std::fill(ddc + 3, ddc + 6, 0.0);
    return;
  }
  double c0[6], cp[6], cm[6];
  Residual(phi, s, c0);
  Residual(phi, s + kOrientationStep, cp);
  Residual(phi, s - kOrientationStep, cm);
  for (int a = 3; a < 6; ++a) {
    dc[a] = (cp[a] - cm[a]) / (2 * kOrientationStep);
    ddc[a] = (cp[a] - 2 * c0[a] + cm[a]) / (kOrientationStep * kOrientationStep);
  }
}

bool PoseConstraint::Evaluate(const double* z, double* out) const {
  if (!features_->Evaluate(z, phi_.data())) return false;
  Residual(phi_.data(), s_map_->Value(z), out);
  return true;
}

bool PoseConstraint::EvaluateJacobian(const double* z, double* out, double* jac) const {
  const double s = s_map_->Value(z);
  if (!features_->EvaluateJacobian(z, phi_.data(), phi_jac_.data())) return false;
  Residual(phi_.data(), s, out);
  const int m = num_outputs();
  std::fill(jac, jac + m * ni_, 0.0);
  double L[3][9];
  if (orientation_) OrientationMap(s, L);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n_; ++j) {
      if (i < 3) {
        jac[i * ni_ + j] = phi_jac_[i * n_ + j];
      } else {
        double v = 0.0;
        for (int k = 0; k < 9; ++k) v += L[i - 3][k] * phi_jac_[(3 + k) * n_ + j];
        jac[i * ni_ + j] = v;
      }
    }
  }
  double dc[6], ddc[6];
  SDerivatives(phi_.data(), s, dc, ddc);
  for (int i = 0; i < m; ++i) s_map_->AddGradient(z, dc[i], jac + i * ni_);
  return true;
}

bool PoseConstraint::EvaluateHessian(const double* z, const double* w, double* hess) const {
  const double s = s_map_->Value(z);
  const int m = num_outputs();
  std::fill(hess, hess + ni_ * ni_, 0.0);
  // q-q block: Hessian of omega^T phi, omega the weights carried through L.
  std::fill(omega_.begin(), omega_.end(), 0.0);
  for (int i = 0; i < 3; ++i) omega_[i] = w[i];
  double L[3][9];
  if (orientation_) {
    OrientationMap(s, L);
    for (int a = 0; a < 3; ++a) {
      for (int k = 0; k < 9; ++k) omega_[3 + k] += w[3 + a] * L[a][k];
    }
  }
  if (!features_->EvaluateHessian(z, omega_.data(), phi_hess_.data())) return false;
  for (int a = 0; a < n_; ++a) {
    for (int b = 0; b < n_; ++b) hess[a * ni_ + b] = phi_hess_[a * n_ + b];
  }
  // s terms: (w.c_ss) grad_s grad_s^T + (w.c_s) hess_s + cross terms in (q, s).
  if (!features_->EvaluateJacobian(z, phi_.data(), phi_jac_.data())) return false;
  double dc[6], ddc[6];
  SDerivatives(phi_.data(), s, dc, ddc);
  double wc_s = 0.0, wc_ss = 0.0;
  for (int i = 0; i < m; ++i) {
    wc_s += w[i] * dc[i];
    wc_ss += w[i] * ddc[i];
  }
  std::fill(grad_s_.begin(), grad_s_.end(), 0.0);
  s_map_->AddGradient(z, 1.0, grad_s_.data());
  for (int a = 0; a < ni_; ++a) {
    if (grad_s_[a] == 0.0) continue;
    for (int b = 0; b < ni_; ++b) hess[a * ni_ + b] += wc_ss * grad_s_[a] * grad_s_[b];
  }
  s_map_->AddHessian(z, wc_s, hess, ni_);
  if (orientation_ && !orientation_->is_constant()) {
    // d/dq of w_e^T dL/ds vec R(q).
    double Lp[3][9], Lm[3][9];
    OrientationMap(s + kOrientationStep, Lp);
    OrientationMap(s - kOrientationStep, Lm);
    for (int j = 0; j < n_; ++j) {
      double g = 0.0;
      for (int a = 0; a < 3; ++a) {
        for (int k = 0; k < 9; ++k) {
          g += w[3 + a] * (Lp[a][k] - Lm[a][k]) / (2 * kOrientationStep) *
               phi_jac_[(3 + k) * n_ + j];
        }
      }
      for (int b = 0; b < ni_; ++b) {
        hess[j * ni_ + b] += g * grad_s_[b];
        hess[b * ni_ + j] += g * grad_s_[b];
      }
    }
  }
  return true;
}

std::vector<bool> PoseConstraint::JacobianStructure() const {
  const int m = num_outputs();
  std::vector<bool> st(static_cast<size_t>(m) * ni_, false);
  const std::vector<int> deps = s_map_->Dependencies();
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n_; ++j) st[i * ni_ + j] = true;
    for (int d : deps) st[i * ni_ + d] = true;
  }
  return st;
}

}  // namespace sotp::recipes::internal

namespace sotp::recipes::internal {

FixedArcLengthFunction::FixedArcLengthFunction(std::shared_ptr<const NlpFunction> c, double s)
    : c_(std::move(c)), n_(c_->num_inputs() - 1), s_(s) {
  z_.resize(n_ + 1);
  jac_.resize(static_cast<size_t>(c_->num_outputs()) * (n_ + 1));
  hess_.resize(static_cast<size_t>(n_ + 1) * (n_ + 1));
}

bool FixedArcLengthFunction::Evaluate(const double* q, double* out) const {
  std::copy(q, q + n_, z_.begin());
  z_[n_] = s_;
  return c_->Evaluate(z_.data(), out);
}

bool FixedArcLengthFunction::EvaluateJacobian(const double* q, double* out, double* jac) const {
  std::copy(q, q + n_, z_.begin());
  z_[n_] = s_;
  if (!c_->EvaluateJacobian(z_.data(), out, jac_.data())) return false;
  for (int i = 0; i < c_->num_outputs(); ++i) {
    std::copy(&jac_[i * (n_ + 1)], &jac_[i * (n_ + 1)] + n_, jac + i * n_);
  }
  return true;
}

bool FixedArcLengthFunction::EvaluateHessian(const double* q, const double* w, double* hess) const {
  std::copy(q, q + n_, z_.begin());
  z_[n_] = s_;
  if (!c_->EvaluateHessian(z_.data(), w, hess_.data())) return false;
  for (int a = 0; a < n_; ++a) {
    std::copy(&hess_[a * (n_ + 1)], &hess_[a * (n_ + 1)] + n_, hess + a * n_);
  }
  return true;
}

namespace {
constexpr double kRateHessianStep = 1e-4;  // mm of path
}

PathRateConstraint::PathRateConstraint(std::shared_ptr<const NlpFunction> c, double s)
    : c_(std::move(c)), n_(c_->num_inputs() - 1), m_(c_->num_outputs()), s_(s) {
  const size_t ni = static_cast<size_t>(n_) + 1;
  zc_.resize(ni);
  dir_.resize(ni);
  cout_.resize(m_);
  jac_.resize(m_ * ni);
  hess_.resize(ni * ni);
  hess2_.resize(ni * ni);
  w_.resize(m_);
}

bool PathRateConstraint::Rate(const double* z, double* out) const {
  std::copy(z, z + n_, zc_.begin());
  zc_[n_] = s_;
  std::copy(z + n_, z + 2 * n_, dir_.begin());
  dir_[n_] = 1.0;
  if (!c_->EvaluateJacobian(zc_.data(), cout_.data(), jac_.data())) return false;
  for (int i = 0; i < m_; ++i) {
    double r = 0.0;
    for (int b = 0; b <= n_; ++b) r += jac_[i * (n_ + 1) + b] * dir_[b];
    out[i] = r;
  }
  return true;
}

bool PathRateConstraint::Evaluate(const double* z, double* out) const { return Rate(z, out); }

bool PathRateConstraint::EvaluateJacobian(const double* z, double* out, double* jac) const {
  if (!Rate(z, out)) return false;
  const int ni = 2 * n_;
  for (int i = 0; i < m_; ++i) {
    // dr_i/du = dc_i/dq; dr_i/dq = (d2c_i/dz2) [u, 1] restricted to the q rows.
    std::fill(w_.begin(), w_.end(), 0.0);
    w_[i] = 1.0;
    if (!c_->EvaluateHessian(zc_.data(), w_.data(), hess_.data())) return false;
    for (int a = 0; a < n_; ++a) {
      double v = 0.0;
      for (int b = 0; b <= n_; ++b) v += hess_[a * (n_ + 1) + b] * dir_[b];
      jac[i * ni + a] = v;
      jac[i * ni + n_ + a] = jac_[i * (n_ + 1) + a];
    }
  }
  return true;
}

bool PathRateConstraint::EvaluateHessian(const double* z, const double* w, double* hess) const {
  const int ni = 2 * n_, nz = n_ + 1;
  std::fill(hess, hess + ni * ni, 0.0);
  std::copy(z, z + n_, zc_.begin());
  zc_[n_] = s_;
  std::copy(z + n_, z + 2 * n_, dir_.begin());
  dir_[n_] = 1.0;
  // (q, u): d/du_b of d(w^T r)/dq_a = d2(w^T c)/dq_a dq_b.
  if (!c_->EvaluateHessian(zc_.data(), w, hess_.data())) return false;
  for (int a = 0; a < n_; ++a) {
    for (int b = 0; b < n_; ++b) {
      hess[a * ni + n_ + b] = hess[(n_ + b) * ni + a] = hess_[a * nz + b];
    }
  }
  // (q, q): the derivative of the Hessian of w^T c along d = [u, 1].
  std::vector<double>& zp = zc_;
  for (int b = 0; b < nz; ++b) zp[b] += kRateHessianStep * dir_[b];
  if (!c_->EvaluateHessian(zp.data(), w, hess_.data())) return false;
  for (int b = 0; b < nz; ++b) zp[b] -= 2 * kRateHessianStep * dir_[b];
  if (!c_->EvaluateHessian(zp.data(), w, hess2_.data())) return false;
  for (int a = 0; a < n_; ++a) {
    for (int b = 0; b <= a; ++b) {
      const double d =
          (hess_[a * nz + b] - hess2_[a * nz + b] + hess_[b * nz + a] - hess2_[b * nz + a]) /
          (4 * kRateHessianStep);
      hess[a * ni + b] = hess[b * ni + a] = d;
    }
  }
  return true;
}

}  // namespace sotp::recipes::internal
