#pragma once
// Internal helpers for the built-in model tables.
#include <cmath>

#include "sotp/models/dh.h"

namespace sotp::models::internal {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

/// Solid-cylinder inertia about its centre: radius r (m), length L (m), axis 0/1/2 = x/y/z of the
/// link frame.
inline Inertia CylinderInertia(double mass, const Eigen::Vector3d& com, double r, double L,
                               int axis) {
  Inertia in;
  in.mass = mass;
  in.com = com;
  const double axial = 0.5 * mass * r * r;
  const double transverse = mass * (3.0 * r * r + L * L) / 12.0;
  in.rotational = Eigen::Vector3d::Constant(transverse).asDiagonal();
  in.rotational(axis, axis) = axial;
  return in;
}

inline Inertia DiagonalInertia(double mass, const Eigen::Vector3d& com, double ixx, double iyy,
                               double izz) {
  Inertia in;
  in.mass = mass;
  in.com = com;
  in.rotational = Eigen::Vector3d(ixx, iyy, izz).asDiagonal();
  return in;
}

inline DhLink Row(const char* name, double a, double alpha, double d, double theta) {
  DhLink row;
  row.name = name;
  row.link_name = std::string(name) + "_link";
  row.a = a;
  row.alpha = alpha;
  row.d = d;
  row.theta = theta;
  return row;
}

}  // namespace sotp::models::internal
