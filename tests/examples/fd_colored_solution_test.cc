// Issue 3 acceptance: solving every built-in problem with colored finite-difference Jacobians
// (derivatives: fd-colored) reaches the same optimum as exact AD within 1e-6 relative.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sotp/examples/problems.h"
#include "sotp/solvers/ocp_solve.h"

namespace sotp {
namespace {

class FdColoredSolution : public ::testing::TestWithParam<std::string> {};

OcpSolveReport Solve(const examples::BuiltinProblem& b, DerivativeMode mode) {
  OcpSolveOptions o;
  o.transcription = TranscriptionKind::kHermiteSimpson;
  o.intervals = b.default_intervals;
  o.derivatives = mode;
  // fd-colored forces the limited-memory Hessian; use it for AD too so both runs are the same
  // algorithm and only the Jacobian differs.
  o.solver_options.hessian = SolverOptions::Hessian::kLimitedMemory;
  o.solver_options.tolerance = 1e-10;
  o.solver_options.max_iterations = 3000;
  return SolveOcp(b.problem, o);
}

TEST_P(FdColoredSolution, SameObjectiveAsAd) {
  const examples::BuiltinProblem b = examples::MakeProblem(GetParam());
  const OcpSolveReport ad = Solve(b, DerivativeMode::kAd);
  const OcpSolveReport fd = Solve(b, DerivativeMode::kFdColored);
  ASSERT_TRUE(ad.success()) << ad.result.FullReport();
  ASSERT_TRUE(fd.success()) << fd.result.FullReport();
  EXPECT_GT(fd.colors, 0);
  const double rel = std::abs(fd.objective - ad.objective) / std::max(1.0, std::abs(ad.objective));
  RecordProperty("relative_difference", std::to_string(rel));
  RecordProperty("colors", fd.colors);
  EXPECT_LE(rel, 1e-6) << "ad " << ad.objective << " fd-colored " << fd.objective;
}

INSTANTIATE_TEST_SUITE_P(Builtins, FdColoredSolution, ::testing::ValuesIn(examples::ProblemNames()),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (char& c : n) {
                             if (c == '-') c = '_';
                           }
                           return n;
                         });

}  // namespace
}  // namespace sotp
