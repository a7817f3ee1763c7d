#pragma once
// Internal to the NLopt backends: the NLP as NLopt's gradient-based algorithms see it. Includes no
// NLopt header.
//
//   variables    the free variables only: those with lower == upper are fixed at that value and
//                removed (SLSQP's least-squares subproblem can misbehave on zero-width boxes);
//   equalities   one vector  h(y) = g_r(x(y)) - lo_r = 0    for rows with lo_r == hi_r;
//   inequalities one vector  c(y) <= 0 with  g_r - hi_r  for finite hi_r  and  lo_r - g_r  for
//                finite lo_r (a two-sided row contributes both);
//   bounds       [xl, xu] of the free variables, +-inf as +-HUGE_VAL.
//
// Rows whose Jacobian has no structural entry in a free column are constant in y and dropped
// (their violation is still reported by Nlp::MaxViolation). Gradients come from the NLP's
// sparse Jacobian through sparse::DenseRowMajorScatter, as dense row-major m x n blocks, which is
// the layout of nlopt_mfunc.

#include <Eigen/Core>
#include <functional>

#include <string>
#include <vector>

#include "sotp/core/sparse/convert.h"

namespace sotp {
class Nlp;
}

namespace sotp::internal {

class NloptProblem {
 public:
  /// @param verbosity 1 or more prints one line per gradient evaluation (an SQP iteration).
  NloptProblem(Nlp& nlp, int verbosity);

  int num_free() const { return static_cast<int>(free_.size()); }
  int num_fixed() const { return nlp_num_variables_ - num_free(); }
  int num_equalities() const { return static_cast<int>(eq_rows_.size()); }
  int num_inequalities() const { return static_cast<int>(ineq_.size()); }
  int num_dropped_rows() const { return dropped_rows_; }
  /// NLP row of equality i (0 <= i < num_equalities()).
  int equality_row(int i) const { return eq_rows_[i]; }

  /// Bounds of the free variables (HUGE_VAL for none) and the initial point clipped into them.
  std::vector<double> lower() const;
  std::vector<double> upper() const;
  std::vector<double> start() const;

  /// The full NLP point for free values `y` (size num_free()).
  Eigen::VectorXd Expand(const double* y) const;

  // Evaluations in NLopt's calling conventions (grad may be null: values only).
  // A failed evaluation returns HUGE_VAL (objective) or fills HUGE_VAL (constraints), which makes
  // SLSQP's line search step back. A failure at the very first point, or an exception, sets
  // stop_requested(): the caller's NLopt callback must then stop the run.
  double Objective(const double* y, double* grad);
  void Equalities(const double* y, double* result, double* grad);
  void Inequalities(const double* y, double* result, double* grad);

  int objective_evaluations() const { return objective_evaluations_; }
  int failed_evaluations() const { return failed_evaluations_; }
  bool stop_requested() const { return stop_requested_; }
  const std::string& stop_reason() const { return stop_reason_; }

  /// The caller's SolverOptions::stop_requested (may be empty), polled by PollCallerStop.
  void set_caller_stop(std::function<bool()> stop) { caller_stop_ = std::move(stop); }
  /// True, and remembered, once the caller's function has asked to stop.
  bool PollCallerStop() {
    if (!caller_stopped_ && caller_stop_ && caller_stop_()) caller_stopped_ = true;
    return caller_stopped_;
  }
  bool caller_stopped() const { return caller_stopped_; }

 private:
  struct Inequality {
    int row;
    double bound;
    double sign;  // +1: g - hi <= 0; -1: lo - g <= 0
  };

  void Load(const double* y);
  bool Constraints(const double* y);
  bool Jacobian(const double* y);
  void Fail(const std::string& why, bool fatal);

  Nlp& nlp_;
  int verbosity_;
  int nlp_num_variables_;
  std::vector<int> free_;  // NLP index of each free variable
  Eigen::VectorXd x_;      // full point, fixed entries preset
  std::vector<int> eq_rows_;
  std::vector<Inequality> ineq_;
  int dropped_rows_ = 0;
  sparse::DenseRowMajorScatter eq_scatter_, ineq_scatter_;
  std::vector<double> g_, jac_, grad_;

  int objective_evaluations_ = 0;
  int failed_evaluations_ = 0;
  bool stop_requested_ = false;
  std::string stop_reason_;
  std::function<bool()> caller_stop_;
  bool caller_stopped_ = false;
};

}  // namespace sotp::internal
