// Nominal ROCR6 model. The paper (sotp-paper.md, section 4) gives no kinematic or inertial
// parameters; every number below is either solved from the paper's requirements or taken from
// the UR5 (the UR-class arm the geometry follows), as documented per item in docs/models.md.
#include "sotp/models/builtin_models.h"

#include "internal/builtin_util.h"

namespace sotp::models {

using internal::CylinderInertia;
using internal::kPi;
using internal::Row;

Eigen::VectorXd Rocr6Q0() {
  Eigen::VectorXd q(6);
  q << -2.61, 0.47, 0.96, 0.14, -1.57, -2.61;
  return q;
}

Eigen::VectorXd Rocr6Qmax() {
  Eigen::VectorXd q(6);
  q << 3.12, 2.55, 2.55, 3.12, 3.12, 3.12;
  return q;
}

DhTable Rocr6DhTable() {
  // UR5 (CB3) values kept: d1, d5, d6, the alphas and the link masses of the base and wrist.
  const double d1 = 0.089159, d5 = 0.09465, d6 = 0.0823;
  // Solved (Newton, to 0.1 um) so that fKine(q0) = (350, 350, 300) mm with the offsets below.
  const double a2 = -0.2883596, a3 = -0.2563447, d4 = 0.1242174;
  // Zero position "arm upright" (as Aubo/JAKA-style UR-class arms): theta offsets -pi/2 on joints
  // 2 and 4 relative to the UR convention, so that q0's q2 + q3 + q4 = pi/2 and q5 = -pi/2 put
  // the tool axis vertical (pointing down) above the table.
  const double h = kPi / 2.0;
  DhTable t;
  t.name = "rocr6";
  t.description =
      "Nominal ROCR6 (Si Valley 6-axis cobot of the paper, parameters unpublished): UR-class 6R "
      "geometry solved for fKine(q0) = (350, 350, 300) mm, dynamics scaled from the UR5";
  t.convention = DhConvention::kStandard;
  t.links = {Row("joint1", 0.0, h, d1, 0.0),   Row("joint2", a2, 0.0, 0.0, -h),
             Row("joint3", a3, 0.0, 0.0, 0.0), Row("joint4", 0.0, h, d4, -h),
             Row("joint5", 0.0, -h, d5, 0.0),  Row("joint6", 0.0, 0.0, d6, 0.0)};
  // Masses: UR5 link masses, with upper arm and forearm scaled by the length ratio to the UR5
  // (|a2| / 0.425 and |a3| / 0.39225). COMs: the UR5's, with the along-link coordinate scaled the
  // same way. Rotational inertia: solid cylinders r = 0.06 m (0.0375 m for the flange link).
  const double s2 = -a2 / 0.425, s3 = -a3 / 0.39225;
  const double m[6] = {3.7, 8.393 * s2, 2.33 * s3, 1.219, 1.219, 0.1879};
  t.links[0].inertia = CylinderInertia(m[0], {0.0, -0.02561, 0.00193}, 0.06, 0.15, 1);
  t.links[1].inertia = CylinderInertia(m[1], {0.2125 * s2, 0.0, 0.11336}, 0.06, -a2, 0);
  t.links[2].inertia = CylinderInertia(m[2], {0.15 * s3, 0.0, 0.0265}, 0.06, -a3, 0);
  t.links[3].inertia = CylinderInertia(m[3], {0.0, -0.0018, 0.01634}, 0.06, 0.12, 1);
  t.links[4].inertia = CylinderInertia(m[4], {0.0, 0.0018, 0.01634}, 0.06, 0.12, 1);
  t.links[5].inertia = CylinderInertia(m[5], {0.0, 0.0, -0.001159}, 0.0375, 0.0345, 2);
  // Limits: |q| <= qmax from the paper; speeds: UR5's 180 deg/s; torques: UR joint sizes
  // (size 3: 150 N m for base and shoulder, size 2: 56 N m for the elbow of this shorter arm,
  // size 1: 28 N m for the wrists); accelerations: an assumed 10 rad/s^2.
  const Eigen::VectorXd qmax = Rocr6Qmax();
  const double effort[6] = {150.0, 150.0, 56.0, 28.0, 28.0, 28.0};
  for (int i = 0; i < 6; ++i) {
    t.links[i].limits.lower = -qmax(i);
    t.links[i].limits.upper = qmax(i);
    t.links[i].limits.velocity = kPi;
    t.links[i].limits.acceleration = 10.0;
    t.links[i].limits.effort = effort[i];
  }
  t.sources = {
      {"geometry",
       "UR-class 6R (UR5 CB3 standard DH structure, universal-robots.com 'DH parameters "
       "for calculations of kinematics and dynamics'); d1 = 0.089159, d5 = 0.09465, "
       "d6 = 0.0823 m from the UR5; a2 = -0.2883596, a3 = -0.2563447, d4 = 0.1242174 m "
       "solved so that fKine(q0) = (350, 350, 300) mm (paper eq. 65/67)"},
      {"joint offsets", "theta2 = theta4 = -pi/2 (arm upright at q = 0): assumption chosen so that "
                        "q0 = [-2.61, 0.47, 0.96, 0.14, -1.57, -2.61] has the tool axis vertical"},
      {"position limits", "|q| <= qmax = [3.12, 2.55, 2.55, 3.12, 3.12, 3.12] rad (paper eq. 69)"},
      {"masses", "UR5 CB3 link masses [3.7, 8.393, 2.33, 1.219, 1.219, 0.1879] kg (UR); upper arm "
                 "and forearm scaled by the length ratio to the UR5 (assumption)"},
      {"centres of mass", "UR5 CB3 COMs (UR), along-link coordinate scaled like the masses"},
      {"rotational inertia", "solid cylinders r = 0.06 m (flange 0.0375 m) along each link "
                             "(assumption, as ROS ur_description does; UR publishes none for UR5)"},
      {"velocity limits", "3.14159 rad/s on every joint (UR5 datasheet: 180 deg/s) (assumption)"},
      {"torque limits", "[150, 150, 56, 28, 28, 28] N m: UR joint sizes 3, 3, 2, 1, 1, 1 "
                        "(assumption for a 5 kg payload arm of this reach)"},
      {"acceleration limits", "10 rad/s^2 on every joint (assumption; not published)"},
      {"friction, armature", "none (rigid-body nominal model)"},
  };
  return t;
}

RobotModel MakeRocr6() { return BuildFromDh(Rocr6DhTable()); }

}  // namespace sotp::models
