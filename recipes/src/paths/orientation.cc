/// @file orientation.cc
/// Constant and keyframe-slerp tool orientation along a path, and the `orientation:` config parser.

#include "sotp/recipes/orientation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "internal/checks.h"
#include "internal/yaml_util.h"

namespace sotp::recipes {

using internal::Num;

namespace {

using internal::CheckKeys;
using internal::ReadDouble;
using internal::ReadList;

/// A rotation given as {rpy: [..]}, {quaternion: [w,x,y,z]} or {matrix: [[..],[..],[..]]}.
Eigen::Quaterniond ReadRotation(const YAML::Node& n, const std::string& key,
                                const std::set<std::string>& extra_keys = {}) {
  if (!n.IsMap()) throw InputError(key + ": expected a mapping with rpy, quaternion or matrix");
  std::set<std::string> allowed{"rpy", "quaternion", "matrix"};
  allowed.insert(extra_keys.begin(), extra_keys.end());
  CheckKeys(n, allowed, key + ".", "");
  const int given = (n["rpy"] ? 1 : 0) + (n["quaternion"] ? 1 : 0) + (n["matrix"] ? 1 : 0);
  if (given != 1) throw InputError(key + ": give exactly one of rpy, quaternion or matrix");
  if (n["rpy"]) {
    const auto r = ReadList(n["rpy"], key + ".rpy", 3);
    for (int i = 0; i < 3; ++i)
      internal::RequireFinite(key + ".rpy[" + std::to_string(i) + "]", r[i]);
    return Eigen::Quaterniond(RotationFromRpy(r[0], r[1], r[2]));
  }
  if (n["quaternion"]) {
    const auto q = ReadList(n["quaternion"], key + ".quaternion", 4);
    Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
    if (!quat.coeffs().allFinite() || !(quat.norm() > 1e-12))
      throw InputError(key + ".quaternion = " + YAML::Dump(n["quaternion"]) +
                       ": must be a finite non-zero [w, x, y, z]");
    return quat.normalized();
  }
  const YAML::Node m = n["matrix"];
  if (!m.IsSequence() || m.size() != 3)
    throw InputError(key + ".matrix: expected 3 rows of 3 numbers");
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i) {
    const auto row = ReadList(m[i], key + ".matrix[" + std::to_string(i) + "]", 3);
    for (int j = 0; j < 3; ++j) R(i, j) = row[static_cast<size_t>(j)];
  }
  try {
    return OrientationProfile::Constant(R).quaternion(0.0);
  } catch (const InputError& e) {
    throw InputError(key + ".matrix: " + e.what());
  }
}

}  // namespace

Eigen::Matrix3d RotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

