#include "nlopt_problem.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "sotp/core/nlp.h"

namespace sotp::internal {

NloptProblem::NloptProblem(Nlp& nlp, int verbosity)
    : nlp_(nlp), verbosity_(verbosity), nlp_num_variables_(nlp.num_variables()) {
  const int n = nlp.num_variables();
  const Eigen::VectorXd& xl = nlp.variable_lower();
  const Eigen::VectorXd& xu = nlp.variable_upper();
  x_ = nlp.initial_point();
  std::vector<int> column_map(n, -1);
  for (int j = 0; j < n; ++j) {
    if (xl[j] == xu[j]) {
      x_[j] = xl[j];
    } else {
      column_map[j] = static_cast<int>(free_.size());
      free_.push_back(j);
    }
  }

  // Rows that still depend on a free variable, structurally.
  const sparse::SparsityPattern& pattern = nlp.jacobian_pattern();
  std::vector<bool> live(nlp.num_constraints(), false);
  for (int k = 0; k < pattern.nnz(); ++k) {
    if (column_map[pattern.col_index()[k]] >= 0) live[pattern.row_index()[k]] = true;
  }
  std::vector<sparse::RowTarget> eq_targets, ineq_targets;
  const Eigen::VectorXd& lo = nlp.constraint_lower();
  const Eigen::VectorXd& hi = nlp.constraint_upper();
  for (int r = 0; r < nlp.num_constraints(); ++r) {
    const bool bounded = std::isfinite(lo[r]) || std::isfinite(hi[r]);
    if (!live[r] || !bounded) {
      if (bounded) ++dropped_rows_;
      continue;
    }
    if (lo[r] == hi[r]) {
      eq_targets.push_back({r, num_equalities(), 1.0});
      eq_rows_.push_back(r);
      continue;
    }
    if (std::isfinite(hi[r])) {
      ineq_targets.push_back({r, num_inequalities(), 1.0});
      ineq_.push_back({r, hi[r], 1.0});
    }
    if (std::isfinite(lo[r])) {
      ineq_targets.push_back({r, num_inequalities(), -1.0});
      ineq_.push_back({r, lo[r], -1.0});
    }
  }
  eq_scatter_ =
      sparse::DenseRowMajorScatter(pattern, eq_targets, column_map, num_equalities(), num_free());
  ineq_scatter_ = sparse::DenseRowMajorScatter(pattern, ineq_targets, column_map,
                                               num_inequalities(), num_free());
  g_.assign(nlp.num_constraints(), 0.0);
  jac_.assign(pattern.nnz(), 0.0);
  grad_.assign(n, 0.0);
}

std::vector<double> NloptProblem::lower() const {
  std::vector<double> v(free_.size());
  for (size_t i = 0; i < free_.size(); ++i) {
    const double b = nlp_.variable_lower()[free_[i]];
    v[i] = std::isinf(b) ? -HUGE_VAL : b;
  }
  return v;
}

std::vector<double> NloptProblem::upper() const {
  std::vector<double> v(free_.size());
  for (size_t i = 0; i < free_.size(); ++i) {
    const double b = nlp_.variable_upper()[free_[i]];
    v[i] = std::isinf(b) ? HUGE_VAL : b;
  }
  return v;
}

std::vector<double> NloptProblem::start() const {
  std::vector<double> v(free_.size());
  for (size_t i = 0; i < free_.size(); ++i) {
    const int j = free_[i];
    v[i] = std::clamp(nlp_.initial_point()[j], nlp_.variable_lower()[j], nlp_.variable_upper()[j]);
  }
  return v;
}

Eigen::VectorXd NloptProblem::Expand(const double* y) const {
  Eigen::VectorXd x = x_;
  for (size_t i = 0; i < free_.size(); ++i) x[free_[i]] = y[i];
  return x;
}

void NloptProblem::Load(const double* y) {
  for (size_t i = 0; i < free_.size(); ++i) x_[free_[i]] = y[i];
}

void NloptProblem::Fail(const std::string& why, bool fatal) {
  ++failed_evaluations_;
  if (fatal && !stop_requested_) {
    stop_requested_ = true;
    stop_reason_ = why;
  }
}

bool NloptProblem::Constraints(const double* y) {
  Load(y);
  return nlp_.EvalConstraints(x_.data(), g_.data());
}

bool NloptProblem::Jacobian(const double* y) {
  Load(y);
  return nlp_.EvalJacobian(x_.data(), jac_.data());
}

double NloptProblem::Objective(const double* y, double* grad) {
  const bool first = objective_evaluations_ == 0;
  ++objective_evaluations_;
  try {
    Load(y);
    double f = 0.0;
    bool ok = nlp_.EvalObjective(x_.data(), &f);
    if (ok && grad) {
      ok = nlp_.EvalGradient(x_.data(), grad_.data());
      for (size_t i = 0; i < free_.size(); ++i) grad[i] = grad_[free_[i]];
    }
    if (!ok) {
      if (grad) std::fill(grad, grad + free_.size(), 0.0);
      Fail("the objective or its gradient could not be evaluated at the initial point", first);
      return HUGE_VAL;
    }
    if (verbosity_ >= 1 && grad) {
      const Nlp::Violation v = nlp_.MaxViolation(x_.data());
      if (objective_evaluations_ == 1) {
        std::printf("%6s %18s %10s\n", "evals", "objective", "max_viol");
      }
      std::printf("%6d %18.10e %10.3e\n", objective_evaluations_, f, v.max);
      std::fflush(stdout);
    }
    return f;
  } catch (const std::exception& e) {
    Fail(std::string("the objective callback threw: ") + e.what(), true);
  } catch (...) {
    Fail("the objective callback threw an unknown exception", true);
  }
  return HUGE_VAL;
}

void NloptProblem::Equalities(const double* y, double* result, double* grad) {
  const int m = num_equalities(), n = num_free();
  try {
    bool ok = Constraints(y);
    if (ok && grad) ok = Jacobian(y);
    if (ok) {
      for (int i = 0; i < m; ++i)
        result[i] = g_[eq_rows_[i]] - nlp_.constraint_lower()[eq_rows_[i]];
      if (grad) eq_scatter_.Apply(jac_.data(), grad);
      return;
    }
    Fail("equality constraints could not be evaluated", false);
  } catch (const std::exception& e) {
    Fail(std::string("the constraint callback threw: ") + e.what(), true);
  } catch (...) {
    Fail("the constraint callback threw an unknown exception", true);
  }
  std::fill(result, result + m, HUGE_VAL);
  if (grad) std::fill(grad, grad + static_cast<size_t>(m) * n, 0.0);
}

void NloptProblem::Inequalities(const double* y, double* result, double* grad) {
  const int m = num_inequalities(), n = num_free();
  try {
    bool ok = Constraints(y);
    if (ok && grad) ok = Jacobian(y);
    if (ok) {
      for (int i = 0; i < m; ++i) {
        const Inequality& c = ineq_[i];
        result[i] = c.sign * (g_[c.row] - c.bound);
      }
      if (grad) ineq_scatter_.Apply(jac_.data(), grad);
      return;
    }
    Fail("inequality constraints could not be evaluated", false);
  } catch (const std::exception& e) {
    Fail(std::string("the constraint callback threw: ") + e.what(), true);
  } catch (...) {
    Fail("the constraint callback threw an unknown exception", true);
  }
  std::fill(result, result + m, HUGE_VAL);
  if (grad) std::fill(grad, grad + static_cast<size_t>(m) * n, 0.0);
}

}  // namespace sotp::internal
