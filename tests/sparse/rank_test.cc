#include "sotp/core/sparse/rank.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "sparse_test_problems.h"

namespace sotp::sparse {
namespace {

using testing::CartPoleExtras;
using testing::MakeCartPoleNlp;
using testing::PerturbedPoint;

bool Contains(const std::vector<std::string>& labels, const std::string& label) {
  return std::find(labels.begin(), labels.end(), label) != labels.end();
}

TEST(DiagnoseEqualityRank, TranscriptionHasFullRank) {
  auto nlp = MakeCartPoleNlp(50);
  const RankReport report = DiagnoseEqualityRank(*nlp, PerturbedPoint(*nlp));
  EXPECT_TRUE(report.failure.empty()) << report.failure;
  EXPECT_EQ(report.num_equalities, 4 * 50 + 8);  // the speed limits are inequalities
  EXPECT_EQ(report.rank, report.num_equalities);
  EXPECT_TRUE(report.full_rank());
  EXPECT_TRUE(report.dependent_rows.empty());
  EXPECT_GT(report.tolerance, 0.0);
}

TEST(DiagnoseEqualityRank, DuplicatedConstraintIsNamed) {
  CartPoleExtras extras;
  extras.duplicate_defect = true;
  auto nlp = MakeCartPoleNlp(50, extras);
  const RankReport report = DiagnoseEqualityRank(*nlp, PerturbedPoint(*nlp));
  EXPECT_EQ(report.rank, report.num_equalities - 1) << report.ToString();
  ASSERT_EQ(report.dependent_labels.size(), 1u) << report.ToString();
  // Either copy may be the one found dependent; it must be explained by the other.
  const std::string original = "defect[10].theta", copy = "duplicate of defect[10].theta";
  const std::string& dependent = report.dependent_labels[0];
  ASSERT_TRUE(dependent == original || dependent == copy) << report.ToString();
  const std::string& partner = dependent == original ? copy : original;
  ASSERT_FALSE(report.combination_labels[0].empty());
  EXPECT_EQ(report.combination_labels[0][0], partner) << report.ToString();
  EXPECT_NEAR(std::abs(report.combination_coefficients[0][0]), 1.0, 1e-8);
  EXPECT_EQ(report.combination_labels[0].size(), 1u) << report.ToString();
  EXPECT_NE(report.ToString().find(dependent), std::string::npos);
}

TEST(DiagnoseEqualityRank, SummedConstraintIsExplainedByItsParts) {
  CartPoleExtras extras;
  extras.summed_defect = true;
  auto nlp = MakeCartPoleNlp(50, extras);
  const RankReport report = DiagnoseEqualityRank(*nlp, PerturbedPoint(*nlp));
  ASSERT_EQ(report.dependent_rows.size(), 1u) << report.ToString();
  std::vector<std::string> involved = report.combination_labels[0];
  involved.push_back(report.dependent_labels[0]);
  EXPECT_EQ(involved.size(), 3u) << report.ToString();
  for (const char* label : {"defect[3].x", "defect[4].x", "defect[3].x + defect[4].x"}) {
    EXPECT_TRUE(Contains(involved, label)) << label << "\n" << report.ToString();
  }
}

TEST(MostViolated, ListsConstraintsAndBoundsByLabel) {
  auto nlp = MakeCartPoleNlp(10);
  Eigen::VectorXd x = nlp->initial_point();
  x[0] = 5.0;  // cart position of node 0: bound [-2, 2] and initial.x = 0 violated by 5 and 3
  const auto violated = MostViolated(*nlp, x, 10);
  ASSERT_EQ(violated.size(), 10u);
  EXPECT_EQ(violated[0].label, "initial.x");
  EXPECT_DOUBLE_EQ(violated[0].violation, 5.0);
  EXPECT_EQ(violated[0].row, nlp->num_constraints() - 8);
  for (size_t k = 1; k < violated.size(); ++k) {
    EXPECT_GE(violated[k - 1].violation, violated[k].violation);
  }
  const auto bound = std::find_if(violated.begin(), violated.end(),
                                  [](const auto& v) { return v.label == "bound on node 0.q.x"; });
  ASSERT_NE(bound, violated.end());
  EXPECT_DOUBLE_EQ(bound->violation, 3.0);
  EXPECT_EQ(bound->variable, 0);
  EXPECT_EQ(bound->row, -1);
  EXPECT_EQ(MostViolated(*nlp, x, 3).size(), 3u);
  const std::string text = DiagnosticReport(*nlp, x);
  EXPECT_NE(text.find("bound on node 0.q.x"), std::string::npos) << text;
  EXPECT_NE(text.find("full rank"), std::string::npos) << text;
}

TEST(MostViolated, EmptyAtAFeasiblePoint) {
  auto nlp = MakeCartPoleNlp(4);
  // All rows satisfied: only equalities can be violated by the guess; use a system with none.
  Nlp trivial;
  trivial.AddVariables("y", 1, Eigen::VectorXd::Constant(1, -1), Eigen::VectorXd::Constant(1, 1),
                       Eigen::VectorXd::Zero(1));
  const int r = trivial.AddConstraint(-1.0, 1.0, "box");
  trivial.AddLinearTerm(r, 0, 1.0);
  trivial.Finalize();
  EXPECT_TRUE(MostViolated(trivial, Eigen::VectorXd::Zero(1)).empty());
  EXPECT_EQ(DiagnoseEqualityRank(trivial, Eigen::VectorXd::Zero(1)).num_equalities, 0);
  EXPECT_FALSE(MostViolated(*nlp, nlp->initial_point()).empty());
}

}  // namespace
}  // namespace sotp::sparse