OrientationProfile OrientationProfile::Constant(const Eigen::Matrix3d& rotation) {
  if (!rotation.allFinite()) throw InputError("rotation: must have finite entries");
  const double ortho = (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm();
  const double det = rotation.determinant();
  if (ortho > 1e-6 || std::abs(det - 1.0) > 1e-6)
    throw InputError("rotation: not a rotation matrix (|R'R - I| = " + Num(ortho) +
                     ", det = " + Num(det) + ")");
  OrientationProfile p;
  p.keys_.push_back({0.0, Eigen::Quaterniond(rotation).normalized()});
  return p;
}

OrientationProfile OrientationProfile::Slerp(std::vector<OrientationKeyframe> keyframes) {
  if (keyframes.empty()) throw InputError("keyframes: need at least one keyframe");
  for (size_t i = 0; i < keyframes.size(); ++i) {
    const std::string key = "keyframes[" + std::to_string(i) + "]";
    internal::RequireFinite(key + ".s", keyframes[i].s);
    if (i > 0 && !(keyframes[i].s > keyframes[i - 1].s))
      internal::Fail(key + ".s", Num(keyframes[i].s),
                     "must be greater than keyframes[" + std::to_string(i - 1) +
                         "].s = " + Num(keyframes[i - 1].s));
    Eigen::Quaterniond& q = keyframes[i].rotation;
    if (!q.coeffs().allFinite() || !(q.norm() > 1e-12))
      throw InputError(key + ".rotation: must be a finite non-zero quaternion");
    q.normalize();
    // Same hemisphere as the previous key, so slerp takes the short way round.
    if (i > 0 && q.dot(keyframes[i - 1].rotation) < 0.0) q.coeffs() *= -1.0;
  }
  OrientationProfile p;
  p.keys_ = std::move(keyframes);
  return p;
}

Eigen::Quaterniond OrientationProfile::quaternion(double s) const {
  if (keys_.size() == 1 || s <= keys_.front().s) return keys_.front().rotation;
  if (s >= keys_.back().s) return keys_.back().rotation;
  auto it = std::upper_bound(keys_.begin(), keys_.end(), s,
                             [](double x, const OrientationKeyframe& k) { return x < k.s; });
  const OrientationKeyframe& b = *it;
  const OrientationKeyframe& a = *std::prev(it);
  return a.rotation.slerp((s - a.s) / (b.s - a.s), b.rotation);
}

Eigen::Vector3d OrientationProfile::angular_rate(double s) const {
  if (keys_.size() == 1 || s < keys_.front().s || s >= keys_.back().s)
    return Eigen::Vector3d::Zero();
  auto it = std::upper_bound(keys_.begin(), keys_.end(), s,
                             [](double x, const OrientationKeyframe& k) { return x < k.s; });
  const OrientationKeyframe& b = *it;
  const OrientationKeyframe& a = *std::prev(it);
  // slerp: R(s) = exp(t·θ·axis) R_a in world frame, so ω = θ·axis / Δs, constant per segment.
  const Eigen::AngleAxisd rel(b.rotation * a.rotation.conjugate());
  return rel.axis() * rel.angle() / (b.s - a.s);
}

std::optional<OrientationProfile> MakeOrientationProfile(const OrientationConfig& config,
                                                         const Eigen::Matrix3d& default_rotation,
                                                         double path_length) {
  try {
    if (config.type == "none") return std::nullopt;
    if (config.type == "constant")
      return OrientationProfile::Constant(config.rotation.value_or(default_rotation));
    if (config.type == "slerp") {
      for (size_t i = 0; i < config.keyframes.size(); ++i) {
        const double s = config.keyframes[i].s;
        if (s < -1e-9 || s > path_length * (1.0 + 1e-12) + 1e-9)
          internal::Fail("keyframes[" + std::to_string(i) + "].s", Num(s),
                         "outside the path [0, " + Num(path_length) + "] mm");
      }
      return OrientationProfile::Slerp(config.keyframes);
    }
  } catch (const InputError& e) {
    throw InputError(std::string("orientation.") + e.what());
  }
  throw InputError("orientation.type = '" + config.type +
                   "': unknown orientation type (expected constant, slerp or none)");
}

OrientationConfig ParseOrientationConfig(const std::string& yaml_text) {
  const YAML::Node node = internal::Load(yaml_text, "orientation");
  OrientationConfig c;
  if (node["type"]) c.type = node["type"].IsScalar() ? node["type"].Scalar() : "";
  if (c.type == "constant") {
    CheckKeys(node, {"type", "rotation"}, "orientation.", " for type 'constant'");
    if (node["rotation"])
      c.rotation = ReadRotation(node["rotation"], "orientation.rotation").toRotationMatrix();
  } else if (c.type == "slerp") {
    CheckKeys(node, {"type", "keyframes"}, "orientation.", " for type 'slerp'");
    const YAML::Node k = node["keyframes"];
    if (!k || !k.IsSequence() || k.size() == 0)
      throw InputError("orientation.keyframes: required for type 'slerp' (a list of {s, rpy})");
    for (size_t i = 0; i < k.size(); ++i) {
      const std::string key = "orientation.keyframes[" + std::to_string(i) + "]";
      if (!k[i].IsMap() || !k[i]["s"]) throw InputError(key + ".s: required (arc length, mm)");
      OrientationKeyframe f;
      f.s = ReadDouble(k[i]["s"], key + ".s");
      f.rotation = ReadRotation(k[i], key, {"s"});
      c.keyframes.push_back(f);
    }
  } else if (c.type == "none") {
    CheckKeys(node, {"type"}, "orientation.", " for type 'none'");
  } else {
    throw InputError("orientation.type = '" + c.type +
                     "': unknown orientation type (expected constant, slerp or none)");
  }
  return c;
}

}  // namespace sotp::recipes
