#pragma once
/// @file dh.h
/// Denavit-Hartenberg tables (standard and modified) with inertial parameters, and their YAML
/// form. Lengths in metres, angles in radians.
///
/// Standard DH (Denavit and Hartenberg 1955, as in Spong/Corke): row i gives
///   ^{i-1}T_i = Rz(theta_i + q_i) Tz(d_i) Tx(a_i) Rx(alpha_i)
/// and the inertial parameters of link i are expressed in DH frame i (at the link's distal joint).
/// Modified DH (Craig 1986): row i gives
///   ^{i-1}T_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i + q_i) Tz(d_i)
/// with the row holding (a_{i-1}, alpha_{i-1}, d_i, theta_i), and link i's inertia in frame i
/// (at joint i). Prismatic rows add q_i to d_i instead of theta_i.
///
/// YAML schema (unknown keys are errors; see docs/models.md for a full example):
/// @code
/// name: my_arm
/// description: free text
/// convention: standard            # standard | modified
/// gravity: [0, 0, -9.81]          # m/s², base frame (optional)
/// base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}   # optional, URDF rpy convention
/// tool: {xyz: [0, 0, 0], rpy: [0, 0, 0]}   # optional, in the last DH frame
/// joints:
///   - name: shoulder
///     type: revolute              # revolute | prismatic
///     a: 0.0
///     alpha: 1.5707963267948966
///     d: 0.089159
///     theta: 0.0                  # constant offset
///     limits: {lower: -3.14, upper: 3.14, velocity: 3.15, acceleration: 10, effort: 150}
///     inertial: {mass: 3.7, com: [0, -0.02561, 0.00193],
///                inertia: {ixx: 0.01, iyy: 0.01, izz: 0.0067, ixy: 0, ixz: 0, iyz: 0}}
///     drive: {armature: 0, viscous: 0, coulomb: 0, coulomb_smoothing: 0.01}
/// sources:
///   - {item: DH table, source: manufacturer datasheet}
/// @endcode

#include <string>
#include <vector>

#include "sotp/models/robot_model.h"

namespace sotp::models {

enum class DhConvention { kStandard, kModified };

/// One DH row plus the link's physical data.
struct DhLink {
  std::string name;                       ///< joint name
  std::string link_name;                  ///< link name (defaults to "<name>_link")
  JointType type = JointType::kRevolute;  ///< revolute or prismatic
  double a = 0.0;                         ///< m
  double alpha = 0.0;                     ///< rad
  double d = 0.0;                         ///< m (offset for prismatic joints)
  double theta = 0.0;                     ///< rad (offset for revolute joints)
  JointLimits limits;
  JointDrive drive;
  Inertia inertia;  ///< in the DH link frame (see the file comment)
};

/// A full DH description of an arm.
struct DhTable {
  std::string name;
  std::string description;
  DhConvention convention = DhConvention::kStandard;
  std::vector<DhLink> links;
  Transform base;  ///< pose of DH frame 0 in the base frame
  Transform tool;  ///< tool frame in the last DH frame
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  std::vector<ParameterSource> sources;
};

/// Builds the model of a DH table. @throws sotp::InputError (see RobotModel's constructor).
RobotModel BuildFromDh(const DhTable& table);

/// Parses the YAML form. `origin` names the source in error messages (e.g. the file name).
/// @throws sotp::InputError naming the offending key for malformed YAML, a missing or unknown
///   key, a bad value, an unknown joint type, negative mass or a bad inertia.
DhTable ParseDhYaml(const std::string& yaml_text, const std::string& origin = "<string>");

/// Reads and parses a YAML DH file. @throws sotp::InputError if it cannot be read or parsed.
RobotModel LoadDhYamlFile(const std::string& path);

}  // namespace sotp::models
