#pragma once
/// @file checks.h
/// Input checks shared by the path and servo sources: each throws sotp::InputError whose message
/// names the field and the offending value.

#include <cmath>
#include <sstream>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sotp/core/errors.h"

namespace sotp::recipes::internal {

/// "12.5" with up to 10 significant digits.
inline std::string Num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

/// "(x, y, z)".
inline std::string Vec(const Eigen::Vector3d& v) {
  return "(" + Num(v.x()) + ", " + Num(v.y()) + ", " + Num(v.z()) + ")";
}

[[noreturn]] inline void Fail(const std::string& field, const std::string& value,
                              const std::string& why) {
  throw InputError(field + " = " + value + ": " + why);
}

inline void RequireFinite(const std::string& field, double v) {
  if (!std::isfinite(v)) Fail(field, Num(v), "must be a finite number");
}

inline void RequireFinite(const std::string& field, const Eigen::Vector3d& v) {
  if (!v.allFinite()) Fail(field, Vec(v), "must have finite coordinates");
}

/// Coordinates beyond this (10 km) are no robot's workspace, and their differences and norms
/// lose every digit of the path's geometry (or overflow, at 1e308).
constexpr double kMaxCoordinateMm = 1e7;

/// A path point: finite, within +-kMaxCoordinateMm.
inline void RequirePoint(const std::string& field, const Eigen::Vector3d& v) {
  RequireFinite(field, v);
  if (v.cwiseAbs().maxCoeff() > kMaxCoordinateMm) {
    Fail(field, Vec(v), "has a coordinate beyond +-" + Num(kMaxCoordinateMm) + " mm");
  }
}

inline void RequirePositive(const std::string& field, double v) {
  RequireFinite(field, v);
  if (!(v > 0.0)) Fail(field, Num(v), "must be > 0");
}

/// Unit vector along `v`; throws if v is zero or not finite.
inline Eigen::Vector3d RequireDirection(const std::string& field, const Eigen::Vector3d& v) {
  RequireFinite(field, v);
  const double n = v.norm();
  if (!(n > 1e-12)) Fail(field, Vec(v), "must be a non-zero vector");
  return v / n;
}

/// In-plane reference axes (u, v) for a plane with unit normal n: u is world x projected onto the
/// plane (world y if n is nearly parallel to x), v = n × u.
inline void PlaneAxes(const Eigen::Vector3d& n, Eigen::Vector3d* u, Eigen::Vector3d* v) {
  Eigen::Vector3d ref = Eigen::Vector3d::UnitX();
  if (std::abs(n.dot(ref)) > 0.9) ref = Eigen::Vector3d::UnitY();
  *u = (ref - ref.dot(n) * n).normalized();
  *v = n.cross(*u);
}

}  // namespace sotp::recipes::internal
