// The mesh-refinement driver (RefineMesh, the paper's Algorithm 1) on Bryson–Denham and the
// brachistochrone: the residual error falls, one progress line per iteration, the warm start
// carries over, and the stopping rules (tolerance, iteration cap, interval cap, solver failure).
#include <gtest/gtest.h>

#include <cstdio>

#include <cctype>
#include <cmath>
#include <sstream>
#include <string>
#include <tuple>

#include "ipopt_solve.h"
#include "sotp/core/errors.h"
#include "sotp/core/quadrature.h"
#include "sotp/examples/problems.h"
#include "sotp/solvers/registry.h"
#include "sotp/transcription/mesh_refinement.h"

namespace sotp {
namespace {

using testing_support::IpoptSolve;

int CountLines(const std::string& s, const std::string& prefix) {
  std::istringstream in(s);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) n += line.rfind(prefix, 0) == 0 ? 1 : 0;
  return n;
}

class Refinement : public ::testing::TestWithParam<std::tuple<std::string, TranscriptionKind>> {};

TEST_P(Refinement, ReducesTheResidualAndReportsEachIteration) {
  const auto [name, kind] = GetParam();
  const examples::BuiltinProblem bp = examples::MakeProblem(name);
  const auto transcription = MakeTranscription(kind);
  MeshRefinementOptions options;
  options.tolerance = kind == TranscriptionKind::kTrapezoidal ? 1e-4 : 1e-6;
  options.max_iterations = 6;
  // The h driver on every method (Radau's default is hp, tested in hp_refinement_test.cc).
  options.method = RefinementMethod::kH;
  std::ostringstream progress;
  const MeshRefinementResult r = RefineMesh(bp.problem, *transcription, {Mesh::Uniform(8)},
                                            IpoptSolve(), options, nullptr, &progress);
  SCOPED_TRACE(progress.str() + r.message);
  ASSERT_GE(r.iterations.size(), 2u);
  EXPECT_TRUE(r.solved);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(CountLines(progress.str(), "mesh refinement "), static_cast<int>(r.iterations.size()));
  const MeshIteration& first = r.iterations.front();
  const MeshIteration& last = r.iterations.back();
  EXPECT_EQ(first.intervals, 8);
  EXPECT_GT(last.intervals, first.intervals);
  EXPECT_LE(last.max_error, options.tolerance);
  EXPECT_LT(last.max_error, 0.1 * first.max_error);
  for (size_t i = 0; i < r.iterations.size(); ++i) {
    const MeshIteration& it = r.iterations[i];
    EXPECT_EQ(it.iteration, static_cast<int>(i) + 1);
    EXPECT_TRUE(it.solved) << it.solver_status;
    ASSERT_EQ(it.errors.size(), 1u);
    EXPECT_EQ(static_cast<int>(it.errors[0].size()), it.intervals);
    if (i > 0) {
      EXPECT_GE(it.intervals, r.iterations[i - 1].intervals);
    }
  }
  // The final NLP is on the final mesh, and its solution still solves the problem.
  ASSERT_NE(r.problem, nullptr);
  EXPECT_EQ(r.problem->total_intervals(), last.intervals);
  // The estimate includes the objective's quadrature error and a check on the halved mesh, so a
  // converged J is within a small multiple of the (relative) tolerance of the reference, up to
  // the reference's own digits (2e-6). (With the dynamics residual alone, trapezoidal
  // Bryson–Denham used to "converge" at J = 4.06 on 26 intervals at tol 1e-4: 1.5 % off.)
  ASSERT_TRUE(bp.reference.has_value());
  auto initial = transcription->Build(bp.problem, {Mesh::Uniform(8)});
  const NlpSolveOutcome first_solve = IpoptSolve()(*initial);
  ASSERT_TRUE(first_solve.success);
  const double initial_error = std::abs(initial->Objective(first_solve.x) - *bp.reference);
  const double final_error = std::abs(r.solution.objective - *bp.reference);
  EXPECT_LT(final_error, initial_error);
  std::printf("%s %s: relative J error %.3e at tol %.1e\n", name.c_str(),
              transcription->name().c_str(), final_error / std::abs(*bp.reference),
              options.tolerance);
  EXPECT_LT(final_error, (10 * options.tolerance + 2e-6) * std::abs(*bp.reference));
}

INSTANTIATE_TEST_SUITE_P(
    Problems, Refinement,
    ::testing::Values(std::make_tuple("bryson-denham", TranscriptionKind::kHermiteSimpson),
                      std::make_tuple("brachistochrone", TranscriptionKind::kHermiteSimpson),
                      std::make_tuple("bryson-denham", TranscriptionKind::kTrapezoidal),
                      std::make_tuple("bryson-denham",
                                      TranscriptionKind::kHermiteSimpsonCompressed),
                      std::make_tuple("bryson-denham", TranscriptionKind::kRadau),
                      std::make_tuple("brachistochrone", TranscriptionKind::kRadau)),
    [](const auto& param_info) {
      std::string n = std::get<0>(param_info.param) + "_" + ToString(std::get<1>(param_info.param));
      for (char& c : n) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return n;
    });

TEST(RefineMeshStops, AtTheIterationCap) {
  const examples::BuiltinProblem bp = examples::MakeBrysonDenham();
  MeshRefinementOptions options;
  options.tolerance = 1e-14;  // unreachable
  options.max_iterations = 2;
  int calls = 0;
  const auto r = RefineMesh(bp.problem, *MakeTranscription(TranscriptionKind::kHermiteSimpson),
                            {Mesh::Uniform(6)}, IpoptSolve(&calls), options);
  EXPECT_FALSE(r.converged);
  EXPECT_TRUE(r.solved);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(r.iterations.size(), 2u);
  EXPECT_NE(r.message.find("not converged"), std::string::npos) << r.message;
}

TEST(RefineMeshStops, BeforeExceedingTheIntervalCap) {
  const examples::BuiltinProblem bp = examples::MakeBrysonDenham();
  MeshRefinementOptions options;
  options.tolerance = 1e-14;
  options.max_iterations = 10;
  options.max_intervals = 12;
  int calls = 0;
  const auto r = RefineMesh(bp.problem, *MakeTranscription(TranscriptionKind::kHermiteSimpson),
                            {Mesh::Uniform(6)}, IpoptSolve(&calls), options);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(calls, 1);  // the second mesh would exceed 12 intervals, so it is not solved
  EXPECT_NE(r.message.find("max_intervals"), std::string::npos) << r.message;
}

TEST(RefineMeshStops, WhenTheSolverFails) {
  const examples::BuiltinProblem bp = examples::MakeBrysonDenham();
  MeshRefinementOptions options;
  int calls = 0;
  const NlpSolveFn failing = [&](CollocationProblem& cp) {
    ++calls;
    NlpSolveOutcome out;
    out.x = cp.nlp().initial_point();
    out.status = "failed";
    return out;
  };
  std::ostringstream progress;
  const auto r = RefineMesh(bp.problem, *MakeTranscription(TranscriptionKind::kTrapezoidal),
                            {Mesh::Uniform(6)}, failing, options, nullptr, &progress);
  EXPECT_EQ(calls, 1);
  EXPECT_FALSE(r.solved);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("solver failed"), std::string::npos) << r.message;
  EXPECT_EQ(CountLines(progress.str(), "mesh refinement "), 1);
}

