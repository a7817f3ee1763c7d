// Known-answer suite: every built-in problem with a reference value, under every transcription
// and the backends that take it where the size allows, solved through the one-call driver
// (SolveOcp), and the two backends against each other on the same NLP.
//
// Tolerances are the issue's (relative): block-move 1e-6, lq-scalar 1e-8, Bryson–Denham 1e-3,
// brachistochrone tf 1e-4, double integrator 1e-3, robot arm 1e-3. Hermite–Simpson meets them on
// the meshes below; trapezoidal collocation is second order, so it gets finer meshes (never a
// looser tolerance). Measured relative errors (Ipopt, tol 1e-10) on this build, for the record:
//
//   problem            HS N: error          trapezoidal N: error
//   block-move         20: 4e-16            5000: 1.6e-7   (2000: 1.0e-6, too close to call)
//   lq-scalar          40: 6.0e-10          8000: ~3e-9    (5000: 8.2e-9)
//   bryson-denham      20: 7.5e-6           160: 3.5e-4    (80: 1.4e-3)
//   brachistochrone    20: 1.8e-6           80: 2.1e-5     (40: 7.9e-5)
//   double-integrator  20: 8.5e-9           80: 3.1e-4     (40: 1.25e-3)
//   robot-arm          20: 7.5e-5           80: 2.4e-4     (40: 1.3e-3)
//
// hermite-simpson-compressed gives the separated form's solution (same errors, same meshes);
// radau (K = 3) at 20 intervals: block-move 1.1e-14, lq-scalar 3.3e-11, bryson-denham 1.9e-5,
// brachistochrone 1.7e-6 (the reference's own last digit; 1.7e-6 at 10 intervals too),
// double-integrator 7.8e-9, robot-arm 3.0e-5 (10 intervals: 4.6e-4).
//
// nlopt-slsqp is dense (O(n^3) per iteration): it gets the reference checks only where
// <= 40 intervals meet the tolerance, and the Ipopt comparison on meshes chosen to keep each
// case within a few seconds (robot-arm Hermite–Simpson at 40 intervals takes 180 s with SLSQP,
// cart-pole 54 s, brachistochrone 15 s; at 20 intervals 7.8 s, 2.5 s and 1.2 s).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "sotp/core/errors.h"
#include "sotp/examples/problems.h"
#include "sotp/solvers/ocp_solve.h"

