// Every available backend on the same problems with known optima (Ceres' habit of running each
// backend through the same suites).

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <string>
#include <tuple>

#include "sotp/core/errors.h"
#include "sotp/core/nlp.h"
#include "sotp/solvers/registry.h"
#include "test_problems.h"

namespace sotp::testing {
namespace {

bool HasEqualityRows(const Nlp& nlp) {
  for (int r = 0; r < nlp.num_constraints(); ++r) {
    if (nlp.constraint_lower()[r] == nlp.constraint_upper()[r]) return true;
  }
  return false;
}

class BackendSuite : public ::testing::TestWithParam<std::tuple<std::string, int>> {
 protected:
  std::unique_ptr<NlpSolver> solver() const { return MakeSolver(std::get<0>(GetParam())); }
  KnownProblem problem() const { return KnownProblems()[std::get<1>(GetParam())]; }

  // A backend that takes inequality rows only must refuse a problem with equalities, by an
  // InputError that points to nlopt-auglag; the case is then reported (not silently skipped) as
  // unsupported and true is returned.
  bool RefusedAsUnsupported(Nlp& nlp) {
    const std::unique_ptr<NlpSolver> s = solver();
    if (s->handles_equality_constraints() || !HasEqualityRows(nlp)) return false;
    try {
      s->Solve(nlp, SolverOptions{});
      ADD_FAILURE() << s->name() << " solved a problem with equality rows instead of refusing it";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("nlopt-auglag"), std::string::npos) << msg;
      EXPECT_NE(msg.find(s->name()), std::string::npos) << msg;
    }
    RecordProperty("unsupported", "equality constraints");
    std::cout << "[ UNSUPPORTED ] " << s->name() << " refuses " << problem().name
              << ": it has equality constraints\n";
    return true;
  }
};

TEST_P(BackendSuite, ReachesKnownOptimum) {
  const KnownProblem p = problem();
  std::unique_ptr<Nlp> nlp = p.make();
  if (RefusedAsUnsupported(*nlp)) return;
  SolverOptions options;
  const SolveResult r = solver()->Solve(*nlp, options);
  SCOPED_TRACE(p.name + ": " + r.FullReport());
  ASSERT_TRUE(r.success());
  EXPECT_NEAR(r.objective, p.objective, 1e-6 * std::max(1.0, std::abs(p.objective)));
  ASSERT_EQ(r.x.size(), p.x.size());
  EXPECT_LT((r.x - p.x).lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_LE(r.max_violation, 1e-7);
  EXPECT_GT(r.iterations, 0);
  // The timing split adds up and is not negative.
  EXPECT_GE(r.wall_time_s, 0.0);
  EXPECT_GE(r.eval_time_s, 0.0);
  EXPECT_LE(r.eval_time_s, r.wall_time_s + 1e-9);
  EXPECT_NEAR(r.solver_time_s, r.wall_time_s - r.eval_time_s, 1e-9);
  EXPECT_EQ(r.solver, std::get<0>(GetParam()));
}

TEST_P(BackendSuite, LimitedMemoryAlsoConverges) {
  const KnownProblem p = problem();
  std::unique_ptr<Nlp> nlp = p.make();
  if (RefusedAsUnsupported(*nlp)) return;
  SolverOptions options;
  options.hessian = SolverOptions::Hessian::kLimitedMemory;
  const SolveResult r = solver()->Solve(*nlp, options);
  SCOPED_TRACE(p.name + ": " + r.FullReport());
  ASSERT_TRUE(r.success());
  EXPECT_NEAR(r.objective, p.objective, 1e-6 * std::max(1.0, std::abs(p.objective)));
}

TEST_P(BackendSuite, IsSilentAtVerbosityZero) {
  std::unique_ptr<Nlp> nlp = problem().make();
  if (!solver()->handles_equality_constraints() && HasEqualityRows(*nlp)) return;  // see above
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  solver()->Solve(*nlp, SolverOptions{});
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
}

std::string Name(const ::testing::TestParamInfo<std::tuple<std::string, int>>& param_info) {
  std::string s =
      std::get<0>(param_info.param) + "_" + KnownProblems()[std::get<1>(param_info.param)].name;
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

// A build with every backend switched off has nothing to instantiate.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(BackendSuite);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(BackendFailures);

INSTANTIATE_TEST_SUITE_P(
    AllAvailable, BackendSuite,
    ::testing::Combine(::testing::ValuesIn(AvailableSolverNames()),
                       ::testing::Range(0, static_cast<int>(KnownProblems().size()))),
    Name);

// Problems where the only correct answer is a failure status, never an exception.
class BackendFailures : public ::testing::TestWithParam<std::string> {};

TEST_P(BackendFailures, InfeasibleProblemIsAStatusNotAnException) {
  std::unique_ptr<Nlp> nlp = MakeInfeasible();
  SolveResult r;
  ASSERT_NO_THROW(r = MakeSolver(GetParam())->Solve(*nlp, SolverOptions{}));
  SCOPED_TRACE(r.FullReport());
  EXPECT_FALSE(r.success());
  EXPECT_GT(r.max_violation, 0.1);
  EXPECT_FALSE(r.max_violation_label.empty());
  EXPECT_FALSE(r.message.empty());
}

TEST_P(BackendFailures, UnboundedProblemIsNotASuccess) {
  Nlp nlp;
  nlp.AddVariables("x", 1, Eigen::VectorXd::Constant(1, -kInf), Eigen::VectorXd::Constant(1, kInf),
                   Eigen::VectorXd::Zero(1));
  nlp.AddObjectiveLinearTerm(0, 1.0);  // min x
  nlp.Finalize();
  const SolveResult r = MakeSolver(GetParam())->Solve(nlp, SolverOptions{});
  EXPECT_FALSE(r.success()) << r.FullReport();
}

TEST_P(BackendFailures, IterationLimit) {
  // HS071 has an equality row; the inequality-only backends get the cut Rosenbrock instead.
  const bool equalities = MakeSolver(GetParam())->handles_equality_constraints();
  std::unique_ptr<Nlp> nlp = equalities ? MakeHs071() : MakeConstrainedRosenbrock();
  SolverOptions options;
  options.max_iterations = 2;
  const SolveResult r = MakeSolver(GetParam())->Solve(*nlp, options);
  SCOPED_TRACE(r.FullReport());
  EXPECT_EQ(r.status, SolveStatus::kMaxIterations);
  EXPECT_EQ(r.x.size(), nlp->num_variables());
}

TEST_P(BackendFailures, EqualityRowsAreRefusedOnlyByInequalityOnlyBackends) {
  std::unique_ptr<Nlp> nlp = MakeEqualityQp(false);
  const std::unique_ptr<NlpSolver> s = MakeSolver(GetParam());
  if (s->handles_equality_constraints()) {
    EXPECT_TRUE(s->Solve(*nlp, SolverOptions{}).success());
    return;
  }
  try {
    s->Solve(*nlp, SolverOptions{});
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("inequality constraints only"), std::string::npos) << msg;
    EXPECT_NE(msg.find("2 equality row(s)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'sum'"), std::string::npos) << msg;  // the first equality row's label
    EXPECT_NE(msg.find("nlopt-auglag"), std::string::npos) << msg;
  }
}

TEST_P(BackendFailures, WallTimeLimit) {
  // 20 ms per evaluation and a 0.2 s limit: the backend's own set-up (about 35 ms for Ipopt
  // under make sanitize) stays a small share of the time.
  std::unique_ptr<Nlp> nlp = MakeSlowRosenbrock(20);
  SolverOptions options;
  options.max_wall_time_s = 0.2;
  const SolveResult r = MakeSolver(GetParam())->Solve(*nlp, options);
  SCOPED_TRACE(r.FullReport());
  EXPECT_EQ(r.status, SolveStatus::kMaxTime);
  EXPECT_LT(r.wall_time_s, 1.0);
  // Nearly all of the time is spent sleeping inside the callbacks.
  EXPECT_GT(r.eval_time_s, 0.5 * r.wall_time_s);
}

TEST_P(BackendFailures, EvaluationFailureAtTheStart) {
  std::unique_ptr<Nlp> nlp = MakeLogBarrier(-1.0);
  SolveResult r;
  ASSERT_NO_THROW(r = MakeSolver(GetParam())->Solve(*nlp, SolverOptions{}));
  SCOPED_TRACE(r.FullReport());
  EXPECT_EQ(r.status, SolveStatus::kEvaluationError);
  EXPECT_TRUE(std::isnan(r.objective));
}

TEST_P(BackendFailures, ThrowingCallbackIsAStatusNotAnException) {
  std::unique_ptr<Nlp> nlp = MakeThrowing(1.0);  // throws on the way from 0 to the optimum 5
  SolveResult r;
  ASSERT_NO_THROW(r = MakeSolver(GetParam())->Solve(*nlp, SolverOptions{}));
  SCOPED_TRACE(r.FullReport());
  EXPECT_EQ(r.status, SolveStatus::kEvaluationError);
  EXPECT_NE(r.message.find("deliberate test exception"), std::string::npos) << r.message;
}

TEST_P(BackendFailures, UnfinalizedNlpIsAnInputError) {
  Nlp nlp;
  nlp.AddVariables("x", 1, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1),
                   Eigen::VectorXd::Zero(1));
  EXPECT_THROW(MakeSolver(GetParam())->Solve(nlp, SolverOptions{}), InputError);
}

TEST(NlpMultiplierGuess, WrongSizesAndNonFiniteEntriesAreInputErrorsNamingTheVector) {
  std::unique_ptr<Nlp> nlp = MakeHs071();  // 4 variables, 2 rows
  const Eigen::Vector4d z = Eigen::Vector4d::Zero();
  auto message = [&](const NlpMultipliers& m) {
    try {
      nlp->set_initial_multipliers(m);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({Eigen::Vector3d::Zero(), z, z}).find("lambda has size 3, expected 2"),
            std::string::npos);
  EXPECT_NE(message({Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), z}).find("z_lower"),
            std::string::npos);
  EXPECT_NE(message({Eigen::Vector2d(0, NAN), z, z}).find("lambda has a non-finite entry"),
            std::string::npos);
  EXPECT_FALSE(nlp->has_initial_multipliers());
  // Bound multipliers are clamped at zero from below (they are >= 0 by convention).
  nlp->set_initial_multipliers({Eigen::Vector2d(-1, 2), Eigen::Vector4d(-1, 0, 3, 0), z});
  ASSERT_TRUE(nlp->has_initial_multipliers());
  EXPECT_EQ(nlp->initial_multipliers().z_lower, Eigen::Vector4d(0, 0, 3, 0));
  EXPECT_EQ(nlp->initial_multipliers().lambda, Eigen::Vector2d(-1, 2));
  nlp->clear_initial_multipliers();
  EXPECT_FALSE(nlp->has_initial_multipliers());
}

INSTANTIATE_TEST_SUITE_P(AllAvailable, BackendFailures, ::testing::ValuesIn(AvailableSolverNames()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           std::string s = param_info.param;
                           for (char& c : s) {
                             if (c == '-') c = '_';
                           }
                           return s;
                         });

}  // namespace
}  // namespace sotp::testing
