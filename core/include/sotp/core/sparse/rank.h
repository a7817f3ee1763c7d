#pragma once
/// @file rank.h
/// Diagnostics of a point of an Nlp (what `sotp solve --diagnose` prints): the numerical rank of
/// the Jacobian of the equality constraints, with the constraints that are linearly dependent on
/// others named by label, and the most violated constraints and variable bounds.
///
/// The rank comes from a sparse QR factorization with column pivoting of J_eq^T (SuiteSparseQR,
/// T. A. Davis, "Algorithm 915, SuiteSparseQR", ACM TOMS 38(1), 2011), whose columns are the
/// equality rows scaled to unit 2-norm (so a row's scale does not decide whether it counts).
/// SPQR's rank detection (Heath's method) moves a column whose remaining norm falls below the
/// tolerance behind the others: those columns are the dependent rows reported. It is a reliable
/// detector of exact dependencies (duplicated or summed constraints, structurally zero rows) and
/// an estimate for near-dependencies.

#include <Eigen/Core>

#include <string>
#include <vector>

#include "sotp/core/nlp.h"

namespace sotp::sparse {

/// Result of DiagnoseEqualityRank.
struct RankReport {
  int num_equalities = 0;  ///< rows with lower == upper
  int rank = 0;            ///< numerical rank of J_eq (rows scaled to unit norm)
  double tolerance = 0.0;  ///< SPQR's column-norm tolerance actually used
  /// Equality rows found dependent on the others (Nlp row indices) and their labels.
  std::vector<int> dependent_rows;
  std::vector<std::string> dependent_labels;
  /// For each dependent row, the independent rows it is (numerically) a combination of, with
  /// the coefficients of the unit-scaled rows; empty for a zero row.
  std::vector<std::vector<int>> combination_rows;
  std::vector<std::vector<std::string>> combination_labels;
  std::vector<std::vector<double>> combination_coefficients;
  /// Non-empty if the Jacobian could not be evaluated or factorized.
  std::string failure;

  bool full_rank() const { return failure.empty() && rank == num_equalities; }
  /// Human-readable summary naming every dependent row and what it depends on.
  std::string ToString() const;
};

/// Numerical rank of the equality-constraint Jacobian at x (size num_variables), from
/// Nlp::EvalJacobian. `tol` < 0 selects SPQR's default, 20 (m + n) eps max column norm.
/// @throws sotp::InputError if nlp is not finalized or x has the wrong size.
RankReport DiagnoseEqualityRank(Nlp& nlp, const Eigen::VectorXd& x, double tol = -1);

/// A violated constraint row or variable bound.
struct ViolatedConstraint {
  int row = -1;       ///< constraint row, or -1 for a variable bound
  int variable = -1;  ///< variable index for a bound, else -1
  std::string label;  ///< constraint label, or "bound on <variable label>"
  double value = 0.0, lower = 0.0, upper = 0.0;
  double violation = 0.0;  ///< max(lower - value, value - upper) > 0
};

/// The k largest violations at x among constraint rows and variable bounds, largest first.
/// If the constraints cannot be evaluated, returns one entry with label "(constraints could not
/// be evaluated)" and infinite violation.
/// @throws sotp::InputError if nlp is not finalized or x has the wrong size.
std::vector<ViolatedConstraint> MostViolated(Nlp& nlp, const Eigen::VectorXd& x, int k = 10);

/// Human-readable report of the rank diagnosis and the 10 most violated constraints at x.
/// @throws sotp::InputError if nlp is not finalized or x has the wrong size.
std::string DiagnosticReport(Nlp& nlp, const Eigen::VectorXd& x);

}  // namespace sotp::sparse
