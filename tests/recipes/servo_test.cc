// Servo-rate resampling and path-deviation measurement.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "sotp/core/errors.h"
#include "sotp/recipes/servo.h"

namespace sotp::recipes {
namespace {

// Two joints, each a cubic in t.
Eigen::Vector2d Cubic(double t) {
  return {1 - 2 * t + 0.5 * t * t + 0.3 * t * t * t, 0.2 + t * t * t};
}
Eigen::Vector2d CubicD(double t) { return {-2 + t + 0.9 * t * t, 3 * t * t}; }
Eigen::Vector2d CubicDD(double t) { return {1 + 1.8 * t, 6 * t}; }

void SampleCubic(const Eigen::VectorXd& t, Eigen::MatrixXd* q, Eigen::MatrixXd* qd) {
  q->resize(t.size(), 2);
  qd->resize(t.size(), 2);
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    q->row(k) = Cubic(t[k]).transpose();
    qd->row(k) = CubicD(t[k]).transpose();
  }
}

TEST(Servo, ReproducesCubicExactly) {
  Eigen::VectorXd t(5);
  t << 0.0, 0.13, 0.5, 0.51, 1.237;  // irregular, end off the 4 ms grid
  Eigen::MatrixXd q, qd;
  SampleCubic(t, &q, &qd);
  const ServoTrajectory s = ResampleAtServoRate(t, q, qd);
  ASSERT_EQ(s.t.size(), 311);  // 0, 0.004, ..., 1.236, then 1.237
  EXPECT_NEAR(s.t[1] - s.t[0], 0.004, 1e-15);
  EXPECT_DOUBLE_EQ(s.t[s.t.size() - 1], 1.237);
  for (Eigen::Index j = 0; j < s.t.size(); ++j) {
    EXPECT_LT((s.q.row(j).transpose() - Cubic(s.t[j])).norm(), 1e-12) << s.t[j];
    EXPECT_LT((s.qd.row(j).transpose() - CubicD(s.t[j])).norm(), 1e-11) << s.t[j];
    EXPECT_LT((s.qdd.row(j).transpose() - CubicDD(s.t[j])).norm(), 1e-9) << s.t[j];
  }
  EXPECT_EQ(s.tau.size(), 0);
}

TEST(Servo, HitsTheSamplesAndInterpolatesTorque) {
  Eigen::VectorXd t(4);
  t << 0.0, 0.008, 0.008, 0.02;  // a repeated time (phase boundary)
  Eigen::MatrixXd q(4, 1), qd(4, 1), tau(4, 1);
  q << 0.0, 1.0, 1.0, 3.0;
  qd << 0.0, 50.0, 50.0, 0.0;
  tau << 0.0, 8.0, 2.0, 14.0;
  const ServoTrajectory s = ResampleAtServoRate(t, q, qd, 0.002, &tau);
  ASSERT_EQ(s.t.size(), 11);
  EXPECT_NEAR(s.q(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(s.q(4, 0), 1.0, 1e-14);  // t = 0.008
  EXPECT_NEAR(s.qd(4, 0), 50.0, 1e-10);
  EXPECT_NEAR(s.q(10, 0), 3.0, 1e-14);  // t = 0.02
  EXPECT_NEAR(s.qd(10, 0), 0.0, 1e-10);
  EXPECT_NEAR(s.tau(2, 0), 4.0, 1e-12);  // halfway through the first interval
  EXPECT_NEAR(s.tau(4, 0), 2.0, 1e-12);  // at the boundary: the later phase's value
  EXPECT_NEAR(s.tau(7, 0), 8.0, 1e-12);  // t = 0.014
}

TEST(Servo, BadInputThrows) {
  Eigen::VectorXd t(3);
  t << 0.0, 0.2, 0.1;
  const Eigen::MatrixXd q = Eigen::MatrixXd::Zero(3, 2);
  try {
    ResampleAtServoRate(t, q, q);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t[2] = 0.1"), std::string::npos) << e.what();
  }
  t << 0.0, 0.1, 0.2;
  EXPECT_THROW(ResampleAtServoRate(t, q, q, 0.0), InputError);
  EXPECT_THROW(ResampleAtServoRate(t, q, Eigen::MatrixXd::Zero(2, 2)), InputError);
  const Eigen::MatrixXd tau_bad = Eigen::MatrixXd::Zero(3, 1);
  EXPECT_THROW(ResampleAtServoRate(t, q, q, 0.004, &tau_bad), InputError);
}

// "Kinematics" that is the identity: q = (x, y, z) in mm.
const PositionKinematics kIdentityFk = [](const Eigen::VectorXd& q) {
  return Eigen::Vector3d(q[0], q[1], q[2]);
};

TEST(Deviation, OffsetCircleAcrossTheSeam) {
  auto c = MakePaperCirclePath();
  const double L = c->length(), dr = 0.5, dz = 0.3;
  // Start 40 mm before the end, go once round and 40 mm beyond the start.
  const int K = 700;
  Eigen::MatrixXd q(K, 3);
  for (int k = 0; k < K; ++k) {
    const double s = (L - 40) + (L + 80) * k / (K - 1);
    const double a = s / 100;
    q.row(k) << 250 + (100 + dr) * std::cos(a), 350 + (100 + dr) * std::sin(a), 300 + dz;
  }
  const PathDeviation d = ComputePathDeviation(q, kIdentityFk, *c);
  const double expected = std::hypot(dr, dz);
  EXPECT_NEAR(d.max, expected, 1e-9);
  EXPECT_NEAR(d.rms, expected, 1e-9);
  EXPECT_NEAR(d.deviation.minCoeff(), expected, 1e-9);
  // s is continuous across the seam and tracks the true arc length.
  for (int k = 1; k < K; ++k) EXPECT_GT(d.s[k], d.s[k - 1]);
  EXPECT_NEAR(d.s[0], L - 40, 1e-7);
  EXPECT_NEAR(d.s[K - 1] - d.s[0], L + 80, 1e-7);
}

TEST(Deviation, KnownBumpOnALineAndHelix) {
  auto line = MakeLinePath({0, 0, 0}, {100, 0, 0});
  Eigen::MatrixXd q(101, 3);
  for (int k = 0; k <= 100; ++k) q.row(k) << k, 0.01 * std::sin(M_PI * k / 100), 0;
  const PathDeviation d = ComputePathDeviation(q, kIdentityFk, *line);
  EXPECT_NEAR(d.max, 0.01, 1e-12);
  EXPECT_NEAR(d.s_at_max, 50.0, 1e-9);
  EXPECT_EQ(d.index_at_max, 50);

  auto h = MakeHelixPath({0, 0, 0}, 50, 30, 2);
  const double s0 = 123.0;
  const PathPoint p = h->Evaluate(s0);
  const Eigen::Vector3d normal = p.dd_position.normalized();
  const PathProjection pr = ProjectOntoPathGlobal(*h, p.position - 0.7 * normal);
  EXPECT_NEAR(pr.distance, 0.7, 1e-10);
  EXPECT_NEAR(pr.s, s0, 1e-8);
}

TEST(Deviation, RecoversFromAJump) {
  // A jump along the path (e.g. a sample far ahead) falls back to the global search.
  auto c = MakePaperCirclePath();
  Eigen::MatrixXd q(3, 3);
  q.row(0) = c->position(10).transpose();
  q.row(1) = c->position(330).transpose();
  q.row(2) = c->position(331).transpose();
  const PathDeviation d = ComputePathDeviation(q, kIdentityFk, *c);
  EXPECT_LT(d.max, 1e-9);
  EXPECT_NEAR(c->WrapArcLength(d.s[1]), 330, 1e-7);
}

}  // namespace
}  // namespace sotp::recipes
