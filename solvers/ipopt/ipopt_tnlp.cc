#include "ipopt_tnlp.h"

#include <cstdio>
#include <exception>

#include "sotp/core/nlp.h"
#include "sotp/core/sparse/convert.h"

namespace sotp::internal {

NlpTnlp::NlpTnlp(Nlp& nlp, bool exact_hessian, int verbosity, double max_wall_time_s,
                 Clock::time_point start, std::function<bool()> stop_requested)
    : nlp_(nlp), exact_hessian_(exact_hessian && nlp.has_hessian()), verbosity_(verbosity),
      max_wall_time_s_(max_wall_time_s), start_(start), stop_requested_(std::move(stop_requested)) {
}

template <typename F>
bool NlpTnlp::Guard(F&& evaluate) {
  bool ok = false;
  try {
    ok = evaluate();
  } catch (const std::exception& e) {
    if (callback_exception_.empty()) callback_exception_ = e.what();
  } catch (...) {
    if (callback_exception_.empty()) callback_exception_ = "unknown exception";
  }
  last_evaluation_failed_ = !ok;
  if (!ok) ++failed_evaluations_;
  return ok;
}

bool NlpTnlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                           Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = nlp_.num_variables();
  m = nlp_.num_constraints();
  nnz_jac_g = nlp_.jacobian_pattern().nnz();
  nnz_h_lag = exact_hessian_ ? nlp_.hessian_pattern().nnz() : 0;
  index_style = C_STYLE;
  return true;
}

bool NlpTnlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                              Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  // Ipopt reads any bound beyond +-nlp_upper_bound_inf (1e19) as infinite, so +-inf is fine.
  for (Ipopt::Index j = 0; j < n; ++j) {
    x_l[j] = nlp_.variable_lower()[j];
    x_u[j] = nlp_.variable_upper()[j];
  }
  for (Ipopt::Index r = 0; r < m; ++r) {
    g_l[r] = nlp_.constraint_lower()[r];
    g_u[r] = nlp_.constraint_upper()[r];
  }
  return true;
}

bool NlpTnlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                                 Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                                 bool init_lambda, Ipopt::Number* lambda) {
  if (init_x) {
    for (Ipopt::Index j = 0; j < n; ++j) x[j] = nlp_.initial_point()[j];
  }
  // Ipopt asks for multipliers only with warm_start_init_point yes: the Nlp's guess if it has
  // one (DoSolve then turns the warm start on), else zero, which Ipopt pushes away from zero
  // (warm_start_mult_bound_push).
  const NlpMultipliers& guess = nlp_.initial_multipliers();
  if (init_z) {
    const bool have = guess.z_lower.size() == n;
    for (Ipopt::Index j = 0; j < n; ++j) {
      z_L[j] = have ? guess.z_lower[j] : 0.0;
      z_U[j] = have ? guess.z_upper[j] : 0.0;
    }
  }
  if (init_lambda) {
    const bool have = guess.lambda.size() == m;
    for (Ipopt::Index r = 0; r < m; ++r) lambda[r] = have ? guess.lambda[r] : 0.0;
  }
  return true;
}

bool NlpTnlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  return Guard([&] { return nlp_.EvalObjective(x, &obj_value); });
}

bool NlpTnlp::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) {
  return Guard([&] { return nlp_.EvalGradient(x, grad_f); });
}

bool NlpTnlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) {
  return Guard([&] { return nlp_.EvalConstraints(x, g); });
}

bool NlpTnlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                         Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (values == nullptr) {
    sparse::SlotTriplets(nlp_.jacobian_pattern(), iRow, jCol, 0);
    return true;
  }
  return Guard([&] { return nlp_.EvalJacobian(x, values); });
}

bool NlpTnlp::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor,
                     Ipopt::Index, const Ipopt::Number* lambda, bool, Ipopt::Index,
                     Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (!exact_hessian_) return false;  // not called: hessian_approximation is limited-memory
  if (values == nullptr) {
    // Lower triangle (row >= column), which is what Ipopt expects of a symmetric matrix.
    sparse::SlotTriplets(nlp_.hessian_pattern(), iRow, jCol, 0);
    return true;
  }
  return Guard([&] { return nlp_.EvalHessian(x, obj_factor, lambda, values); });
}

void NlpTnlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                                const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                                const Ipopt::Number*, const Ipopt::Number* lambda,
                                Ipopt::Number obj_value, const Ipopt::IpoptData*,
                                Ipopt::IpoptCalculatedQuantities*) {
  finalized_ = true;
  solver_return_ = status;
  objective_ = obj_value;
  if (x) x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  if (z_L) z_lower_ = Eigen::Map<const Eigen::VectorXd>(z_L, n);
  if (z_U) z_upper_ = Eigen::Map<const Eigen::VectorXd>(z_U, n);
  if (lambda) lambda_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
}

bool NlpTnlp::intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter,
                                    Ipopt::Number obj_value, Ipopt::Number inf_pr,
                                    Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number,
                                    Ipopt::Number, Ipopt::Number, Ipopt::Number alpha_pr,
                                    Ipopt::Index ls_trials, const Ipopt::IpoptData*,
                                    Ipopt::IpoptCalculatedQuantities*) {
  iterations_ = iter;
  if (verbosity_ == 1) {
    if (iter == 0) {
      std::printf("%5s %16s %10s %10s %9s %9s %3s\n", "iter", "objective", "inf_pr", "inf_du", "mu",
                  "alpha_pr", "ls");
    }
    std::printf("%4d%c %16.9e %10.3e %10.3e %9.2e %9.2e %3d\n", static_cast<int>(iter),
                mode == Ipopt::RestorationPhaseMode ? 'r' : ' ', obj_value, inf_pr, inf_du, mu,
                alpha_pr, static_cast<int>(ls_trials));
    std::fflush(stdout);
  }
  if (!callback_exception_.empty()) return false;  // stop: a callback threw
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  if (elapsed > max_wall_time_s_) {
    time_limit_hit_ = true;
    return false;
  }
  if (stop_requested_ && stop_requested_()) {
    caller_stopped_ = true;
    return false;
  }
  return true;
}

}  // namespace sotp::internal
