// Honest accuracy: the estimated discretization error sees the three kinds of problem on which a
// dynamics-residual-only estimate fails, and mesh refinement reaches a relative tolerance on
// each (|J - J*| / |J*| <= tol and estimated error <= tol) or says why it did not.
//  - boundary layer: x' = -x + u, min ∫ x^2 + u^2 on [0, 40], x(0) = x(40) = 1; layers of width
//    1/sqrt(2) at both ends; J* = 2 sqrt(2) tanh(40 / sqrt(2)).
//  - linear dynamics that Hermite–Simpson's interpolant satisfies exactly: x' = u,
//    min ∫ x^2 + u^2 on [0, 1], x(0) = 1, x(1) free; x* = cosh(1 - t) / cosh(1), J* = tanh(1).
//  - singular arc: x' = u, |u| <= 1, min ∫ x^2 on [0, 2], x(0) = 1: u = -1 until x = 0 at t = 1,
//    then the singular arc u = 0; J* = 1/3.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "sotp/core/point_function.h"
#include "sotp/solvers/registry.h"
#include "sotp/transcription/error_estimate.h"
#include "sotp/transcription/mesh_refinement.h"
#include "sotp/transcription/transcription.h"

namespace sotp {
namespace {

struct Decay {  // x' = -a x + u
  double a;
  template <typename T>
  bool operator()(const T* x, const T* u, const T*, const T&, T* xdot) const {
    xdot[0] = -a * x[0] + u[0];
    return true;
  }
};
struct Quadratic {  // x^2 + c u^2
  double c;
  template <typename T>
  bool operator()(const T* x, const T* u, const T*, const T&, T* out) const {
    out[0] = x[0] * x[0] + c * u[0] * u[0];
    return true;
  }
};

Problem Scalar(const std::string& name, double a, double c, double tf, bool fixed_end,
               double u_bound) {
  Phase ph(name, 1, 1);
  ph.tf = EndpointBounds::Fixed(tf);
  ph.x0_lower = ph.x0_upper = Eigen::VectorXd::Constant(1, 1.0);
  if (fixed_end) ph.xf_lower = ph.xf_upper = Eigen::VectorXd::Constant(1, 1.0);
  ph.x0_guess = Eigen::VectorXd::Constant(1, 1.0);
  ph.xf_guess = Eigen::VectorXd::Constant(1, fixed_end ? 1.0 : 0.0);
  if (u_bound > 0) {
    ph.u_lower[0] = -u_bound;
    ph.u_upper[0] = u_bound;
  }
  ph.dynamics = MakePointFunction<1, 1, 0>(Decay{a}, 1);
  ph.lagrange = MakePointFunction<1, 1, 0>(Quadratic{c}, 1);
  Problem p;
  p.name = name;
  p.phases.push_back(ph);
  return p;
}

struct Case {
  Problem problem;
  double reference;
};

Case BoundaryLayer() {
  return {Scalar("boundary-layer", 1.0, 1.0, 40.0, true, 0.0),
          2.0 * std::sqrt(2.0) * std::tanh(40.0 / std::sqrt(2.0))};
}
Case LinearExact() { return {Scalar("linear", 0.0, 1.0, 1.0, false, 0.0), std::tanh(1.0)}; }
Case SingularArc() { return {Scalar("singular-arc", 0.0, 0.0, 2.0, false, 1.0), 1.0 / 3.0}; }

NlpSolveFn IpoptSolve() {
  return [](CollocationProblem& cp) {
    SolverOptions o;
    o.tolerance = 1e-12;
    o.constraint_tolerance = 1e-12;
    o.max_iterations = 500;
    const SolveResult r = MakeSolver("ipopt")->Solve(cp.nlp(), o);
    NlpSolveOutcome out;
    out.success = r.success();
    out.x = r.x.size() == cp.nlp().num_variables() ? r.x : cp.nlp().initial_point();
    out.status = ToString(r.status);
    out.iterations = r.iterations;
    return out;
  };
}

double RelativeError(double j, double ref) { return std::abs(j - ref) / std::abs(ref); }

// On uniform meshes the estimate is never far below the true relative error of J: a solve that
// looks converged (tiny defects) but is not is reported with a large estimated error.
void CheckUniformEstimates(const Case& c, TranscriptionKind kind) {
  const auto tr = MakeTranscription(kind);
  for (int n : {10, 40, 160}) {
    auto cp = tr->Build(c.problem, {Mesh::Uniform(n)});
    const NlpSolveOutcome out = IpoptSolve()(*cp);
    ASSERT_TRUE(out.success) << c.problem.name << " n=" << n;
    Solution s = cp->Reconstruct(out.x);
    s.objective = cp->Objective(out.x);
    const double est = EstimateDiscretizationError(c.problem, s, *tr).estimate;
    const double actual = RelativeError(s.objective, c.reference);
    std::printf("%-15s %-16s n=%4d  J=%.12g  actual %.3e  estimated %.3e\n", c.problem.name.c_str(),
                tr->name().c_str(), n, s.objective, actual, est);
    EXPECT_GE(est, 0.2 * actual) << c.problem.name << " n=" << n;
  }
}

TEST(Accuracy, UniformMeshEstimatesSeeTheError) {
  for (auto kind : {TranscriptionKind::kHermiteSimpson, TranscriptionKind::kTrapezoidal}) {
    CheckUniformEstimates(BoundaryLayer(), kind);
    CheckUniformEstimates(LinearExact(), kind);
    CheckUniformEstimates(SingularArc(), kind);
  }
}

void CheckRefinement(const Case& c, double tol, int max_iterations) {
  const auto tr = MakeTranscription(TranscriptionKind::kHermiteSimpson);
  MeshRefinementOptions o;
  o.tolerance = tol;
  o.max_iterations = max_iterations;
  std::ostringstream progress;
  const MeshRefinementResult r =
      RefineMesh(c.problem, *tr, {Mesh::Uniform(10)}, IpoptSolve(), o, nullptr, &progress);
  const double actual = RelativeError(r.solution.objective, c.reference);
  std::printf("%s%s: %s, J=%.12g actual %.3e estimated %.3e\n", progress.str().c_str(),
              c.problem.name.c_str(), r.message.c_str(), r.solution.objective, actual,
              r.estimated_error);
  ASSERT_TRUE(r.solved) << r.message;
  if (r.converged) {
    EXPECT_LE(r.estimated_error, tol) << c.problem.name;
    EXPECT_LE(actual, tol) << c.problem.name << ": converged but J is off";
  } else {
    EXPECT_GT(r.estimated_error, tol);
    EXPECT_NE(r.message.find("largest error"), std::string::npos) << r.message;
  }
}

TEST(Accuracy, RefinementReachesTheToleranceOnABoundaryLayer) {
  CheckRefinement(BoundaryLayer(), 1e-6, 10);
}
TEST(Accuracy, RefinementReachesTheToleranceWithExactlyInterpolatedDynamics) {
  CheckRefinement(LinearExact(), 1e-9, 10);
}
TEST(Accuracy, RefinementReachesTheToleranceOnASingularArc) {
  CheckRefinement(SingularArc(), 1e-6, 12);
}

}  // namespace
}  // namespace sotp

namespace sotp {
namespace {

TEST(Accuracy, RefinementThatRunsOutOfIterationsSaysWhereItStands) {
  const Case c = SingularArc();
  const auto tr = MakeTranscription(TranscriptionKind::kHermiteSimpson);
  MeshRefinementOptions o;
  o.tolerance = 1e-9;
  o.max_iterations = 2;
  const MeshRefinementResult r = RefineMesh(c.problem, *tr, {Mesh::Uniform(10)}, IpoptSolve(), o);
  EXPECT_TRUE(r.solved);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.estimated_error, o.tolerance);
  EXPECT_NE(r.message.find("not converged after 2 iterations: largest error"), std::string::npos)
      << r.message;
}

}  // namespace
}  // namespace sotp
