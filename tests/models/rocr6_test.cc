// The paper's requirements on the nominal ROCR6 (REFERENCES.md, ROCR6 section), and IK along the
// paper's circle (eq. 65) with the tool orientation held at its q0 value.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "sotp/core/errors.h"
#include "sotp/models/builtin_models.h"
#include "sotp/models/ik.h"
#include "sotp/models/kinematics.h"
#include "sotp/models/registry.h"

namespace sotp::models {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d CircleMm(double s) {
  return {250.0 + 100.0 * std::cos(s / 100.0), 350.0 + 100.0 * std::sin(s / 100.0), 300.0};
}

double RotationError(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(Eigen::Matrix3d(a * b.transpose())).angle();
}

TEST(Rocr6, ForwardKinematicsAtQ0) {
  const RobotModel m = MakeRocr6();
  const Pose<double> pose = tool_pose(m, Rocr6Q0());
  EXPECT_LT((1000.0 * pose.p - Eigen::Vector3d(350, 350, 300)).norm(), 0.01);  // mm
  // Tool axis vertical (pointing down). q0 is given to 0.01 rad, so q2+q3+q4 = 1.57 and
  // q5 = -1.57 miss pi/2 by 0.8 mrad each: the axis is vertical to 1.2 mrad.
  const double tilt = std::acos(std::min(1.0, -pose.R(2, 2)));
  EXPECT_LT(tilt, 1.2e-3);
  // With the exact angles the axis is vertical to round-off.
  Eigen::VectorXd q = Rocr6Q0();
  q(3) = kPi / 2 - q(1) - q(2);
  q(4) = -kPi / 2;
  EXPECT_NEAR(tool_pose(m, q).R(2, 2), -1.0, 1e-15);
}

TEST(Rocr6, LimitsAndQ0) {
  const RobotModel m = MakeRocr6();
  EXPECT_EQ(m.dof(), 6);
  EXPECT_TRUE(m.position_upper().isApprox(Rocr6Qmax()));
  EXPECT_TRUE(m.position_lower().isApprox(-Rocr6Qmax()));
  EXPECT_TRUE((Rocr6Q0().cwiseAbs().array() < Rocr6Qmax().array()).all());
  EXPECT_TRUE((m.torque_limit().array() > 0).all());
  EXPECT_TRUE((m.velocity_limit().array() > 0).all());
  EXPECT_GE(m.sources().size(), 8u);
}

TEST(Rocr6, CircleIkAt1000SamplesIsExactContinuousAndCloses) {
  const RobotModel m = MakeRocr6();
  const Eigen::VectorXd q0 = Rocr6Q0();
  const Eigen::Matrix3d R0 = tool_pose(m, q0).R;
  const int n = 1000;
  std::vector<double> s(n + 1);
  for (int k = 0; k <= n; ++k) s[k] = 200.0 * kPi * k / n;
  auto path = [&](double si) { return Pose<double>{CircleMm(si) / 1000.0, R0}; };
  IkOptions opt;
  opt.max_joint_step = 0.05;
  const std::vector<Eigen::VectorXd> q = FollowPath(m, path, s, q0, opt);
  ASSERT_EQ(q.size(), s.size());
  double max_pos_mm = 0, max_rot = 0, max_step = 0;
  for (int k = 0; k <= n; ++k) {
    const Pose<double> pose = tool_pose(m, q[k]);
    max_pos_mm = std::max(max_pos_mm, (1000.0 * pose.p - CircleMm(s[k])).norm());
    max_rot = std::max(max_rot, RotationError(pose.R, R0));
    EXPECT_TRUE((q[k].cwiseAbs().array() <= Rocr6Qmax().array()).all()) << "sample " << k;
    if (k > 0) max_step = std::max(max_step, (q[k] - q[k - 1]).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(max_pos_mm, 1e-9);
  EXPECT_LT(max_rot, 1e-9);
  EXPECT_LT(max_step, 0.01);  // continuous: 2 pi / 1000 of arc moves no joint by more than this
  // Closes: the last sample (s = 200 pi, the start point again) returns to the first solution,
  // which is q0 up to q0's own 0.05 um FK offset from the circle start.
  EXPECT_LT((q[n] - q[0]).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((q[0] - q0).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(Rocr6, IkFailuresNameTheTarget) {
  const RobotModel m = MakeRocr6();
  const Pose<double> far{Eigen::Vector3d(2.0, 0.0, 0.3), tool_pose(m, Rocr6Q0()).R};
  const IkResult r = SolveIk(m, far, Rocr6Q0());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("(2000, 0, 300) mm"), std::string::npos) << r.message;
  auto path = [&](double s) { return Pose<double>{Eigen::Vector3d(0.35 + s, 0.35, 0.3), far.R}; };
  try {
    FollowPath(m, path, {0.0, 0.1, 0.5, 2.0}, Rocr6Q0());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s = "), std::string::npos) << e.what();
  }
  EXPECT_THROW(SolveIk(m, far, Eigen::VectorXd::Zero(5)), InputError);
}

TEST(Rocr6, PositionOnlyIk) {
  const RobotModel m = MakeRocr6();
  const Pose<double> target{Eigen::Vector3d(0.3, 0.3, 0.35), Eigen::Matrix3d::Identity()};
  const IkResult r = SolveIk(m, target, Rocr6Q0(), {}, true);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_LT((tool_pose(m, r.q).p - target.p).norm(), 1e-12);
}

}  // namespace
}  // namespace sotp::models
