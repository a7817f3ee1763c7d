#pragma once
/// @file path.h
/// Cartesian tool paths ℛ(s) parametrized by arc length s in mm (paper §2, eq. 16 and eq. 65).
///
/// Every path is an immutable object with a length L and a position, first and second derivative
/// with respect to s at any s in [0, L]. Because s is the arc length, |dℛ/ds| = 1, the tangent is
/// dℛ/ds and the curvature is |d²ℛ/ds²|. The path-planning NLP evaluates ℛ at known s (one constant
/// per collocation point), so evaluation in double is all it needs.
///
/// Positions are in mm, first derivatives are dimensionless, second derivatives in 1/mm.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace sotp::recipes {

/// Position and its first two arc-length derivatives at one s.
struct PathPoint {
  Eigen::Vector3d position;     ///< ℛ(s), mm.
  Eigen::Vector3d d_position;   ///< dℛ/ds, unit vector (dimensionless).
  Eigen::Vector3d dd_position;  ///< d²ℛ/ds², 1/mm; its norm is the curvature.
};

/// A Cartesian path parametrized by arc length. Arguments outside [0, length()] are clamped to the
/// nearest end (for a closed path use WrapArcLength() first if you want to go round).
class Path {
 public:
  virtual ~Path() = default;

  /// Total arc length L, mm (> 0).
  double length() const { return length_; }
  /// True when ℛ(L) = ℛ(0) and the tangent is continuous there (full circle, closed spline).
  bool closed() const { return closed_; }
  /// Short human-readable description, e.g. "circle(center=(250,350,300), r=100)".
  virtual std::string Describe() const = 0;

  /// Position, first and second derivative at arc length s (mm), clamped to [0, L].
  PathPoint Evaluate(double s) const;
  /// ℛ(s), mm.
  Eigen::Vector3d position(double s) const { return Evaluate(s).position; }
  /// dℛ/ds (unit vector).
  Eigen::Vector3d d_position(double s) const { return Evaluate(s).d_position; }
  /// d²ℛ/ds², 1/mm.
  Eigen::Vector3d dd_position(double s) const { return Evaluate(s).dd_position; }
  /// Unit tangent; equals d_position(s).
  Eigen::Vector3d tangent(double s) const { return Evaluate(s).d_position; }
  /// Curvature κ(s) = |d²ℛ/ds²|, 1/mm.
  double curvature(double s) const { return Evaluate(s).dd_position.norm(); }

  /// For a closed path, s mapped into [0, L); for an open path, s clamped to [0, L].
  double WrapArcLength(double s) const;
  /// n ≥ 2 positions at uniformly spaced s from 0 to L inclusive (for plots and initial guesses).
  std::vector<Eigen::Vector3d> Sample(int n) const;

 protected:
  /// @param length  arc length in mm; must be finite and > 0 (checked by the subclasses).
  Path(double length, bool closed) : length_(length), closed_(closed) {}
  /// Evaluate at s already clamped to [0, L].
  virtual PathPoint DoEvaluate(double s) const = 0;

 private:
  double length_;
  bool closed_;
};

/// Straight segment from `start` to `end` (mm).
/// @throws sotp::InputError if a coordinate is not finite or start == end.
std::unique_ptr<Path> MakeLinePath(const Eigen::Vector3d& start, const Eigen::Vector3d& end);

/// Circular arc of radius `radius` (mm) around `center` (mm) in the plane with unit normal
/// `normal`, starting at angle `start_angle` (rad) and sweeping `sweep` (rad; positive is
/// counter-clockwise about `normal`, |sweep| ≤ 2π). The in-plane reference axes are u = the
/// projection of world x onto the plane (world y if normal ∥ x) and v = normal × u, so for normal =
/// z the start point is center + radius·(cos a, sin a, 0). A sweep of ±2π gives a closed path.
/// @throws sotp::InputError for radius ≤ 0, a zero normal, sweep = 0 or |sweep| > 2π, non-finite
/// input.
std::unique_ptr<Path> MakeArcPath(const Eigen::Vector3d& center, double radius,
                                  const Eigen::Vector3d& normal, double start_angle, double sweep);

/// Circular arc through the given start point: the radius is |start − center|, the start point must
/// lie in the plane through `center` with normal `normal` (to 1e-6 of the radius).
/// @throws sotp::InputError as MakeArcPath, or if `start` is off the plane or equals `center`.
std::unique_ptr<Path> MakeArcPathFromStart(const Eigen::Vector3d& center,
                                           const Eigen::Vector3d& normal,
                                           const Eigen::Vector3d& start, double sweep);

/// The paper's eq. 65 circle: center (250, 350, 300) mm, radius 100 mm, plane z = 300,
/// counter-clockwise from (350, 350, 300); ℛ(s) = (250 + 100 cos(s/100), 350 + 100 sin(s/100),
/// 300), s ∈ [0, 200π].
std::unique_ptr<Path> MakePaperCirclePath();

/// Circular helix around the axis through `center` along `axis` (unit after normalization):
/// ℛ(θ) = center + r(cos(a+θ) u + sin(a+θ) v) + (pitch/2π) θ axis, θ ∈ [0, 2π·turns], with u, v as
/// in MakeArcPath. `pitch` is the rise per turn in mm (may be negative or zero); curvature is
/// r/(r² + c²) with c = pitch/2π.
/// @throws sotp::InputError for radius ≤ 0, turns ≤ 0, a zero axis or non-finite input.
std::unique_ptr<Path> MakeHelixPath(const Eigen::Vector3d& center, double radius, double pitch,
                                    double turns,
                                    const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ(),
                                    double start_angle = 0.0);

/// Polyline through `waypoints` (mm) with every corner replaced by a tangent circular arc of radius
/// `blend_radius` (mm): a chain of line–arc–line segments, exactly arc-length parametrized and C¹
/// (curvature jumps from 0 to 1/blend_radius at the tangent points). Collinear interior waypoints
/// need no blend. The path passes through the first and last waypoint but not the blended corners.
/// @throws sotp::InputError for fewer than 2 waypoints, repeated consecutive waypoints, a reversal
///         (180° corner), blend_radius ≤ 0, or blends that do not fit on a segment (the message
///         names the segment and the largest radius that fits).
std::unique_ptr<Path> MakeBlendedPolylinePath(const std::vector<Eigen::Vector3d>& waypoints,
                                              double blend_radius);

/// C² cubic spline through `waypoints` (mm) in chord-length parameter, re-parametrized by arc
/// length (Gauss–Legendre arc-length table plus Newton inversion, |dℛ/ds| = 1 to ~1e-12). When
/// the first and last waypoint coincide the spline is periodic and the path closed; otherwise
/// natural end conditions are used.
/// @throws sotp::InputError for fewer than 2 distinct points, repeated consecutive points,
///         non-finite coordinates, or a spline whose speed vanishes somewhere.
std::unique_ptr<Path> MakeSplinePath(const std::vector<Eigen::Vector3d>& waypoints);

/// Reads waypoints from a CSV file: one point per row as x,y,z in mm (comma, semicolon or blank
/// separated); a first row that is not numeric is taken as a header; blank lines and lines starting
/// with '#' are skipped; extra columns are an error.
/// @throws sotp::InputError naming the file and line for an unreadable file or a malformed row.
std::vector<Eigen::Vector3d> ReadWaypointsCsv(const std::string& filename);

}  // namespace sotp::recipes
