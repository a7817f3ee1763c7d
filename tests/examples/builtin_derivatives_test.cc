// AD derivatives of every built-in problem against central finite differences, within 1e-6
// (sparse::CheckDerivatives: |a - b| / max(1, |b|)), Jacobian and Hessian of the Lagrangian,
// under both transcriptions. tests/sparse checks each problem at one perturbed point on its
// default mesh; here the points are the initial guess itself and a second, larger
// perturbation on a non-uniform mesh, and the free-final-time problems (brachistochrone,
// robot-arm) are also checked with tf far from its guess, where the time-scaling terms of the
// Hessian (d2/dtf dx, d2/dtf2) are large.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "sotp/core/sparse/derivative_check.h"
#include "sotp/examples/problems.h"
#include "sotp/transcription/transcription.h"

namespace sotp {
namespace {

struct Case {
  std::string problem;
  TranscriptionKind kind;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.problem << " / " << ToString(c.kind); }

std::vector<Case> AllCases() {
  std::vector<Case> cases;
  for (const std::string& name : examples::ProblemNames()) {
    for (TranscriptionKind kind :
         {TranscriptionKind::kHermiteSimpson, TranscriptionKind::kTrapezoidal}) {
      cases.push_back({name, kind});
    }
  }
  return cases;
}

std::unique_ptr<CollocationProblem> Build(const Case& c) {
  const examples::BuiltinProblem bp = examples::MakeProblem(c.problem);
  const Mesh mesh = Mesh::FromPoints({0.0, 0.1, 0.25, 0.3, 0.5, 0.55, 0.8, 1.0});
  return MakeTranscription(c.kind)->Build(bp.problem,
                                          std::vector<Mesh>(bp.problem.phases.size(), mesh));
}

// Keeps x a little inside its bounds (fixed variables stay put): on a bound the checker's
// stencil turns one-sided, whose O(h) error (~1e-6 here) would blur the 1e-6 comparison.
void KeepInside(const Nlp& nlp, Eigen::VectorXd* x) {
  for (int j = 0; j < x->size(); ++j) {
    const double lo = nlp.variable_lower()[j], hi = nlp.variable_upper()[j];
    if (lo == hi) {
      (*x)[j] = lo;
      continue;
    }
    const double margin = std::isfinite(hi - lo) ? 1e-3 * (hi - lo) : 1e-3;
    (*x)[j] = std::clamp((*x)[j], lo + margin, hi - margin);
  }
}

// Every variable moved by a different amount (up to 20% of max(1, |x|)), kept inside bounds.
Eigen::VectorXd Scrambled(const Nlp& nlp) {
  Eigen::VectorXd x = nlp.initial_point();
  for (int j = 0; j < x.size(); ++j) {
    x[j] += 0.2 * std::max(1.0, std::abs(x[j])) * std::sin(2.1 + 0.9 * j + 0.05 * j * j);
  }
  KeepInside(nlp, &x);
  return x;
}

void ExpectPasses(Nlp& nlp, const Eigen::VectorXd& x, const std::string& where) {
  const sparse::DerivativeCheckReport report = sparse::CheckDerivatives(nlp, x);
  SCOPED_TRACE(where + "\n" + report.ToString());
  EXPECT_TRUE(report.failure.empty());
  EXPECT_TRUE(report.passed(1e-6));
  EXPECT_TRUE(report.hessian_checked);
  EXPECT_GT(report.num_jacobian_entries, 0);
  // Every structural entry is checked; the double integrator with a fixed time is a linear
  // program, whose Hessian has none (the pattern-error count below shows it is zero).
  EXPECT_EQ(report.num_hessian_entries, nlp.hessian_pattern().nnz());
  EXPECT_EQ(report.num_pattern_errors_jacobian, 0);
  EXPECT_EQ(report.num_pattern_errors_hessian, 0);
}

class BuiltinDerivatives : public ::testing::TestWithParam<Case> {};

TEST_P(BuiltinDerivatives, AtTheInitialGuess) {
  auto cp = Build(GetParam());
  ExpectPasses(cp->nlp(), cp->nlp().initial_point(), "initial guess");
}

TEST_P(BuiltinDerivatives, AtAScrambledPoint) {
  auto cp = Build(GetParam());
  ExpectPasses(cp->nlp(), Scrambled(cp->nlp()), "scrambled point");
  // The exact patterns (structural nonzeros only) hold the same derivatives.
  cp->nlp().SetSparsity(SparsityMode::kExact, SparsityMode::kExact);
  ExpectPasses(cp->nlp(), Scrambled(cp->nlp()), "scrambled point, exact sparsity");
}

// The built-ins with a free final time, where D = tf - t0 scales the dynamics.
class FreeFinalTimeDerivatives : public ::testing::TestWithParam<Case> {};

TEST_P(FreeFinalTimeDerivatives, WithTheFinalTimeMoved) {
  const examples::BuiltinProblem bp = examples::MakeProblem(GetParam().problem);
  const Phase& ph = bp.problem.phases[0];
  ASSERT_FALSE(ph.tf.fixed());
  auto cp = Build(GetParam());
  Nlp& nlp = cp->nlp();
  for (double factor : {0.6, 1.7}) {
    Eigen::VectorXd x = Scrambled(nlp);
    x[cp->tf_index(0)] = std::clamp(factor * ph.tf_guess, ph.tf.lower, ph.tf.upper);
    ExpectPasses(nlp, x, "tf = " + std::to_string(x[cp->tf_index(0)]));
  }
}

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  std::string n = info.param.problem + "_" + ToString(info.param.kind);
  for (char& c : n) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return n;
}

INSTANTIATE_TEST_SUITE_P(AllBuiltins, BuiltinDerivatives, ::testing::ValuesIn(AllCases()),
                         CaseName);
INSTANTIATE_TEST_SUITE_P(FreeFinalTime, FreeFinalTimeDerivatives,
                         ::testing::Values(Case{"brachistochrone",
                                                TranscriptionKind::kHermiteSimpson},
                                           Case{"brachistochrone", TranscriptionKind::kTrapezoidal},
                                           Case{"robot-arm", TranscriptionKind::kHermiteSimpson},
                                           Case{"robot-arm", TranscriptionKind::kTrapezoidal}),
                         CaseName);

}  // namespace
}  // namespace sotp
