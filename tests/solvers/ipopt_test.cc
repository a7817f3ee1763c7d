// Ipopt-specific behaviour: Hessian modes, multipliers and their sign convention, printing.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "sotp/core/errors.h"
#include "sotp/core/nlp.h"
#include "sotp/core/sparse/convert.h"
#include "sotp/solvers/registry.h"
#include "test_problems.h"

#ifdef SOTP_TEST_HAVE_IPOPT

namespace sotp::testing {
namespace {

// Central finite differences of the objective and constraints, independent of any AD.
void FiniteDifferences(Nlp& nlp, const Eigen::VectorXd& x, Eigen::VectorXd* grad,
                       Eigen::MatrixXd* jac) {
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  grad->resize(n);
  jac->resize(m, n);
  Eigen::VectorXd gp(m), gm(m);
  for (int j = 0; j < n; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    double fp = 0, fm = 0;
    ASSERT_TRUE(nlp.EvalObjective(xp.data(), &fp));
    ASSERT_TRUE(nlp.EvalObjective(xm.data(), &fm));
    ASSERT_TRUE(nlp.EvalConstraints(xp.data(), gp.data()));
    ASSERT_TRUE(nlp.EvalConstraints(xm.data(), gm.data()));
    (*grad)[j] = (fp - fm) / (2 * h);
    jac->col(j) = (gp - gm) / (2 * h);
  }
}

TEST(Ipopt, Hs071MultipliersSatisfyKktWithIpoptSigns) {
  std::unique_ptr<Nlp> nlp = MakeHs071();
  const SolveResult r = MakeSolver("ipopt")->Solve(*nlp, SolverOptions{});
  ASSERT_EQ(r.status, SolveStatus::kSolved) << r.FullReport();
  ASSERT_EQ(r.lambda.size(), 2);
  ASSERT_EQ(r.z_lower.size(), 4);
  ASSERT_EQ(r.z_upper.size(), 4);
  Eigen::VectorXd grad;
  Eigen::MatrixXd jac;
  FiniteDifferences(*nlp, r.x, &grad, &jac);
  // grad f + J^T lambda - z_L + z_U = 0 (solver.h documents this convention).
  const Eigen::VectorXd residual = grad + jac.transpose() * r.lambda - r.z_lower + r.z_upper;
  EXPECT_LT(residual.lpNorm<Eigen::Infinity>(), 1e-6) << residual.transpose();
  // The product >= 25 is active at its lower bound: lambda < 0 in this convention. x0 = 1 sits
  // at its lower bound: z_L[0] > 0. Nothing is at an upper bound.
  EXPECT_LT(r.lambda[0], -1e-3);
  EXPECT_GT(r.z_lower[0], 1e-3);
  EXPECT_LT(r.z_upper.lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_GE(r.z_lower.minCoeff(), 0.0);
  // Ipopt's published multipliers for HS071.
  EXPECT_NEAR(r.lambda[0], -0.55229366, 1e-6);
  EXPECT_NEAR(r.lambda[1], 0.16146857, 1e-6);
  EXPECT_NEAR(r.z_lower[0], 1.08787121, 1e-6);
}

TEST(Ipopt, ExactAndLimitedMemoryHessiansReachTheSameOptimum) {
  SolverOptions exact, lbfgs;
  lbfgs.hessian = SolverOptions::Hessian::kLimitedMemory;
  std::unique_ptr<Nlp> a = MakeHs071(), b = MakeHs071();
  const SolveResult ra = MakeSolver("ipopt")->Solve(*a, exact);
  const SolveResult rb = MakeSolver("ipopt")->Solve(*b, lbfgs);
  ASSERT_TRUE(ra.success()) << ra.FullReport();
  ASSERT_TRUE(rb.success()) << rb.FullReport();
  EXPECT_NEAR(ra.objective, 17.014017140224, 1e-6);
  EXPECT_NEAR(rb.objective, 17.014017140224, 1e-6);
  EXPECT_NE(ra.message.find("Hessian: exact"), std::string::npos) << ra.message;
  EXPECT_NE(rb.message.find("Hessian: limited-memory"), std::string::npos) << rb.message;
  EXPECT_GT(a->stats().hessian_evals, 0);
  EXPECT_EQ(b->stats().hessian_evals, 0);
}

// Rosenbrock with hand-written first derivatives and no Hessian.
class RosenbrockNoHessian final : public NlpFunction {
 public:
  int num_inputs() const override { return 2; }
  int num_outputs() const override { return 1; }
  bool Evaluate(const double* z, double* out) const override { return Rosenbrock{}(z, out); }
  bool EvaluateJacobian(const double* z, double* out, double* jac) const override {
    Rosenbrock{}(z, out);
    jac[0] = -2.0 * (1.0 - z[0]) - 400.0 * z[0] * (z[1] - z[0] * z[0]);
    jac[1] = 200.0 * (z[1] - z[0] * z[0]);
    return true;
  }
};

TEST(Ipopt, FallsBackToLimitedMemoryWithoutAHessian) {
  Nlp nlp;
  nlp.AddVariables("x", 2, Eigen::Vector2d::Constant(-kInf), Eigen::Vector2d::Constant(kInf),
                   Eigen::Vector2d(-1.2, 1.0));
  nlp.AddObjectiveTerm(nlp.AddFunction(std::make_shared<RosenbrockNoHessian>(), {0, 1}, "f"), 0,
                       1.0);
  nlp.Finalize();
  ASSERT_FALSE(nlp.has_hessian());
  SolverOptions o;
  o.backend_options = {{"hessian_approximation", "exact"}};  // cannot be honoured
  const SolveResult r = MakeSolver("ipopt")->Solve(nlp, o);
  ASSERT_TRUE(r.success()) << r.FullReport();
  EXPECT_NEAR(r.x[0], 1.0, 1e-6);
  EXPECT_NE(r.message.find("limited-memory"), std::string::npos) << r.message;
}

TEST(Ipopt, FixedVariablesKeepTheirValueAndGetKktMultipliers) {
  std::unique_ptr<Nlp> nlp = MakeEqualityQp(true);
  const SolveResult r = MakeSolver("ipopt")->Solve(*nlp, SolverOptions{});
  ASSERT_TRUE(r.success()) << r.FullReport();
  EXPECT_EQ(r.x[4], 0.5);
  Eigen::VectorXd grad;
  Eigen::MatrixXd jac;
  FiniteDifferences(*nlp, r.x, &grad, &jac);
  const Eigen::VectorXd residual = grad + jac.transpose() * r.lambda - r.z_lower + r.z_upper;
  EXPECT_LT(residual.lpNorm<Eigen::Infinity>(), 1e-6) << residual.transpose();
  EXPECT_GE(r.z_lower.minCoeff(), 0.0);
  EXPECT_GE(r.z_upper.minCoeff(), 0.0);
}

TEST(Ipopt, RecoversFromFailedEvaluationsByBacktracking) {
  std::unique_ptr<Nlp> nlp = MakeLogBarrier(10.0);
  const SolveResult r = MakeSolver("ipopt")->Solve(*nlp, SolverOptions{});
  ASSERT_TRUE(r.success()) << r.FullReport();
  EXPECT_NEAR(r.x[0], 1.0, 1e-6);
}

// A re-solve from the previous primal-dual point (Nlp::set_initial_multipliers): HS071 with the
// constraint sum x^2 = 40 moved to 40.5 is solved cold and from the optimum of the original
// problem with its multipliers; both reach the same point (against a cold solve, since HS071 has
// no published optimum for 40.5), the warm one in fewer iterations. Without the multipliers, a
// warm_start_init_point start from the same x has only zero multipliers to start from.
TEST(Ipopt, WarmStartFromThePreviousPrimalDualPointTakesFewerIterations) {
  std::unique_ptr<Nlp> first = MakeHs071();
  const SolveResult r0 = MakeSolver("ipopt")->Solve(*first, SolverOptions{});
  ASSERT_EQ(r0.status, SolveStatus::kSolved) << r0.FullReport();
  auto moved = [] {
    std::unique_ptr<Nlp> nlp = MakeHs071();
    nlp->SetConstraintBounds(1, 40.5, 40.5);
    return nlp;
  };
  std::unique_ptr<Nlp> cold = moved(), warm = moved();
  SolverOptions o;
  const SolveResult rc = MakeSolver("ipopt")->Solve(*cold, o);
  ASSERT_EQ(rc.status, SolveStatus::kSolved) << rc.FullReport();
  warm->set_initial_point(r0.x);
  EXPECT_FALSE(warm->has_initial_multipliers());
  warm->set_initial_multipliers({r0.lambda, r0.z_lower, r0.z_upper});
  ASSERT_TRUE(warm->has_initial_multipliers());
  o.backend_options = {{"mu_init", "1e-6"},
                       {"warm_start_bound_push", "1e-6"},
                       {"warm_start_mult_bound_push", "1e-6"}};
  const SolveResult rw = MakeSolver("ipopt")->Solve(*warm, o);
  ASSERT_EQ(rw.status, SolveStatus::kSolved) << rw.FullReport();
  EXPECT_LT((rw.x - rc.x).lpNorm<Eigen::Infinity>(), 1e-6) << rw.x.transpose();
  EXPECT_NEAR(rw.lambda[1], rc.lambda[1], 1e-5);
  EXPECT_LT(rw.iterations, rc.iterations) << "warm " << rw.iterations << ", cold " << rc.iterations;
  EXPECT_LE(rw.iterations, 4) << rw.FullReport();
  // The multipliers are what made the difference: the same start and options without them.
  std::unique_ptr<Nlp> primal = moved();
  primal->set_initial_point(r0.x);
  o.backend_options.push_back({"warm_start_init_point", "yes"});
  const SolveResult rp = MakeSolver("ipopt")->Solve(*primal, o);
  EXPECT_GT(rp.iterations, rw.iterations) << rp.FullReport();
  // A backend option can still turn the warm start off: then Ipopt starts cold from x.
  SolverOptions off;
  off.backend_options = {{"warm_start_init_point", "no"}};
  std::unique_ptr<Nlp> again = moved();
  again->set_initial_point(r0.x);
  again->set_initial_multipliers({r0.lambda, r0.z_lower, r0.z_upper});
  const SolveResult ro = MakeSolver("ipopt")->Solve(*again, off);
  ASSERT_TRUE(ro.success()) << ro.FullReport();
  EXPECT_GT(ro.iterations, rw.iterations);
}

TEST(Ipopt, BackendOptionsOverrideTheMappedFields) {
  std::unique_ptr<Nlp> nlp = MakeHs071();
  SolverOptions o;
  o.max_iterations = 1000;
  o.backend_options = {{"max_iter", "1"}};
  const SolveResult r = MakeSolver("ipopt")->Solve(*nlp, o);
  EXPECT_EQ(r.status, SolveStatus::kMaxIterations) << r.FullReport();
  EXPECT_EQ(r.iterations, 1);
}

TEST(Ipopt, VerbosityOnePrintsOneLinePerIteration) {
  std::unique_ptr<Nlp> nlp = MakeHs071();
  SolverOptions o;
  o.verbosity = 1;
  ::testing::internal::CaptureStdout();
  const SolveResult r = MakeSolver("ipopt")->Solve(*nlp, o);
  const std::string out = ::testing::internal::GetCapturedStdout();
  ASSERT_TRUE(r.success());
  int lines = 0;
  std::istringstream is(out);
  for (std::string line; std::getline(is, line);) ++lines;
  // Header, iterations 0..N, and the final summary line.
  EXPECT_EQ(lines, r.iterations + 3) << out;
  EXPECT_EQ(out.find("This program contains Ipopt"), std::string::npos) << out;  // no banner
}

TEST(Ipopt, ReportsNameTheSolverAndTheWorstRow) {
  std::unique_ptr<Nlp> nlp = MakeInfeasible();
  const SolveResult r = MakeSolver("ipopt")->Solve(*nlp, SolverOptions{});
  EXPECT_EQ(r.status, SolveStatus::kInfeasible) << r.FullReport();
  EXPECT_NE(r.BriefReport().find("ipopt: infeasible"), std::string::npos) << r.BriefReport();
  EXPECT_NE(r.FullReport().find(r.max_violation_label), std::string::npos);
  EXPECT_TRUE(r.max_violation_label == "disk" || r.max_violation_label == "sum")
      << r.max_violation_label;
}

}  // namespace
}  // namespace sotp::testing

#endif  // SOTP_TEST_HAVE_IPOPT
