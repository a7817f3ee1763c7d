#pragma once
/// @file derivative_check.h
/// Compares the derivatives an Nlp hands to the solvers against central finite differences and
/// names the worst entries by their row and column labels (what `sotp solve --check-derivatives`
/// prints). Checked are
///  - the constraint Jacobian from the active mode, Nlp::EvalJacobian (AD, or the override such
///    as colored finite differences), against central differences of Nlp::EvalConstraints, one
///    column at a time, so that entries outside jacobian_pattern() are seen too;
///  - the lower triangle of the Hessian of the Lagrangian L = f + lambda^T g (Nlp::EvalHessian,
///    obj_factor 1, multipliers lambda drawn uniformly from [-1, 1] with a fixed seed) against
///    central differences of grad L = EvalGradient + J^T lambda, with J from EvalJacobianExact.
///
/// The error measure of an entry with checked value a and finite-difference reference b is
///   rel_error = |a - b| / max(1, |b|),
/// i.e. absolute for entries of magnitude below one and relative above. An entry the pattern
/// declares structurally zero but whose reference has |b| > pattern_zero_tolerance is a
/// *pattern error*: it is reported with value 0 and counts like any other entry. Variables
/// fixed at Finalize (Nlp::variable_fixed) have no columns and are not checked.

#include <Eigen/Core>

#include <string>
#include <vector>

#include "sotp/core/nlp.h"

namespace sotp::sparse {

/// Options of CheckDerivatives.
struct DerivativeCheckOptions {
  /// Pass/fail threshold on the largest rel_error (see passed()). Default 1e-6.
  double tolerance = 1e-6;
  /// Relative step of the reference differences: h_j = step * max(1, |x_j|). Default
  /// cbrt(eps) ~ 6.06e-6, which balances O(h^2) truncation and O(eps / h) rounding (~1e-10).
  double step = 6.0554544523933395e-06;
  /// How many of the worst entries to keep per matrix. Default 10.
  int max_entries = 10;
  /// Also check the Hessian of the Lagrangian when the Nlp has one (Nlp::has_hessian()).
  bool check_hessian = true;
  /// |reference| above which an entry outside the pattern is a pattern error. Default 1e-7:
  /// well above the differencing noise (~1e-10) and below the default tolerance.
  double pattern_zero_tolerance = 1e-7;
  /// Keep the difference stencil inside the variable bounds where possible (see colored_fd.h).
  bool respect_bounds = true;
  /// Seed of the random multipliers used for the Hessian check.
  unsigned int seed = 12345;

  /// Empty if valid, otherwise a message naming the bad field.
  std::string Validate() const;
};

/// One compared entry. For a pattern error, value is 0 and outside_pattern is true.
struct DerivativeEntry {
  int row = 0;  ///< constraint row (Jacobian) or variable (Hessian)
  int col = 0;  ///< variable
  std::string row_label, col_label;
  double value = 0.0;      ///< from the checked derivative
  double reference = 0.0;  ///< central finite difference
  double rel_error = 0.0;  ///< |value - reference| / max(1, |reference|)
  bool outside_pattern = false;
};

/// Result of CheckDerivatives.
struct DerivativeCheckReport {
  double max_rel_error_jacobian = 0;
  double max_rel_error_hessian = 0;
  bool hessian_checked = false;
  int num_jacobian_entries = 0;  ///< compared pattern entries
  int num_hessian_entries = 0;
  int num_pattern_errors_jacobian = 0;
  int num_pattern_errors_hessian = 0;
  /// Worst entries (largest rel_error first), at most max_entries each.
  std::vector<DerivativeEntry> worst_jacobian, worst_hessian;
  /// Non-empty if an evaluation failed (then passed() is false).
  std::string failure;

  /// True if nothing failed and both maxima are <= tol.
  bool passed(double tol) const;
  /// Multi-line human-readable summary with the worst entries and their labels.
  std::string ToString() const;
};

/// Checks the derivatives of `nlp` at `x` (size num_variables). Costs 2 n constraint evaluations
/// (plus 2 n gradient/Jacobian evaluations for the Hessian) and O(m n) work: meant for a check,
/// not for every iteration.
/// @throws sotp::InputError if nlp is not finalized, x has the wrong size or options are invalid.
DerivativeCheckReport CheckDerivatives(Nlp& nlp, const Eigen::VectorXd& x,
                                       const DerivativeCheckOptions& options = {});

}  // namespace sotp::sparse
