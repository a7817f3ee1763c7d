/// @file blended_polyline.cc
/// Polyline with circular corner blends: each corner between directions d_in and d_out (turning
/// angle φ) is replaced by the arc of radius r tangent to both legs, whose tangent points lie
/// t = r·tan(φ/2) before and after the corner. The result is a chain of exactly arc-length
/// parametrized line and arc pieces, hence C¹ with |dℛ/ds| = 1.

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "internal/checks.h"
#include "sotp/recipes/path.h"

namespace sotp::recipes {
namespace {

using internal::Num;
using internal::Vec;

/// One piece: a line (radius 0) from `a` along `u`, or an arc around `center` starting at
/// center + r·(−w) and heading along `u` (w points from the arc toward its center).
struct Piece {
  double s0 = 0.0, len = 0.0;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), u = Eigen::Vector3d::Zero();
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), center = Eigen::Vector3d::Zero();
  double r = 0.0;
};

class BlendedPolylinePath final : public Path {
 public:
  BlendedPolylinePath(std::vector<Piece> pieces, double total, size_t n_points, double r)
      : Path(total, false), pieces_(std::move(pieces)), n_points_(n_points), r_(r) {}
  std::string Describe() const override {
    return "polyline(" + std::to_string(n_points_) + " waypoints, blend_radius=" + Num(r_) +
           ", length=" + Num(length()) + ")";
  }

 protected:
  PathPoint DoEvaluate(double s) const override {
    auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s,
                               [](double x, const Piece& p) { return x < p.s0; });
    const Piece& p = *(it == pieces_.begin() ? it : std::prev(it));
    const double ds = std::min(s - p.s0, p.len);
    if (p.r == 0.0) return {p.a + ds * p.u, p.u, Eigen::Vector3d::Zero()};
    const double al = ds / p.r;
    const double c = std::cos(al), sn = std::sin(al);
    // Position center + r(−cos α w + sin α u); derivative (sin α w + cos α u).
    PathPoint q;
    q.position = p.center + p.r * (-c * p.w + sn * p.u);
    q.d_position = sn * p.w + c * p.u;
    q.dd_position = (c * p.w - sn * p.u) / p.r;
    return q;
  }

 private:
  std::vector<Piece> pieces_;
  size_t n_points_;
  double r_;
};

}  // namespace

std::unique_ptr<Path> MakeBlendedPolylinePath(const std::vector<Eigen::Vector3d>& waypoints,
                                              double blend_radius) {
  const size_t n = waypoints.size();
  if (n < 2) internal::Fail("waypoints", std::to_string(n) + " points", "need at least 2");
  for (size_t i = 0; i < n; ++i)
    internal::RequirePoint("waypoints[" + std::to_string(i) + "]", waypoints[i]);
  internal::RequirePositive("blend_radius", blend_radius);

  std::vector<Eigen::Vector3d> dir(n - 1);
  std::vector<double> seg(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) {
    seg[i] = (waypoints[i + 1] - waypoints[i]).norm();
    if (!(seg[i] > 1e-9))
      internal::Fail("waypoints[" + std::to_string(i + 1) + "]", Vec(waypoints[i + 1]),
                     "repeats waypoints[" + std::to_string(i) + "]");
    dir[i] = (waypoints[i + 1] - waypoints[i]) / seg[i];
  }
  // Turning angle and tangent distance at each interior corner (index = waypoint).
  std::vector<double> phi(n, 0.0), trim(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    const double c = std::clamp(dir[i - 1].dot(dir[i]), -1.0, 1.0);
    const double s = dir[i - 1].cross(dir[i]).norm();
    phi[i] = std::atan2(s, c);
    if (phi[i] < 1e-10) continue;  // collinear: no blend needed
    if (phi[i] > M_PI - 1e-6)
      internal::Fail("waypoints[" + std::to_string(i) + "]", Vec(waypoints[i]),
                     "the path reverses direction there (180 degree corner cannot be blended)");
    trim[i] = blend_radius * std::tan(0.5 * phi[i]);
  }
  for (size_t i = 0; i + 1 < n; ++i) {
    const double need = trim[i] + trim[i + 1];
    if (need > seg[i] * (1.0 + 1e-12)) {
      // Largest radius that fits this segment given the two corner angles.
      const double k =
          (i > 0 ? std::tan(0.5 * phi[i]) : 0.0) + (i + 2 < n ? std::tan(0.5 * phi[i + 1]) : 0.0);
      internal::Fail("blend_radius", Num(blend_radius),
                     "too big: the blends at both ends of segment " + std::to_string(i) +
                         " (waypoints[" + std::to_string(i) + "] -> waypoints[" +
                         std::to_string(i + 1) + "], length " + Num(seg[i]) + " mm) need " +
                         Num(need) + " mm; at most " + Num(seg[i] / k) + " fits");
    }
  }

  std::vector<Piece> pieces;
  double s = 0.0;
  for (size_t i = 0; i + 1 < n; ++i) {
    Piece line;
    line.s0 = s;
    line.a = waypoints[i] + trim[i] * dir[i];
    line.u = dir[i];
    line.len = std::max(0.0, seg[i] - trim[i] - trim[i + 1]);
    if (line.len > 0.0) {
      pieces.push_back(line);
      s += line.len;
    }
    const size_t k = i + 1;  // the corner at the end of this segment
    if (k + 1 < n && trim[k] > 0.0) {
      Piece arc;
      arc.s0 = s;
      arc.r = blend_radius;
      arc.u = dir[i];
      arc.w = (dir[k] - dir[k].dot(dir[i]) * dir[i]).normalized();
      const Eigen::Vector3d tangent_point = waypoints[k] - trim[k] * dir[i];
      arc.center = tangent_point + blend_radius * arc.w;
      arc.a = tangent_point;
      arc.len = blend_radius * phi[k];
      pieces.push_back(arc);
      s += arc.len;
    }
  }
  return std::make_unique<BlendedPolylinePath>(std::move(pieces), s, n, blend_radius);
}

}  // namespace sotp::recipes
