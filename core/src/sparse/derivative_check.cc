#include "sotp/core/sparse/derivative_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "fd_stencil.h"
#include "sotp/core/errors.h"

namespace sotp::sparse {
namespace {

double RelError(double value, double reference) {
  return std::abs(value - reference) / std::max(1.0, std::abs(reference));
}

/// Keeps the `capacity` entries with the largest rel_error.
class WorstEntries {
 public:
  explicit WorstEntries(int capacity) : capacity_(std::max(capacity, 0)) {}

  /// Cheap pre-test so labels are only built for entries that will be kept.
  bool WouldKeep(double rel_error) const {
    if (capacity_ == 0) return false;
    return static_cast<int>(entries_.size()) < capacity_ || rel_error > entries_.back().rel_error;
  }
  void Add(DerivativeEntry e) {
    if (!WouldKeep(e.rel_error)) return;
    const auto at = std::upper_bound(
        entries_.begin(), entries_.end(), e.rel_error,
        [](double r, const DerivativeEntry& other) { return r > other.rel_error; });
    entries_.insert(at, std::move(e));
    if (static_cast<int>(entries_.size()) > capacity_) entries_.pop_back();
  }
  std::vector<DerivativeEntry> Take() { return std::move(entries_); }

 private:
  int capacity_;
  std::vector<DerivativeEntry> entries_;
};

/// Central-difference driver over the columns of `pattern`: for every column j it calls
/// eval(point, out) at the two stencil points, forms the quotient d (size pattern.num_rows())
/// and compares d against values in the column's slots (restricted to rows >= j when
/// lower_only) and against zero elsewhere. Columns of variables fixed at Finalize are not in the
/// patterns and are skipped, and so are their rows when lower_only (the rows of a Hessian are
/// variables too). Returns false if an evaluation fails.
template <typename Eval, typename RowLabel>
bool CompareColumns(Nlp& nlp, const Eigen::VectorXd& x, const SparsityPattern& pattern,
                    const std::vector<double>& values, bool lower_only,
                    const DerivativeCheckOptions& opt, Eval&& eval, RowLabel&& row_label,
                    double* max_error, int* num_entries, int* num_pattern_errors,
                    std::vector<DerivativeEntry>* worst_out) {
  const int m = pattern.num_rows(), n = pattern.num_cols();
  std::vector<double> xw(x.data(), x.data() + n), plus(m), minus(m), d(m);
  std::vector<int> mark(m, -1);
  WorstEntries worst(opt.max_entries);
  auto consider = [&](int r, int j, double value, double reference, bool outside) {
    const double err = RelError(value, reference);
    *max_error = std::max(*max_error, err);
    if (!worst.WouldKeep(err) || err == 0.0) return;
    worst.Add({r, j, row_label(r), nlp.variable_label(j), value, reference, err, outside});
  };
  for (int j = 0; j < n; ++j) {
    if (nlp.variable_fixed(j)) continue;
    const double h = internal::FdStep(x[j], opt.step);
    const internal::FdStencil st = internal::CentralStencil(
        x[j], h, nlp.variable_lower()[j], nlp.variable_upper()[j], opt.respect_bounds);
    xw[j] = st.plus;
    if (!eval(xw.data(), plus.data())) return false;
    xw[j] = st.minus;
    if (!eval(xw.data(), minus.data())) return false;
    xw[j] = x[j];
    const double inv = 1.0 / (st.plus - st.minus);
    for (int r = 0; r < m; ++r) d[r] = (plus[r] - minus[r]) * inv;
    for (int s = pattern.col_ptr()[j]; s < pattern.col_ptr()[j + 1]; ++s) {
      const int r = pattern.row_index()[s];
      mark[r] = j;
      ++*num_entries;
      consider(r, j, values[s], d[r], false);
    }
    for (int r = lower_only ? j : 0; r < m; ++r) {
      if (mark[r] == j || std::abs(d[r]) <= opt.pattern_zero_tolerance) continue;
      if (lower_only && nlp.variable_fixed(r)) continue;
      ++*num_pattern_errors;
      consider(r, j, 0.0, d[r], true);
    }
  }
  *worst_out = worst.Take();
  return true;
}

void AppendEntries(std::ostringstream& os, const std::vector<DerivativeEntry>& entries) {
  char buf[160];
  for (const DerivativeEntry& e : entries) {
    std::snprintf(buf, sizeof(buf), "    %-12.5g %-12.5g %-10.3g ", e.value, e.reference,
                  e.rel_error);
    os << buf << e.row_label << " / " << e.col_label << " (" << e.row << ", " << e.col << ")"
       << (e.outside_pattern ? "  [outside the sparsity pattern]" : "") << "\n";
  }
}

}  // namespace

std::string DerivativeCheckOptions::Validate() const {
  if (!(tolerance > 0.0)) {
    return "DerivativeCheckOptions.tolerance = " + std::to_string(tolerance) + " must be > 0";
  }
  if (!(step > 0.0) || !(step <= 0.1)) {
    return "DerivativeCheckOptions.step = " + std::to_string(step) + " must be in (0, 0.1]";
  }
  if (max_entries < 0) {
    return "DerivativeCheckOptions.max_entries = " + std::to_string(max_entries) + " must be >= 0";
  }
  if (!(pattern_zero_tolerance >= 0.0)) {
    return "DerivativeCheckOptions.pattern_zero_tolerance must be >= 0";
  }
  return "";
}

bool DerivativeCheckReport::passed(double tol) const {
  return failure.empty() && max_rel_error_jacobian <= tol &&
         (!hessian_checked || max_rel_error_hessian <= tol);
}

std::string DerivativeCheckReport::ToString() const {
  std::ostringstream os;
  if (!failure.empty()) os << "derivative check FAILED to evaluate: " << failure << "\n";
  os << "Jacobian: " << num_jacobian_entries << " entries, max rel error " << max_rel_error_jacobian
     << ", " << num_pattern_errors_jacobian << " nonzeros outside the pattern\n";
  if (!worst_jacobian.empty()) {
    os << "  worst entries:  value        reference    rel.error  row / column\n";
    AppendEntries(os, worst_jacobian);
  }
  if (hessian_checked) {
    os << "Hessian of the Lagrangian (lower triangle): " << num_hessian_entries
       << " entries, max rel error " << max_rel_error_hessian << ", " << num_pattern_errors_hessian
       << " nonzeros outside the pattern\n";
    if (!worst_hessian.empty()) {
      os << "  worst entries:  value        reference    rel.error  row / column\n";
      AppendEntries(os, worst_hessian);
    }
  } else {
    os << "Hessian: not checked\n";
  }
  return os.str();
}

DerivativeCheckReport CheckDerivatives(Nlp& nlp, const Eigen::VectorXd& x,
                                       const DerivativeCheckOptions& options) {
  if (!nlp.finalized()) throw InputError("CheckDerivatives: the Nlp is not finalized");
  if (x.size() != nlp.num_variables()) {
    throw InputError("CheckDerivatives: x has size " + std::to_string(x.size()) + ", expected " +
                     std::to_string(nlp.num_variables()));
  }
  const std::string problem = options.Validate();
  if (!problem.empty()) throw InputError(problem);
  DerivativeCheckReport report;
  const int m = nlp.num_constraints();

  // Jacobian from the active derivative mode.
  const SparsityPattern& jp = nlp.jacobian_pattern();
  std::vector<double> jac(jp.nnz());
  if (!nlp.EvalJacobian(x.data(), jac.data())) {
    report.failure = "EvalJacobian returned false at the check point";
    return report;
  }
  auto constraints = [&](const double* xp, double* g) { return nlp.EvalConstraints(xp, g); };
  auto constraint_label = [&](int r) { return nlp.constraint_label(r); };
  if (!CompareColumns(nlp, x, jp, jac, false, options, constraints, constraint_label,
                      &report.max_rel_error_jacobian, &report.num_jacobian_entries,
                      &report.num_pattern_errors_jacobian, &report.worst_jacobian)) {
    report.failure = "EvalConstraints returned false at a perturbed point";
    return report;
  }
  if (!options.check_hessian || !nlp.has_hessian()) return report;

  // Hessian of the Lagrangian with fixed random multipliers.
  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> lambda(m);
  for (double& l : lambda) l = uniform(rng);
  const SparsityPattern& hp = nlp.hessian_pattern();
  std::vector<double> hess(hp.nnz());
  if (!nlp.EvalHessian(x.data(), 1.0, lambda.data(), hess.data())) {
    report.failure = "EvalHessian returned false at the check point";
    return report;
  }
  std::vector<double> jac_work(jp.nnz());
  auto lagrangian_gradient = [&](const double* xp, double* grad) {
    if (!nlp.EvalGradient(xp, grad) || !nlp.EvalJacobianExact(xp, jac_work.data())) return false;
    for (int s = 0; s < jp.nnz(); ++s)
      grad[jp.col_index()[s]] += jac_work[s] * lambda[jp.row_index()[s]];
    return true;
  };
  auto variable_label = [&](int i) { return nlp.variable_label(i); };
  report.hessian_checked = true;
  if (!CompareColumns(nlp, x, hp, hess, true, options, lagrangian_gradient, variable_label,
                      &report.max_rel_error_hessian, &report.num_hessian_entries,
                      &report.num_pattern_errors_hessian, &report.worst_hessian)) {
    report.failure = "EvalGradient/EvalJacobianExact returned false at a perturbed point";
  }
  return report;
}

}  // namespace sotp::sparse
