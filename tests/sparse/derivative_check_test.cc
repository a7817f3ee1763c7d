#include "sotp/core/sparse/derivative_check.h"

#include <gtest/gtest.h>

#include "sotp/core/errors.h"
#include "sotp/core/sparse/colored_fd.h"
#include "sparse_test_problems.h"

namespace sotp::sparse {
namespace {

using testing::MakeCartPoleNlp;
using testing::MakePlantedNlp;
using testing::PerturbedPoint;
using testing::PlantedFunction;

TEST(CheckDerivatives, AutomaticDifferentiationPasses) {
  auto nlp = MakeCartPoleNlp(30);
  const DerivativeCheckReport report = CheckDerivatives(*nlp, PerturbedPoint(*nlp));
  EXPECT_TRUE(report.passed(1e-6)) << report.ToString();
  EXPECT_TRUE(report.hessian_checked);
  EXPECT_EQ(report.num_jacobian_entries, nlp->jacobian_pattern().nnz());
  EXPECT_EQ(report.num_hessian_entries, nlp->hessian_pattern().nnz());
  EXPECT_EQ(report.num_pattern_errors_jacobian, 0);
  EXPECT_EQ(report.num_pattern_errors_hessian, 0);
  EXPECT_LT(report.max_rel_error_jacobian, 1e-8);
}

TEST(CheckDerivatives, ColoredFiniteDifferenceModePasses) {
  auto nlp = MakeCartPoleNlp(30);
  EnableColoredFiniteDifferences(*nlp);
  DerivativeCheckOptions options;
  options.check_hessian = false;
  const DerivativeCheckReport report = CheckDerivatives(*nlp, PerturbedPoint(*nlp), options);
  EXPECT_TRUE(report.passed(1e-6)) << report.ToString();
  EXPECT_FALSE(report.hessian_checked);
}

TEST(CheckDerivatives, PlantedWrongJacobianEntryIsCaughtAndLocated) {
  auto nlp = MakePlantedNlp({/*jacobian=*/true, false, false});
  const DerivativeCheckReport report = CheckDerivatives(*nlp, nlp->initial_point());
  EXPECT_FALSE(report.passed(1e-6));
  ASSERT_FALSE(report.worst_jacobian.empty());
  const DerivativeEntry& worst = report.worst_jacobian.front();
  EXPECT_EQ(worst.row_label, "plant.second");
  EXPECT_EQ(worst.col_label, "v.c");
  EXPECT_EQ(worst.row, 1);
  EXPECT_EQ(worst.col, 2);
  EXPECT_FALSE(worst.outside_pattern);
  EXPECT_NEAR(worst.value, 1.1 * worst.reference, 1e-8);
  EXPECT_GT(report.max_rel_error_jacobian, 0.05);
  // Every other entry is right.
  for (size_t k = 1; k < report.worst_jacobian.size(); ++k) {
    EXPECT_LT(report.worst_jacobian[k].rel_error, 1e-8);
  }
  // The Hessian check differentiates J^T lambda built from the same (wrong) Jacobian, so it is
  // flagged too; the Jacobian report is what locates the error.
  EXPECT_NE(report.ToString().find("plant.second / v.c"), std::string::npos) << report.ToString();
}

TEST(CheckDerivatives, PlantedWrongHessianEntryIsCaughtAndLocated) {
  auto nlp = MakePlantedNlp({false, /*hessian=*/true, false});
  const DerivativeCheckReport report = CheckDerivatives(*nlp, nlp->initial_point());
  EXPECT_LT(report.max_rel_error_jacobian, 1e-8);
  EXPECT_FALSE(report.passed(1e-6));
  ASSERT_FALSE(report.worst_hessian.empty());
  const DerivativeEntry& worst = report.worst_hessian.front();
  // Lower triangle: row b (index 1), column a (index 0).
  EXPECT_EQ(worst.row_label, "v.b");
  EXPECT_EQ(worst.col_label, "v.a");
  EXPECT_GT(worst.rel_error, 0.1);
}

TEST(CheckDerivatives, NonzeroOutsidePatternIsReportedAsPatternError) {
  auto nlp = MakePlantedNlp({false, false, /*structure=*/true});
  // The wrong declaration shows in the exact pattern (the block one holds the whole block).
  nlp->SetSparsity(SparsityMode::kExact, SparsityMode::kExact);
  const DerivativeCheckReport report = CheckDerivatives(*nlp, nlp->initial_point());
  EXPECT_FALSE(report.passed(1e-6));
  EXPECT_EQ(report.num_pattern_errors_jacobian, 1);
  ASSERT_FALSE(report.worst_jacobian.empty());
  const DerivativeEntry& worst = report.worst_jacobian.front();
  EXPECT_TRUE(worst.outside_pattern);
  EXPECT_EQ(worst.row_label, "plant.first");
  EXPECT_EQ(worst.col_label, "v.c");
  EXPECT_EQ(worst.value, 0.0);
  EXPECT_NEAR(worst.reference, std::cos(1.2), 1e-8);
  EXPECT_NE(report.ToString().find("outside the sparsity pattern"), std::string::npos);
}

TEST(CheckDerivatives, WorstEntriesAreSortedAndCapped) {
  auto nlp = MakeCartPoleNlp(10);
  DerivativeCheckOptions options;
  options.max_entries = 3;
  const DerivativeCheckReport report = CheckDerivatives(*nlp, PerturbedPoint(*nlp), options);
  ASSERT_LE(report.worst_jacobian.size(), 3u);
  for (size_t k = 1; k < report.worst_jacobian.size(); ++k) {
    EXPECT_GE(report.worst_jacobian[k - 1].rel_error, report.worst_jacobian[k].rel_error);
  }
  if (!report.worst_jacobian.empty()) {
    EXPECT_EQ(report.worst_jacobian.front().rel_error, report.max_rel_error_jacobian);
  }
}

TEST(CheckDerivatives, RejectsBadInput) {
  auto nlp = MakePlantedNlp({});
  EXPECT_THROW(CheckDerivatives(*nlp, Eigen::VectorXd::Zero(2)), InputError);
  DerivativeCheckOptions bad;
  bad.step = 0.0;
  EXPECT_THROW(CheckDerivatives(*nlp, nlp->initial_point(), bad), InputError);
}

}  // namespace
}  // namespace sotp::sparse