namespace sotp {
namespace {

constexpr TranscriptionKind kHS = TranscriptionKind::kHermiteSimpson;
constexpr TranscriptionKind kTrap = TranscriptionKind::kTrapezoidal;
constexpr TranscriptionKind kHSC = TranscriptionKind::kHermiteSimpsonCompressed;
constexpr TranscriptionKind kRadau = TranscriptionKind::kRadau;  // degree 3

struct Case {
  std::string problem;
  TranscriptionKind kind;
  std::string solver;
  int intervals;
  double tolerance;  // relative, on the objective
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.problem << " / " << ToString(c.kind) << " / " << c.solver << " / " << c.intervals
      << " intervals / tol " << c.tolerance;
}

std::string CaseName(const std::string& problem, TranscriptionKind kind, const std::string& solver,
                     int intervals) {
  std::string n = problem + "_" + ToString(kind) + "_" + solver + "_" + std::to_string(intervals);
  for (char& c : n) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return n;
}

OcpSolveReport Solve(const examples::BuiltinProblem& bp, TranscriptionKind kind,
                     const std::string& solver, int intervals) {
  OcpSolveOptions o;
  o.transcription = kind;
  o.intervals = intervals;
  o.solver = solver;
  o.solver_options.tolerance = 1e-10;
  return SolveOcp(bp.problem, o);
}

// The issue's tolerances, stated here so that editing a problem cannot loosen its test.
const std::vector<Case>& ReferenceCases() {
  static const std::vector<Case> cases = {
      {"block-move", kHS, "ipopt", 20, 1e-6},
      {"block-move", kHS, "nlopt-slsqp", 20, 1e-6},
      {"block-move", kTrap, "ipopt", 5000, 1e-6},
      {"lq-scalar", kHS, "ipopt", 40, 1e-8},
      {"lq-scalar", kHS, "nlopt-slsqp", 40, 1e-8},
      {"lq-scalar", kTrap, "ipopt", 8000, 1e-8},
      {"bryson-denham", kHS, "ipopt", 20, 1e-3},
      {"bryson-denham", kHS, "nlopt-slsqp", 20, 1e-3},
      {"bryson-denham", kTrap, "ipopt", 160, 1e-3},
      {"brachistochrone", kHS, "ipopt", 20, 1e-4},
      {"brachistochrone", kHS, "nlopt-slsqp", 20, 1e-4},
      {"brachistochrone", kTrap, "ipopt", 80, 1e-4},
      {"double-integrator", kHS, "ipopt", 20, 1e-3},
      {"double-integrator", kHS, "nlopt-slsqp", 20, 1e-3},
      {"double-integrator", kTrap, "ipopt", 80, 1e-3},
      {"robot-arm", kHS, "ipopt", 20, 1e-3},
      {"robot-arm", kHS, "ipopt", 50, 1e-3},
      {"robot-arm", kTrap, "ipopt", 80, 1e-3},
      // The compressed Hermite-Simpson and Radau (degree 3) transcriptions.
      {"block-move", kHSC, "ipopt", 20, 1e-6},
      {"lq-scalar", kHSC, "ipopt", 40, 1e-8},
      {"bryson-denham", kHSC, "ipopt", 20, 1e-3},
      {"brachistochrone", kHSC, "ipopt", 20, 1e-4},
      {"double-integrator", kHSC, "ipopt", 20, 1e-3},
      {"robot-arm", kHSC, "ipopt", 20, 1e-3},
      {"block-move", kRadau, "ipopt", 20, 1e-6},
      {"lq-scalar", kRadau, "ipopt", 20, 1e-8},
      {"bryson-denham", kRadau, "ipopt", 20, 1e-3},
      {"brachistochrone", kRadau, "ipopt", 20, 1e-4},
      {"double-integrator", kRadau, "ipopt", 20, 1e-3},
      {"robot-arm", kRadau, "ipopt", 20, 1e-3},
      // The L-BFGS preset on the Hermite-Simpson meshes above (same NLPs, other Hessian).
      {"block-move", kHS, "ipopt-lbfgs", 20, 1e-6},
      {"lq-scalar", kHS, "ipopt-lbfgs", 40, 1e-8},
      {"bryson-denham", kHS, "ipopt-lbfgs", 20, 1e-3},
      {"brachistochrone", kHS, "ipopt-lbfgs", 20, 1e-4},
      {"double-integrator", kHS, "ipopt-lbfgs", 20, 1e-3},
      {"robot-arm", kHS, "ipopt-lbfgs", 20, 1e-3},
  };
  return cases;
}

class KnownOptimum : public ::testing::TestWithParam<Case> {};

TEST_P(KnownOptimum, MatchesTheReference) {
  const Case& c = GetParam();
  const examples::BuiltinProblem bp = examples::MakeProblem(c.problem);
  ASSERT_TRUE(bp.reference.has_value());
  const OcpSolveReport rep = Solve(bp, c.kind, c.solver, c.intervals);
  SCOPED_TRACE(rep.result.FullReport());
  ASSERT_TRUE(rep.success());
  const double ref = *bp.reference;
  EXPECT_LE(std::abs(rep.objective - ref), c.tolerance * std::abs(ref))
      << c.problem << ": J = " << rep.objective << ", reference " << ref;
  // Minimum-time problems: the objective is tf, and the reconstruction agrees.
  const Phase& ph = bp.problem.phases[0];
  if (!ph.tf.fixed()) {
    EXPECT_NEAR(rep.solution.phases[0].tf, rep.objective, 1e-12 * ref);
    EXPECT_LE(std::abs(rep.solution.phases[0].tf - ref), c.tolerance * ref);
  }
  EXPECT_LT(rep.max_defect, 1e-7);
  EXPECT_LT(rep.result.max_violation, 1e-7) << rep.result.max_violation_label;
  EXPECT_EQ(rep.problem->total_intervals(), c.intervals);
}

INSTANTIATE_TEST_SUITE_P(Builtins, KnownOptimum, ::testing::ValuesIn(ReferenceCases()),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                           const Case& c = param_info.param;
                           return CaseName(c.problem, c.kind, c.solver, c.intervals);
                         });

// nlopt-slsqp and Ipopt on the same NLP reach the same optimum within 1e-5 relative.
struct Pair {
  std::string problem;
  TranscriptionKind kind;
  int intervals;  // <= 40
};

void PrintTo(const Pair& c, std::ostream* os) {
  *os << c.problem << " / " << ToString(c.kind) << " / " << c.intervals << " intervals";
}

const std::vector<Pair>& PairCases() {
  static const std::vector<Pair> cases = {
      {"block-move", kHS, 40},        {"block-move", kTrap, 40},
      {"lq-scalar", kHS, 40},         {"lq-scalar", kTrap, 40},
      {"bryson-denham", kHS, 40},     {"bryson-denham", kTrap, 40},
      {"brachistochrone", kHS, 20},   {"brachistochrone", kTrap, 40},
      {"double-integrator", kHS, 40}, {"double-integrator", kTrap, 40},
      {"robot-arm", kHS, 10},         {"robot-arm", kTrap, 20},
      {"cart-pole", kHS, 20},         {"cart-pole", kTrap, 40},
  };
  return cases;
}

class SlsqpMatchesIpopt : public ::testing::TestWithParam<Pair> {};

TEST_P(SlsqpMatchesIpopt, SameOptimumOnTheSameNlp) {
  const Pair& c = GetParam();
  ASSERT_LE(c.intervals, 40);
  const examples::BuiltinProblem bp = examples::MakeProblem(c.problem);
  const OcpSolveReport ipopt = Solve(bp, c.kind, "ipopt", c.intervals);
  const OcpSolveReport slsqp = Solve(bp, c.kind, "nlopt-slsqp", c.intervals);
  ASSERT_TRUE(ipopt.success()) << ipopt.result.FullReport();
  ASSERT_TRUE(slsqp.success()) << slsqp.result.FullReport();
  EXPECT_LE(std::abs(slsqp.objective - ipopt.objective), 1e-5 * std::abs(ipopt.objective))
      << "ipopt " << ipopt.objective << ", slsqp " << slsqp.objective;
  EXPECT_LT(slsqp.result.max_violation, 1e-6) << slsqp.result.max_violation_label;
  EXPECT_EQ(slsqp.result.solver, "nlopt-slsqp");
  EXPECT_EQ(ipopt.result.solver, "ipopt");
}

INSTANTIATE_TEST_SUITE_P(Builtins, SlsqpMatchesIpopt, ::testing::ValuesIn(PairCases()),
                         [](const ::testing::TestParamInfo<Pair>& param_info) {
                           const Pair& c = param_info.param;
                           return CaseName(c.problem, c.kind, "both", c.intervals);
                         });

// What docs/framework.md ("Solver backends") says of the other NLopt backends on the OCPs:
// MMA and CCSAQ refuse every collocation NLP (its defects are equality rows), and the augmented
// Lagrangian reaches block-move's optimum given enough evaluations.
TEST(OtherBackends, MmaAndCcsaqRefuseEveryBuiltinProblem) {
  for (const std::string& name : examples::ProblemNames()) {
    for (const char* solver : {"nlopt-mma", "nlopt-ccsaq"}) {
      try {
        Solve(examples::MakeProblem(name), kHS, solver, 5);
        ADD_FAILURE() << solver << " did not refuse " << name;
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("nlopt-auglag"), std::string::npos) << e.what();
      }
    }
  }
}

