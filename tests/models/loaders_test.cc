// URDF export/import round trip, DH YAML loading, and bad input naming the offending item.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "sotp/core/errors.h"
#include "sotp/models/dh.h"
#include "sotp/models/dynamics.h"
#include "sotp/models/kinematics.h"
#include "sotp/models/registry.h"
#include "sotp/models/urdf.h"
#include "test_util.h"

namespace sotp::models {
namespace {

using testing::NearRel;

void ExpectInputError(const std::function<void()>& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no InputError; expected one mentioning '" << fragment << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
        << "message '" << e.what() << "' does not mention '" << fragment << "'";
  }
}

void ExpectSameDynamics(const RobotModel& a, const RobotModel& b, double rel) {
  ASSERT_EQ(a.dof(), b.dof());
  testing::RandomState rs(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = rs.Q(a), qd = rs.Uniform(a.dof(), 2.0),
                          qdd = rs.Uniform(a.dof(), 5.0);
    EXPECT_TRUE(NearRel(inverse_dynamics(b, q, qd, qdd), inverse_dynamics(a, q, qd, qdd), rel));
    EXPECT_TRUE(NearRel(mass_matrix(b, q), mass_matrix(a, q), rel));
    EXPECT_TRUE(NearRel(tool_pose(b, q).p, tool_pose(a, q).p, rel));
    EXPECT_TRUE(NearRel(tool_pose(b, q).R, tool_pose(a, q).R, rel));
  }
}

class UrdfRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(UrdfRoundTrip, ExportThenImportGivesSameDynamics) {
  const RobotModel model = *MakeModel(GetParam());
  const RobotModel back = ParseUrdf(ExportUrdf(model), "roundtrip");
  EXPECT_EQ(back.name(), model.name());
  ExpectSameDynamics(model, back, 1e-12);
  EXPECT_TRUE(back.position_lower() == model.position_lower());
  EXPECT_TRUE(back.torque_limit() == model.torque_limit());
  EXPECT_TRUE(back.velocity_limit() == model.velocity_limit());
  EXPECT_TRUE(back.position_upper() == model.position_upper());
  EXPECT_TRUE(back.acceleration_limit() == model.acceleration_limit());
  EXPECT_EQ(back.sources().size(), model.sources().size());
  EXPECT_EQ(back.tool_name(), model.tool_name());
}

TEST_P(UrdfRoundTrip, FileExportIsAtomicAndLoadable) {
  const RobotModel model = *MakeModel(GetParam());
  const std::string path = ::testing::TempDir() + "/sotp_models_" + GetParam() + ".urdf";
  WriteUrdfFile(model, path);
  ExpectSameDynamics(model, *MakeModel(path), 1e-12);
  std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Shipped, UrdfRoundTrip, ::testing::ValuesIn(testing::ShippedModels()));

const char* kTwoLink = R"(<?xml version="1.0"?>
<robot name="two">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="2"/>
  </joint>
  <link name="l1">
    <inertial><origin xyz="0.1 0 0" rpy="0 0 0"/><mass value="MASS"/>
      <inertia ixx="IXX" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="j2" type="JTYPE">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="2"/>
  </joint>
  <link name="l2">
    <inertial><origin xyz="0.1 0 0" rpy="0 0.3 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="flange" type="fixed">
    <parent link="l2"/><child link="tool0"/><origin xyz="0.05 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool0"/>
</robot>)";

std::string TwoLink(const std::string& mass = "1", const std::string& ixx = "0.01",
                    const std::string& type = "continuous") {
  std::string s = kTwoLink;
  auto rep = [&](const std::string& key, const std::string& v) {
    s.replace(s.find(key), key.size(), v);
  };
  rep("MASS", mass);
  rep("IXX", ixx);
  rep("JTYPE", type);
  return s;
}

