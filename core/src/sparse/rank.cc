#include "sotp/core/sparse/rank.h"

#include <SuiteSparseQR.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "cholmod_matrix.h"
#include "sotp/core/errors.h"

namespace sotp::sparse {
namespace {

using internal::CholmodCommon;
using internal::CholmodSubmatrix;

void CheckPoint(const Nlp& nlp, const Eigen::VectorXd& x, const char* who) {
  if (!nlp.finalized()) throw InputError(std::string(who) + ": the Nlp is not finalized");
  if (x.size() != nlp.num_variables()) {
    throw InputError(std::string(who) + ": x has size " + std::to_string(x.size()) + ", expected " +
                     std::to_string(nlp.num_variables()));
  }
}

/// Dependent rows explained: at most this many get a combination (each costs one back solve).
constexpr int kMaxCombinations = 50;
/// Coefficients below this (of unit-scaled rows) are not listed in a combination.
constexpr double kCombinationCutoff = 1e-8;

/// Solves R11 c = b for the upper-triangular leading rank x rank block of R (CSC, long indices,
/// rows sorted, diagonal last in each column). b is overwritten by c.
bool BackSolve(const cholmod_sparse* R, long rank, std::vector<double>* b) {
  const auto* p = static_cast<const SuiteSparse_long*>(R->p);
  const auto* i = static_cast<const SuiteSparse_long*>(R->i);
  const auto* v = static_cast<const double*>(R->x);
  for (long j = rank - 1; j >= 0; --j) {
    const long last = p[j + 1] - 1;
    if (last < p[j] || i[last] != j || v[last] == 0.0) return false;
    const double c = (*b)[j] / v[last];
    (*b)[j] = c;
    for (long e = p[j]; e < last; ++e) (*b)[i[e]] -= c * v[e];
  }
  return true;
}

}  // namespace

RankReport DiagnoseEqualityRank(Nlp& nlp, const Eigen::VectorXd& x, double tol) {
  CheckPoint(nlp, x, "DiagnoseEqualityRank");
  RankReport report;
  std::vector<int> eq_rows;
  for (int r = 0; r < nlp.num_constraints(); ++r) {
    if (nlp.constraint_lower()[r] == nlp.constraint_upper()[r]) eq_rows.push_back(r);
  }
  report.num_equalities = static_cast<int>(eq_rows.size());
  if (eq_rows.empty()) return report;

  const SparsityPattern& jp = nlp.jacobian_pattern();
  std::vector<double> jac(jp.nnz());
  if (!nlp.EvalJacobian(x.data(), jac.data())) {
    report.failure = "EvalJacobian returned false";
    return report;
  }
  // Unit 2-norm scaling of the equality rows; zero rows stay zero (and are dependent).
  const int m_eq = report.num_equalities;
  std::vector<int> local(nlp.num_constraints(), -1);
  for (int k = 0; k < m_eq; ++k) local[eq_rows[k]] = k;
  std::vector<double> scale(m_eq, 0.0);
  for (int s = 0; s < jp.nnz(); ++s) {
    const int k = local[jp.row_index()[s]];
    if (k >= 0) scale[k] += jac[s] * jac[s];
  }
  for (double& sc : scale) sc = sc > 0.0 ? 1.0 / std::sqrt(sc) : 1.0;

  CholmodCommon common;
  CholmodSubmatrix at(jp, eq_rows, CholmodSubmatrix::Layout::kTransposed, &common);
  at.SetValues(jac.data(), scale.data());
  cholmod_sparse* R = nullptr;
  SuiteSparse_long* E = nullptr;
  const double spqr_tol = tol < 0.0 ? SPQR_DEFAULT_TOL : tol;
  const SuiteSparse_long rank =
      SuiteSparseQR<double>(SPQR_ORDERING_DEFAULT, spqr_tol, 0, at.get(), &R, &E, common.get());
  if (rank < 0 || !R) {
    report.failure =
        "SuiteSparseQR failed (CHOLMOD status " + std::to_string(common.get()->status) + ")";
    if (R) cholmod_l_free_sparse(&R, common.get());
    if (E) cholmod_l_free(m_eq, sizeof(SuiteSparse_long), E, common.get());
    return report;
  }
  report.rank = static_cast<int>(rank);
  report.tolerance = common.get()->SPQR_tol_used;
  auto column = [&](long k) { return E ? static_cast<int>(E[k]) : static_cast<int>(k); };

  // The dead columns of A E = Q [R11 R12] are the dependent rows; A_dead ~ A_live R11^-1 R12.
  const auto* rp = static_cast<const SuiteSparse_long*>(R->p);
  const auto* ri = static_cast<const SuiteSparse_long*>(R->i);
  const auto* rv = static_cast<const double*>(R->x);
  std::vector<double> b(rank);
  for (long k = rank; k < m_eq; ++k) {
    const int row = eq_rows[column(k)];
    report.dependent_rows.push_back(row);
    report.dependent_labels.push_back(nlp.constraint_label(row));
    std::vector<int> combo_rows;
    std::vector<std::string> combo_labels;
    std::vector<double> combo_coeffs;
    if ((k - rank) < kMaxCombinations && k < static_cast<long>(R->ncol)) {
      std::fill(b.begin(), b.end(), 0.0);
      for (long e = rp[k]; e < rp[k + 1]; ++e) {
        if (ri[e] < rank) b[ri[e]] = rv[e];
      }
      if (BackSolve(R, rank, &b)) {
        std::vector<long> order(rank);
        std::iota(order.begin(), order.end(), 0L);
        std::sort(order.begin(), order.end(),
                  [&](long a, long c) { return std::abs(b[a]) > std::abs(b[c]); });
        for (long idx : order) {
          if (std::abs(b[idx]) < kCombinationCutoff) break;
          combo_rows.push_back(eq_rows[column(idx)]);
          combo_labels.push_back(nlp.constraint_label(combo_rows.back()));
          combo_coeffs.push_back(b[idx]);
        }
      }
    }
    report.combination_rows.push_back(std::move(combo_rows));
    report.combination_labels.push_back(std::move(combo_labels));
    report.combination_coefficients.push_back(std::move(combo_coeffs));
  }
  cholmod_l_free_sparse(&R, common.get());
  if (E) cholmod_l_free(m_eq, sizeof(SuiteSparse_long), E, common.get());
  return report;
}

std::string RankReport::ToString() const {
  std::ostringstream os;
  if (!failure.empty()) {
    os << "equality rank: not computed (" << failure << ")\n";
    return os.str();
  }
  os << "equality constraints: " << num_equalities << ", numerical rank " << rank
     << " (SPQR tolerance " << tolerance << " on unit-scaled rows)";
  if (full_rank()) {
    os << ": full rank\n";
    return os.str();
  }
  os << ": rank-deficient by " << num_equalities - rank << "\n";
  constexpr size_t kMaxListed = 8;
  for (size_t d = 0; d < dependent_rows.size(); ++d) {
    os << "  dependent: " << dependent_labels[d] << " (row " << dependent_rows[d] << ")";
    const auto& rows = combination_rows[d];
    if (rows.empty()) {
      os << " -- zero row (or not analysed)\n";
      continue;
    }
    os << " ~ combination of";
    for (size_t i = 0; i < rows.size() && i < kMaxListed; ++i) {
      os << (i ? ", " : " ") << combination_coefficients[d][i] << " * " << combination_labels[d][i]
         << " (row " << rows[i] << ")";
    }
    if (rows.size() > kMaxListed) os << ", ... (" << rows.size() - kMaxListed << " more)";
    os << "\n";
  }
  return os.str();
}

std::vector<ViolatedConstraint> MostViolated(Nlp& nlp, const Eigen::VectorXd& x, int k) {
  CheckPoint(nlp, x, "MostViolated");
  std::vector<ViolatedConstraint> all;
  std::vector<double> g(nlp.num_constraints());
  if (!nlp.EvalConstraints(x.data(), g.data())) {
    ViolatedConstraint v;
    v.label = "(constraints could not be evaluated)";
    v.violation = std::numeric_limits<double>::infinity();
    all.push_back(v);
    return all;
  }
  auto consider = [&](int row, int variable, std::string label, double value, double lo,
                      double hi) {
    const double violation = std::max(lo - value, value - hi);
    if (violation > 0.0) all.push_back({row, variable, std::move(label), value, lo, hi, violation});
  };
  for (int r = 0; r < nlp.num_constraints(); ++r) {
    consider(r, -1, nlp.constraint_label(r), g[r], nlp.constraint_lower()[r],
             nlp.constraint_upper()[r]);
  }
  for (int j = 0; j < nlp.num_variables(); ++j) {
    consider(-1, j, "bound on " + nlp.variable_label(j), x[j], nlp.variable_lower()[j],
             nlp.variable_upper()[j]);
  }
  const size_t keep = std::min(all.size(), static_cast<size_t>(std::max(k, 0)));
  std::partial_sort(all.begin(), all.begin() + keep, all.end(),
                    [](const ViolatedConstraint& a, const ViolatedConstraint& b) {
                      return a.violation > b.violation;
                    });
  all.resize(keep);
  return all;
}

std::string DiagnosticReport(Nlp& nlp, const Eigen::VectorXd& x) {
  CheckPoint(nlp, x, "DiagnosticReport");
  std::ostringstream os;
  const RankReport rank = DiagnoseEqualityRank(nlp, x);
  os << rank.ToString();
  const auto violated = MostViolated(nlp, x, 10);
  if (violated.empty()) {
    os << "no constraint or bound is violated\n";
    return os.str();
  }
  os << "most violated (violation, value, [lower, upper], label):\n";
  for (const ViolatedConstraint& v : violated) {
    os << "  " << v.violation << "  " << v.value << "  [" << v.lower << ", " << v.upper << "]  "
       << v.label << "\n";
  }
  return os.str();
}

}  // namespace sotp::sparse
