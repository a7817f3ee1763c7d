// Path planning (PP) internals and behaviour: the closed-form pose derivatives against nested-Jet
// AD of the same forward kinematics, on the ROCR6 and on a chain that mixes revolute and
// prismatic joints.

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "arc_length_map.h"
#include "path_error.h"
#include "pose_constraint.h"
#include "pose_features.h"
#include "pose_geometry.h"
#include "sotp/models/builtin_models.h"
#include "sotp/models/ik.h"
#include "sotp/models/kinematics.h"
#include "sotp/models/registry.h"
#include "sotp/models/robot_model.h"
#include "sotp/recipes/baseline.h"
#include "sotp/recipes/orientation.h"
#include "sotp/recipes/path.h"
#include "sotp/recipes/path_planning.h"
#include "sotp/recipes/trajectory_planning.h"

namespace sotp::recipes {
namespace {

using ModelPtr = std::shared_ptr<const models::RobotModel>;

// Revolute, prismatic, revolute, prismatic, revolute: every (i, j) type pair, with offsets and
// tilted axes so no derivative vanishes by symmetry.
ModelPtr MixedChain() {
  models::RobotModelSpec spec;
  spec.name = "mixed";
  const models::JointType R = models::JointType::kRevolute, P = models::JointType::kPrismatic;
  const models::JointType types[] = {R, P, R, P, R};
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1, 0.2, 0).normalized(),
                                  Eigen::Vector3d(0, 1, 0.3).normalized(), Eigen::Vector3d::UnitZ(),
                                  Eigen::Vector3d(0.3, 0, 1).normalized()};
  for (int i = 0; i < 5; ++i) {
    models::Joint j;
    j.name = "j" + std::to_string(i + 1);
    j.link_name = "l" + std::to_string(i + 1);
    j.type = types[i];
    j.axis = axes[i];
    j.origin.p = Eigen::Vector3d(0.1 * i, 0.05, 0.2 - 0.03 * i);
    j.origin.R =
        Eigen::AngleAxisd(0.3 * (i + 1), Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
    j.limits.lower = -3;
    j.limits.upper = 3;
    j.inertia.mass = 1.0;
    j.inertia.rotational = 1e-3 * Eigen::Matrix3d::Identity();
    spec.joints.push_back(j);
  }
  spec.tool.p = Eigen::Vector3d(0.02, -0.01, 0.1);
  spec.tool.R = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return std::make_shared<const models::RobotModel>(std::move(spec));
}

void ExpectSameDerivatives(const ModelPtr& model) {
  const int n = model->dof();
  const auto analytic = internal::MakeAnalyticPoseFeatures(model);
  const auto ad = internal::MakePoseFeatures(model);
  ASSERT_EQ(analytic->num_inputs(), n);
  ASSERT_EQ(analytic->num_outputs(), 12);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uq(-1.5, 1.5), uw(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> q(n), w(12);
    for (double& v : q) v = uq(rng);
    for (double& v : w) v = uw(rng);
    std::vector<double> va(12), vb(12), ja(12 * n), jb(12 * n), ha(n * n), hb(n * n);
    ASSERT_TRUE(analytic->Evaluate(q.data(), va.data()));
    ASSERT_TRUE(ad->Evaluate(q.data(), vb.data()));
    for (int i = 0; i < 12; ++i) EXPECT_NEAR(va[i], vb[i], 1e-10) << "value " << i;
    ASSERT_TRUE(analytic->EvaluateJacobian(q.data(), va.data(), ja.data()));
    ASSERT_TRUE(ad->EvaluateJacobian(q.data(), vb.data(), jb.data()));
    for (int k = 0; k < 12 * n; ++k) EXPECT_NEAR(ja[k], jb[k], 1e-10) << "jacobian " << k;
    ASSERT_TRUE(analytic->EvaluateHessian(q.data(), w.data(), ha.data()));
    ASSERT_TRUE(ad->EvaluateHessian(q.data(), w.data(), hb.data()));
    for (int k = 0; k < n * n; ++k) EXPECT_NEAR(ha[k], hb[k], 1e-9) << "hessian " << k;
  }
}

TEST(PathPlanning, AnalyticPoseDerivativesMatchAdOnTheRocr6) {
  ExpectSameDerivatives(models::MakeModel("rocr6"));
}

TEST(PathPlanning, AnalyticPoseDerivativesMatchAdOnAMixedChain) {
  ExpectSameDerivatives(MixedChain());
}

// The path-rate row r(q, u) = dc/dq u + dc/ds of the PP: its value against a central difference
// of c along the path direction, its Jacobian against central differences of r, and its Hessian
// against central differences of the exact Jacobian. On the circle with a slerp-free constant
// orientation and with orientation: none (3 rows).
void ExpectPathRateDerivatives(const std::optional<OrientationProfile>& orientation) {
  const auto model = models::MakeModel("rocr6");
  const std::shared_ptr<const Path> path = MakePaperCirclePath();
  const int n = 6;
  const auto c = std::make_shared<internal::PoseConstraint>(
      model, path, orientation, n + 1, std::make_shared<internal::AffineArcLength>(n, 0.0, 1.0));
  const double s = 123.4;
  const internal::PathRateConstraint r(c, s);
  const int m = r.num_outputs(), ni = 2 * n;
  ASSERT_EQ(r.num_inputs(), ni);
  std::vector<double> z(ni);
  const Eigen::VectorXd q0 = models::Rocr6Q0();
  for (int i = 0; i < n; ++i) {
    z[i] = q0[i] + 0.05 * (i - 2);
    z[n + i] = 0.004 * (i % 3 - 1) + 0.001;
  }
  // Value: d/dt c([q + t u, s + t]) at t = 0.
  std::vector<double> out(m), jac(m * ni);
  ASSERT_TRUE(r.EvaluateJacobian(z.data(), out.data(), jac.data()));
  {
    const double h = 1e-5;
    std::vector<double> zp(n + 1), zm(n + 1), cp(m), cm(m);
    for (int i = 0; i < n; ++i) {
      zp[i] = z[i] + h * z[n + i];
      zm[i] = z[i] - h * z[n + i];
    }
    zp[n] = s + h;
    zm[n] = s - h;
    ASSERT_TRUE(c->Evaluate(zp.data(), cp.data()));
    ASSERT_TRUE(c->Evaluate(zm.data(), cm.data()));
    for (int i = 0; i < m; ++i) EXPECT_NEAR(out[i], (cp[i] - cm[i]) / (2 * h), 1e-7) << i;
  }
  std::vector<double> w(m);
  for (int i = 0; i < m; ++i) w[i] = 0.7 - 0.3 * i;
  std::vector<double> hess(ni * ni);
  ASSERT_TRUE(r.EvaluateHessian(z.data(), w.data(), hess.data()));
  const double h = 1e-6;
  for (int b = 0; b < ni; ++b) {
    std::vector<double> zp = z, zm = z, op(m), om(m), jp(m * ni), jm(m * ni);
    zp[b] += h;
    zm[b] -= h;
    ASSERT_TRUE(r.EvaluateJacobian(zp.data(), op.data(), jp.data()));
    ASSERT_TRUE(r.EvaluateJacobian(zm.data(), om.data(), jm.data()));
    for (int i = 0; i < m; ++i) {
      EXPECT_NEAR(jac[i * ni + b], (op[i] - om[i]) / (2 * h), 1e-6) << "jacobian " << i << "," << b;
    }
    for (int a = 0; a < ni; ++a) {
      double fd = 0.0;
      for (int i = 0; i < m; ++i) fd += w[i] * (jp[i * ni + a] - jm[i * ni + a]) / (2 * h);
      EXPECT_NEAR(hess[a * ni + b], fd, 1e-5) << "hessian " << a << "," << b;
      EXPECT_DOUBLE_EQ(hess[a * ni + b], hess[b * ni + a]);
    }
  }
}

TEST(PathPlanning, PathRateDerivativesWithOrientation) {
  const auto model = models::MakeModel("rocr6");
  ExpectPathRateDerivatives(
      OrientationProfile::Constant(models::tool_pose<double>(*model, models::Rocr6Q0()).R));
}

TEST(PathPlanning, PathRateDerivativesPositionOnly) { ExpectPathRateDerivatives(std::nullopt); }

// --- The PP on the paper's circle. ------------------------------------------------------------

struct Circle {
  ModelPtr model = models::MakeModel("rocr6");
  std::shared_ptr<const Path> path = MakePaperCirclePath();
  Eigen::VectorXd q0 = models::Rocr6Q0();
  std::optional<OrientationProfile> orientation =
      OrientationProfile::Constant(models::tool_pose<double>(*model, q0).R);
};

PathPlanningOptions CircleOptions(int intervals, int iterations, double tol_joint,
                                  double tol_cart) {
  PathPlanningOptions o;
  o.initial_intervals = intervals;
  o.max_iterations = iterations;
  o.tol_joint_rad = tol_joint;
  o.tol_cartesian_mm = tol_cart;
  o.qmax = models::Rocr6Qmax();
  o.solver_options.tolerance = 1e-9;
  o.solver_options.constraint_tolerance = 1e-9;
  return o;
}

// The PP interpolant converges at the order of the cubic Hermite of the ideal joint path,
// O(h^4): halving h divides the Cartesian error by ~16. (With the pose pinned at the midpoints
// the slopes drifted and the ratio was 2^3 = 8: 1.58e-2 mm at 19 intervals, 5.9e-4 at 57.)
TEST(PathPlanning, InterpolantErrorIsFourthOrderOnTheCircle) {
  const Circle c;
  double err[2];
  for (int r = 0; r < 2; ++r) {
    const PathPlanningResult pp =
        PlanPath(c.model, c.path, c.orientation, c.q0, c.q0, CircleOptions(20 << r, 1, 1.0, 1.0));
    ASSERT_TRUE(pp.solved) << pp.message;
    err[r] = pp.iterations.back().max_cartesian_error_mm;
  }
  RecordProperty("error_ratio", std::to_string(err[0] / err[1]));
  std::cout << "PP Cartesian error: " << err[0] << " mm (20 intervals), " << err[1]
            << " mm (40), ratio " << err[0] / err[1] << "\n";
  EXPECT_GT(err[0] / err[1], 13.0) << err[0] << " mm at 20 intervals, " << err[1] << " at 40";
  EXPECT_LT(err[0] / err[1], 19.0) << err[0] << " mm at 20 intervals, " << err[1] << " at 40";
}

// The key nodes' slopes u_k = dq/ds are those of the ideal joint path: J(q_k) u_k equals the
// path's tangent (position rows, per mm) and zero rotation rate (constant orientation).
TEST(PathPlanning, KeyNodeSlopesAreTheIdealPathTangent) {
  const Circle c;
  const PathPlanningResult pp =
      PlanPath(c.model, c.path, c.orientation, c.q0, c.q0, CircleOptions(19, 1, 1.0, 1.0));
  ASSERT_TRUE(pp.solved) << pp.message;
  for (int k = 0; k < pp.solution.t.size(); ++k) {
    const Eigen::VectorXd q = pp.solution.x.col(k), u = pp.solution.u.col(k);
    const Eigen::Matrix<double, 6, Eigen::Dynamic> J = models::tool_jacobian(*c.model, q);
    const Eigen::Vector3d v = 1000.0 * J.topRows(3) * u;  // mm per mm
    const Eigen::Vector3d w = J.bottomRows(3) * u;        // rad per mm
    const Eigen::Vector3d t = c.path->Evaluate(pp.solution.t[k]).d_position;
    EXPECT_LE((v - t).norm(), 1e-8) << "node " << k;
    EXPECT_LE(w.norm(), 1e-8) << "node " << k;
  }
}

// The error definition shared by PP and the baseline, against what it must give for a joint
// path offset from the ideal one by a constant delta in joint 1: mean joint deviation delta, and
// the tool displaced by about delta |dp/dq1|.
TEST(PathPlanning, PathErrorOfAnOffsetJointPath) {
  const Circle c;
  const Eigen::Matrix3d R0 = models::tool_pose<double>(*c.model, c.q0).R;
  const double delta = 1e-4;
  const std::vector<double> nodes = {0.0, 100.0, 250.0};
  const models::IkOptions ik;
  auto ideal = [&](double s) {
    return models::SolveIk(*c.model, internal::PathTarget(*c.path, c.orientation, R0, s), c.q0, ik,
                           false)
        .q;
  };
  const auto e = internal::MeasurePathErrors(
      *c.model, *c.path, c.orientation, R0, nodes,
      [&](double s) {
        Eigen::VectorXd q = ideal(s);
        q[0] += delta;
        return q;
      },
      16);
  ASSERT_EQ(e.joint.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(e.joint[k], delta, 1e-9) << k;
    const Eigen::VectorXd q = ideal(nodes[k]);
    const double lever = 1000.0 * models::tool_jacobian(*c.model, q).topRows(3).col(0).norm();
    EXPECT_NEAR(e.cartesian[k], delta * lever, 0.2 * delta * lever) << k;
  }
  // The ideal path itself has no error.
  const auto zero =
      internal::MeasurePathErrors(*c.model, *c.path, c.orientation, R0, nodes, ideal, 16);
  EXPECT_LE(zero.max_joint, 1e-9);
  EXPECT_LE(zero.max_cartesian, 1e-6);
}

// Issue 9 item 5: at tight tolerances on the circle, SOTP's PP needs no more key nodes than the
// time-domain baseline with the same error definition at the same points (it needed 112 against
// 52 while the PP pinned the midpoints).
TEST(PathPlanning, NoMoreNodesThanTheBaselineAtTightTolerances) {
  const Circle c;
  const double tol_joint = 1e-4, tol_cart = 2e-4;
  const PathPlanningResult pp = PlanPath(c.model, c.path, c.orientation, c.q0, c.q0,
                                         CircleOptions(19, 12, tol_joint, tol_cart));
  ASSERT_TRUE(pp.converged) << pp.message;
  BaselineOptions bo;
  bo.tol_joint_rad = tol_joint;
  bo.tol_cartesian_mm = tol_cart;
  bo.qmax = models::Rocr6Qmax();
  bo.tp.formulation = TpFormulation::kReduced;
  bo.tp.limit_rounds = 0;  // the path error does not depend on the limit check
  bo.tp.limits.position_lower = c.model->position_lower().cwiseMax(-bo.qmax);
  bo.tp.limits.position_upper = c.model->position_upper().cwiseMin(bo.qmax);
  bo.tp.limits.velocity = c.model->velocity_limit();
  bo.tp.limits.acceleration = c.model->acceleration_limit();
  bo.tp.limits.torque = c.model->torque_limit();
  const BaselineResult b = RunBaseline(c.model, c.path, c.orientation, c.q0, bo);
  ASSERT_TRUE(b.converged) << b.message;
  RecordProperty("pp_nodes", static_cast<int>(pp.key_s.size()));
  RecordProperty("baseline_nodes", b.nodes);
  EXPECT_LE(static_cast<int>(pp.key_s.size()), b.nodes);
  EXPECT_LE(b.iterations.back().max_cartesian_error_mm, tol_cart);
}

}  // namespace
}  // namespace sotp::recipes