TEST(Urdf, ImportsASerialChainWithFixedTool) {
  const RobotModel m = ParseUrdf(TwoLink(), "two.urdf");
  EXPECT_EQ(m.dof(), 2);
  EXPECT_EQ(m.tool_name(), "tool0");
  EXPECT_TRUE(std::isinf(m.position_upper()(1)));  // continuous
  EXPECT_DOUBLE_EQ(m.velocity_limit()(0), 2.0);
  const Pose<double> p = tool_pose<double>(m, Eigen::Vector2d::Zero());
  EXPECT_TRUE(NearRel(p.p, Eigen::Vector3d(0.25, 0, 0.1), 1e-15));
  // Inertial rpy rotates the inertia into the link frame: still a proper inertia.
  ExpectSameDynamics(m, ParseUrdf(ExportUrdf(m)), 1e-12);
}

TEST(Urdf, BadInputNamesTheItem) {
  ExpectInputError([] { ParseUrdf("<robot name='x'><link name='a'>", "bad.urdf"); },
                   "malformed URDF");
  ExpectInputError([] { ParseUrdf(TwoLink("1", "0.01", "helical"), "t.urdf"); }, "joint 'j2'");
  ExpectInputError([] { ParseUrdf(TwoLink("1", "0.01", "floating"), "t.urdf"); },
                   "unsupported joint type");
  ExpectInputError([] { ParseUrdf(TwoLink("-2"), "t.urdf"); }, "link 'l1': negative mass");
  ExpectInputError([] { ParseUrdf(TwoLink("1", "-0.5"), "t.urdf"); }, "not positive definite");
  // Issue 14: urdfdom logs a mass of "nan" and drops the inertial element; sotp refuses it.
  ExpectInputError([] { ParseUrdf(TwoLink("nan"), "t.urdf"); },
                   "link 'l1' <inertial><mass>: attribute value='nan'");
  ExpectInputError([] { ParseUrdf(TwoLink("1", "inf"), "t.urdf"); },
                   "link 'l1' <inertial><inertia>: attribute ixx='inf'");
  ExpectInputError([] { ParseUrdf(TwoLink("1", "0.01 0.02"), "t.urdf"); }, "ixx='0.01 0.02'");
  ExpectInputError([] { LoadUrdfFile("/nonexistent/robot.urdf"); }, "/nonexistent/robot.urdf");
  std::string branching = TwoLink();
  branching.replace(branching.find("<link name=\"tool0\"/>"), 20,
                    "<link name=\"tool0\"/><joint name=\"j3\" type=\"fixed\"><parent link=\"l1\"/>"
                    "<child link=\"extra\"/></joint><link name=\"extra\"/>");
  ExpectInputError([&] { ParseUrdf(branching, "b.urdf"); }, "link 'l1' has 2 child joints");
}

const char* kYaml = R"(
name: planar2
convention: CONV
gravity: [0, 0, -9.81]
joints:
  - name: j1
    a: 0.3
    alpha: 0
    d: 0
    limits: {lower: -3, upper: 3, velocity: 2, acceleration: 5, effort: 50}
    inertial: {mass: MASS, com: [-0.15, 0, 0], inertia: {ixx: 0.001, iyy: 0.01, izz: IZZ}}
  - name: j2
    type: JTYPE
    a: 0.2
    inertial: {mass: 1.0, com: [-0.1, 0, 0], inertia: {ixx: 0.001, iyy: 0.005, izz: 0.005}}
    drive: {armature: 0.01, viscous: 0.1, coulomb: 0.2}
sources:
  - {item: everything, source: test}
)";

std::string Yaml(const std::string& mass = "2.0", const std::string& izz = "0.01",
                 const std::string& type = "revolute", const std::string& conv = "standard") {
  std::string s = kYaml;
  auto rep = [&](const std::string& key, const std::string& v) {
    s.replace(s.find(key), key.size(), v);
  };
  rep("MASS", mass);
  rep("IZZ", izz);
  rep("JTYPE", type);
  rep("CONV", conv);
  return s;
}

