#pragma once
// Shared helpers for the models tests.
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sotp/models/builtin_models.h"
#include "sotp/models/robot_model.h"

namespace sotp::models::testing {

inline std::vector<std::string> ShippedModels() { return {"rocr6", "ur5", "puma560"}; }

/// Uniform in the position limits (clipped to +-pi where wider), qd in +-2 rad/s, qdd in +-5.
struct RandomState {
  explicit RandomState(unsigned seed) : rng(seed) {}
  Eigen::VectorXd Q(const RobotModel& m) {
    Eigen::VectorXd q(m.dof());
    for (int i = 0; i < m.dof(); ++i) {
      const double lo = std::max(m.joint(i).limits.lower, -3.14159);
      const double hi = std::min(m.joint(i).limits.upper, 3.14159);
      q(i) = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    return q;
  }
  Eigen::VectorXd Uniform(int n, double r) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v(i) = std::uniform_real_distribution<double>(-r, r)(rng);
    return v;
  }
  std::mt19937 rng;
};

/// |a - b|_inf <= rel * |b|_inf + abs_floor
inline ::testing::AssertionResult NearRel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                          double rel, double abs_floor = 1e-14) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure() << "size mismatch";
  const double err = (a - b).cwiseAbs().maxCoeff();
  const double tol = rel * b.cwiseAbs().maxCoeff() + abs_floor;
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max error " << err << " > tol " << tol << "\nA=\n"
                                       << a << "\nB=\n"
                                       << b;
}

}  // namespace sotp::models::testing
