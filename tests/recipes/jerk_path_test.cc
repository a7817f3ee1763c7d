// The pieces of the convex TP's jerk limit (issue 13) on their own: the C2 joint path through
// the PP path's key nodes and midpoints (tp_common.h, C2JointPath) and the jerk-limited start
// shape of a segment at rest (convex_segment.h), each against an independent reference.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "convex_segment.h"
#include "tp_common.h"

namespace sotp::recipes::internal {
namespace {

// Cubic Hermite pieces of q(s) (one joint) on [0, 40] mm, as the PP hands them over: exact
// values and slopes at the nodes, C1 only.
template <typename F, typename DF>
std::vector<PpCubic> HermiteOf(F f, DF df, int pieces) {
  std::vector<PpCubic> out;
  const double L = 40.0, h = L / pieces;
  for (int k = 0; k < pieces; ++k) {
    const double a = k * h, b = a + h;
    PpCubic c;
    c.s0 = a;
    c.s1 = b;
    c.c.resize(1, 4);
    const double y0 = f(a), y1 = f(b), d0 = df(a), d1 = df(b);
    c.c(0, 0) = y0;
    c.c(0, 1) = d0;
    c.c(0, 2) = (3 * (y1 - y0) / h - 2 * d0 - d1) / h;
    c.c(0, 3) = (d0 + d1 - 2 * (y1 - y0) / h) / (h * h);
    out.push_back(c);
  }
  return out;
}

std::vector<PpCubic> HermiteOfSine(int pieces) {
  return HermiteOf([](double s) { return std::sin(s / 10); },
                   [](double s) { return std::cos(s / 10) / 10; }, pieces);
}

TEST(JerkPath, C2SplineInterpolatesTheNodesAndMidpointsAndIsC2) {
  const std::vector<PpCubic> pp = HermiteOfSine(8);
  std::vector<double> knots;
  const std::vector<PpCubic> sp = C2JointPath(pp, &knots);
  ASSERT_EQ(sp.size(), 16u);
  ASSERT_EQ(knots.size(), 17u);
  double q[1], dq[1], ddq[1], q2[1], dq2[1], ddq2[1];
  for (size_t k = 0; k < sp.size(); ++k) {
    // Interpolates the PP path at both ends of every piece (key nodes and midpoints).
    for (double x : {sp[k].s0, sp[k].s1}) {
      EvalCubic(sp[k], x, q, dq, ddq);
      const PpCubic& host = pp[std::min<size_t>(k / 2, pp.size() - 1)];
      EvalCubic(host, x, q2, dq2, ddq2);
      EXPECT_NEAR(q[0], q2[0], 1e-12) << "s = " << x;
    }
    // C2 at the inner knots: value, slope and curvature continuous.
    if (k + 1 < sp.size()) {
      EvalCubic(sp[k], sp[k].s1, q, dq, ddq);
      EvalCubic(sp[k + 1], sp[k + 1].s0, q2, dq2, ddq2);
      EXPECT_NEAR(q[0], q2[0], 1e-12);
      EXPECT_NEAR(dq[0], dq2[0], 1e-12);
      EXPECT_NEAR(ddq[0], ddq2[0], 1e-10);
    }
  }
  // Clamped with the PP slopes at both ends.
  EvalCubic(sp.front(), 0.0, q, dq, ddq);
  EXPECT_NEAR(dq[0], 0.1, 1e-12);
  EvalCubic(sp.back(), 40.0, q, dq, ddq);
  EXPECT_NEAR(dq[0], std::cos(4.0) / 10, 1e-12);
  // The PP's own error bound, h^4 / 384 max|q''''| (h = 5 mm, |q''''| <= 1e-4): the spline
  // stays within it of the function too, and much closer to the PP path.
  const double bound = std::pow(5.0, 4) / 384 * 1e-4;
  double to_f = 0, to_pp = 0;
  for (size_t k = 0; k < sp.size(); ++k) {
    for (int m = 0; m <= 10; ++m) {
      const double x = sp[k].s0 + (sp[k].s1 - sp[k].s0) * m / 10;
      EvalCubic(sp[k], x, q, dq, ddq);
      EvalCubic(pp[k / 2], x, q2, dq2, ddq2);
      to_f = std::max(to_f, std::abs(q[0] - std::sin(x / 10)));
      to_pp = std::max(to_pp, std::abs(q[0] - q2[0]));
    }
  }
  std::cout << "spline vs sin " << to_f << ", vs the PP cubics " << to_pp << ", PP bound " << bound
            << "\n";
  EXPECT_LT(to_f, bound);
  EXPECT_LT(to_pp, 0.2 * bound);
}

// FitC2JointPath on a path whose curvature jumps at s = 20 mm (q = (s - 20)^2 / 200 beyond it,
// 0 before: C1, as a blend between a line and an arc): the spline through nodes and midpoints
// cannot follow the jump and strays from the PP path next to it; the intervals above the
// tolerance get more knots until none is, the others keep 2 pieces, and the spline stays C2.
TEST(JerkPath, FitRefinesOnlyWhereTheSplineLeavesTheTolerance) {
  const std::vector<PpCubic> pp =
      HermiteOf([](double s) { return s > 20 ? (s - 20) * (s - 20) / 200 : 0.0; },
                [](double s) { return s > 20 ? (s - 20) / 100 : 0.0; }, 8);
  const double tol = 2e-4;  // rad
  double q[1], dq[1], ddq[1], q2[1], dq2[1], ddq2[1];
  int evaluations = 0;
  // Per key-node interval: the largest distance between the spline and the PP cubic / tol.
  auto ratio = [&](const C2PathFit& f) {
    ++evaluations;
    EXPECT_EQ(f.knots.size(), f.pieces.size() + 1);
    std::vector<double> r(pp.size(), 0.0);
    for (const PpCubic& piece : f.pieces) {
      const size_t k = std::min<size_t>(static_cast<size_t>(piece.s0 / 5.0 + 1e-9), 7);
      for (int m = 0; m <= 20; ++m) {
        const double x = piece.s0 + (piece.s1 - piece.s0) * m / 20;
        EvalCubic(piece, x, q, dq, ddq);
        EvalCubic(pp[k], x, q2, dq2, ddq2);
        r[k] = std::max(r[k], std::abs(q[0] - q2[0]) / tol);
      }
    }
    return r;
  };
  const C2PathFit fit = FitC2JointPath(pp, ratio, 6);
  std::cout << "first ratio " << fit.first_ratio << ", after " << fit.rounds << " refinements "
            << fit.ratio << ", pieces " << fit.pieces.size() << "\n";
  EXPECT_GT(fit.first_ratio, 1.0);  // the case needs the refinement
  EXPECT_LE(fit.ratio, 1.0);
  EXPECT_GE(fit.rounds, 1);
  EXPECT_EQ(evaluations, fit.rounds + 1);
  // Only the intervals next to the jump were refined.
  for (size_t k = 0; k < pp.size(); ++k) {
    if (k == 3 || k == 4) {
      EXPECT_GT(fit.per_interval[k], 2) << k;
    } else {
      EXPECT_EQ(fit.per_interval[k], 2) << k;
    }
  }
  for (size_t k = 0; k + 1 < fit.pieces.size(); ++k) {
    EvalCubic(fit.pieces[k], fit.pieces[k].s1, q, dq, ddq);
    EvalCubic(fit.pieces[k + 1], fit.pieces[k + 1].s0, q2, dq2, ddq2);
    EXPECT_NEAR(q[0], q2[0], 1e-12);
    EXPECT_NEAR(dq[0], dq2[0], 1e-12);
    EXPECT_NEAR(ddq[0], ddq2[0], 1e-9);
  }
  // Without refinements the caller gets the first spline and its ratio above 1.
  const C2PathFit none = FitC2JointPath(pp, ratio, 0);
  EXPECT_EQ(none.rounds, 0);
  EXPECT_EQ(none.pieces.size(), 16u);
  EXPECT_DOUBLE_EQ(none.ratio, fit.first_ratio);
}

// The start shape b = b_r theta^(4/3), a = (2/3) b_r theta^(1/3) / ds: b' = 2a (b'' in s is
// twice the arc acceleration), s''' = sqrt(b) da/ds is the constant (2/9) b_r^(3/2) / ds^2, and
// the quadrature of the segment time in theta = u^3 gives the closed form 3 ds / sqrt(b_r).
TEST(JerkPath, RestSegmentShapeIsTheJerkLimitedStart) {
  const double ds = 0.8, br = 2.5e4;
  for (SegmentKind kind : {SegmentKind::kJerkRestLeft, SegmentKind::kJerkRestRight}) {
    const bool left = kind == SegmentKind::kJerkRestLeft;
    SegmentState<double> v{left ? 0.0 : br, left ? br : 0.0, 0.0, 0.0, kind, ds};
    for (double th : {0.1, 0.37, 0.8}) {
      const double e = 1e-6;
      const double db = (v.B(ds, th + e) - v.B(ds, th - e)) / (2 * e * ds);
      EXPECT_NEAR(db, 2 * v.A(th), 1e-6 * std::abs(2 * v.A(th))) << th;
      const double da = (v.A(th + e) - v.A(th - e)) / (2 * e * ds);
      const double speed = std::sqrt(v.B(ds, th));
      EXPECT_NEAR(speed * da, v.SJerk(ds, speed), 1e-6 * std::abs(v.SJerk(ds, speed))) << th;
    }
    EXPECT_NEAR(v.SJerk(ds, 0.0), 2.0 / 9.0 * br * std::sqrt(br) / (ds * ds), 1e-9);
    double time = 0, density, speed;
    for (const QuadraturePoint& q : SegmentQuadrature(kind)) {
      ASSERT_TRUE(TimeDensity(v, kind, ds, q, &density, &speed));
      time += density * q.weight * ds;
    }
    EXPECT_NEAR(time, 3 * ds / std::sqrt(br), 1e-12);
  }
}

}  // namespace
}  // namespace sotp::recipes::internal
