// Properties every path must have (arc-length parametrization, derivatives, continuity), run on one
// instance of each path kind, plus known answers per kind.

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sotp/core/errors.h"
#include "sotp/recipes/path.h"

namespace sotp::recipes {
namespace {

struct PathCase {
  std::string name;
  std::function<std::unique_ptr<Path>()> make;
};
void PrintTo(const PathCase& c, std::ostream* os) { *os << c.name; }

std::vector<Eigen::Vector3d> EllipsePoints(int n, bool closed) {
  std::vector<Eigen::Vector3d> pts;
  const int last = closed ? n : n - 1;
  for (int i = 0; i <= last; ++i) {
    const double a = (closed ? 2.0 * M_PI : 4.0) * i / n;
    pts.emplace_back(300 + 120 * std::cos(a), 200 + 60 * std::sin(a), 250 + 20 * std::sin(2 * a));
  }
  if (closed) pts.back() = pts.front();
  return pts;
}

std::vector<PathCase> AllPaths() {
  return {
      {"line",
       [] {
         return MakeLinePath({0, 0, 0}, {100, 200, -50});
       }},
      {"paper_circle", [] { return MakePaperCirclePath(); }},
      {"tilted_arc",
       [] {
         return MakeArcPath({10, 20, 30}, 40, {1, 1, 2}, 0.3, -2.0);
       }},
      {"helix",
       [] {
         return MakeHelixPath({0, 0, 100}, 50, 20, 2.5, {0.2, -0.1, 1}, 0.7);
       }},
      {"polyline",
       [] {
         return MakeBlendedPolylinePath(
             {{0, 0, 0}, {100, 0, 0}, {100, 100, 50}, {0, 150, 50}, {0, 150, 200}}, 15);
       }},
      {"spline_open", [] { return MakeSplinePath(EllipsePoints(9, false)); }},
      {"spline_closed", [] { return MakeSplinePath(EllipsePoints(12, true)); }},
      {"spline_two_points",
       [] {
         return MakeSplinePath({{1, 2, 3}, {4, 6, 3}});
       }},
  };
}

class EveryPath : public ::testing::TestWithParam<PathCase> {
 protected:
  void SetUp() override { path_ = GetParam().make(); }
  std::vector<double> Stations(int n = 97) const {
    std::vector<double> s;
    for (int i = 0; i <= n; ++i) s.push_back(path_->length() * i / n);
    return s;
  }
  std::unique_ptr<Path> path_;
};

TEST_P(EveryPath, UnitSpeedAndTangentIsDerivative) {
  for (double s : Stations()) {
    const PathPoint p = path_->Evaluate(s);
    EXPECT_NEAR(p.d_position.norm(), 1.0, 1e-9) << "s = " << s;
    EXPECT_LT((path_->tangent(s) - p.d_position).norm(), 1e-15);
    // Second derivative is normal to the tangent for a unit-speed curve.
    EXPECT_NEAR(p.d_position.dot(p.dd_position), 0.0, 1e-9) << "s = " << s;
    EXPECT_NEAR(path_->curvature(s), p.dd_position.norm(), 1e-15);
  }
}

TEST_P(EveryPath, FiniteDifferenceDerivatives) {
  const double h = 1e-4;
  for (double s : Stations()) {
    const double sc = std::clamp(s, h, path_->length() - h);  // central differences inside [0, L]
    const Eigen::Vector3d fd1 = (path_->position(sc + h) - path_->position(sc - h)) / (2 * h);
    EXPECT_LT((fd1 - path_->d_position(sc)).norm(), 1e-7) << "s = " << sc;
    const Eigen::Vector3d fd2 = (path_->d_position(sc + h) - path_->d_position(sc - h)) / (2 * h);
    // Piecewise paths have curvature jumps at piece boundaries: skip stations straddling one.
    if ((path_->dd_position(sc + h) - path_->dd_position(sc - h)).norm() < 1e-6) {
      EXPECT_LT((fd2 - path_->dd_position(sc)).norm(), 1e-6) << "s = " << sc;
    }
  }
}

TEST_P(EveryPath, ArcLengthIsExact) {
  // The sum of short arcs, each from its chord c as c(1 + κ²c²/24), equals the arc length.
  const double L = path_->length();
  const int n = 20000;
  double sum = 0.0;
  Eigen::Vector3d prev = path_->position(0.0);
  for (int i = 1; i <= n; ++i) {
    const Eigen::Vector3d p = path_->position(L * i / n);
    const double c = (p - prev).norm(), k = path_->curvature(L * (i - 0.5) / n);
    sum += c * (1.0 + k * k * c * c / 24.0);  // arc over chord, to O(h⁴)
    prev = p;
  }
  EXPECT_NEAR(sum, L, 1e-9 * L);
}

TEST_P(EveryPath, ContinuousTangent) {
  const double L = path_->length(), h = 1e-3;
  double kmax = 0.0;
  for (double s : Stations(1000)) kmax = std::max(kmax, path_->curvature(s));
  for (double s = 0.0; s + h <= L; s += h * 37.1) {
    EXPECT_LE((path_->position(s + h) - path_->position(s)).norm(), h * (1 + 1e-9) + 1e-12);
    EXPECT_LE((path_->tangent(s + h) - path_->tangent(s)).norm(), kmax * h * 1.01 + 1e-9)
        << "tangent jump near s = " << s;
  }
}

TEST_P(EveryPath, ClampsOutsideRange) {
  EXPECT_LT((path_->position(-5.0) - path_->position(0.0)).norm(), 1e-15);
  EXPECT_LT((path_->position(path_->length() + 5.0) - path_->position(path_->length())).norm(),
            1e-15);
  EXPECT_FALSE(path_->Describe().empty());
}

TEST_P(EveryPath, ClosedPathsReturnToStartOpenPathsClamp) {
  const double L = path_->length();
  if (!path_->closed()) {
    EXPECT_EQ(path_->WrapArcLength(L + 3.0), L);
    EXPECT_EQ(path_->WrapArcLength(-3.0), 0.0);
    return;
  }
  EXPECT_LT((path_->position(L) - path_->position(0)).norm(), 1e-9);
  EXPECT_LT((path_->tangent(L) - path_->tangent(0)).norm(), 1e-9);
  EXPECT_NEAR(path_->WrapArcLength(L + 3.0), 3.0, 1e-9);
  EXPECT_NEAR(path_->WrapArcLength(-3.0), L - 3.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Paths, EveryPath, ::testing::ValuesIn(AllPaths()),
                         [](const auto& param_info) { return param_info.param.name; });

TEST(PaperCircle, MatchesEquation65) {
  auto c = MakePaperCirclePath();
  EXPECT_NEAR(c->length(), 200 * M_PI, 1e-12);
  EXPECT_TRUE(c->closed());
  for (double s : {0.0, 10.0, 123.4, 314.0, 600.0, 200 * M_PI}) {
    const Eigen::Vector3d ref(250 + 100 * std::cos(s / 100), 350 + 100 * std::sin(s / 100), 300);
    EXPECT_LT((c->position(s) - ref).norm(), 1e-12) << s;
    EXPECT_NEAR(c->curvature(s), 0.01, 1e-15);
  }
  EXPECT_LT((c->position(0) - Eigen::Vector3d(350, 350, 300)).norm(), 1e-12);
}

TEST(Arc, FromStartPointEqualsFromAngle) {
  const Eigen::Vector3d n(0.3, -0.2, 1.0);
  auto a = MakeArcPath({1, 2, 3}, 25, n, 1.1, 1.5);
  auto b = MakeArcPathFromStart({1, 2, 3}, n, a->position(0), 1.5);
  for (double s : {0.0, 7.0, a->length()})
    EXPECT_LT((a->position(s) - b->position(s)).norm(), 1e-10);
  EXPECT_NEAR(a->length(), 25 * 1.5, 1e-12);
  EXPECT_FALSE(a->closed());
}

TEST(Helix, KnownCurvatureAndRise) {
  const double r = 50, pitch = 20, c = pitch / (2 * M_PI);
  auto h = MakeHelixPath({0, 0, 0}, r, pitch, 3);
  EXPECT_NEAR(h->length(), 3 * 2 * M_PI * std::sqrt(r * r + c * c), 1e-10);
  EXPECT_NEAR(h->curvature(17.0), r / (r * r + c * c), 1e-14);
  EXPECT_LT((h->position(h->length()) - Eigen::Vector3d(r, 0, 3 * pitch)).norm(), 1e-10);
  EXPECT_FALSE(h->closed());
}

TEST(BlendedPolyline, ArcsHaveBlendCurvatureAndLengthIsExact) {
  // Square corner: each 90° blend shortens the path by 2r − πr/2.
  const double r = 10;
  auto p = MakeBlendedPolylinePath({{0, 0, 0}, {100, 0, 0}, {100, 100, 0}}, r);
  EXPECT_NEAR(p->length(), 200 - 2 * r + M_PI * r / 2, 1e-12);
  EXPECT_NEAR(p->curvature(100 - r + 0.5 * M_PI * r / 2), 1.0 / r, 1e-12);
  EXPECT_NEAR(p->curvature(10.0), 0.0, 1e-15);
  EXPECT_LT((p->position(p->length()) - Eigen::Vector3d(100, 100, 0)).norm(), 1e-12);
  // Collinear interior points need no blend.
  auto q = MakeBlendedPolylinePath({{0, 0, 0}, {50, 0, 0}, {100, 0, 0}}, r);
  EXPECT_NEAR(q->length(), 100, 1e-12);
}

TEST(BlendedPolyline, LargestFittingRadiusIsAccepted) {
  // Two 90° corners on a 40 mm segment: each trims r, so r = 20 fits exactly.
  const std::vector<Eigen::Vector3d> w{{0, 0, 0}, {50, 0, 0}, {50, 40, 0}, {100, 40, 0}};
  EXPECT_NO_THROW(MakeBlendedPolylinePath(w, 20.0));
  EXPECT_THROW(MakeBlendedPolylinePath(w, 20.01), InputError);
}

TEST(SplinePath, InterpolatesWaypointsAndClosedIsPeriodic) {
  auto pts = EllipsePoints(12, true);
  auto sp = MakeSplinePath(pts);
  EXPECT_TRUE(sp->closed());
  // Every waypoint lies on the path (scan for the nearest sample).
  for (const auto& w : pts) {
    double best = INFINITY;
    for (int i = 0; i <= 20000; ++i)
      best = std::min(best, (sp->position(sp->length() * i / 20000) - w).norm());
    EXPECT_LT(best, 0.05);
  }
  EXPECT_LT((sp->dd_position(0.0) - sp->dd_position(sp->length())).norm(), 1e-9);  // C² closure
  // Densely sampled smooth curve: the spline length approaches the true curve's.
  std::vector<Eigen::Vector3d> circle;
  for (int i = 0; i <= 64; ++i)
    circle.emplace_back(100 * std::cos(2 * M_PI * i / 64), 100 * std::sin(2 * M_PI * i / 64), 0);
  circle.back() = circle.front();
  auto cs = MakeSplinePath(circle);
  EXPECT_NEAR(cs->length(), 200 * M_PI, 1e-4);
  EXPECT_NEAR(cs->curvature(cs->length() / 3), 0.01, 1e-5);
}

}  // namespace
}  // namespace sotp::recipes
