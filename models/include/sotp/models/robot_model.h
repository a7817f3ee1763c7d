#pragma once
/// @file robot_model.h
/// The immutable description of a serial-chain manipulator. Algorithms that need scratch memory
/// take a separate `RobotData<Scalar>` workspace (robot_data.h), so one model can be shared by
/// many threads and scalar types (the Pinocchio model/data split).
///
/// Units are SI throughout: metres, radians, kilograms, seconds, newtons, N·m.
///
/// Frame conventions. Joint i (1-based in prose, 0-based in code) moves the "moving frame" M_i of
/// the link it carries. At q_i = 0, M_i coincides with the joint frame J_i, whose pose in M_{i-1}
/// (M_0 = base) is `Joint::origin`. A revolute joint rotates M_i about `Joint::axis` (a unit
/// vector in J_i) by q_i; a prismatic joint translates it along that axis by q_i. The tool frame
/// is a fixed transform from M_n. Link inertia is expressed in M_i.

#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace sotp::models {

/// Joint types of a serial chain. Fixed joints are accepted when building a model and are merged
/// into their neighbours (transform composed, inertia lumped into the parent moving link).
enum class JointType { kRevolute, kPrismatic, kFixed };

/// "revolute" | "prismatic" | "fixed".
std::string ToString(JointType type);
/// Parses "revolute", "continuous" (a revolute joint without position limits), "prismatic" or
/// "fixed". @throws sotp::InputError naming `what` and the value otherwise.
JointType JointTypeFromString(const std::string& value, const std::string& what);

/// A rigid transform: x_parent = R * x_child + p. p in metres.
struct Transform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();

  Transform operator*(const Transform& b) const { return {R * b.R, R * b.p + p}; }
  Transform Inverse() const { return {R.transpose(), -R.transpose() * p}; }
  /// Rotation from roll-pitch-yaw (URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)), xyz in m.
  static Transform FromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);
  /// Roll-pitch-yaw of R (URDF convention), rad.
  Eigen::Vector3d Rpy() const;
};

/// Inertial parameters of one rigid link.
struct Inertia {
  double mass = 0.0;                                     ///< kg, >= 0
  Eigen::Vector3d com = Eigen::Vector3d::Zero();         ///< centre of mass, m, in the link frame
  Eigen::Matrix3d rotational = Eigen::Matrix3d::Zero();  ///< kg·m², about the COM, link-frame axes

  /// The same body seen from a frame F where `link_in_F` is the link frame's pose in F.
  Inertia Transformed(const Transform& link_in_F) const;
  /// Sum of two bodies expressed in the same frame.
  Inertia operator+(const Inertia& other) const;
};

/// Joint limits. Infinity where there is none.
struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();        ///< rad or m
  double upper = std::numeric_limits<double>::infinity();         ///< rad or m
  double velocity = std::numeric_limits<double>::infinity();      ///< rad/s or m/s, symmetric
  double acceleration = std::numeric_limits<double>::infinity();  ///< rad/s² or m/s², symmetric
  double effort = std::numeric_limits<double>::infinity();        ///< N·m or N, symmetric
};

/// Optional drive terms, all expressed on the link side of the gearbox.
/// tau_drive = armature * qdd + viscous * qd + coulomb * tanh(qd / coulomb_smoothing).
struct JointDrive {
  double armature = 0.0;  ///< reflected rotor inertia G²·J_m, kg·m² (or kg for prismatic)
  double viscous = 0.0;   ///< viscous friction, N·m·s/rad (or N·s/m)
  double coulomb = 0.0;   ///< Coulomb friction magnitude, N·m (or N)
  /// Velocity scale of the tanh that smooths the Coulomb term, rad/s (or m/s). Smaller is closer
  /// to sign(qd) but stiffer for a collocation solver.
  double coulomb_smoothing = 1e-2;
};

/// One joint and the link it moves.
struct Joint {
  std::string name;       ///< joint name (unique)
  std::string link_name;  ///< name of the link it moves
  JointType type = JointType::kRevolute;
  Transform origin;                                 ///< pose of J_i in M_{i-1} (m, rad)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit vector in J_i
  JointLimits limits;
  JointDrive drive;
  Inertia inertia;  ///< of the moved link, in M_i
};

/// Where a parameter of a shipped model comes from (shown by `sotp model NAME --info`).
struct ParameterSource {
  std::string item;    ///< e.g. "DH table", "masses", "torque limits"
  std::string source;  ///< citation or the explicit assumption
};

/// Everything needed to build a RobotModel. Joints may include fixed joints.
struct RobotModelSpec {
  std::string name;
  std::string description;
  std::vector<Joint> joints;  ///< base to tip
  Transform tool;             ///< tool frame in the last link's frame
  std::string tool_name = "tool";
  std::string base_name = "base";
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  ///< m/s², in the base frame
  std::vector<ParameterSource> sources;
};

/// An immutable serial-chain robot. Build it from a RobotModelSpec; the constructor validates
/// every item and merges fixed joints.
class RobotModel {
 public:
  /// @throws sotp::InputError naming the offending joint/link and value for: empty chain,
  ///   duplicate or empty names, zero or non-finite axis, non-finite transform or non-orthonormal
  ///   rotation, negative or non-finite mass, rotational inertia that is not symmetric positive
  ///   semidefinite, lower > upper, negative velocity /
  ///   acceleration / effort limits, negative drive terms or non-positive Coulomb smoothing.
  explicit RobotModel(RobotModelSpec spec);

  const std::string& name() const { return name_; }
  const std::string& description() const { return description_; }
  /// Number of moving joints n.
  int dof() const { return static_cast<int>(joints_.size()); }
  /// Moving joints, base to tip (fixed joints already merged).
  const std::vector<Joint>& joints() const { return joints_; }
  const Joint& joint(int i) const { return joints_.at(static_cast<size_t>(i)); }
  const Transform& tool() const { return tool_; }
  const std::string& tool_name() const { return tool_name_; }
  const std::string& base_name() const { return base_name_; }
  /// Gravity in the base frame, m/s².
  const Eigen::Vector3d& gravity() const { return gravity_; }
  const std::vector<ParameterSource>& sources() const { return sources_; }

  /// Joint limit vectors (n); ±infinity where there is none.
  Eigen::VectorXd position_lower() const;
  Eigen::VectorXd position_upper() const;
  Eigen::VectorXd velocity_limit() const;
  Eigen::VectorXd acceleration_limit() const;
  Eigen::VectorXd torque_limit() const;

  /// True when any joint has armature or friction.
  bool has_drive_terms() const;
  /// A copy without armature and friction (rigid-body dynamics only).
  RobotModel WithoutDriveTerms() const;
  /// A copy with another gravity vector (m/s², base frame).
  RobotModel WithGravity(const Eigen::Vector3d& gravity) const;
  /// The spec this model would be rebuilt from (fixed joints already merged).
  RobotModelSpec ToSpec() const;

 private:
  std::string name_;
  std::string description_;
  std::vector<Joint> joints_;
  Transform tool_;
  std::string tool_name_;
  std::string base_name_;
  Eigen::Vector3d gravity_;
  std::vector<ParameterSource> sources_;
};

/// Throws sotp::InputError unless `v` has `model.dof()` entries; `what` names the vector.
void CheckSize(const RobotModel& model, Eigen::Index size, const std::string& what);

}  // namespace sotp::models
