// NLopt SLSQP specifics: the constraint mapping, fixed variables, no multipliers, the
// feasibility check on "converged" points, printing.

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "sotp/core/nlp.h"
#include "sotp/solvers/registry.h"
#include "test_problems.h"

#ifdef SOTP_TEST_HAVE_NLOPT

namespace sotp::testing {
namespace {

SolveResult SolveSlsqp(Nlp& nlp, const SolverOptions& options = SolverOptions{}) {
  return MakeSolver("nlopt-slsqp")->Solve(nlp, options);
}

TEST(Slsqp, HasNoMultipliersAndSaysWhatIterationsCount) {
  std::unique_ptr<Nlp> nlp = MakeHs071();
  const SolveResult r = SolveSlsqp(*nlp);
  ASSERT_EQ(r.status, SolveStatus::kSolved) << r.FullReport();
  EXPECT_EQ(r.lambda.size(), 0);
  EXPECT_EQ(r.z_lower.size(), 0);
  EXPECT_EQ(r.z_upper.size(), 0);
  EXPECT_EQ(r.iterations + 1, nlp->stats().objective_evals);  // + Solve's own at x
  EXPECT_NE(r.message.find("objective evaluations"), std::string::npos) << r.message;
}

// NLopt's SLSQP takes no multiplier guess: one set on the Nlp is ignored (the same iterates).
TEST(Slsqp, IgnoresAMultiplierGuess) {
  std::unique_ptr<Nlp> plain = MakeHs071(), guessed = MakeHs071();
  guessed->set_initial_multipliers(
      {Eigen::Vector2d(-0.5, 0.2), Eigen::Vector4d::Constant(1.0), Eigen::Vector4d::Zero()});
  const SolveResult a = MakeSolver("nlopt-slsqp")->Solve(*plain, SolverOptions{});
  const SolveResult b = MakeSolver("nlopt-slsqp")->Solve(*guessed, SolverOptions{});
  ASSERT_TRUE(a.success()) << a.FullReport();
  ASSERT_TRUE(b.success()) << b.FullReport();
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ((a.x - b.x).lpNorm<Eigen::Infinity>(), 0.0);
}

TEST(Slsqp, EliminatesFixedVariablesAndConstantRows) {
  std::unique_ptr<Nlp> nlp = MakeEqualityQp(true);
  const SolveResult r = SolveSlsqp(*nlp);
  ASSERT_TRUE(r.success()) << r.FullReport();
  EXPECT_EQ(r.x[4], 0.5);  // exactly its bound, though the initial value was 3
  EXPECT_NE(r.message.find("1 fixed variable(s) eliminated"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("1 constraint row(s) depend only on fixed variables"), std::string::npos)
      << r.message;
}

TEST(Slsqp, AllVariablesFixed) {
  Nlp nlp;
  nlp.AddVariables("x", 2, Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(1.0, 2.0),
                   Eigen::Vector2d::Zero());
  const int f = nlp.AddFunction(MakeAutoDiff<2>(SquaredNorm2{}, 2, 1), {0, 1}, "f");
  nlp.AddObjectiveTerm(f, 0, 1.0);
  const int row = nlp.AddConstraint(-kInf, 4.0, "disk");
  nlp.AddTerm(row, f, 0, 1.0);
  nlp.Finalize();
  const SolveResult r = SolveSlsqp(nlp);
  EXPECT_EQ(r.status, SolveStatus::kInfeasible) << r.FullReport();  // 1 + 4 > 4
  EXPECT_DOUBLE_EQ(r.objective, 5.0);
  EXPECT_EQ(r.max_violation_label, "disk");
}

TEST(Slsqp, StartOutsideTheBoundsIsClipped) {
  std::unique_ptr<Nlp> nlp = MakeHs071();
  nlp->set_initial_point(Eigen::Vector4d(0.0, 7.0, 5.0, 1.0));
  const SolveResult r = SolveSlsqp(*nlp);
  ASSERT_TRUE(r.success()) << r.FullReport();
  EXPECT_NEAR(r.objective, 17.014017140224, 1e-6);
}

TEST(Slsqp, ConvergedButInfeasibleIsNotSolved) {
  // A tolerance SLSQP cannot meet at its stopping point: with constraint_tolerance tiny the
  // feasibility threshold (10 x) is below what the run achieves after a handful of evaluations.
  std::unique_ptr<Nlp> nlp = MakeHs071();
  SolverOptions o;
  o.tolerance = 1e-2;  // stops early, on the relative change of f
  o.constraint_tolerance = 1e-15;
  const SolveResult r = SolveSlsqp(*nlp, o);
  if (r.max_violation > 1e-14) {
    EXPECT_FALSE(r.success()) << r.FullReport();
  } else {
    EXPECT_TRUE(r.success()) << r.FullReport();
  }
}

TEST(Slsqp, VerbosityOnePrintsEvaluations) {
  std::unique_ptr<Nlp> nlp = MakeHs071();
  SolverOptions o;
  o.verbosity = 1;
  ::testing::internal::CaptureStdout();
  const SolveResult r = SolveSlsqp(*nlp, o);
  const std::string out = ::testing::internal::GetCapturedStdout();
  ASSERT_TRUE(r.success());
  EXPECT_NE(out.find("objective"), std::string::npos) << out;
  EXPECT_NE(out.find("nlopt-slsqp: "), std::string::npos) << out;
}

}  // namespace
}  // namespace sotp::testing

#endif  // SOTP_TEST_HAVE_NLOPT
