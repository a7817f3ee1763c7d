// Universal Robots UR5 (CB3): published DH table, link masses and centres of mass.
#include "internal/builtin_util.h"
#include "sotp/models/builtin_models.h"

namespace sotp::models {

using internal::CylinderInertia;
using internal::kPi;
using internal::Row;

DhTable Ur5DhTable() {
  const double h = kPi / 2.0;
  DhTable t;
  t.name = "ur5";
  t.description = "Universal Robots UR5 (CB3), published DH and dynamic parameters";
  t.convention = DhConvention::kStandard;
  t.links = {
      Row("shoulder_pan", 0.0, h, 0.089159, 0.0), Row("shoulder_lift", -0.425, 0.0, 0.0, 0.0),
      Row("elbow", -0.39225, 0.0, 0.0, 0.0),      Row("wrist_1", 0.0, h, 0.10915, 0.0),
      Row("wrist_2", 0.0, -h, 0.09465, 0.0),      Row("wrist_3", 0.0, 0.0, 0.0823, 0.0)};
  t.links[0].inertia = CylinderInertia(3.7, {0.0, -0.02561, 0.00193}, 0.06, 0.15, 1);
  t.links[1].inertia = CylinderInertia(8.393, {0.2125, 0.0, 0.11336}, 0.06, 0.425, 0);
  t.links[2].inertia = CylinderInertia(2.33, {0.15, 0.0, 0.0265}, 0.06, 0.39225, 0);
  t.links[3].inertia = CylinderInertia(1.219, {0.0, -0.0018, 0.01634}, 0.06, 0.12, 1);
  t.links[4].inertia = CylinderInertia(1.219, {0.0, 0.0018, 0.01634}, 0.06, 0.12, 1);
  t.links[5].inertia = CylinderInertia(0.1879, {0.0, 0.0, -0.001159}, 0.0375, 0.0345, 2);
  const double effort[6] = {150.0, 150.0, 150.0, 28.0, 28.0, 28.0};
  for (int i = 0; i < 6; ++i) {
    t.links[i].limits.lower = -2.0 * kPi;
    t.links[i].limits.upper = 2.0 * kPi;
    t.links[i].limits.velocity = kPi;
    t.links[i].limits.acceleration = 10.0;
    t.links[i].limits.effort = effort[i];
  }
  t.sources = {
      {"DH table", "Universal Robots, 'DH parameters for calculations of kinematics and dynamics' "
                   "(universal-robots.com), UR5 CB3: d1 0.089159, a2 -0.425, a3 -0.39225, d4 "
                   "0.10915, d5 0.09465, d6 0.0823 m"},
      {"masses", "same UR page: [3.7, 8.393, 2.33, 1.219, 1.219, 0.1879] kg"},
      {"centres of mass", "same UR page, in the DH link frames"},
      {"rotational inertia", "not published for the UR5; solid cylinders r = 0.06 m (flange "
                             "0.0375 m) along each link (assumption, as ROS ur_description)"},
      {"position limits", "+-2 pi rad on every joint (UR5 datasheet: +-360 deg)"},
      {"velocity limits", "pi rad/s (UR5 datasheet: 180 deg/s)"},
      {"torque limits", "[150, 150, 150, 28, 28, 28] N m (UR joint sizes 3, 3, 3, 1, 1, 1)"},
      {"acceleration limits", "10 rad/s^2 (assumption; not published)"},
  };
  return t;
}

RobotModel MakeUr5() { return BuildFromDh(Ur5DhTable()); }

}  // namespace sotp::models
