#include "pose_geometry.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

#include "sotp/models/kinematics.h"
#include "sotp/models/robot_data.h"

namespace sotp::recipes::internal {
namespace {

Eigen::Vector3d E(const models::internal::V3<double>& v) { return {v[0], v[1], v[2]}; }
Eigen::Matrix3d E(const models::internal::M3<double>& a) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = a(i, j);
  return r;
}

class AnalyticPoseFeatures final : public NlpFunction {
 public:
  explicit AnalyticPoseFeatures(std::shared_ptr<const models::RobotModel> m)
      : model_(std::move(m)), n_(model_->dof()), d_(*model_), q_(n_), a_(n_), o_(n_) {}

  int num_inputs() const override { return n_; }
  int num_outputs() const override { return 12; }
  bool HasHessian() const override { return true; }

  bool Evaluate(const double* z, double* out) const override {
    Update(z);
    Write(out);
    return true;
  }

  bool EvaluateJacobian(const double* z, double* out, double* jac) const override {
    Update(z);
    Write(out);
    for (int i = 0; i < n_; ++i) {
      Eigen::Vector3d dp;
      Eigen::Matrix3d dR;
      if (d_.revolute[i]) {
        dp = a_[i].cross(p_ - o_[i]);
        for (int c = 0; c < 3; ++c) dR.col(c) = a_[i].cross(R_.col(c));
      } else {
        dp = a_[i];
        dR.setZero();
      }
      for (int r = 0; r < 3; ++r) jac[r * n_ + i] = 1000.0 * dp[r];
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) jac[(3 + 3 * r + c) * n_ + i] = dR(r, c);
      }
    }
    return true;
  }

  bool EvaluateHessian(const double* z, const double* w, double* hess) const override {
    Update(z);
    const Eigen::Vector3d wp = 1000.0 * Eigen::Vector3d(w[0], w[1], w[2]);
    Eigen::Matrix3d W;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) W(r, c) = w[3 + 3 * r + c];
    // sum W o ([a_i]x [a_j]x R) = tr(M A) with M = R W^T and A = a_j a_i^T - (a_i.a_j) I.
    const Eigen::Matrix3d M = R_ * W.transpose();
    const double trM = M.trace();
    for (int j = 0; j < n_; ++j) {
      const Eigen::Vector3d v = p_ - o_[j];
      const double wp_aj = wp.dot(a_[j]), wp_v = wp.dot(v);
      for (int i = 0; i <= j; ++i) {
        double h = 0.0;
        if (d_.revolute[i]) {
          const double ai_aj = a_[i].dot(a_[j]);
          if (d_.revolute[j]) {
            // wp . (a_j (a_i.v) - v (a_i.a_j)) + a_i^T M a_j - (a_i.a_j) tr M
            h = wp_aj * a_[i].dot(v) - wp_v * ai_aj + a_[i].dot(M * a_[j]) - ai_aj * trM;
          } else if (i < j) {
            h = wp.dot(a_[i].cross(a_[j]));
          }
        }
        hess[i * n_ + j] = hess[j * n_ + i] = h;
      }
    }
    return true;
  }

 private:
  void Update(const double* z) const {
    for (int i = 0; i < n_; ++i) q_(i) = z[i];
    models::update_kinematics(*model_, d_, q_);
    for (int i = 0; i < n_; ++i) {
      a_[i] = E(d_.world_R[i] * d_.axis[i]);
      o_[i] = E(d_.world_p[i]);
    }
    p_ = E(d_.tool_world_p);
    R_ = E(d_.tool_world_R);
  }
  void Write(double* out) const {
    for (int r = 0; r < 3; ++r) out[r] = 1000.0 * p_[r];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) out[3 + 3 * r + c] = R_(r, c);
  }

  std::shared_ptr<const models::RobotModel> model_;
  int n_;
  mutable models::RobotData<double> d_;
  mutable models::Vec<double> q_;
  mutable std::vector<Eigen::Vector3d> a_, o_;
  mutable Eigen::Vector3d p_;
  mutable Eigen::Matrix3d R_;
};

}  // namespace

std::shared_ptr<NlpFunction> MakeAnalyticPoseFeatures(std::shared_ptr<const models::RobotModel> m) {
  return std::make_shared<AnalyticPoseFeatures>(std::move(m));
}

}  // namespace sotp::recipes::internal
