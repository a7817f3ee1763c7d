#include "sotp/core/sparse/projection.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <Eigen/Cholesky>

#include "cholmod_matrix.h"
#include "sotp/core/errors.h"

namespace sotp::sparse {
namespace {

using internal::CholmodCommon;
using internal::CholmodSubmatrix;

constexpr int kMaxActiveSetRounds = 5;
constexpr double kMaxRegularization = 1e-2;
constexpr double kArmijo = 1e-4;
constexpr double kMinStep = 1.0 / 1024.0;
/// A column with more entries than max(kDenseMinCount, kDenseFraction * rows) is handled by the
/// low-rank correction instead of the sparse factorization; at most kMaxDense such columns.
constexpr int kDenseMinCount = 40;
constexpr double kDenseFraction = 0.1;
constexpr size_t kMaxDense = 64;

/// The equality residual c = g_eq(x) - b and its norms.
class EqualityResidual {
 public:
  explicit EqualityResidual(Nlp& nlp) : nlp_(nlp), g_(nlp.num_constraints()) {
    for (int r = 0; r < nlp.num_constraints(); ++r) {
      if (nlp.constraint_lower()[r] == nlp.constraint_upper()[r]) rows_.push_back(r);
    }
    c_.resize(rows_.size());
  }
  const std::vector<int>& rows() const { return rows_; }
  /// Evaluates c at x; false on a non-finite constraint value.
  bool Eval(const Eigen::VectorXd& x) {
    if (!nlp_.EvalConstraints(x.data(), g_.data())) return false;
    for (size_t k = 0; k < rows_.size(); ++k) {
      c_[k] = g_[rows_[k]] - nlp_.constraint_lower()[rows_[k]];
    }
    return c_.allFinite();
  }
  const Eigen::VectorXd& c() const { return c_; }

