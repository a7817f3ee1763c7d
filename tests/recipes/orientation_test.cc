// Constant and slerp orientation profiles and their config parsing.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "sotp/core/errors.h"
#include "sotp/recipes/orientation.h"

namespace sotp::recipes {
namespace {

Eigen::Matrix3d Rz(double a) { return RotationFromRpy(0, 0, a); }

TEST(Orientation, ConstantEverywhere) {
  const Eigen::Matrix3d R = RotationFromRpy(0.1, -0.4, 2.0);
  auto p = OrientationProfile::Constant(R);
  EXPECT_TRUE(p.is_constant());
  for (double s : {-1.0, 0.0, 55.0, 1e6}) EXPECT_LT((p.rotation(s) - R).norm(), 1e-12);
  EXPECT_LT(p.angular_rate(3.0).norm(), 1e-15);
  EXPECT_THROW(OrientationProfile::Constant(2.0 * R), InputError);
}

TEST(Orientation, SlerpInterpolatesAndHolds) {
  auto p =
      OrientationProfile::Slerp({{0.0, Eigen::Quaterniond(Rz(0.0))},
                                 {100.0, Eigen::Quaterniond(Rz(M_PI / 2))},
                                 {300.0, Eigen::Quaterniond(RotationFromRpy(0.5, 0, M_PI / 2))}});
  EXPECT_LT((p.rotation(50.0) - Rz(M_PI / 4)).norm(), 1e-12);
  EXPECT_LT((p.rotation(-10.0) - Rz(0.0)).norm(), 1e-12);
  EXPECT_LT((p.rotation(400.0) - RotationFromRpy(0.5, 0, M_PI / 2)).norm(), 1e-12);
  // Angular rate matches the finite-difference rotation rate: (R(s+h) R(s)^T − I)/h ≈ [ω]×.
  for (double s : {20.0, 150.0, 280.0}) {
    const double h = 1e-6;
    const Eigen::Matrix3d W =
        (p.rotation(s + h) * p.rotation(s).transpose() - Eigen::Matrix3d::Identity()) / h;
    const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
    EXPECT_LT((w - p.angular_rate(s)).norm(), 1e-6) << s;
  }
  // Short way round: keys 350° apart in yaw are 10° apart.
  auto q = OrientationProfile::Slerp(
      {{0.0, Eigen::Quaterniond(Rz(0.0))}, {10.0, Eigen::Quaterniond(Rz(-10.0 * M_PI / 180))}});
  EXPECT_LT((q.rotation(5.0) - Rz(-5.0 * M_PI / 180)).norm(), 1e-12);
}

TEST(Orientation, BadKeyframesNameTheField) {
  try {
    OrientationProfile::Slerp({{0.0, Eigen::Quaterniond::Identity()},
                               {20.0, Eigen::Quaterniond::Identity()},
                               {10.0, Eigen::Quaterniond::Identity()}});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("keyframes[2].s = 10"), std::string::npos) << e.what();
  }
  EXPECT_THROW(OrientationProfile::Slerp({}), InputError);
}

TEST(OrientationConfig, ParseAndMake) {
  const Eigen::Matrix3d R0 = RotationFromRpy(M_PI, 0, 0);
  auto def = MakeOrientationProfile(ParseOrientationConfig(""), R0, 100.0);
  ASSERT_TRUE(def.has_value());
  EXPECT_LT((def->rotation(10.0) - R0).norm(), 1e-12);

  auto c = MakeOrientationProfile(
      ParseOrientationConfig("type: constant\nrotation: {quaternion: [0, 1, 0, 0]}"), R0, 100);
  EXPECT_LT((c->rotation(0) - R0).norm(), 1e-12);

  auto sl = MakeOrientationProfile(
      ParseOrientationConfig("type: slerp\nkeyframes:\n  - {s: 0, rpy: [0, 0, 0]}\n"
                             "  - {s: 100, matrix: [[0,-1,0],[1,0,0],[0,0,1]]}\n"),
      R0, 100);
  EXPECT_LT((sl->rotation(50.0) - Rz(M_PI / 4)).norm(), 1e-12);

  EXPECT_FALSE(MakeOrientationProfile(ParseOrientationConfig("type: none"), R0, 1).has_value());

  auto msg = [](const std::string& yaml, double L) -> std::string {
    try {
      MakeOrientationProfile(ParseOrientationConfig(yaml), Eigen::Matrix3d::Identity(), L);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(msg("type: slerpy", 1).find("orientation.type = 'slerpy'"), std::string::npos);
  EXPECT_NE(msg("type: slerp\nkeyframes: [{s: 0, rpy: [0,0,0]}, {s: 500, rpy: [0,0,1]}]", 100)
                .find("orientation.keyframes[1].s = 500"),
            std::string::npos);
  EXPECT_NE(
      msg("type: slerp\nkeyframes: [{s: 0, rpy: [0,0]}]", 100).find("orientation.keyframes[0].rpy"),
      std::string::npos);
  EXPECT_NE(msg("type: constant\nrotation: {matrix: [[2,0,0],[0,1,0],[0,0,1]]}", 1)
                .find("orientation.rotation.matrix"),
            std::string::npos);
  EXPECT_NE(msg("type: constant\nspin: 3", 1).find("orientation.spin: unknown key"),
            std::string::npos);
}

}  // namespace
}  // namespace sotp::recipes