TEST(DhYaml, PlanarArmHasTheTextbookGravityTorque) {
  const RobotModel m = BuildFromDh(ParseDhYaml(Yaml(), "planar.yaml"));
  ASSERT_EQ(m.dof(), 2);
  EXPECT_EQ(m.sources().size(), 1u);
  // Planar arm in the x-y plane with gravity along -z: no gravity torque about z axes.
  const RobotModel vertical = m.WithGravity(Eigen::Vector3d(0, -9.81, 0));
  const Eigen::VectorXd g = gravity_torques<double>(vertical, Eigen::Vector2d::Zero());
  // Link 1: m1 g (l1/2) + m2 g (l1 + l2/2); link 2: m2 g l2/2.
  EXPECT_NEAR(g(0), 9.81 * (2.0 * 0.15 + 1.0 * 0.4), 1e-12);
  EXPECT_NEAR(g(1), 9.81 * 1.0 * 0.1, 1e-12);
  EXPECT_NEAR(tool_pose<double>(m, Eigen::Vector2d::Zero()).p.x(), 0.5, 1e-15);
}

TEST(DhYaml, ModifiedConventionMatchesStandardForPlanarArm) {
  // Modified DH: row i carries a_{i-1}; a planar arm with a = [0, 0.3] plus a tool offset 0.2.
  const std::string mod = R"(
name: planar2m
convention: modified
tool: {xyz: [0.2, 0, 0]}
joints:
  - {name: j1, a: 0.0, inertial: {mass: 2.0, com: [0.15, 0, 0], inertia: {ixx: 0.001, iyy: 0.01, izz: 0.01}}}
  - {name: j2, a: 0.3, inertial: {mass: 1.0, com: [0.1, 0, 0], inertia: {ixx: 0.001, iyy: 0.005, izz: 0.005}},
     drive: {armature: 0.01, viscous: 0.1, coulomb: 0.2}}
)";
  const RobotModel s = BuildFromDh(ParseDhYaml(Yaml(), "std"));
  const RobotModel m = BuildFromDh(ParseDhYaml(mod, "mod"));
  ExpectSameDynamics(s, m, 1e-12);
}

TEST(DhYaml, BadInputNamesTheItem) {
  ExpectInputError([] { ParseDhYaml("name: [unclosed", "bad.yaml"); }, "malformed YAML");
  ExpectInputError([] { ParseDhYaml(Yaml("-1"), "a.yaml"); }, "joints[0] ('j1').inertial.mass");
  ExpectInputError([] { ParseDhYaml(Yaml("2.0", "0.01", "screw"), "a.yaml"); },
                   "unknown joint type 'screw'");
  ExpectInputError([] { BuildFromDh(ParseDhYaml(Yaml("2.0", "-0.01"), "a.yaml")); },
                   "not positive definite");
  ExpectInputError([] { ParseDhYaml(Yaml("2.0", "0.01", "revolute", "sideways"), "a.yaml"); },
                   "convention");
  std::string typo = Yaml();
  typo.replace(typo.find("alpha: 0"), 8, "alhpa: 0");
  ExpectInputError([&] { ParseDhYaml(typo, "a.yaml"); }, "joints[0] ('j1').alhpa");
  ExpectInputError([] { LoadDhYamlFile("/nonexistent/arm.yaml"); }, "/nonexistent/arm.yaml");
  // Issue 14: a mass or inertia that is not a number, or infinite, is refused naming it.
  ExpectInputError([] { ParseDhYaml(Yaml(".nan"), "a.yaml"); },
                   "joints[0] ('j1').inertial.mass: expected a number, got '.nan'");
  ExpectInputError([] { BuildFromDh(ParseDhYaml(Yaml("2.0", ".inf"), "a.yaml")); },
                   "inertia is not finite");
  ExpectInputError([] { MakeModel("no_such_robot"); }, "registered: puma560, rocr6, ur5");
}

TEST(DhYaml, FileLoadsThroughMakeModel) {
  const std::string path = ::testing::TempDir() + "/sotp_models_planar.yaml";
  { std::ofstream(path) << Yaml(); }
  const auto m = MakeModel(path);
  EXPECT_EQ(m->name(), "planar2");
  EXPECT_TRUE(m->has_drive_terms());
  std::remove(path.c_str());
}

}  // namespace
}  // namespace sotp::models
