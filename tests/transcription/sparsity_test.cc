// The NLP of every built-in problem under every transcription hands the solver exactly the
// structural nonzeros: its Jacobian and Hessian patterns equal brute-force patterns found by
// central differences at random points (Jacobian: of the constraints; Hessian: of the gradient
// of the Lagrangian with random multipliers), columns of fixed variables left out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "sotp/core/errors.h"
#include "sotp/examples/problems.h"
#include "sotp/transcription/transcription.h"

namespace sotp {
namespace {

using Entries = std::set<std::pair<int, int>>;

Entries PatternEntries(const sparse::SparsityPattern& p) {
  Entries e;
  for (int j = 0; j < p.num_cols(); ++j) {
    for (int s = p.col_ptr()[j]; s < p.col_ptr()[j + 1]; ++s) e.insert({p.row_index()[s], j});
  }
  return e;
}

// A random point near the initial guess (relative perturbations up to 20 %, at least 0.05),
// free variables inside their bounds. Fixed variables move too: the pattern is the functions'
// structure, which must hold at any value a fixed variable may be given (SetVariableBounds), not
// only at the one it has (brachistochrone's v(0) = 0 zeroes d x'/d theta at the first point).
Eigen::VectorXd RandomPoint(const Nlp& nlp, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd x = nlp.initial_point();
  for (int j = 0; j < x.size(); ++j) {
    x[j] += 0.2 * std::max(0.25, std::abs(x[j])) * u(rng);
    if (!nlp.variable_fixed(j)) {
      x[j] = std::clamp(x[j], nlp.variable_lower()[j], nlp.variable_upper()[j]);
    }
  }
  return x;
}

// Entries (r, j) of the derivative of eval (size rows) with respect to free x_j that are
// nonzero at one of the points; rows >= j only when lower.
template <typename Eval>
Entries BruteForce(const Nlp& nlp, int rows, bool lower, const std::vector<Eigen::VectorXd>& xs,
                   Eval&& eval) {
  Entries e;
  std::vector<double> plus(rows), minus(rows);
  for (const Eigen::VectorXd& x : xs) {
    Eigen::VectorXd xw = x;
    for (int j = 0; j < x.size(); ++j) {
      if (nlp.variable_fixed(j)) continue;
      const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
      xw[j] = x[j] + h;
      EXPECT_TRUE(eval(xw.data(), plus.data()));
      xw[j] = x[j] - h;
      EXPECT_TRUE(eval(xw.data(), minus.data()));
      xw[j] = x[j];
      for (int r = lower ? j : 0; r < rows; ++r) {
        if (lower && nlp.variable_fixed(r)) continue;
        const double d = (plus[r] - minus[r]) / (2 * h);
        if (std::abs(d) > 1e-6 * std::max(1.0, std::abs(plus[r]))) e.insert({r, j});
      }
    }
  }
  return e;
}

TEST(Sparsity, EveryBuiltinProblemHandsOnlyStructuralNonzeros) {
  for (const std::string& name : examples::ProblemNames()) {
    for (TranscriptionKind kind :
         {TranscriptionKind::kTrapezoidal, TranscriptionKind::kHermiteSimpson}) {
      SCOPED_TRACE(name + ", " + ToString(kind));
      const examples::BuiltinProblem b = examples::MakeProblem(name);
      std::vector<Mesh> meshes(b.problem.phases.size(), Mesh::Uniform(5));
      auto cp = MakeTranscription(kind)->Build(b.problem, meshes);
      Nlp& nlp = cp->nlp();
      std::mt19937 rng(7);
      std::vector<Eigen::VectorXd> xs;
      for (int k = 0; k < 3; ++k) xs.push_back(RandomPoint(nlp, rng));

      const Entries jac =
          BruteForce(nlp, nlp.num_constraints(), false, xs,
                     [&](const double* x, double* g) { return nlp.EvalConstraints(x, g); });
      EXPECT_EQ(PatternEntries(nlp.jacobian_pattern()), jac);

      ASSERT_TRUE(nlp.has_hessian());
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      std::vector<double> lambda(nlp.num_constraints());
      for (double& l : lambda) l = u(rng);
      const sparse::SparsityPattern& jp = nlp.jacobian_pattern();
      std::vector<double> jv(jp.nnz());
      const Entries hess =
          BruteForce(nlp, nlp.num_variables(), true, xs, [&](const double* x, double* grad) {
            if (!nlp.EvalGradient(x, grad) || !nlp.EvalJacobianExact(x, jv.data())) return false;
            for (int s = 0; s < jp.nnz(); ++s)
              grad[jp.col_index()[s]] += jv[s] * lambda[jp.row_index()[s]];
            return true;
          });
      EXPECT_EQ(PatternEntries(nlp.hessian_pattern()), hess);
    }
  }
}

// A variable fixed at Finalize has no column; it may be moved to another fixed value but not
// freed, and variables free at Finalize may be fixed later.
TEST(Sparsity, VariablesFixedAtFinalizeHaveNoColumn) {
  Nlp nlp;
  nlp.AddVariables("x", 3, Eigen::Vector3d(0.0, 1.0, -5.0), Eigen::Vector3d(2.0, 1.0, 5.0),
                   Eigen::Vector3d(1.0, 1.0, 0.0));
  const int r = nlp.AddConstraint(0.0, 0.0, "row");
  nlp.AddLinearTerm(r, 0, 1.0);
  nlp.AddLinearTerm(r, 1, 2.0);
  nlp.AddLinearTerm(r, 2, 3.0);
  nlp.Finalize();
  EXPECT_FALSE(nlp.variable_fixed(0));
  EXPECT_TRUE(nlp.variable_fixed(1));
  EXPECT_EQ(PatternEntries(nlp.jacobian_pattern()), Entries({{0, 0}, {0, 2}}));
  nlp.SetVariableBounds(1, 3.0, 3.0);
  nlp.SetVariableBounds(0, 1.5, 1.5);
  EXPECT_THROW(nlp.SetVariableBounds(1, 0.0, 4.0), InputError);
  nlp.SetVariableBounds(0, 0.0, 2.0);
  double g = 0.0;
  const double x[3] = {1.0, 3.0, 1.0};
  ASSERT_TRUE(nlp.EvalConstraints(x, &g));
  EXPECT_DOUBLE_EQ(g, 10.0);
}

}  // namespace
}  // namespace sotp
