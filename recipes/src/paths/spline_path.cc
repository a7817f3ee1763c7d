/// @file spline_path.cc
/// Arc-length parametrized C² cubic spline through waypoints.
///
/// The spline S(u) interpolates the points at chord-length parameters u_i (natural end conditions,
/// or periodic when the first and last point coincide). Its arc length σ(u) = ∫|S'| du is
/// tabulated by 8-point Gauss–Legendre quadrature on 8 sub-intervals per spline piece; ℛ(s) =
/// S(u(s)) with u(s) found by a bracketed Newton iteration on σ(u) = s. Then
/// dℛ/ds = S'/|S'| and d²ℛ/ds² = (S'' − (T·S'')T)/|S'|², so |dℛ/ds| = 1 to rounding and the
/// parametrization is exact to the quadrature accuracy (~1e-13 mm for smooth data).

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include "internal/checks.h"
#include "sotp/core/quadrature.h"
#include "sotp/recipes/path.h"

namespace sotp::recipes {
namespace {

using internal::Num;

constexpr int kSub = 8;  // arc-length sub-intervals per spline piece

class SplinePath final : public Path {
 public:
  /// Coefficients of piece i in t = u − u_i: a + b t + c t² + d t³.
  struct Piece {
    double u0, h;
    Eigen::Vector3d a, b, c, d;
  };

  SplinePath(std::vector<Piece> pieces, std::vector<double> sub_u, std::vector<double> sub_s,
             bool closed, size_t n_points)
      : Path(sub_s.back(), closed), pieces_(std::move(pieces)), sub_u_(std::move(sub_u)),
        sub_s_(std::move(sub_s)), n_points_(n_points) {}

  std::string Describe() const override {
    return std::string(closed() ? "closed " : "") + "spline(" + std::to_string(n_points_) +
           " waypoints, length=" + Num(length()) + ")";
  }

  static Eigen::Vector3d Speed(const Piece& p, double t) {
    return p.b + t * (2.0 * p.c + 3.0 * t * p.d);
  }
  /// ∫ |S'| over [u_lo, u_hi] inside one piece.
  static double ArcLength(const Piece& p, double u_lo, double u_hi) {
    const double half = 0.5 * (u_hi - u_lo), mid = 0.5 * (u_hi + u_lo) - p.u0;
    double sum = 0.0;
    for (int k = 0; k < GaussLegendre8::kPoints; ++k) {
      sum += GaussLegendre8::kWeights[k] * Speed(p, mid + half * GaussLegendre8::kNodes[k]).norm();
    }
    return half * sum;
  }

 protected:
  PathPoint DoEvaluate(double s) const override {
    // Sub-interval j with sub_s_[j] <= s < sub_s_[j+1].
    size_t j =
        static_cast<size_t>(std::upper_bound(sub_s_.begin(), sub_s_.end(), s) - sub_s_.begin());
    j = std::min(std::max<size_t>(j, 1), sub_s_.size() - 1) - 1;
    const Piece& p = pieces_[j / kSub];
    const double ua = sub_u_[j], ub = sub_u_[j + 1];
    const double target = s - sub_s_[j];
    const double span = sub_s_[j + 1] - sub_s_[j];
    double lo = ua, hi = ub;
    double u = ua + (ub - ua) * (span > 0.0 ? target / span : 0.0);
    for (int it = 0; it < 50; ++it) {
      const double f = ArcLength(p, ua, u) - target;
      if (f > 0.0) hi = u;
      else lo = u;
      double un = u - f / Speed(p, u - p.u0).norm();
      // Once close, one more Newton step is exact to rounding (quadratic convergence).
      if (std::abs(f) <= 1e-9 * (1.0 + span)) {
        if (un > ua && un < ub) u = un;
        break;
      }
      if (!(un > lo && un < hi)) un = 0.5 * (lo + hi);  // Newton left the bracket: bisect
      if (un == u) break;
      u = un;
    }
    const double t = u - p.u0;
    const Eigen::Vector3d d1 = Speed(p, t);
    const Eigen::Vector3d d2 = 2.0 * p.c + 6.0 * t * p.d;
    const double sp = d1.norm();
    const Eigen::Vector3d tan = d1 / sp;
    PathPoint q;
    q.position = p.a + t * (p.b + t * (p.c + t * p.d));
    q.d_position = tan;
    q.dd_position = (d2 - tan.dot(d2) * tan) / (sp * sp);
    return q;
  }

