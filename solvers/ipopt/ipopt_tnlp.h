#pragma once
// Internal to the Ipopt backend: the adapter that presents an sotp::Nlp as an Ipopt::TNLP.
// This header includes Ipopt and must never be included from a public header.

#include <IpTNLP.hpp>

#include <Eigen/Core>

#include <chrono>
#include <functional>
#include <string>

namespace sotp {
class Nlp;
}

namespace sotp::internal {

/// TNLP over an Nlp: bounds, starting point and multiplier guess from the Nlp, derivatives from
/// its exact Jacobian (triplets of the CSC pattern) and, when `exact_hessian`, its Hessian of
/// the Lagrangian (lower triangle). Evaluation failures are returned to Ipopt as `false` (Ipopt
/// then cuts the step); exceptions from the callbacks are caught here and end the run, since
/// they must not travel through Ipopt's C-compatible frames. Records the final iterate and
/// multipliers.
class NlpTnlp final : public Ipopt::TNLP {
 public:
  using Clock = std::chrono::steady_clock;

  /// @param verbosity       1 prints one line per iteration to stdout, otherwise silent.
  /// @param max_wall_time_s wall-time budget (s) measured from `start`; +inf for none.
  /// @param stop_requested  polled each iteration (may be empty): true stops the run.
  NlpTnlp(Nlp& nlp, bool exact_hessian, int verbosity, double max_wall_time_s,
          Clock::time_point start, std::function<bool()> stop_requested = {});

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess,
              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  // What the run left behind.
  bool finalized() const { return finalized_; }
  Ipopt::SolverReturn solver_return() const { return solver_return_; }
  const Eigen::VectorXd& x() const { return x_; }
  const Eigen::VectorXd& lambda() const { return lambda_; }
  const Eigen::VectorXd& z_lower() const { return z_lower_; }
  const Eigen::VectorXd& z_upper() const { return z_upper_; }
  double objective() const { return objective_; }
  int iterations() const { return iterations_; }
  int failed_evaluations() const { return failed_evaluations_; }
  bool last_evaluation_failed() const { return last_evaluation_failed_; }
  bool time_limit_hit() const { return time_limit_hit_; }
  /// The caller's stop_requested asked to stop.
  bool caller_stopped() const { return caller_stopped_; }
  /// Non-empty if a callback threw; the run was then stopped.
  const std::string& callback_exception() const { return callback_exception_; }

 private:
  // Runs an Nlp evaluation, turning a failure into `false` and an exception into a recorded
  // message plus `false`.
  template <typename F>
  bool Guard(F&& evaluate);

  Nlp& nlp_;
  bool exact_hessian_;
  int verbosity_;
  double max_wall_time_s_;
  Clock::time_point start_;

  bool finalized_ = false;
  Ipopt::SolverReturn solver_return_ = Ipopt::UNASSIGNED;
  Eigen::VectorXd x_, lambda_, z_lower_, z_upper_;
  double objective_ = 0.0;
  int iterations_ = 0;
  int failed_evaluations_ = 0;
  bool last_evaluation_failed_ = false;
  bool time_limit_hit_ = false;
  std::function<bool()> stop_requested_;
  bool caller_stopped_ = false;
  std::string callback_exception_;
};

}  // namespace sotp::internal
