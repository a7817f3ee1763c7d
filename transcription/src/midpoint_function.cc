#include "midpoint_function.h"

#include <algorithm>

namespace sotp::internal {

MidpointFunction::MidpointFunction(std::shared_ptr<const NlpFunction> g,
                                   std::shared_ptr<const NlpFunction> fk,
                                   std::shared_ptr<const NlpFunction> f1, double h, int nx, int nu,
                                   int np)
    : g_(std::move(g)), fk_(std::move(fk)), f1_(std::move(f1)), h_(h), nx_(nx), nu_(nu) {
  n_ = nx + nu + np + 2;
  nz_ = 2 * nx + 3 * nu + np + 2;
  const int p0 = 2 * nx + 3 * nu;  // p, t0, tf in z
  for (int j = 0; j < n_; ++j) {
    const int tail = j - nx - nu;  // p, t0, tf index when >= 0
    map_k_.push_back(tail >= 0 ? p0 + tail : j);
    map_1_.push_back(tail >= 0 ? p0 + tail : nx + nu + j);
    map_g_.push_back(tail >= 0 ? p0 + tail : j >= nx ? 2 * nx + 2 * nu + (j - nx) : -1);
  }
  zk_.resize(n_);
  z1_.resize(n_);
  y_.resize(n_);
  Fk_.resize(nx);
  F1_.resize(nx);
  Jk_.resize(nx, n_);
  J1_.resize(nx, n_);
  Jg_.resize(g_->num_outputs(), n_);
  Jy_.resize(n_, nz_);
}

bool MidpointFunction::Inner(const double* z) const {
  for (int j = 0; j < n_; ++j) {
    zk_[j] = z[map_k_[j]];
    z1_[j] = z[map_1_[j]];
  }
  for (int j = nx_; j < n_; ++j) y_[j] = z[map_g_[j]];
  return true;
}

bool MidpointFunction::Evaluate(const double* z, double* out) const {
  Inner(z);
  if (!fk_->Evaluate(zk_.data(), Fk_.data()) || !f1_->Evaluate(z1_.data(), F1_.data())) {
    return false;
  }
  for (int i = 0; i < nx_; ++i) {
    y_[i] = 0.5 * (z[i] + z[nx_ + nu_ + i]) + h_ / 8.0 * (Fk_[i] - F1_[i]);
  }
  return g_->Evaluate(y_.data(), out);
}

void MidpointFunction::InnerJacobian() const {
  Jy_.setZero();
  for (int i = 0; i < nx_; ++i) {
    Jy_(i, i) += 0.5;
    Jy_(i, nx_ + nu_ + i) += 0.5;
    for (int j = 0; j < n_; ++j) {
      Jy_(i, map_k_[j]) += h_ / 8.0 * Jk_(i, j);
      Jy_(i, map_1_[j]) -= h_ / 8.0 * J1_(i, j);
    }
  }
  for (int j = nx_; j < n_; ++j) Jy_(j, map_g_[j]) = 1.0;
}

bool MidpointFunction::EvaluateJacobian(const double* z, double* out, double* jac) const {
  Inner(z);
  if (!fk_->EvaluateJacobian(zk_.data(), Fk_.data(), Jk_.data()) ||
      !f1_->EvaluateJacobian(z1_.data(), F1_.data(), J1_.data())) {
    return false;
  }
  for (int i = 0; i < nx_; ++i) {
    y_[i] = 0.5 * (z[i] + z[nx_ + nu_ + i]) + h_ / 8.0 * (Fk_[i] - F1_[i]);
  }
  if (!g_->EvaluateJacobian(y_.data(), out, Jg_.data())) return false;
  InnerJacobian();
  const int m = g_->num_outputs();
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(jac, m, nz_);
  J.noalias() = Jg_ * Jy_;
  return true;
}

bool MidpointFunction::EvaluateHessian(const double* z, const double* w, double* hess) const {
  const int m = g_->num_outputs();
  Eigen::VectorXd out(m);
  std::vector<double> jac(static_cast<size_t>(m) * nz_);
  if (!EvaluateJacobian(z, out.data(), jac.data())) return false;  // fills Jg_, Jy_, y_
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Hg(n_, n_), Hk(n_, n_),
      H1(n_, n_);
  if (!g_->EvaluateHessian(y_.data(), w, Hg.data())) return false;
  const Eigen::Map<const Eigen::VectorXd> wv(w, m);
  const Eigen::VectorXd v = (Jg_.transpose() * wv).head(nx_);  // weights on x_m
  if (!fk_->EvaluateHessian(zk_.data(), v.data(), Hk.data()) ||
      !f1_->EvaluateHessian(z1_.data(), v.data(), H1.data())) {
    return false;
  }
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> H(hess, nz_,
                                                                                       nz_);
  H.noalias() = Jy_.transpose() * Hg * Jy_;
  for (int a = 0; a < n_; ++a) {
    for (int b = 0; b < n_; ++b) {
      H(map_k_[a], map_k_[b]) += h_ / 8.0 * Hk(a, b);
      H(map_1_[a], map_1_[b]) -= h_ / 8.0 * H1(a, b);
    }
  }
  return true;
}

std::vector<bool> MidpointFunction::JacobianStructure() const {
  const std::vector<bool> gs = g_->JacobianStructure();
  const std::vector<bool> ks = fk_->JacobianStructure(), s1 = f1_->JacobianStructure();
  // Structure of dy/dz.
  std::vector<std::vector<bool>> ys(n_, std::vector<bool>(nz_, false));
  for (int i = 0; i < nx_; ++i) {
    ys[i][i] = ys[i][nx_ + nu_ + i] = true;
    for (int j = 0; j < n_; ++j) {
      if (ks[i * n_ + j]) ys[i][map_k_[j]] = true;
      if (s1[i * n_ + j]) ys[i][map_1_[j]] = true;
    }
  }
  for (int j = nx_; j < n_; ++j) ys[j][map_g_[j]] = true;
  const int m = g_->num_outputs();
  std::vector<bool> s(static_cast<size_t>(m) * nz_, false);
  for (int r = 0; r < m; ++r) {
    for (int j = 0; j < n_; ++j) {
      if (!gs[r * n_ + j]) continue;
      for (int c = 0; c < nz_; ++c) {
        if (ys[j][c]) s[r * nz_ + c] = true;
      }
    }
  }
  return s;
}

bool StateFunction::Evaluate(const double* z, double* out) const {
  std::copy(z, z + nx_, out);
  return true;
}

bool StateFunction::EvaluateJacobian(const double* z, double* out, double* jac) const {
  Evaluate(z, out);
  std::fill(jac, jac + static_cast<size_t>(nx_) * n_, 0.0);
  for (int i = 0; i < nx_; ++i) jac[i * n_ + i] = 1.0;
  return true;
}

bool StateFunction::EvaluateHessian(const double*, const double*, double* hess) const {
  std::fill(hess, hess + static_cast<size_t>(n_) * n_, 0.0);
  return true;
}

std::vector<bool> StateFunction::JacobianStructure() const {
  std::vector<bool> s(static_cast<size_t>(nx_) * n_, false);
  for (int i = 0; i < nx_; ++i) s[i * n_ + i] = true;
  return s;
}

}  // namespace sotp::internal
