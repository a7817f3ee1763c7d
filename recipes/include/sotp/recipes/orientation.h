#pragma once
/// @file orientation.h
/// Tool orientation along a path: held constant or slerp-interpolated between keyframes given at
/// arc-length values s (mm). Rotations map tool-frame vectors to world-frame vectors.
///
/// YAML form of the `orientation:` section (ParseOrientationConfig):
///   type: constant                       # default; without a rotation: the tool orientation at q0
///   rotation: {rpy: [r, p, y]}           # or {quaternion: [w, x, y, z]} or {matrix:
///   [[..],[..],[..]]}
///   ---
///   type: slerp
///   keyframes: [{s: 0, rpy: [..]}, {s: 300, quaternion: [..]}, ...]   # s in mm, increasing
///   type: none                           # position-only path constraints
/// rpy are rad, R = Rz(y)·Ry(p)·Rx(r).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sotp::recipes {

/// One slerp keyframe.
struct OrientationKeyframe {
  double s = 0.0;                                                ///< arc length, mm.
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  ///< unit quaternion.
};

/// The orientation of the tool as a function of s. Cheap to copy.
class OrientationProfile {
 public:
  /// The same rotation everywhere.
  /// @throws sotp::InputError if `rotation` is not a rotation matrix (to 1e-6).
  static OrientationProfile Constant(const Eigen::Matrix3d& rotation);
  /// Shortest-arc slerp between consecutive keyframes, held before the first and after the last.
  /// @throws sotp::InputError for no keyframes, non-increasing or non-finite s, or a zero
  /// quaternion
  ///         ("keyframes[2].s = 10: must be greater than keyframes[1].s = 20").
  static OrientationProfile Slerp(std::vector<OrientationKeyframe> keyframes);

  /// Rotation at arc length s (mm).
  Eigen::Matrix3d rotation(double s) const { return quaternion(s).toRotationMatrix(); }
  /// Unit quaternion at s.
  Eigen::Quaterniond quaternion(double s) const;
  /// Angular rate dθ/ds in world frame, rad/mm (zero for a constant profile and outside the
  /// keyframe range); at a keyframe, the rate of the segment that starts there.
  Eigen::Vector3d angular_rate(double s) const;
  /// True for a constant profile (one keyframe).
  bool is_constant() const { return keys_.size() == 1; }
  /// The keyframes (one for a constant profile).
  const std::vector<OrientationKeyframe>& keyframes() const { return keys_; }

 private:
  OrientationProfile() = default;
  std::vector<OrientationKeyframe> keys_;
};

/// Rotation from roll-pitch-yaw (rad): R = Rz(yaw)·Ry(pitch)·Rx(roll).
Eigen::Matrix3d RotationFromRpy(double roll, double pitch, double yaw);

/// The `orientation:` section of a config.
struct OrientationConfig {
  /// constant | slerp | none. Default constant.
  std::string type = "constant";
  /// constant: the rotation; unset = the caller's default (the tool orientation at q0).
  std::optional<Eigen::Matrix3d> rotation;
  /// slerp: the keyframes, s increasing.
  std::vector<OrientationKeyframe> keyframes;
};

/// Parses the YAML text of an `orientation:` section; an empty string gives the default.
/// @throws sotp::InputError naming the key ("orientation.keyframes[1].s") for bad YAML or values.
OrientationConfig ParseOrientationConfig(const std::string& yaml_text);

/// Builds the profile; `default_rotation` (the tool orientation at q0) is used when the constant
/// rotation is unset. Returns nullopt for type none.
/// @param path_length  keyframe s must lie in [0, path_length] (mm).
/// @throws sotp::InputError for an unknown type or keyframes outside the path.
std::optional<OrientationProfile> MakeOrientationProfile(const OrientationConfig& config,
                                                         const Eigen::Matrix3d& default_rotation,
                                                         double path_length);

}  // namespace sotp::recipes
