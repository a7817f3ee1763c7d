/// @file primitive_paths.cc
/// The Path base class (clamping, wrapping, sampling) and the closed-form paths: straight line,
/// circular arc (and the paper's eq. 65 circle) and helix. All are exactly arc-length parametrized,
/// so no re-parametrization is needed.

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "internal/checks.h"
#include "sotp/recipes/path.h"

namespace sotp::recipes {

PathPoint Path::Evaluate(double s) const {
  // NaN must not propagate silently into an NLP: treat it as a caller's mistake.
  if (std::isnan(s)) internal::Fail("s", "nan", "arc length must be a number");
  return DoEvaluate(std::clamp(s, 0.0, length_));
}

double Path::WrapArcLength(double s) const {
  if (!closed_) return std::clamp(s, 0.0, length_);
  double w = std::fmod(s, length_);
  if (w < 0.0) w += length_;
  // fmod of a value a hair below a multiple of L can round up to L itself.
  return w >= length_ ? 0.0 : w;
}

std::vector<Eigen::Vector3d> Path::Sample(int n) const {
  if (n < 2) internal::Fail("n", std::to_string(n), "need at least 2 samples");
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) out.push_back(position(length_ * i / (n - 1)));
  return out;
}

namespace {

using internal::Num;
using internal::Vec;

constexpr double kTwoPi = 2.0 * M_PI;

class LinePath final : public Path {
 public:
  LinePath(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
      : Path((b - a).norm(), false), a_(a), dir_((b - a) / (b - a).norm()) {}
  std::string Describe() const override {
    return "line(" + Vec(a_) + " -> " + Vec(a_ + dir_ * length()) + ")";
  }

 protected:
  PathPoint DoEvaluate(double s) const override {
    return {a_ + s * dir_, dir_, Eigen::Vector3d::Zero()};
  }

 private:
  Eigen::Vector3d a_, dir_;
};

/// Helix with rise c per radian; c = 0 is a circular arc. θ = a + σ s/ℓ, ℓ = sqrt(r² + c²).
class HelixLikePath final : public Path {
 public:
  HelixLikePath(const Eigen::Vector3d& center, double r, double c, const Eigen::Vector3d& n,
                double start_angle, double sweep, std::string name)
      : Path(std::abs(sweep) * std::sqrt(r * r + c * c),
             c == 0.0 && std::abs(std::abs(sweep) - kTwoPi) < 1e-12),
        center_(center), n_(n), r_(r), c_(c), a_(start_angle), sigma_(sweep > 0 ? 1.0 : -1.0),
        ell_(std::sqrt(r * r + c * c)), name_(std::move(name)) {
    internal::PlaneAxes(n_, &u_, &v_);
  }
  std::string Describe() const override {
    std::string d = name_ + "(center=" + Vec(center_) + ", r=" + Num(r_);
    if (c_ != 0.0) d += ", pitch=" + Num(c_ * kTwoPi);
    return d + ", length=" + Num(length()) + ")";
  }

 protected:
  PathPoint DoEvaluate(double s) const override {
    // σ multiplies the angle only: a clockwise helix still rises along +n with s.
    const double t = s / ell_;
    const double th = a_ + sigma_ * t;
    const double ct = std::cos(th), st = std::sin(th);
    const Eigen::Vector3d radial = ct * u_ + st * v_;
    const Eigen::Vector3d across = -st * u_ + ct * v_;
    PathPoint p;
    p.position = center_ + r_ * radial + c_ * t * n_;
    p.d_position = (sigma_ * r_ * across + c_ * n_) / ell_;
    p.dd_position = -(r_ / (ell_ * ell_)) * radial;
    return p;
  }

 private:
  Eigen::Vector3d center_, n_, u_, v_;
  double r_, c_, a_, sigma_, ell_;
  std::string name_;
};

void CheckSweep(double sweep) {
  internal::RequireFinite("sweep", sweep);
  if (sweep == 0.0) internal::Fail("sweep", Num(sweep), "must be non-zero");
  if (std::abs(sweep) > kTwoPi * (1.0 + 1e-12))
    internal::Fail("sweep", Num(sweep), "|sweep| must be <= 2*pi (use a helix for more turns)");
}

}  // namespace

std::unique_ptr<Path> MakeLinePath(const Eigen::Vector3d& start, const Eigen::Vector3d& end) {
  internal::RequireFinite("start", start);
  internal::RequireFinite("end", end);
  if (!((end - start).norm() > 1e-9))
    internal::Fail("end", Vec(end), "must differ from start " + Vec(start));
  return std::make_unique<LinePath>(start, end);
}

std::unique_ptr<Path> MakeArcPath(const Eigen::Vector3d& center, double radius,
                                  const Eigen::Vector3d& normal, double start_angle, double sweep) {
  internal::RequireFinite("center", center);
  internal::RequirePositive("radius", radius);
  const Eigen::Vector3d n = internal::RequireDirection("normal", normal);
  internal::RequireFinite("start_angle", start_angle);
  CheckSweep(sweep);
  const bool full = std::abs(std::abs(sweep) - kTwoPi) < 1e-12;
  return std::make_unique<HelixLikePath>(center, radius, 0.0, n, start_angle,
                                         full ? std::copysign(kTwoPi, sweep) : sweep,
                                         full ? "circle" : "arc");
}

std::unique_ptr<Path> MakeArcPathFromStart(const Eigen::Vector3d& center,
                                           const Eigen::Vector3d& normal,
                                           const Eigen::Vector3d& start, double sweep) {
  internal::RequireFinite("center", center);
  internal::RequireFinite("start", start);
  const Eigen::Vector3d n = internal::RequireDirection("normal", normal);
  const Eigen::Vector3d d = start - center;
  const double off_plane = d.dot(n);
  const Eigen::Vector3d in_plane = d - off_plane * n;
  const double r = in_plane.norm();
  if (!(r > 1e-9)) internal::Fail("start", Vec(start), "must differ from center " + Vec(center));
  if (std::abs(off_plane) > 1e-6 * r)
    internal::Fail("start", Vec(start),
                   "is " + Num(off_plane) + " mm off the circle's plane through center " +
                       Vec(center) + " with normal " + Vec(n));
  Eigen::Vector3d u, v;
  internal::PlaneAxes(n, &u, &v);
  const double a = std::atan2(in_plane.dot(v), in_plane.dot(u));
  return MakeArcPath(center, r, n, a, sweep);
}

std::unique_ptr<Path> MakePaperCirclePath() {
  return MakeArcPath(Eigen::Vector3d(250.0, 350.0, 300.0), 100.0, Eigen::Vector3d::UnitZ(), 0.0,
                     kTwoPi);
}

std::unique_ptr<Path> MakeHelixPath(const Eigen::Vector3d& center, double radius, double pitch,
                                    double turns, const Eigen::Vector3d& axis, double start_angle) {
  internal::RequireFinite("center", center);
  internal::RequirePositive("radius", radius);
  internal::RequireFinite("pitch", pitch);
  internal::RequirePositive("turns", turns);
  internal::RequireFinite("start_angle", start_angle);
  const Eigen::Vector3d n = internal::RequireDirection("axis", axis);
  return std::make_unique<HelixLikePath>(center, radius, pitch / kTwoPi, n, start_angle,
                                         kTwoPi * turns, "helix");
}

}  // namespace sotp::recipes
