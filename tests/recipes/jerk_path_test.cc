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

// Cubic Hermite pieces of q(s) = sin(s / 10) (one joint) on [0, 40] mm, as the PP hands them
// over: exact values and slopes at the nodes, C1 only.
std::vector<PpCubic> HermiteOfSine(int pieces) {
  std::vector<PpCubic> out;
  const double L = 40.0, h = L / pieces;
  auto f = [](double s) { return std::sin(s / 10); };
  auto df = [](double s) { return std::cos(s / 10) / 10; };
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
