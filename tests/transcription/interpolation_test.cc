// Each method's interpolants (Kelly 2017 §3-4) reproduce the polynomials of their degree
// exactly, Hermite–Simpson recovers block-move's cubic from a solve, and the integrated
// dynamics residual (error_estimate.h) matches hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "sotp/core/point_function.h"
#include "sotp/examples/problems.h"
#include "sotp/solvers/registry.h"
#include "sotp/transcription/error_estimate.h"
#include "sotp/transcription/transcription.h"

namespace sotp {
namespace {

using Fn = std::function<double(double)>;

// A one-state, one-control PhaseSolution filled from x(t), x'(t), u(t) on a non-uniform mesh.
PhaseSolution SampledSolution(TranscriptionKind kind, const Fn& x, const Fn& xdot, const Fn& u,
                              double t0, double tf) {
  PhaseSolution ps;
  ps.kind = kind;
  ps.mesh = Mesh::FromPoints({0.0, 0.1, 0.35, 0.5, 0.9, 1.0});
  ps.t0 = t0;
  ps.tf = tf;
  const int n = ps.mesh.intervals();
  ps.t.resize(n + 1);
  ps.x.resize(1, n + 1);
  ps.u.resize(1, n + 1);
  ps.f.resize(1, n + 1);
  for (int k = 0; k <= n; ++k) {
    const double t = t0 + ps.mesh.tau[k] * (tf - t0);
    ps.t[k] = t;
    ps.x(0, k) = x(t);
    ps.u(0, k) = u(t);
    ps.f(0, k) = xdot(t);
  }
  if (kind == TranscriptionKind::kHermiteSimpson) {
    ps.xm.resize(1, n);
    ps.um.resize(1, n);
    ps.fm.resize(1, n);
    for (int k = 0; k < n; ++k) {
      const double t = 0.5 * (ps.t[k] + ps.t[k + 1]);
      ps.xm(0, k) = x(t);
      ps.um(0, k) = u(t);
      ps.fm(0, k) = xdot(t);
    }
  }
  return ps;
}

TEST(Interpolants, HermiteSimpsonReproducesCubicStateAndQuadraticControl) {
  const Fn x = [](double t) { return 1.0 - 2.0 * t + 0.5 * t * t - 0.75 * t * t * t; };
  const Fn xd = [](double t) { return -2.0 + t - 2.25 * t * t; };
  const Fn u = [](double t) { return 0.3 + 1.7 * t - 0.9 * t * t; };
  const PhaseSolution ps = SampledSolution(TranscriptionKind::kHermiteSimpson, x, xd, u, -0.5, 1.5);
  for (int i = 0; i <= 400; ++i) {
    const double t = -0.5 + 2.0 * i / 400.0;
    EXPECT_NEAR(ps.State(t)[0], x(t), 1e-13) << t;
    EXPECT_NEAR(ps.StateRate(t)[0], xd(t), 1e-12) << t;
    EXPECT_NEAR(ps.Control(t)[0], u(t), 1e-13) << t;
  }
  // Outside [t0, tf] the interpolants clamp to the ends.
  EXPECT_NEAR(ps.State(-3.0)[0], x(-0.5), 1e-13);
  EXPECT_NEAR(ps.State(9.0)[0], x(1.5), 1e-13);
  EXPECT_NEAR(ps.Control(9.0)[0], u(1.5), 1e-13);
}

TEST(Interpolants, HermiteSimpsonIsNotExactForQuartics) {
  // The test above must be able to fail: a quartic state is not reproduced between nodes.
  const Fn x = [](double t) { return t * t * t * t; };
  const Fn xd = [](double t) { return 4.0 * t * t * t; };
  const Fn u = [](double t) { return t * t * t; };
  const PhaseSolution ps = SampledSolution(TranscriptionKind::kHermiteSimpson, x, xd, u, 0, 1);
  double worst_x = 0.0, worst_u = 0.0;
  for (int i = 0; i <= 400; ++i) {
    const double t = i / 400.0;
    worst_x = std::max(worst_x, std::abs(ps.State(t)[0] - x(t)));
    worst_u = std::max(worst_u, std::abs(ps.Control(t)[0] - u(t)));
  }
  EXPECT_GT(worst_x, 1e-6);
  EXPECT_GT(worst_u, 1e-6);
}

TEST(Interpolants, TrapezoidalReproducesQuadraticStateAndLinearControl) {
  const Fn x = [](double t) { return 2.0 + 0.5 * t - 1.5 * t * t; };
  const Fn xd = [](double t) { return 0.5 - 3.0 * t; };
  const Fn u = [](double t) { return -1.0 + 4.0 * t; };
  const PhaseSolution ps = SampledSolution(TranscriptionKind::kTrapezoidal, x, xd, u, 1.0, 3.0);
  for (int i = 0; i <= 400; ++i) {
    const double t = 1.0 + 2.0 * i / 400.0;
    EXPECT_NEAR(ps.State(t)[0], x(t), 1e-13) << t;
    EXPECT_NEAR(ps.StateRate(t)[0], xd(t), 1e-12) << t;
    EXPECT_NEAR(ps.Control(t)[0], u(t), 1e-13) << t;
  }
}

TEST(Interpolants, IntervalOfFindsAndClamps) {
  const PhaseSolution ps = SampledSolution(
      TranscriptionKind::kTrapezoidal, [](double) { return 0.0; }, [](double) { return 0.0; },
      [](double) { return 0.0; }, 0.0, 1.0);
  EXPECT_EQ(ps.IntervalOf(-1.0), 0);
  EXPECT_EQ(ps.IntervalOf(0.05), 0);
  EXPECT_EQ(ps.IntervalOf(0.1), 1);
  EXPECT_EQ(ps.IntervalOf(0.95), 4);
  EXPECT_EQ(ps.IntervalOf(1.0), 4);
  EXPECT_EQ(ps.IntervalOf(2.0), 4);
}

Eigen::VectorXd SolveWithIpopt(CollocationProblem& cp) {
  SolverOptions options;
  options.tolerance = 1e-10;
  const SolveResult r = MakeSolver("ipopt")->Solve(cp.nlp(), options);
  EXPECT_TRUE(r.success()) << r.FullReport();
  return r.x;
}

// Block-move's optimum is x* = 3t^2 - 2t^3: Hermite–Simpson represents it exactly on any mesh.
TEST(Interpolants, HermiteSimpsonRecoversBlockMoveCubicFromASolve) {
  const examples::BuiltinProblem bm = examples::MakeBlockMove();
  for (const Mesh& mesh : {Mesh::Uniform(3), Mesh::FromPoints({0.0, 0.15, 0.6, 1.0})}) {
    auto cp = MakeTranscription(TranscriptionKind::kHermiteSimpson)->Build(bm.problem, {mesh});
    const Eigen::VectorXd x = SolveWithIpopt(*cp);
    const Solution sol = cp->Reconstruct(x);
    EXPECT_NEAR(cp->Objective(x), 12.0, 1e-8);
    const PhaseSolution& ps = sol.phases[0];
    for (int i = 0; i <= 200; ++i) {
      const double t = i / 200.0;
      const Eigen::VectorXd s = ps.State(t);
      EXPECT_NEAR(s[0], 3 * t * t - 2 * t * t * t, 1e-8) << t;
      EXPECT_NEAR(s[1], 6 * t - 6 * t * t, 1e-8) << t;
      EXPECT_NEAR(ps.StateRate(t)[0], 6 * t - 6 * t * t, 1e-8) << t;
      EXPECT_NEAR(ps.Control(t)[0], 6 - 12 * t, 1e-7) << t;
    }
    // The interpolant satisfies the dynamics everywhere, so the residual estimate vanishes.
    const auto errors = DynamicsResidualErrors(bm.problem, sol);
    ASSERT_EQ(errors.size(), 1u);
    ASSERT_EQ(static_cast<int>(errors[0].size()), mesh.intervals());
    for (double e : errors[0]) EXPECT_LT(e, 1e-8);
  }
}

// x' = u with a hand-built solution whose residual is known: constant state (rate 0), so the
// residual is |u(t)| and its integral over [a, b] is computed by hand.
struct SingleIntegratorDynamics {
  template <typename T>
  bool operator()(const T*, const T* u, const T*, const T&, T* xdot) const {
    xdot[0] = u[0];
    return true;
  }
};

Problem SingleIntegrator() {
  using Dyn = SingleIntegratorDynamics;
  Problem p;
  Phase ph("si", 1, 1);
  ph.dynamics = MakePointFunction<1, 1, 0>(Dyn{}, 1);
  p.phases.push_back(ph);
  return p;
}

TEST(DynamicsResidualErrors, MatchesHandIntegrals) {
  const Problem p = SingleIntegrator();
  for (TranscriptionKind kind :
       {TranscriptionKind::kTrapezoidal, TranscriptionKind::kHermiteSimpson}) {
    Solution sol;
    sol.phases.push_back(SampledSolution(
        kind, [](double) { return 2.0; }, [](double) { return 0.0; }, [](double t) { return t; },
        0.0, 2.0));
    const auto e = DynamicsResidualErrors(p, sol);
    ASSERT_EQ(e.size(), 1u);
    const PhaseSolution& ps = sol.phases[0];
    ASSERT_EQ(static_cast<int>(e[0].size()), ps.intervals());
    for (int k = 0; k < ps.intervals(); ++k) {
      const double a = ps.t[k], b = ps.t[k + 1];
      EXPECT_NEAR(e[0][k], 0.5 * (b * b - a * a), 1e-12) << ToString(kind) << " interval " << k;
    }
  }
}

}  // namespace
}  // namespace sotp
