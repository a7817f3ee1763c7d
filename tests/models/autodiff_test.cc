// Jet derivatives of forward kinematics and inverse dynamics against central differences, nested
// Jets, and the identities that tie the dynamics functions together.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "sotp/core/errors.h"

#include "sotp/models/dynamics.h"
#include "sotp/models/kinematics.h"
#include "sotp/models/registry.h"
#include "test_util.h"

namespace sotp::models {
namespace {

using testing::NearRel;

// Tool pose as 12 numbers (p, R row-major).
template <typename T>
Vec<T> PoseVector(const RobotModel& m, const Vec<T>& q) {
  const Pose<T> pose = tool_pose(m, q);
  Vec<T> out(12);
  for (int i = 0; i < 3; ++i) out(i) = pose.p(i);
  for (int i = 0; i < 9; ++i) out(3 + i) = pose.R(i / 3, i % 3);
  return out;
}

class Autodiff : public ::testing::TestWithParam<std::string> {};

TEST_P(Autodiff, ForwardKinematicsJetMatchesCentralDifferences) {
  const RobotModel model = *MakeModel(GetParam());
  using J = ceres::Jet<double, 6>;
  testing::RandomState rs(7);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = rs.Q(model);
    Vec<J> qj(6);
    for (int i = 0; i < 6; ++i) qj(i) = J(q(i), i);
    const Vec<J> f = PoseVector(model, qj);
    Eigen::MatrixXd ad(12, 6), fd(12, 6);
    for (int r = 0; r < 12; ++r) ad.row(r) = f(r).v.transpose();
    const double h = 1e-6;
    for (int c = 0; c < 6; ++c) {
      Eigen::VectorXd qp = q, qm = q;
      qp(c) += h;
      qm(c) -= h;
      fd.col(c) = (PoseVector<double>(model, qp) - PoseVector<double>(model, qm)) / (2 * h);
    }
    EXPECT_TRUE(NearRel(ad, fd, 1e-6, 1e-9));
    // The geometric Jacobian's linear rows are the derivative of the position.
    EXPECT_TRUE(NearRel(tool_jacobian(model, q).topRows(3), ad.topRows(3), 1e-12, 1e-14));
  }
}

TEST_P(Autodiff, InverseDynamicsJet18MatchesCentralDifferences) {
  const RobotModel model = *MakeModel(GetParam());  // with friction and armature where shipped
  using J = ceres::Jet<double, 18>;
  testing::RandomState rs(8);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd x(18);
    x << rs.Q(model), rs.Uniform(6, 2.0), rs.Uniform(6, 5.0);
    Vec<J> q(6), qd(6), qdd(6);
    for (int i = 0; i < 6; ++i) {
      q(i) = J(x(i), i);
      qd(i) = J(x(6 + i), 6 + i);
      qdd(i) = J(x(12 + i), 12 + i);
    }
    const Vec<J> tau = inverse_dynamics(model, q, qd, qdd);
    Eigen::MatrixXd ad(6, 18), fd(6, 18);
    for (int r = 0; r < 6; ++r) ad.row(r) = tau(r).v.transpose();
    auto f = [&](const Eigen::VectorXd& y) {
      return inverse_dynamics<double>(model, y.segment(0, 6), y.segment(6, 6), y.segment(12, 6));
    };
    const double h = 1e-6;
    for (int c = 0; c < 18; ++c) {
      Eigen::VectorXd xp = x, xm = x;
      xp(c) += h;
      xm(c) -= h;
      fd.col(c) = (f(xp) - f(xm)) / (2 * h);
    }
    EXPECT_TRUE(NearRel(ad, fd, 1e-6, 1e-7));
    // d tau / d qdd is the mass matrix.
    EXPECT_TRUE(NearRel(ad.rightCols(6), mass_matrix<double>(model, x.head(6)), 1e-12));
  }
}

