// The row selection of the convex TP (recipes/src/sotp/limit_polygon.h): on polygons whose edges
// are known by hand, exactly the rows that carry an edge (or touch a vertex) are kept.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "limit_polygon.h"

namespace sotp::recipes::internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(LimitPolygon, KeepsTheRowsThatCarryAnEdge) {
  // In (a, b), b >= 0:  row 0: -2 <= a <= 2;  row 1: b <= 4;  row 2: b <= 9 (implied by row 1);
  // row 3: a + b <= 5 (cuts the corner (2, 4) off: an edge from (1, 4) to (2, 3));
  // row 4: -100 <= a - b (implied: a >= -2 already).
  const std::vector<LimitRow> rows = {{1, 0, 0, -2, 2},
                                      {0, 1, 0, -kInf, 4},
                                      {0, 1, 0, -kInf, 9},
                                      {1, 1, 0, -kInf, 5},
                                      {1, -1, 0, -100, kInf}};
  const SupportingRows s = FindSupportingRows(rows, 1e3, 1e3);
  ASSERT_TRUE(s.feasible);
  EXPECT_TRUE(s.lower[0]);
  EXPECT_TRUE(s.upper[0]);
  EXPECT_TRUE(s.upper[1]);
  EXPECT_FALSE(s.upper[2]);
  EXPECT_TRUE(s.upper[3]);
  EXPECT_FALSE(s.lower[4]);
  for (bool v : {s.lower[1], s.lower[2], s.lower[3], s.upper[4]}) EXPECT_FALSE(v);
}

TEST(LimitPolygon, AConstantTermShiftsTheRow) {
  // tau = a + 0.5 b + 3 in [-5, 5]: a + 0.5 b <= 2 and >= -8; with b <= 3 and a in [-1, 1]
  // the upper side cuts the corner (1, 3) off and the lower side lies outside.
  const std::vector<LimitRow> rows = {{1, 0.5, 3, -5, 5}, {1, 0, 0, -1, 1}, {0, 1, 0, -kInf, 3}};
  const SupportingRows s = FindSupportingRows(rows, 1e3, 1e3);
  ASSERT_TRUE(s.feasible);
  EXPECT_TRUE(s.upper[0]);
  EXPECT_FALSE(s.lower[0]);
  EXPECT_TRUE(s.upper[1]);
  EXPECT_TRUE(s.lower[1]);
  EXPECT_TRUE(s.upper[2]);
}

TEST(LimitPolygon, ReportsAnEmptyPolygon) {
  // Gravity needs more torque than the limit at rest: g = 10 > 5 whatever a and b.
  const std::vector<LimitRow> rows = {{0, 0, 10, -5, 5}};
  EXPECT_FALSE(FindSupportingRows(rows, 1e3, 1e3).feasible);
  // b <= 1 and b >= 2.
  const std::vector<LimitRow> rows2 = {{0, 1, 0, -kInf, 1}, {0, 1, 0, 2, kInf}};
  EXPECT_FALSE(FindSupportingRows(rows2, 1e3, 1e3).feasible);
}

}  // namespace
}  // namespace sotp::recipes::internal
