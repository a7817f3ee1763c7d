// The NLP of every built-in problem under every transcription hands the solver exactly the
// structural nonzeros: its Jacobian and Hessian patterns equal brute-force patterns found by
// central differences at random points (Jacobian: of the constraints; Hessian: of the gradient
// of the Lagrangian with random multipliers), columns of fixed variables left out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sotp/core/errors.h"
#include "sotp/core/sparse/colored_fd.h"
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
      nlp.SetSparsity(SparsityMode::kExact, SparsityMode::kExact);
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

// The cart-pole's counts (Hermite–Simpson, N = 400) in both modes: the exact ones are the
// issue's true structural counts, the block ones what every function's full local block gives.
// The exact pattern is a subset of the block one, and both carry the same derivatives (the
// block's extra entries are zero).
TEST(Sparsity, BlockAndExactPatternsCarryTheSameDerivatives) {
  const examples::BuiltinProblem b = examples::MakeCartPole();
  auto cp =
      MakeTranscription(TranscriptionKind::kHermiteSimpson)->Build(b.problem, {Mesh::Uniform(400)});
  Nlp& nlp = cp->nlp();
  EXPECT_EQ(nlp.jacobian_sparsity(), SparsityMode::kBlock);  // the default
  std::mt19937 rng(3);
  const Eigen::VectorXd x = RandomPoint(nlp, rng);
  std::vector<double> lambda(nlp.num_constraints());
  for (int r = 0; r < nlp.num_constraints(); ++r) lambda[r] = std::sin(1.0 + r);
  auto dense = [&](bool hessian) {
    const sparse::SparsityPattern& p = hessian ? nlp.hessian_pattern() : nlp.jacobian_pattern();
    std::vector<double> v(p.nnz());
    EXPECT_TRUE(hessian ? nlp.EvalHessian(x.data(), 0.7, lambda.data(), v.data())
                        : nlp.EvalJacobian(x.data(), v.data()));
    std::map<std::pair<int, int>, double> m;
    for (int j = 0; j < p.num_cols(); ++j) {
      for (int s = p.col_ptr()[j]; s < p.col_ptr()[j + 1]; ++s) m[{p.row_index()[s], j}] = v[s];
    }
    return m;
  };
  const int block_jac = nlp.jacobian_pattern().nnz(), block_hess = nlp.hessian_pattern().nnz();
  const auto jac_block = dense(false), hess_block = dense(true);
  nlp.SetSparsity(SparsityMode::kExact, SparsityMode::kExact);
  EXPECT_EQ(nlp.jacobian_pattern().nnz(), 22364);
  EXPECT_EQ(nlp.hessian_pattern().nnz(), 3997);
  EXPECT_EQ(block_jac, 41536);
  EXPECT_EQ(block_hess, 11987);
  const auto jac_exact = dense(false), hess_exact = dense(true);
  for (const auto* pair : {&jac_block, &hess_block}) {
    const auto& block = *pair;
    const auto& exact = pair == &jac_block ? jac_exact : hess_exact;
    for (const auto& [entry, value] : block) {
      const auto it = exact.find(entry);
      if (it == exact.end()) {
        EXPECT_EQ(value, 0.0) << entry.first << "," << entry.second;
      } else {
        EXPECT_NEAR(value, it->second, 1e-12 * std::max(1.0, std::abs(value)));
      }
    }
    for (const auto& kv : exact) EXPECT_EQ(block.count(kv.first), 1u);
  }
  // Back to block: the same pattern as at Finalize.
  nlp.SetSparsity(SparsityMode::kBlock, SparsityMode::kBlock);
  EXPECT_EQ(nlp.jacobian_pattern().nnz(), block_jac);
  EXPECT_EQ(nlp.hessian_pattern().nnz(), block_hess);
  // The colouring is built on the pattern: changing it afterwards is refused.
  sparse::EnableColoredFiniteDifferences(nlp);
  EXPECT_THROW(nlp.SetSparsity(SparsityMode::kExact, SparsityMode::kExact), InputError);
}

// Chosen before Finalize or after it, the same patterns.
TEST(Sparsity, SparsityBeforeAndAfterFinalizeAgree) {
  const examples::BuiltinProblem b = examples::MakeProblem("brachistochrone");
  for (SparsityMode mode : {SparsityMode::kBlock, SparsityMode::kExact}) {
    SCOPED_TRACE(ToString(mode));
    auto before = MakeTranscription(TranscriptionKind::kTrapezoidal)
                      ->Build(b.problem, {Mesh::Uniform(6)}, nullptr,
                              [&](CollocationProblem&, Nlp& nlp) { nlp.SetSparsity(mode, mode); });
    auto after =
        MakeTranscription(TranscriptionKind::kTrapezoidal)->Build(b.problem, {Mesh::Uniform(6)});
    after->nlp().SetSparsity(mode, mode);
    EXPECT_EQ(PatternEntries(before->nlp().jacobian_pattern()),
              PatternEntries(after->nlp().jacobian_pattern()));
    EXPECT_EQ(PatternEntries(before->nlp().hessian_pattern()),
              PatternEntries(after->nlp().hessian_pattern()));
  }
  EXPECT_EQ(ParseSparsityMode("exact"), SparsityMode::kExact);
  EXPECT_EQ(ParseSparsityMode("block"), SparsityMode::kBlock);
  try {
    ParseSparsityMode("dense");
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sparsity: unknown value 'dense'"), std::string::npos);
  }
}

}  // namespace
}  // namespace sotp
