#pragma once
/// @file projection.h
/// Feasible warm start (`--set warm_start=project`): moves a guess onto the equality constraints
/// g_eq(x) = b of an Nlp by Gauss-Newton minimum-norm steps,
///
///   dx = -J_F^T (J_F J_F^T + beta I)^{-1} c,    c = g_eq(x) - b,   J_F = J_eq(:, F),
///
/// the least-change correction of the linearised constraints, with the sparse Cholesky
/// factorization of J_F J_F^T + beta I by CHOLMOD (which forms it from J_F without the user
/// forming the product). Bounds are respected by a bound-aware step: F is the set of free
/// variables; a variable at a bound whose step points outward is removed from F and the step is
/// recomputed (at most a few rounds), and every trial point is clipped to the bounds. A
/// backtracking line search on ||c||_2 makes every accepted step decrease the violation.
/// Inequality rows are left to the NLP solver. For a consistent system with full-rank J the
/// iteration converges quadratically, as Gauss-Newton for zero-residual problems does.

#include <Eigen/Core>

#include <string>

#include "sotp/core/nlp.h"

namespace sotp::sparse {

/// Options of ProjectOntoEqualities.
struct ProjectionOptions {
  /// Gauss-Newton iterations (each one Jacobian, one factorization, a few constraint
  /// evaluations). Default 20.
  int max_iterations = 20;
  /// Stop when max_r |c_r| <= tolerance (units of the constraints). Default 1e-10.
  double tolerance = 1e-10;
  /// beta added to the diagonal of J J^T. Tiny by default (1e-12) so steps stay Gauss-Newton; it
  /// is raised by factors of 100 (up to 1e-2) when the factorization finds J J^T singular, as
  /// with dependent equality rows.
  double regularization = 1e-12;

  /// Empty if valid, otherwise a message naming the bad field.
  std::string Validate() const;
};

/// Result of ProjectOntoEqualities.
struct ProjectionResult {
  Eigen::VectorXd x;             ///< projected point (inside the variable bounds)
  int iterations = 0;            ///< Gauss-Newton steps taken
  double initial_violation = 0;  ///< max |c| at the given x0
  double final_violation = 0;    ///< max |c| at x
  bool converged = false;        ///< final_violation <= tolerance
  std::string message;           ///< why it stopped
};

/// Projects x0 (size num_variables) onto the equality constraints of nlp, within the variable
/// bounds. Never throws for numerical trouble: it stops and says why in message, returning the
/// best point found. Uses Nlp::EvalJacobian (the active derivative mode).
/// @throws sotp::InputError if nlp is not finalized, x0 has the wrong size or options are invalid.
ProjectionResult ProjectOntoEqualities(Nlp& nlp, const Eigen::VectorXd& x0,
                                       const ProjectionOptions& options = {});

}  // namespace sotp::sparse