 private:
  std::vector<Piece> pieces_;
  std::vector<double> sub_u_, sub_s_;  // sub-interval boundaries in u and their arc lengths
  size_t n_points_;
};

}  // namespace

std::unique_ptr<Path> MakeSplinePath(const std::vector<Eigen::Vector3d>& waypoints) {
  const size_t n = waypoints.size();
  if (n < 2) internal::Fail("waypoints", std::to_string(n) + " points", "need at least 2");
  double scale = 1.0;
  for (size_t i = 0; i < n; ++i) {
    internal::RequirePoint("waypoints[" + std::to_string(i) + "]", waypoints[i]);
    scale = std::max(scale, waypoints[i].cwiseAbs().maxCoeff());
  }
  const bool closed = n >= 3 && (waypoints.back() - waypoints.front()).norm() <= 1e-9 * scale;
  // Points of the spline: for a closed curve drop the duplicated last point.
  const std::vector<Eigen::Vector3d> P(waypoints.begin(), waypoints.end() - (closed ? 1 : 0));
  if (closed && P.size() < 3)
    internal::Fail("waypoints", std::to_string(n) + " points",
                   "a closed spline needs at least 3 distinct points");
  const size_t m = closed ? P.size() : P.size() - 1;  // number of pieces
  auto pt = [&](size_t i) -> const Eigen::Vector3d& { return P[i % P.size()]; };
  std::vector<double> h(m);
  for (size_t i = 0; i < m; ++i) {
    h[i] = (pt(i + 1) - P[i]).norm();
    if (!(h[i] > 1e-9 * scale))
      internal::Fail("waypoints[" + std::to_string(i + 1) + "]", internal::Vec(pt(i + 1)),
                     "repeats waypoints[" + std::to_string(i) + "]");
  }

  // Second derivatives M at the knots: natural (M_0 = M_m = 0) or periodic (M_m ≡ M_0).
  const size_t nu = closed ? m : m + 1;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(nu), 3);
  if (m >= 2 || closed) {
    std::vector<Eigen::Triplet<double>> trip;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(nu), 3);
    for (size_t i = 0; i < nu; ++i) {
      const auto I = static_cast<Eigen::Index>(i);
      if (!closed && (i == 0 || i == m)) {
        trip.emplace_back(I, I, 1.0);
        continue;
      }
      const size_t ip = (i + m - 1) % m, in = (i + 1) % nu;  // previous piece, next unknown
      const double h0 = h[closed ? ip : i - 1], h1 = h[i];
      const Eigen::Vector3d prev = closed ? pt(ip) : P[i - 1];
      trip.emplace_back(I, static_cast<Eigen::Index>(closed ? ip : i - 1), h0);
      trip.emplace_back(I, I, 2.0 * (h0 + h1));
      trip.emplace_back(I, static_cast<Eigen::Index>(in), h1);
      rhs.row(I) = (6.0 * ((pt(i + 1) - P[i]) / h1 - (P[i] - prev) / h0)).transpose();
    }
    Eigen::SparseMatrix<double> A(static_cast<Eigen::Index>(nu), static_cast<Eigen::Index>(nu));
    A.setFromTriplets(trip.begin(), trip.end());  // duplicates (m = 2 periodic) are summed
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
    if (lu.info() != Eigen::Success)
      internal::Fail("waypoints", std::to_string(n) + " points", "spline system is singular");
    M = lu.solve(rhs);
  }
  auto Mrow = [&](size_t i) -> Eigen::Vector3d {
    return M.row(static_cast<Eigen::Index>(i % nu)).transpose();
  };

  std::vector<SplinePath::Piece> pieces(m);
  double u0 = 0.0;
  for (size_t i = 0; i < m; ++i) {
    auto& p = pieces[i];
    p.u0 = u0;
    p.h = h[i];
    p.a = P[i];
    p.c = 0.5 * Mrow(i);
    p.d = (Mrow(i + 1) - Mrow(i)) / (6.0 * h[i]);
    p.b = (pt(i + 1) - P[i]) / h[i] - h[i] * (2.0 * Mrow(i) + Mrow(i + 1)) / 6.0;
    u0 += h[i];
  }

  std::vector<double> sub_u{0.0}, sub_s{0.0};
  for (size_t i = 0; i < m; ++i) {
    const auto& p = pieces[i];
    for (int k = 0; k < kSub; ++k) {
      const double ua = p.u0 + p.h * k / kSub, ub = p.u0 + p.h * (k + 1) / kSub;
      double min_speed = SplinePath::Speed(p, ub - p.u0).norm();
      for (int g = 0; g < GaussLegendre8::kPoints; ++g) {
        const double u = 0.5 * (ua + ub) - p.u0 + 0.5 * (ub - ua) * GaussLegendre8::kNodes[g];
        min_speed = std::min(min_speed, SplinePath::Speed(p, u).norm());
      }
      if (!(min_speed > 1e-6))
        internal::Fail("waypoints[" + std::to_string(i) + "]", internal::Vec(P[i]),
                       "the spline through the points has a cusp after this point");
      sub_u.push_back(ub);
      sub_s.push_back(sub_s.back() + SplinePath::ArcLength(p, ua, ub));
    }
  }
  return std::make_unique<SplinePath>(std::move(pieces), std::move(sub_u), std::move(sub_s), closed,
                                      n);
}

}  // namespace sotp::recipes