 private:
  Nlp& nlp_;
  std::vector<int> rows_;
  std::vector<double> g_;
  Eigen::VectorXd c_;
};

Eigen::VectorXd Clip(const Nlp& nlp, const Eigen::VectorXd& x) {
  return x.cwiseMax(nlp.variable_lower()).cwiseMin(nlp.variable_upper());
}

/// Sparse product M y = A_F A_F^T y + beta y over the columns F of A (m_eq x n, CSC).
Eigen::VectorXd NormalProduct(const cholmod_sparse* A, const std::vector<SuiteSparse_long>& cols,
                              double beta, const Eigen::VectorXd& y) {
  const auto* p = static_cast<const SuiteSparse_long*>(A->p);
  const auto* i = static_cast<const SuiteSparse_long*>(A->i);
  const auto* v = static_cast<const double*>(A->x);
  Eigen::VectorXd out = beta * y;
  for (SuiteSparse_long j : cols) {
    double t = 0.0;
    for (SuiteSparse_long e = p[j]; e < p[j + 1]; ++e) t += v[e] * y[i[e]];
    for (SuiteSparse_long e = p[j]; e < p[j + 1]; ++e) out[i[e]] += v[e] * t;
  }
  return out;
}

/// Solves (A_F A_F^T + beta I) y = c. Columns of F in `dense` (a free time, a parameter: one
/// entry in every defect row) would make the product dense, so they are kept out of the CHOLMOD
/// factorization of S = A_S A_S^T + beta I and added back by the Sherman-Morrison-Woodbury
/// formula with U = A_D (m x k dense, k small):
///   (S + U U^T)^{-1} c = S^{-1} c - S^{-1} U (I + U^T S^{-1} U)^{-1} U^T S^{-1} c,
/// followed by a few rounds of iterative refinement against the exact product.
/// Returns false (with *why set) if CHOLMOD fails even at the largest regularization.
bool SolveNormalEquations(const cholmod_sparse* A, const std::vector<SuiteSparse_long>& sparse,
                          const std::vector<SuiteSparse_long>& dense, const Eigen::VectorXd& c,
                          double* beta, CholmodCommon& common, Eigen::VectorXd* y,
                          std::string* why) {
  cholmod_common* cc = common.get();
  auto* As = const_cast<cholmod_sparse*>(A);
  auto* fset = const_cast<SuiteSparse_long*>(sparse.data());
  cholmod_factor* L = cholmod_l_analyze_p(As, nullptr, fset, sparse.size(), cc);
  if (!L) {
    *why = "CHOLMOD analyze failed (status " + std::to_string(cc->status) + ")";
    return false;
  }
  bool factored = false;
  for (; *beta <= kMaxRegularization; *beta *= 100.0) {
    double beta2[2] = {*beta, 0.0};
    if (cholmod_l_factorize_p(As, beta2, fset, sparse.size(), L, cc) && cc->status == CHOLMOD_OK) {
      factored = true;
      break;
    }
  }
  if (!factored) {
    cholmod_l_free_factor(&L, cc);
    *why = "J J^T + beta I not positive definite up to beta = 1e-2";
    return false;
  }
  const long m = static_cast<long>(c.size());
  const long k = static_cast<long>(dense.size());
  // U = A(:, dense) as a dense m x k matrix.
  const auto* p = static_cast<const SuiteSparse_long*>(A->p);
  const auto* ri = static_cast<const SuiteSparse_long*>(A->i);
  const auto* v = static_cast<const double*>(A->x);
  Eigen::MatrixXd U = Eigen::MatrixXd::Zero(m, k);
  for (long d = 0; d < k; ++d) {
    for (SuiteSparse_long e = p[dense[d]]; e < p[dense[d] + 1]; ++e) U(ri[e], d) = v[e];
  }
  // S^{-1} applied to the columns of B (m x cols), in place.
  auto solve = [&](Eigen::MatrixXd* B) {
    cholmod_dense* rhs = cholmod_l_allocate_dense(m, B->cols(), m, CHOLMOD_REAL, cc);
    if (!rhs) return false;
    std::copy(B->data(), B->data() + B->size(), static_cast<double*>(rhs->x));
    cholmod_dense* x = cholmod_l_solve(CHOLMOD_A, L, rhs, cc);
    cholmod_l_free_dense(&rhs, cc);
    if (!x) return false;
    std::copy(static_cast<double*>(x->x), static_cast<double*>(x->x) + B->size(), B->data());
    cholmod_l_free_dense(&x, cc);
    return true;
  };
  Eigen::MatrixXd W = U;
  bool ok = k == 0 || solve(&W);
  Eigen::LDLT<Eigen::MatrixXd> capacitance;
  if (ok && k > 0) capacitance.compute(Eigen::MatrixXd::Identity(k, k) + U.transpose() * W);
  auto apply_inverse = [&](const Eigen::VectorXd& r, Eigen::VectorXd* out) {
    Eigen::MatrixXd b = r;
    if (!solve(&b)) return false;
    *out = b.col(0);
    if (k > 0) *out -= W * capacitance.solve(U.transpose() * *out);
    return true;
  };
  std::vector<SuiteSparse_long> all(sparse);
  all.insert(all.end(), dense.begin(), dense.end());
  ok = ok && apply_inverse(c, y);
  // Iterative refinement: corrects for the Woodbury cancellation and a raised beta only if
  // the latter was needed (the system then solved is the regularized one, as intended).
  for (int round = 0; ok && round < 3; ++round) {
    const Eigen::VectorXd r = c - NormalProduct(A, all, *beta, *y);
    if (r.norm() <= 1e-14 * c.norm()) break;
    Eigen::VectorXd correction;
    ok = apply_inverse(r, &correction);
    if (ok) *y += correction;
  }
  cholmod_l_free_factor(&L, cc);
  if (!ok) *why = "CHOLMOD solve failed";
  return ok && y->allFinite();
}

/// Minimum-norm step on the free columns F = sparse + dense: dx_F = -A_F^T y.
bool MinimumNormStep(CholmodSubmatrix& a, const std::vector<SuiteSparse_long>& sparse,
                     const std::vector<SuiteSparse_long>& dense, const Eigen::VectorXd& c,
                     double* beta, CholmodCommon& common, Eigen::VectorXd* dx, std::string* why) {
  const cholmod_sparse* A = a.get();
  Eigen::VectorXd y;
  if (!SolveNormalEquations(A, sparse, dense, c, beta, common, &y, why)) return false;
  const auto* p = static_cast<const SuiteSparse_long*>(A->p);
  const auto* i = static_cast<const SuiteSparse_long*>(A->i);
  const auto* v = static_cast<const double*>(A->x);
  dx->setZero();
  for (const auto* set : {&sparse, &dense}) {
    for (SuiteSparse_long j : *set) {
      double s = 0.0;
      for (SuiteSparse_long e = p[j]; e < p[j + 1]; ++e) s += v[e] * y[i[e]];
      (*dx)[j] = -s;
    }
  }
  return dx->allFinite();
}

}  // namespace

std::string ProjectionOptions::Validate() const {
  if (max_iterations < 0) {
    return "ProjectionOptions.max_iterations = " + std::to_string(max_iterations) + " must be >= 0";
  }
  if (!(tolerance > 0.0)) return "ProjectionOptions.tolerance must be > 0";
  if (!(regularization > 0.0) || regularization > kMaxRegularization) {
    return "ProjectionOptions.regularization = " + std::to_string(regularization) +
           " must be in (0, 1e-2]";
  }
  return "";
}

ProjectionResult ProjectOntoEqualities(Nlp& nlp, const Eigen::VectorXd& x0,
                                       const ProjectionOptions& options) {
  if (!nlp.finalized()) throw InputError("ProjectOntoEqualities: the Nlp is not finalized");
  if (x0.size() != nlp.num_variables()) {
    throw InputError("ProjectOntoEqualities: x0 has size " + std::to_string(x0.size()) +
                     ", expected " + std::to_string(nlp.num_variables()));
  }
  const std::string problem = options.Validate();
  if (!problem.empty()) throw InputError(problem);

  ProjectionResult result;
  result.x = x0;
  EqualityResidual residual(nlp);
  if (residual.rows().empty()) {
    result.x = Clip(nlp, x0);
    result.converged = true;
    result.message = "no equality constraints";
    return result;
  }
  if (!residual.Eval(x0)) {
    result.message = "constraints are not finite at the initial point";
    result.initial_violation = result.final_violation = INFINITY;
    return result;
  }
  result.initial_violation = residual.c().lpNorm<Eigen::Infinity>();
  Eigen::VectorXd x = Clip(nlp, x0);
  if (!residual.Eval(x)) {
    result.message = "constraints are not finite at the initial point clipped to the bounds";
    result.final_violation = INFINITY;
    return result;
  }
  result.x = x;
  Eigen::VectorXd c = residual.c();
  double violation = c.lpNorm<Eigen::Infinity>();

  const int n = nlp.num_variables();
  const Eigen::VectorXd& lower = nlp.variable_lower();
  const Eigen::VectorXd& upper = nlp.variable_upper();
  CholmodCommon common;
  CholmodSubmatrix a(nlp.jacobian_pattern(), residual.rows(), CholmodSubmatrix::Layout::kRows,
                     &common);
  std::vector<double> jac(nlp.jacobian_pattern().nnz());
  Eigen::VectorXd dx(n), trial(n);
  std::vector<SuiteSparse_long> free_set;
  std::vector<bool> is_dense(n, false);
  {
    const auto* p = static_cast<const SuiteSparse_long*>(a.get()->p);
    const double threshold =
        std::max<double>(kDenseMinCount, kDenseFraction * residual.rows().size());
    for (int j = 0; j < n; ++j) is_dense[j] = p[j + 1] - p[j] > threshold;
  }
  double beta = options.regularization;
  result.message = "iteration limit reached";
  while (true) {
    if (violation <= options.tolerance) {
      result.converged = true;
      result.message = "converged";
      break;
    }
    if (result.iterations >= options.max_iterations) break;
    if (!nlp.EvalJacobian(x.data(), jac.data())) {
      result.message = "Jacobian evaluation failed";
      break;
    }
    a.SetValues(jac.data());
    free_set.clear();
    for (int j = 0; j < n; ++j) {
      if (lower[j] < upper[j]) free_set.push_back(j);
    }
    // Bound-aware step: drop variables at a bound that the step pushes outward, recompute.
    bool ok = false;
    std::string why;
    for (int round = 0; round < kMaxActiveSetRounds; ++round) {
      if (free_set.empty()) {
        why = "no free variable left to move (all fixed or at bounds)";
        break;
      }
      std::vector<SuiteSparse_long> sparse_cols, dense_cols;
      for (SuiteSparse_long j : free_set) {
        (is_dense[j] && dense_cols.size() < kMaxDense ? dense_cols : sparse_cols).push_back(j);
      }
      if (sparse_cols.empty()) std::swap(sparse_cols, dense_cols);
      beta = options.regularization;
      ok = MinimumNormStep(a, sparse_cols, dense_cols, c, &beta, common, &dx, &why);
      if (!ok) break;
      const size_t before = free_set.size();
      free_set.erase(std::remove_if(free_set.begin(), free_set.end(),
                                    [&](SuiteSparse_long j) {
                                      return (x[j] <= lower[j] && dx[j] < 0.0) ||
                                             (x[j] >= upper[j] && dx[j] > 0.0);
                                    }),
                     free_set.end());
      if (free_set.size() == before) break;
    }
    if (!ok) {
      result.message = why;
      break;
    }
    // Backtracking on ||c||_2 over clipped trial points.
    const double phi0 = c.norm();
    bool accepted = false;
    for (double alpha = 1.0; alpha >= kMinStep; alpha *= 0.5) {
      trial = Clip(nlp, x + alpha * dx);
      if (residual.Eval(trial) && residual.c().norm() <= (1.0 - kArmijo * alpha) * phi0) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      result.message = "line search failed: no decrease of ||c|| along the Gauss-Newton step "
                       "(inconsistent constraints or bounds?)";
      break;
    }
    x = trial;
    c = residual.c();
    violation = c.lpNorm<Eigen::Infinity>();
    ++result.iterations;
  }
  result.x = x;
  result.final_violation = violation;
  return result;
}

}  // namespace sotp::sparse