TEST(RefineMeshStops, RejectsBadOptions) {
  const examples::BuiltinProblem bp = examples::MakeBlockMove();
  const auto tr = MakeTranscription(TranscriptionKind::kHermiteSimpson);
  MeshRefinementOptions options;
  options.tolerance = 0.0;
  EXPECT_THROW(RefineMesh(bp.problem, *tr, {Mesh::Uniform(4)}, IpoptSolve(), options), InputError);
  options.tolerance = 1e-6;
  options.max_iterations = 0;
  EXPECT_THROW(RefineMesh(bp.problem, *tr, {Mesh::Uniform(4)}, IpoptSolve(), options), InputError);
}

TEST(RefineMesh, UsesTheCustomErrorFunctionAndOnlySplitsFlaggedIntervals) {
  const examples::BuiltinProblem bp = examples::MakeBlockMove();
  MeshRefinementOptions options;
  options.tolerance = 1.0;
  options.max_iterations = 3;
  // Flags interval 0 of the first mesh only (error 20 x tol -> 2 pieces for p = 4).
  const IntervalErrorFn errors = [](const CollocationProblem& cp, const Solution&) {
    std::vector<std::vector<double>> e(1, std::vector<double>(cp.total_intervals(), 0.0));
    if (cp.total_intervals() == 4) e[0][0] = 20.0;
    return e;
  };
  const auto r = RefineMesh(bp.problem, *MakeTranscription(TranscriptionKind::kHermiteSimpson),
                            {Mesh::Uniform(4)}, IpoptSolve(), options, errors);
  ASSERT_EQ(r.iterations.size(), 2u);
  EXPECT_TRUE(r.converged);
  const Mesh& final_mesh = r.problem->meshes()[0];
  ASSERT_EQ(final_mesh.intervals(), 5);
  EXPECT_NEAR(final_mesh.tau[1], 0.125, 1e-15);
  EXPECT_NEAR(final_mesh.tau[2], 0.25, 1e-15);
  EXPECT_NEAR(r.solution.objective, 12.0, 1e-8);
}

// The Gauss–Legendre rule the error estimates integrate with: exact up to degree 15 on [a, b].
TEST(Quadrature, GaussLegendre8IsExactToDegree15) {
  const double a = 0.3, b = 2.1;
  for (int d = 0; d <= 15; ++d) {
    double sum = 0.0;
    for (int k = 0; k < GaussLegendre8::kPoints; ++k) {
      const double x = 0.5 * (a + b) + 0.5 * (b - a) * GaussLegendre8::kNodes[k];
      sum += 0.5 * (b - a) * GaussLegendre8::kWeights[k] * std::pow(x, d);
    }
    const double exact = (std::pow(b, d + 1) - std::pow(a, d + 1)) / (d + 1);
    EXPECT_NEAR(sum, exact, 1e-13 * std::abs(exact)) << "degree " << d;
  }
}

}  // namespace
}  // namespace sotp
