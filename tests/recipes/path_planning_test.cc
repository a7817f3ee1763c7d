// Path planning (PP) internals and behaviour: the closed-form pose derivatives against nested-Jet
// AD of the same forward kinematics, on the ROCR6 and on a chain that mixes revolute and
// prismatic joints.

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "pose_features.h"
#include "pose_geometry.h"
#include "sotp/models/registry.h"
#include "sotp/models/robot_model.h"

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
    j.origin.R = Eigen::AngleAxisd(0.3 * (i + 1), Eigen::Vector3d(1, 1, 0).normalized())
                     .toRotationMatrix();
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

}  // namespace
}  // namespace sotp::recipes
