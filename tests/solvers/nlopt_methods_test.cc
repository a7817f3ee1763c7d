// The NLopt backends beyond SLSQP (nlopt-auglag with each inner optimizer, nlopt-mma,
// nlopt-ccsaq) and the ipopt-lbfgs preset: what each one is for, its options, and its refusals.
// The shared known-optimum suite (backend_suite_test.cc) runs all of them as well.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "sotp/core/errors.h"
#include "sotp/core/nlp.h"
#include "sotp/solvers/registry.h"
#include "test_problems.h"

namespace sotp::testing {
namespace {

std::string ValidationError(const std::string& solver,
                            std::vector<std::pair<std::string, std::string>> backend_options) {
  SolverOptions options;
  options.backend_options = std::move(backend_options);
  try {
    MakeSolver(solver)->ValidateOptions(options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool Contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

#ifdef SOTP_TEST_HAVE_NLOPT

// Every inner optimizer of the augmented Lagrangian reaches HS071's optimum (equality and
// inequality rows). Measured: slsqp and lbfgs to ~1e-9 in f, mma to ~1e-8.
TEST(NloptAuglag, EveryInnerOptimizerReachesHs071) {
  for (const char* inner : {"slsqp", "lbfgs", "mma"}) {
    std::unique_ptr<Nlp> nlp = MakeHs071();
    SolverOptions options;
    options.backend_options = {{"inner", inner}};
    const SolveResult r = MakeSolver("nlopt-auglag")->Solve(*nlp, options);
    SCOPED_TRACE(std::string("inner ") + inner + ": " + r.FullReport());
    ASSERT_TRUE(r.success());
    EXPECT_NEAR(r.objective, 17.014017140224, 1e-6 * 17.0);
    EXPECT_LT((r.x - Hs071Solution()).lpNorm<Eigen::Infinity>(), 1e-4);
    EXPECT_LE(r.max_violation, 1e-7);
  }
}

TEST(NloptAuglag, InnerOptionIsChecked) {
  const std::string m = ValidationError("nlopt-auglag", {{"inner", "bfgs"}});
  EXPECT_TRUE(Contains(m, "nlopt-auglag option 'inner' = 'bfgs'")) << m;
  EXPECT_TRUE(Contains(m, "lbfgs, slsqp or mma")) << m;
  // `inner` belongs to the augmented Lagrangian only.
  const std::string other = ValidationError("nlopt-mma", {{"inner", "lbfgs"}});
  EXPECT_TRUE(Contains(other, "unknown nlopt-mma option 'inner'")) << other;
}

TEST(NloptMethods, UnknownOptionNamesItAndSuggestsSimilarOnes) {
  for (const char* solver : {"nlopt-slsqp", "nlopt-auglag", "nlopt-mma", "nlopt-ccsaq"}) {
    const std::string m = ValidationError(solver, {{"ftol_rell", "1e-6"}});
    EXPECT_TRUE(Contains(m, std::string("unknown ") + solver + " option 'ftol_rell'")) << m;
    EXPECT_TRUE(Contains(m, "similar options: ftol_rel")) << m;
    EXPECT_TRUE(Contains(m, "known options: ")) << m;
  }
  const std::string far = ValidationError("nlopt-mma", {{"zzz", "1"}});
  EXPECT_FALSE(Contains(far, "similar options")) << far;
  const std::string common = ValidationError("nlopt-slsqp", {{"max_iteration", "10"}});
  EXPECT_TRUE(Contains(common, "similar options: max_iterations")) << common;
  const std::string inner = ValidationError("nlopt-auglag", {{"iner", "mma"}});
  EXPECT_TRUE(Contains(inner, "similar options: inner")) << inner;
}

// MMA and CCSAQ on inequality-constrained problems: the cut Rosenbrock (a strictly active
// nonlinear inequality) and a two-sided linear box.
TEST(NloptCcsa, SolveInequalityProblems) {
  for (const char* solver : {"nlopt-mma", "nlopt-ccsaq"}) {
    std::unique_ptr<Nlp> rosen = MakeConstrainedRosenbrock();
    const SolveResult r = MakeSolver(solver)->Solve(*rosen, SolverOptions{});
    SCOPED_TRACE(std::string(solver) + ": " + r.FullReport());
    ASSERT_TRUE(r.success());
    EXPECT_NEAR(r.objective, 0.25, 1e-7);
    EXPECT_LT((r.x - Eigen::Vector2d(0.5, 0.25)).lpNorm<Eigen::Infinity>(), 1e-6);
    std::unique_ptr<Nlp> box = MakeTwoSidedQp(1.0);
    const SolveResult b = MakeSolver(solver)->Solve(*box, SolverOptions{});
    ASSERT_TRUE(b.success()) << b.FullReport();
    EXPECT_NEAR(b.objective, 2.5, 1e-7);
  }
}

// Fixed variables (equal bounds) are not equality rows: they are eliminated, and MMA takes the
// problem as long as no row is an equality.
TEST(NloptCcsa, FixedVariablesAreNotEqualities) {
  Nlp nlp;
  nlp.AddVariables("x", 2, Eigen::Vector2d(-10.0, 0.5), Eigen::Vector2d(10.0, 0.5),
                   Eigen::Vector2d(0.0, 0.5));
  const int f = nlp.AddFunction(MakeAutoDiff<2>(SquaredNorm2{}, 2, 1), {0, 1}, "norm");
  nlp.AddObjectiveTerm(f, 0, 1.0);
  const int r = nlp.AddConstraint(1.0, kInf, "sum");  // x0 + x1 >= 1: x0 = 0.5
  nlp.AddLinearTerm(r, 0, 1.0);
  nlp.AddLinearTerm(r, 1, 1.0);
  nlp.Finalize();
  const SolveResult s = MakeSolver("nlopt-mma")->Solve(nlp, SolverOptions{});
  ASSERT_TRUE(s.success()) << s.FullReport();
  EXPECT_NEAR(s.x[0], 0.5, 1e-6);
  EXPECT_EQ(s.x[1], 0.5);
}

#endif  // SOTP_TEST_HAVE_NLOPT

#ifdef SOTP_TEST_HAVE_IPOPT

// ipopt-lbfgs is Ipopt with the limited-memory Hessian whatever SolverOptions::hessian says,
// and the same optimum as ipopt.
TEST(IpoptLbfgs, IsIpoptWithTheLimitedMemoryHessian) {
  std::unique_ptr<Nlp> a = MakeHs071(), b = MakeHs071();
  const SolveResult exact = MakeSolver("ipopt")->Solve(*a, SolverOptions{});
  const SolveResult lbfgs = MakeSolver("ipopt-lbfgs")->Solve(*b, SolverOptions{});
  ASSERT_TRUE(exact.success()) << exact.FullReport();
  ASSERT_TRUE(lbfgs.success()) << lbfgs.FullReport();
  EXPECT_TRUE(Contains(exact.message, "[Hessian: exact]")) << exact.message;
  EXPECT_TRUE(Contains(lbfgs.message, "[Hessian: limited-memory]")) << lbfgs.message;
  EXPECT_EQ(lbfgs.solver, "ipopt-lbfgs");
  EXPECT_LT((exact.x - lbfgs.x).lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_EQ(b->stats().hessian_evals, 0);
}

TEST(IpoptLbfgs, RefusesToChooseTheHessianAndChecksOtherOptionsLikeIpopt) {
  const std::string m = ValidationError("ipopt-lbfgs", {{"hessian_approximation", "exact"}});
  EXPECT_TRUE(Contains(m, "hessian_approximation")) << m;
  EXPECT_TRUE(Contains(m, "ipopt-lbfgs")) << m;
  const std::string typo = ValidationError("ipopt-lbfgs", {{"mu_strategi", "adaptive"}});
  EXPECT_TRUE(Contains(typo, "unknown Ipopt option 'mu_strategi'")) << typo;
  EXPECT_TRUE(Contains(typo, "mu_strategy")) << typo;
  EXPECT_EQ(ValidationError("ipopt-lbfgs", {{"mu_strategy", "adaptive"}}), "");
}

#endif  // SOTP_TEST_HAVE_IPOPT

}  // namespace
}  // namespace sotp::testing