TEST_P(Autodiff, NestedJetsGiveSecondDerivatives) {
  const RobotModel model = *MakeModel(GetParam());
  using J1 = ceres::Jet<double, 6>;
  using J2 = ceres::Jet<J1, 6>;
  testing::RandomState rs(9);
  const Eigen::VectorXd q = rs.Q(model);
  Vec<J2> qj(6);
  for (int i = 0; i < 6; ++i) qj(i) = J2(J1(q(i), i), i);
  const Vec<J2> g = gravity_torques(model, qj);
  // Hessian of g_0 from the nested Jet vs differences of the single-Jet gradient.
  const double h = 1e-6;
  Eigen::MatrixXd ad(6, 6), fd(6, 6);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) ad(r, c) = g(0).v(r).v(c);
  for (int c = 0; c < 6; ++c) {
    Vec<J1> qp(6), qm(6);
    for (int i = 0; i < 6; ++i) {
      qp(i) = J1(q(i) + (i == c ? h : 0.0), i);
      qm(i) = J1(q(i) - (i == c ? h : 0.0), i);
    }
    fd.col(c) = (gravity_torques(model, qp)(0).v - gravity_torques(model, qm)(0).v) / (2 * h);
  }
  EXPECT_TRUE(NearRel(ad, fd, 1e-6, 1e-7));
  // Forward dynamics and the mass matrix compile and run on nested Jets too.
  const Vec<J2> z = zero_vector<J2>(6);
  const Vec<J2> qdd = forward_dynamics(model, qj, z, z);
  EXPECT_TRUE(std::isfinite(qdd(0).a.a));
  EXPECT_TRUE(std::isfinite(mass_matrix(model, qj)(0, 0).a.a));
}

TEST_P(Autodiff, DynamicsIdentitiesHold) {
  const RobotModel model = *MakeModel(GetParam());
  testing::RandomState rs(10);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = rs.Q(model), qd = rs.Uniform(6, 2.0), qdd = rs.Uniform(6, 5.0);
    const Eigen::VectorXd tau = inverse_dynamics(model, q, qd, qdd);
    const Eigen::MatrixXd M = mass_matrix(model, q);
    const Eigen::VectorXd h = nonlinear_effects(model, q, qd);
    EXPECT_TRUE(NearRel(M * qdd + h, tau, 1e-12));
    EXPECT_TRUE(NearRel(forward_dynamics(model, q, qd, tau), qdd, 1e-9));
    EXPECT_TRUE(NearRel(
        h, coriolis_torques(model, q, qd) + gravity_torques(model, q) + friction_torques(model, qd),
        1e-12));
    // Drive terms are exactly armature * qdd + friction.
    const RobotModel rigid = model.WithoutDriveTerms();
    Eigen::VectorXd drive = friction_torques(model, qd);
    for (int i = 0; i < 6; ++i) drive(i) += model.joint(i).drive.armature * qdd(i);
    EXPECT_TRUE(NearRel(tau - inverse_dynamics(rigid, q, qd, qdd), drive, 1e-12, 1e-12));
    // The mass matrix is symmetric positive definite.
    EXPECT_TRUE(NearRel(M, M.transpose(), 0.0, 0.0));
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0.0);
  }
}

// The tool acceleration is the time derivative of the tool velocity J_p(q) qd along the motion
// q(t) = q + qd t + qdd t^2 / 2, qd(t) = qd + qdd t (central differences in t).
TEST_P(Autodiff, ToolAccelerationIsTheTimeDerivativeOfTheToolVelocity) {
  const RobotModel model = *MakeModel(GetParam());
  testing::RandomState rs(11);
  const int n = model.dof();
  auto velocity = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                      const Eigen::VectorXd& qdd, double t) -> Eigen::Vector3d {
    const Eigen::VectorXd qt = q + qd * t + 0.5 * qdd * t * t, qdt = qd + qdd * t;
    return tool_jacobian(model, qt).topRows(3) * qdt;
  };
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = rs.Q(model), qd = rs.Uniform(n, 2.0), qdd = rs.Uniform(n, 5.0);
    const double h = 1e-5;
    const Eigen::Vector3d fd = (velocity(q, qd, qdd, h) - velocity(q, qd, qdd, -h)) / (2 * h);
    EXPECT_TRUE(NearRel(tool_acceleration(model, q, qd, qdd), fd, 1e-7, 1e-9));
  }
  EXPECT_THROW(tool_acceleration(model, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n),
                                 Eigen::VectorXd::Zero(n + 1)),
               InputError);
}

TEST(Autodiff, WrongSizeThrowsInputError) {
  const RobotModel model = *MakeModel("rocr6");
  EXPECT_THROW(tool_pose<double>(model, Eigen::VectorXd::Zero(5)), InputError);
  EXPECT_THROW(inverse_dynamics<double>(model, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6),
                                        Eigen::VectorXd::Zero(7)),
               InputError);
}

INSTANTIATE_TEST_SUITE_P(Shipped, Autodiff, ::testing::ValuesIn(testing::ShippedModels()));

}  // namespace
}  // namespace sotp::models
