// Mesh construction and validation, and the eq. 27 rule that turns interval errors into new
// pieces (PiecesFromErrors).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "sotp/core/errors.h"
#include "sotp/transcription/mesh.h"
#include "sotp/transcription/mesh_refinement.h"

namespace sotp {
namespace {

// The message of the InputError `f` throws ("" if it does not throw one).
template <typename F>
std::string InputErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Mesh, UniformHasEqualIntervalsFromZeroToOne) {
  const Mesh m = Mesh::Uniform(7);
  ASSERT_EQ(m.intervals(), 7);
  ASSERT_EQ(m.tau.size(), 8u);
  EXPECT_EQ(m.tau.front(), 0.0);
  EXPECT_EQ(m.tau.back(), 1.0);
  for (int k = 0; k < 7; ++k) EXPECT_NEAR(m.width(k), 1.0 / 7.0, 1e-15);
  EXPECT_NO_THROW(m.Validate("uniform"));
  EXPECT_EQ(Mesh::Uniform(1).tau, (std::vector<double>{0.0, 1.0}));
}

TEST(Mesh, UniformRejectsNonPositiveCounts) {
  for (int n : {0, -3}) {
    const std::string msg = InputErrorOf([&] { Mesh::Uniform(n); });
    EXPECT_NE(msg.find("intervals"), std::string::npos) << msg;
    EXPECT_NE(msg.find(std::to_string(n)), std::string::npos) << msg;
  }
}

TEST(Mesh, FromPointsNormalizes) {
  const Mesh m = Mesh::FromPoints({2.0, 3.0, 6.0});
  EXPECT_EQ(m.tau, (std::vector<double>{0.0, 0.25, 1.0}));
  EXPECT_NE(InputErrorOf([] { Mesh::FromPoints({1.0}); }), "");
  EXPECT_NE(InputErrorOf([] { Mesh::FromPoints({1.0, 1.0}); }), "");
  EXPECT_NE(InputErrorOf([] { Mesh::FromPoints({0.0, 2.0, 1.0, 3.0}); }), "");
}

TEST(Mesh, SplitDividesEachIntervalEqually) {
  const Mesh m = Mesh::FromPoints({0.0, 0.2, 1.0});
  const Mesh s = m.Split({2, 4});
  ASSERT_EQ(s.intervals(), 6);
  const std::vector<double> expected = {0.0, 0.1, 0.2, 0.4, 0.6, 0.8, 1.0};
  for (size_t k = 0; k < expected.size(); ++k) EXPECT_NEAR(s.tau[k], expected[k], 1e-15) << k;
  EXPECT_NO_THROW(s.Validate("split"));
  // Keeping every interval returns the same mesh; counts below one keep the interval.
  EXPECT_EQ(m.Split({1, 1}).tau, m.tau);
  EXPECT_EQ(m.Split({0, 1}).tau, m.tau);
  // One entry per interval is required.
  EXPECT_NE(InputErrorOf([&] { m.Split({2}); }), "");
}

TEST(Mesh, ValidateNamesTheMeshAndTheProblem) {
  Mesh m;
  m.tau = {0.0};
  EXPECT_NE(InputErrorOf([&] { m.Validate("phase 'a' mesh"); }).find("phase 'a' mesh"),
            std::string::npos);
  m.tau = {0.1, 1.0};
  EXPECT_NE(InputErrorOf([&] { m.Validate("m"); }).find("start at 0"), std::string::npos);
  m.tau = {0.0, 0.9};
  EXPECT_NE(InputErrorOf([&] { m.Validate("m"); }).find("end at 1"), std::string::npos);
  m.tau = {0.0, 0.5, 0.5, 1.0};
  EXPECT_NE(InputErrorOf([&] { m.Validate("m"); }).find("node 2"), std::string::npos);
  m.tau = {0.0, 0.6, 0.4, 1.0};
  EXPECT_NE(InputErrorOf([&] { m.Validate("m"); }).find("node 2"), std::string::npos);
  m.tau = {0.0, std::nan(""), 1.0};
  EXPECT_NE(InputErrorOf([&] { m.Validate("m"); }), "");
}

// Eq. 27: the smallest I_k >= 1 with e_k (1 + I_k)^-(p+1) <= tol; the interval becomes 1 + I_k.
TEST(PiecesFromErrors, FollowsEquation27) {
  const double tol = 1e-6;
  // Hermite–Simpson, p = 4: 20 / 2^5 = 0.625 <= 1 -> I = 1; 100 / 2^5 > 1, 100 / 3^5 < 1 -> I = 2.
  EXPECT_EQ(PiecesFromErrors({20 * tol}, tol, 4, 10), (std::vector<int>{2}));
  EXPECT_EQ(PiecesFromErrors({100 * tol}, tol, 4, 10), (std::vector<int>{3}));
  // 3^5 = 243 exactly meets the tolerance (<=); just above needs I = 3.
  EXPECT_EQ(PiecesFromErrors({243 * tol * (1 - 1e-12)}, tol, 4, 10), (std::vector<int>{3}));
  EXPECT_EQ(PiecesFromErrors({250 * tol}, tol, 4, 10), (std::vector<int>{4}));
  // Trapezoidal, p = 2: 20 / 2^3 = 2.5 > 1, 20 / 3^3 < 1 -> I = 2.
  EXPECT_EQ(PiecesFromErrors({20 * tol}, tol, 2, 10), (std::vector<int>{3}));
  // Intervals at or under the tolerance are kept.
  EXPECT_EQ(PiecesFromErrors({tol, 0.5 * tol, 0.0}, tol, 4, 10), (std::vector<int>{1, 1, 1}));
  // Just over the tolerance still adds one point.
  EXPECT_EQ(PiecesFromErrors({1.0001 * tol}, tol, 4, 10), (std::vector<int>{2}));
  // Mixed, in order.
  EXPECT_EQ(PiecesFromErrors({0.0, 20 * tol, 100 * tol}, tol, 4, 10), (std::vector<int>{1, 2, 3}));
}

TEST(PiecesFromErrors, CapsNewPointsPerInterval) {
  const double tol = 1e-6;
  EXPECT_EQ(PiecesFromErrors({1e6}, tol, 4, 10), (std::vector<int>{11}));
  EXPECT_EQ(PiecesFromErrors({1e6}, tol, 4, 3), (std::vector<int>{4}));
  // A failed evaluation (infinite or NaN error) gets the most points, never none.
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(PiecesFromErrors({inf}, tol, 4, 5), (std::vector<int>{6}));
  EXPECT_EQ(PiecesFromErrors({std::nan("")}, tol, 4, 5), (std::vector<int>{6}));
}

}  // namespace
}  // namespace sotp
