// Measured order of accuracy on lq-scalar (x* = sinh(1 - t) / sinh 1, not a polynomial): the
// max state error falls like h^4 for Hermite–Simpson at its collocation points, h^3 for its
// cubic interpolant (see the note at the test), and h^2 for trapezoidal collocation; J matches
// coth(1)/2 within 1e-8 relative at 40 Hermite–Simpson intervals. Cart-pole has no published
// optimum: its Hermite–Simpson objective at N and 2N intervals must agree within 1e-6 relative
// (self-convergence).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "fitted_order.h"
#include "sotp/examples/problems.h"
#include "sotp/solvers/registry.h"
#include "sotp/transcription/transcription.h"

namespace sotp {
namespace {

// Measured: HS objectives at 50/100/200/400 intervals 58.80764217, 58.80766609, 58.80766738,
// 58.80766745, so N = 100 vs 200 differ by 2.2e-8 relative (N = 50 vs 100: 4.1e-7).
constexpr int kCartPoleN = 100;

struct SolvedRun {
  double objective = 0.0;
  Solution solution;
  SolveResult result;
};

SolvedRun SolveBuiltin(const examples::BuiltinProblem& bp, TranscriptionKind kind, int intervals,
                       double tolerance) {
  auto cp = MakeTranscription(kind)->Build(bp.problem, {Mesh::Uniform(intervals)});
  SolverOptions options;
  options.tolerance = tolerance;
  options.constraint_tolerance = 1e-12;
  SolvedRun run;
  run.result = MakeSolver("ipopt")->Solve(cp->nlp(), options);
  EXPECT_TRUE(run.result.success()) << run.result.FullReport();
  run.objective = cp->Objective(run.result.x);
  run.solution = cp->Reconstruct(run.result.x);
  return run;
}

// Max |x~(t) - x*(t)| over 2001 points, x~ the method's own interpolant (PhaseSolution::State).
double MaxInterpolantError(const PhaseSolution& ps) {
  double worst = 0.0;
  for (int i = 0; i <= 2000; ++i) {
    const double t = i / 2000.0;
    worst = std::max(worst, std::abs(ps.State(t)[0] - examples::LqScalarExactState(t)));
  }
  return worst;
}

// Max error of the NLP's own states: at the nodes and (Hermite–Simpson) the midpoints.
double MaxCollocationPointError(const PhaseSolution& ps) {
  double worst = 0.0;
  for (int k = 0; k <= ps.intervals(); ++k) {
    worst = std::max(worst, std::abs(ps.x(0, k) - examples::LqScalarExactState(ps.t[k])));
    if (k < ps.intervals() && ps.xm.cols() > 0) {
      const double tm = 0.5 * (ps.t[k] + ps.t[k + 1]);
      worst = std::max(worst, std::abs(ps.xm(0, k) - examples::LqScalarExactState(tm)));
    }
  }
  return worst;
}

using testing_support::FittedOrder;

struct OrderCase {
  TranscriptionKind kind;
  bool interpolant;       // error of the interpolant on a fine grid, else at collocation points
  double expected_order;  // asserted within +-0.5
};

void PrintTo(const OrderCase& c, std::ostream* os) {
  *os << ToString(c.kind) << (c.interpolant ? " interpolant" : " collocation points") << ", order "
      << c.expected_order;
}

class ConvergenceOrder : public ::testing::TestWithParam<OrderCase> {};

// Measured on this build (Ipopt, tol 1e-12), max state error at N = 5, 10, 20, 40, 80:
//   Hermite–Simpson, nodes and midpoints: 4.7e-6, 3.5e-7, 2.4e-8, 1.6e-9, 1.0e-10 (order 3.9)
//   Hermite–Simpson, interpolant:         8.2e-5, 1.0e-5, 1.3e-6, 1.6e-7, 2.0e-8  (order 3.0)
//   trapezoidal, interpolant:             7.5e-3, 2.2e-3, 5.8e-4, 1.5e-4, 3.8e-5  (order 1.9)
// The issue expects order ~4 for the Hermite–Simpson *interpolant*; it is 3, and this is the
// method, not the code: the KKT conditions of the separated NLP on lq-scalar give
// u_m = lambda_k and u_k = (lambda_{k-1} + lambda_k) / 2 + O(h^2), so the controls (here equal
// to the state rates) carry an O(h^2) error with the pattern (e, -e/2, e) at (node, midpoint,
// node). Simpson's rule annihilates that pattern, so the states at the collocation points stay
// fourth order (and J too), but the cubic interpolant integrates the quadratic through those
// rates and picks up O(h^2) * h = O(h^3) between the points. Reported to the lead.
TEST_P(ConvergenceOrder, LqScalarStateErrorFallsWithTheMeasuredOrder) {
  const OrderCase c = GetParam();
  const examples::BuiltinProblem bp = examples::MakeLqScalar();
  const std::vector<int> meshes = {5, 10, 20, 40};
  std::vector<double> errors;
  std::string table;
  for (int n : meshes) {
    const SolvedRun run = SolveBuiltin(bp, c.kind, n, 1e-12);
    const PhaseSolution& ps = run.solution.phases[0];
    errors.push_back(c.interpolant ? MaxInterpolantError(ps) : MaxCollocationPointError(ps));
    char line[96];
    std::snprintf(line, sizeof(line), "  N = %2d: max state error %.3e\n", n, errors.back());
    table += line;
  }
  const double order = FittedOrder(meshes, errors);
  RecordProperty("fitted_order", std::to_string(order));
  EXPECT_NEAR(order, c.expected_order, 0.5) << ToString(c.kind) << "\n" << table;
  // Each halving of h helps by at least 2^(p - 1).
  for (size_t i = 1; i < errors.size(); ++i) {
    EXPECT_GT(errors[i - 1] / errors[i], std::pow(2.0, c.expected_order - 1.0)) << table;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Methods, ConvergenceOrder,
    ::testing::Values(OrderCase{TranscriptionKind::kHermiteSimpson, false, 4.0},
                      OrderCase{TranscriptionKind::kHermiteSimpson, true, 3.0},
                      OrderCase{TranscriptionKind::kTrapezoidal, false, 2.0},
                      OrderCase{TranscriptionKind::kTrapezoidal, true, 2.0}),
    [](const ::testing::TestParamInfo<OrderCase>& param_info) {
      return std::string(param_info.param.kind == TranscriptionKind::kHermiteSimpson
                             ? "HermiteSimpson"
                             : "Trapezoidal") +
             (param_info.param.interpolant ? "_Interpolant" : "_CollocationPoints");
    });

TEST(Convergence, LqScalarObjectiveAt40HermiteSimpsonIntervals) {
  const SolvedRun run =
      SolveBuiltin(examples::MakeLqScalar(), TranscriptionKind::kHermiteSimpson, 40, 1e-12);
  const double exact = 0.5 / std::tanh(1.0);
  EXPECT_NEAR(run.objective, exact, 1e-8 * exact);
}

TEST(Convergence, CartPoleHermiteSimpsonSelfConverges) {
  const examples::BuiltinProblem bp = examples::MakeCartPole();
  const SolvedRun coarse = SolveBuiltin(bp, TranscriptionKind::kHermiteSimpson, kCartPoleN, 1e-10);
  const SolvedRun fine =
      SolveBuiltin(bp, TranscriptionKind::kHermiteSimpson, 2 * kCartPoleN, 1e-10);
  RecordProperty("objective_N", std::to_string(coarse.objective));
  RecordProperty("objective_2N", std::to_string(fine.objective));
  EXPECT_NEAR(coarse.objective, fine.objective, 1e-6 * std::abs(fine.objective));
}

}  // namespace
}  // namespace sotp