TEST(OtherBackends, AugmentedLagrangianReachesBlockMove) {
  OcpSolveOptions o;
  o.intervals = 10;
  o.solver = "nlopt-auglag";
  o.solver_options.tolerance = 1e-6;
  o.solver_options.max_iterations = 100000;
  const OcpSolveReport rep = SolveOcp(examples::MakeBlockMove().problem, o);
  ASSERT_TRUE(rep.success()) << rep.result.FullReport();
  EXPECT_NEAR(rep.objective, 12.0, 12.0 * 1e-6);
  EXPECT_LT(rep.result.max_violation, 1e-7);
}

TEST(BuiltinProblems, RegistryListsTheSevenProblemsWithTheIssuesReferences) {
  const std::vector<std::string> expected = {
      "block-move",        "lq-scalar", "bryson-denham", "brachistochrone",
      "double-integrator", "robot-arm", "cart-pole"};
  EXPECT_EQ(examples::ProblemNames(), expected);
  for (const auto& name : expected) {
    const examples::BuiltinProblem bp = examples::MakeProblem(name);
    EXPECT_EQ(bp.name, name);
    EXPECT_EQ(bp.problem.name, name);
    EXPECT_NO_THROW(bp.problem.Validate()) << name;
    EXPECT_FALSE(bp.description.empty()) << name;
    EXPECT_GE(bp.default_intervals, 1) << name;
  }
  // ../shared/REFERENCES.md values.
  EXPECT_DOUBLE_EQ(*examples::MakeProblem("block-move").reference, 12.0);
  EXPECT_NEAR(*examples::MakeProblem("lq-scalar").reference, 0.65651764, 1e-8);
  EXPECT_DOUBLE_EQ(*examples::MakeProblem("bryson-denham").reference, 4.0);
  EXPECT_DOUBLE_EQ(*examples::MakeProblem("brachistochrone").reference, 1.8016);
  EXPECT_DOUBLE_EQ(*examples::MakeProblem("double-integrator").reference, 0.25);
  EXPECT_DOUBLE_EQ(*examples::MakeProblem("robot-arm").reference, 9.14138);
  EXPECT_FALSE(examples::MakeProblem("cart-pole").reference.has_value());
  EXPECT_TRUE(examples::MakeProblem("double-integrator").problem.maximize);
}

TEST(BuiltinProblems, UnknownNameNamesTheValueAndTheKnownOnes) {
  try {
    examples::MakeProblem("no-such-problem");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("no-such-problem"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cart-pole"), std::string::npos) << msg;
  }
}

TEST(BuiltinProblems, LqScalarExactStateMeetsTheBoundaryConditionsAndOde) {
  EXPECT_DOUBLE_EQ(examples::LqScalarExactState(0.0), 1.0);
  EXPECT_NEAR(examples::LqScalarExactState(1.0), 0.0, 1e-15);
  const double h = 1e-4;
  for (double t : {0.2, 0.5, 0.9}) {  // x'' = x
    const double xpp = (examples::LqScalarExactState(t + h) - 2 * examples::LqScalarExactState(t) +
                        examples::LqScalarExactState(t - h)) /
                       (h * h);
    EXPECT_NEAR(xpp, examples::LqScalarExactState(t), 1e-6);
  }
}

}  // namespace
}  // namespace sotp
