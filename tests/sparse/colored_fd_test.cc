#include "sotp/core/sparse/colored_fd.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sotp/core/errors.h"
#include "sparse_test_problems.h"

namespace sotp::sparse {
namespace {

using testing::MakeCartPoleNlp;
using testing::PerturbedPoint;

double MaxRelativeDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (size_t k = 0; k < a.size(); ++k) {
    worst = std::max(worst, std::abs(a[k] - b[k]) / std::max(1.0, std::abs(b[k])));
  }
  return worst;
}

TEST(ColoredFiniteDifference, ColorCountIndependentOfIntervals) {
  // The widest row (a defect) bounds the colour count from below: 11 entries in the block
  // pattern (the 11 inputs of its function), 10 in the exact one (its structural nonzeros). The
  // greedy colouring reaches it for every ordering, at any number of intervals,
  // deterministically.
  for (const auto& [mode, expected_widest] :
       {std::pair{SparsityMode::kBlock, 11}, std::pair{SparsityMode::kExact, 10}}) {
    SCOPED_TRACE(ToString(mode));
    auto small = MakeCartPoleNlp(50);
    auto large = MakeCartPoleNlp(400);
    small->SetSparsity(mode, mode);
    large->SetSparsity(mode, mode);
    ColoredFiniteDifference fd_small(*small), fd_large(*large);
    EXPECT_EQ(fd_small.num_colors(), fd_large.num_colors());
    const sparse::SparsityPattern& p = small->jacobian_pattern();
    std::vector<int> row_count(p.num_rows(), 0);
    for (int s = 0; s < p.nnz(); ++s) ++row_count[p.row_index()[s]];
    const int widest = *std::max_element(row_count.begin(), row_count.end());
    EXPECT_EQ(widest, expected_widest);
    EXPECT_EQ(fd_small.num_colors(), widest);
    for (ColoringOrdering o :
         {ColoringOrdering::kNatural, ColoringOrdering::kLargestFirst,
          ColoringOrdering::kSmallestLast, ColoringOrdering::kIncidenceDegree}) {
      ColoredFdOptions options;
      options.ordering = o;
      for (int repeat = 0; repeat < 3; ++repeat) {
        EXPECT_EQ(ColoredFiniteDifference(*small, options).num_colors(), widest) << ToString(o);
        EXPECT_EQ(ColoredFiniteDifference(*large, options).num_colors(), widest) << ToString(o);
      }
    }
  }
}

TEST(ColoredFiniteDifference, AgreesWithAutomaticDifferentiation) {
  for (int intervals : {50, 400}) {
    auto nlp = MakeCartPoleNlp(intervals);
    const Eigen::VectorXd x = PerturbedPoint(*nlp);
    const int nnz = nlp->jacobian_pattern().nnz();
    std::vector<double> ad(nnz), fd(nnz);
    ASSERT_TRUE(nlp->EvalJacobianExact(x.data(), ad.data()));
    ColoredFiniteDifference colored(*nlp);
    ASSERT_TRUE(colored.Evaluate(x.data(), fd.data()));
    EXPECT_LT(MaxRelativeDifference(fd, ad), 1e-6) << intervals << " intervals";
  }
}

TEST(ColoredFiniteDifference, ForwardDifferencesAreFirstOrderAccurate) {
  auto nlp = MakeCartPoleNlp(50);
  const Eigen::VectorXd x = PerturbedPoint(*nlp);
  const int nnz = nlp->jacobian_pattern().nnz();
  std::vector<double> ad(nnz), fd(nnz);
  ASSERT_TRUE(nlp->EvalJacobianExact(x.data(), ad.data()));
  ColoredFdOptions options;
  options.central = false;
  options.relative_step = 1e-8;
  ColoredFiniteDifference forward(*nlp, options);
  ASSERT_TRUE(forward.Evaluate(x.data(), fd.data()));
  EXPECT_LT(MaxRelativeDifference(fd, ad), 1e-5);
}

TEST(ColoredFiniteDifference, OverrideIsUsedByEvalJacobianOnly) {
  auto nlp = MakeCartPoleNlp(50);
  const int colors = EnableColoredFiniteDifferences(*nlp);
  EXPECT_GT(colors, 0);
  ASSERT_TRUE(nlp->has_jacobian_override());
  const Eigen::VectorXd x = PerturbedPoint(*nlp);
  const int nnz = nlp->jacobian_pattern().nnz();
  std::vector<double> via_override(nnz), exact(nnz);
  nlp->stats().Reset();
  ASSERT_TRUE(nlp->EvalJacobian(x.data(), via_override.data()));
  EXPECT_EQ(nlp->stats().constraint_evals, 2 * colors);  // central: two evaluations per colour
  ASSERT_TRUE(nlp->EvalJacobianExact(x.data(), exact.data()));
  EXPECT_LT(MaxRelativeDifference(via_override, exact), 1e-6);
  bool any_difference = false;
  for (int k = 0; k < nnz; ++k) any_difference = any_difference || via_override[k] != exact[k];
  EXPECT_TRUE(any_difference) << "override values are bit-identical to AD: override not used?";
}

/// sqrt(v) is undefined below the lower bound 0; at v = 0 the stencil must move inside.
struct SquareRoot {
  template <typename T>
  bool operator()(const T* z, T* out) const {
    using std::sqrt;
    if (z[0] < 0.0) return false;
    out[0] = sqrt(z[0] + 1.0) * z[1];
    return true;
  }
};

TEST(ColoredFiniteDifference, StencilStaysInsideBounds) {
  Nlp nlp;
  nlp.AddVariables("v", 2, Eigen::Vector2d(0.0, -1.0), Eigen::Vector2d(1.0, 1.0),
                   Eigen::Vector2d(0.0, 1.0));
  const int f = nlp.AddFunction(MakeAutoDiff<2>(SquareRoot{}, 2, 1), {0, 1}, "root");
  const int r = nlp.AddConstraint(0.0, 0.0, "root row");
  nlp.AddTerm(r, f, 0, 1.0);
  nlp.Finalize();
  std::vector<double> values(2), exact(2);
  const Eigen::Vector2d x(0.0, 1.0);  // first variable at its lower bound, second at its upper
  ColoredFiniteDifference fd(nlp);
  ASSERT_TRUE(fd.Evaluate(x.data(), values.data()));
  ASSERT_TRUE(nlp.EvalJacobianExact(x.data(), exact.data()));
  EXPECT_NEAR(values[0], exact[0], 1e-5);  // one-sided accuracy at the bound
  EXPECT_NEAR(values[1], exact[1], 1e-9);  // linear in v1: exact up to rounding

  ColoredFdOptions ignore;
  ignore.respect_bounds = false;
  ColoredFiniteDifference outside(nlp, ignore);
  EXPECT_FALSE(outside.Evaluate(x.data(), values.data()));  // evaluates sqrt at v0 < 0
}

TEST(ColoredFiniteDifference, RejectsBadOptionsAndUnfinalizedNlp) {
  Nlp unfinished;
  EXPECT_THROW(ColoredFiniteDifference{unfinished}, InputError);
  auto nlp = MakeCartPoleNlp(5);
  ColoredFdOptions bad;
  bad.relative_step = -1.0;
  EXPECT_THROW(ColoredFiniteDifference(*nlp, bad), InputError);
  EXPECT_EQ(ColoringOrderingFromString("SMALLEST_LAST"), ColoringOrdering::kSmallestLast);
  EXPECT_THROW(ColoringOrderingFromString("BEST"), InputError);
}

TEST(ColoredFiniteDifference, ColoringIsStructurallyOrthogonal) {
  auto nlp = MakeCartPoleNlp(20);
  ColoredFiniteDifference fd(*nlp);
  const SparsityPattern& p = nlp->jacobian_pattern();
  std::vector<std::vector<int>> seen(p.num_rows());
  for (int j = 0; j < p.num_cols(); ++j) {
    for (int s = p.col_ptr()[j]; s < p.col_ptr()[j + 1]; ++s) {
      auto& colors_in_row = seen[p.row_index()[s]];
      EXPECT_EQ(std::count(colors_in_row.begin(), colors_in_row.end(), fd.colors()[j]), 0);
      colors_in_row.push_back(fd.colors()[j]);
    }
  }
}

}  // namespace
}  // namespace sotp::sparse
