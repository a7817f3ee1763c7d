// core/sparse on every built-in problem (examples/) under both transcriptions: colored finite
// differences agree with AD, the derivative checker passes, the colouring of the
// Hermite-Simpson cart-pole is independent of the mesh size, the rank diagnosis runs and the
// projection reaches the equality constraints from the problems' own guesses.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "sotp/core/sparse/colored_fd.h"
#include "sotp/core/sparse/derivative_check.h"
#include "sotp/core/sparse/projection.h"
#include "sotp/core/sparse/rank.h"
#include "sotp/examples/problems.h"
#include "sotp/transcription/transcription.h"

namespace sotp::sparse {
namespace {

struct Case {
  std::string problem;
  TranscriptionKind kind;
};

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  std::string name = info.param.problem + "_" + ToString(info.param.kind);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

std::vector<Case> AllCases() {
  std::vector<Case> cases;
  for (const std::string& name : examples::ProblemNames()) {
    for (TranscriptionKind kind :
         {TranscriptionKind::kTrapezoidal, TranscriptionKind::kHermiteSimpson}) {
      cases.push_back({name, kind});
    }
  }
  return cases;
}

std::unique_ptr<CollocationProblem> Build(const std::string& name, TranscriptionKind kind,
                                          int intervals = -1) {
  const examples::BuiltinProblem bp = examples::MakeProblem(name);
  const int n = intervals > 0 ? intervals : bp.default_intervals;
  std::vector<Mesh> meshes(bp.problem.phases.size(), Mesh::Uniform(n));
  return MakeTranscription(kind)->Build(bp.problem, meshes);
}

/// The guess moved off any symmetric or zero values, kept inside the bounds.
Eigen::VectorXd Perturbed(const Nlp& nlp) {
  Eigen::VectorXd x = nlp.initial_point();
  for (int j = 0; j < x.size(); ++j) x[j] += 0.05 * std::sin(1.0 + 0.7 * j);
  return x.cwiseMax(nlp.variable_lower()).cwiseMin(nlp.variable_upper());
}

class BuiltinProblemSparse : public ::testing::TestWithParam<Case> {};

TEST_P(BuiltinProblemSparse, ColoredFiniteDifferencesAgreeWithAd) {
  auto cp = Build(GetParam().problem, GetParam().kind);
  Nlp& nlp = cp->nlp();
  ColoredFiniteDifference fd(nlp);
  EXPECT_GT(fd.num_colors(), 0);
  EXPECT_LT(fd.num_colors(), nlp.num_variables());
  const int nnz = nlp.jacobian_pattern().nnz();
  for (const Eigen::VectorXd& x : {nlp.initial_point(), Perturbed(nlp)}) {
    std::vector<double> ad(nnz), colored(nnz);
    ASSERT_TRUE(nlp.EvalJacobianExact(x.data(), ad.data()));
    ASSERT_TRUE(fd.Evaluate(x.data(), colored.data()));
    double worst = 0.0;
    int worst_slot = 0;
    for (int s = 0; s < nnz; ++s) {
      const double e = std::abs(colored[s] - ad[s]) / std::max(1.0, std::abs(ad[s]));
      if (e > worst) worst = e, worst_slot = s;
    }
    EXPECT_LT(worst, 1e-6) << "at "
                           << nlp.constraint_label(nlp.jacobian_pattern().row_index()[worst_slot])
                           << " / "
                           << nlp.variable_label(nlp.jacobian_pattern().col_index()[worst_slot]);
  }
}

TEST_P(BuiltinProblemSparse, DerivativeCheckPasses) {
  auto cp = Build(GetParam().problem, GetParam().kind);
  const DerivativeCheckReport report = CheckDerivatives(cp->nlp(), Perturbed(cp->nlp()));
  EXPECT_TRUE(report.passed(1e-6)) << report.ToString();
  EXPECT_EQ(report.num_pattern_errors_jacobian, 0) << report.ToString();
  EXPECT_EQ(report.num_pattern_errors_hessian, 0) << report.ToString();
}

TEST_P(BuiltinProblemSparse, ColoredModePassesTheChecker) {
  auto cp = Build(GetParam().problem, GetParam().kind);
  EnableColoredFiniteDifferences(cp->nlp());
  DerivativeCheckOptions options;
  options.check_hessian = false;
  const DerivativeCheckReport report = CheckDerivatives(cp->nlp(), Perturbed(cp->nlp()), options);
  EXPECT_TRUE(report.passed(1e-6)) << report.ToString();
}

TEST_P(BuiltinProblemSparse, RankDiagnosisRuns) {
  auto cp = Build(GetParam().problem, GetParam().kind);
  const RankReport report = DiagnoseEqualityRank(cp->nlp(), Perturbed(cp->nlp()));
  EXPECT_TRUE(report.failure.empty()) << report.failure;
  EXPECT_LE(report.rank, report.num_equalities);
  // Transcriptions of well-posed problems have independent equality rows.
  EXPECT_TRUE(report.full_rank()) << report.ToString();
}

TEST_P(BuiltinProblemSparse, ProjectionReachesTheEqualities) {
  auto cp = Build(GetParam().problem, GetParam().kind);
  const ProjectionResult result = ProjectOntoEqualities(cp->nlp(), cp->nlp().initial_point());
  EXPECT_TRUE(result.converged) << result.message << " (violation " << result.initial_violation
                                << " -> " << result.final_violation << ")";
  EXPECT_LE(result.final_violation, std::max(result.initial_violation, 1e-10));
}

INSTANTIATE_TEST_SUITE_P(AllBuiltins, BuiltinProblemSparse, ::testing::ValuesIn(AllCases()),
                         CaseName);

TEST(BuiltinCartPole, HermiteSimpsonColorCountIndependentOfIntervals) {
  auto small = Build("cart-pole", TranscriptionKind::kHermiteSimpson, 50);
  auto large = Build("cart-pole", TranscriptionKind::kHermiteSimpson, 400);
  const int colors_small = ColoredFiniteDifference(small->nlp()).num_colors();
  const int colors_large = ColoredFiniteDifference(large->nlp()).num_colors();
  EXPECT_EQ(colors_small, colors_large);
  RecordProperty("colors", colors_small);
}

}  // namespace
}  // namespace sotp::sparse
