#pragma once
/// @file nlp.h
/// The nonlinear program as the solvers see it:
///
///   min_x  sum_t a_t g_{f(t), i(t)}(x_{I_f}) + b^T x + c0
///   s.t.   lo_r <= sum_t a_rt g_{f,i}(x_{I_f}) + sum_v B_rv x_v <= hi_r,    xl <= x <= xu
///
/// i.e. constraints and objective are linear combinations of the outputs of small NlpFunctions
/// (each evaluated once per x on the variables it touches) plus linear terms. This is how
/// collocation is built: a defect is linear in the node states and in the scaled dynamics at
/// the collocation points. The Jacobian pattern (and the lower triangle of the Hessian of the
/// Lagrangian) is fixed at Finalize(); every value pass is a scatter into precomputed slots.
/// Every variable and constraint row has a label, so diagnostics can name them.

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sotp/core/nlp_function.h"
#include "sotp/core/sparse/pattern.h"

namespace sotp {

/// Counters and timers of the evaluation callbacks (seconds are wall-clock).
struct NlpEvalStats {
  int objective_evals = 0;
  int gradient_evals = 0;
  int constraint_evals = 0;
  int jacobian_evals = 0;
  int hessian_evals = 0;
  double seconds = 0.0;  ///< total wall time spent inside Eval* (functions and derivatives)
  void Reset() { *this = NlpEvalStats{}; }
};

/// Multipliers of an NLP point, in the sign convention of sotp/solvers/solver.h:
/// grad f + J^T lambda - z_lower + z_upper = 0 at a KKT point, z_lower, z_upper >= 0.
struct NlpMultipliers {
  Eigen::VectorXd lambda;   ///< constraint multipliers, size num_constraints
  Eigen::VectorXd z_lower;  ///< lower-bound multipliers, size num_variables
  Eigen::VectorXd z_upper;  ///< upper-bound multipliers, size num_variables
};

/// Which entries a derivative pattern of the NLP holds (docs/framework.md "Sparsity").
/// kBlock: every entry of each function's local block (all its outputs x inputs, all its input
/// pairs), structural zeros included: the default, because Ipopt's MUMPS factors it faster (its
/// per-point blocks amalgamate into few fronts; the exact pattern gives ~4x more, tiny fronts).
/// kExact: only each function's structural nonzeros (JacobianStructure(), HessianStructure()).
/// Variables fixed at Finalize have no columns in either.
enum class SparsityMode { kBlock, kExact };
/// "block" | "exact". Parse throws sotp::InputError naming the value.
std::string ToString(SparsityMode mode);
SparsityMode ParseSparsityMode(const std::string& name);

class Nlp {
 public:
  Nlp() = default;

  // ----------------------------------------------------------------------------------------
  // Building (before Finalize)

  /// Adds `n` variables named `name[0..n)` (or `name.component_names[i]`) and returns the index
  /// of the first. `lower`, `upper`, `initial` have size n (use +-inf for no bound).
  int AddVariables(const std::string& name, int n, const Eigen::VectorXd& lower,
                   const Eigen::VectorXd& upper, const Eigen::VectorXd& initial,
                   const std::vector<std::string>& component_names = {});

  /// Registers a function evaluated on variables `inputs` (size f->num_inputs(), distinct).
  /// Returns its id; its outputs are referenced as (id, output index).
  /// `output_names` (optional, one per output) name the outputs in evaluation-failure reports.
  int AddFunction(std::shared_ptr<const NlpFunction> function, std::vector<int> inputs,
                  const std::string& label, std::vector<std::string> output_names = {});

  /// Adds a constraint row lower <= (terms) <= upper; equality when lower == upper.
  int AddConstraint(double lower, double upper, const std::string& label);
  /// Adds coeff * output `output` of function `function` to constraint `row`.
  void AddTerm(int row, int function, int output, double coeff);
  /// Adds coeff * x[variable] to constraint `row`.
  void AddLinearTerm(int row, int variable, double coeff);
  /// Adds coeff * output of a function to the objective.
  void AddObjectiveTerm(int function, int output, double coeff);
  /// Adds coeff * x[variable] to the objective.
  void AddObjectiveLinearTerm(int variable, double coeff);
  /// Adds a constant to the objective.
  void AddObjectiveConstant(double c) { objective_constant_ += c; }
  /// Declares that the NLP's objective is the negative of the problem's (a maximization):
  /// solvers still minimize it, and results report the problem's own, maximized value.
  void set_maximization(bool maximize) { maximization_ = maximize; }
  bool maximization() const { return maximization_; }

  /// Replaces the bounds of constraint `row` / variable `index` (before or after Finalize: bounds
  /// do not change the patterns). A variable fixed (lower == upper) at Finalize has no column in
  /// the patterns, so after Finalize it may be fixed at another value but not freed.
  /// @throws sotp::InputError for a bad index, NaN, lower > upper, or freeing a variable that
  /// was fixed at Finalize.
  void SetConstraintBounds(int row, double lower, double upper);
  void SetVariableBounds(int index, double lower, double upper);

  /// Fixes the sparsity patterns and scatter maps. No building afterwards. The patterns hold
  /// each function's local blocks or only its structural nonzeros (SetSparsity), and no entries
  /// in the columns (and Hessian rows) of variables fixed here (lower == upper).
  /// @throws sotp::InputError on inconsistent input (bad indices, NaN bounds, lower > upper).
  void Finalize();
  bool finalized() const { return finalized_; }
  /// The patterns of the Jacobian and of the Hessian (default kBlock for both). Before Finalize,
  /// or after it (the patterns and scatter maps are rebuilt; patterns or values read before are
  /// then stale). @throws sotp::InputError after Finalize when a Jacobian override is set.
  void SetSparsity(SparsityMode jacobian, SparsityMode hessian);
  SparsityMode jacobian_sparsity() const { return jac_mode_; }
  SparsityMode hessian_sparsity() const { return hess_mode_; }

  // ----------------------------------------------------------------------------------------
  // Queries

  int num_variables() const { return static_cast<int>(x_lower_.size()); }
  int num_constraints() const { return static_cast<int>(g_lower_.size()); }
  int num_functions() const { return static_cast<int>(functions_.size()); }
  const Eigen::VectorXd& variable_lower() const { return x_lower_; }
  const Eigen::VectorXd& variable_upper() const { return x_upper_; }
  const Eigen::VectorXd& constraint_lower() const { return g_lower_; }
  const Eigen::VectorXd& constraint_upper() const { return g_upper_; }
  const Eigen::VectorXd& initial_point() const { return x_initial_; }
  void set_initial_point(const Eigen::VectorXd& x0);
  /// A multiplier guess to start from together with initial_point(), e.g. the multipliers a
  /// solver returned for a neighbouring problem with the same variables and rows (a re-solve
  /// after a bound change). Backends that can use one do (Ipopt: it then starts with
  /// warm_start_init_point, see docs/framework.md); the others ignore it. Bound multipliers are
  /// clamped at 0 from below.
  /// @throws sotp::InputError for wrong sizes or non-finite entries.
  void set_initial_multipliers(const NlpMultipliers& m);
  void clear_initial_multipliers() { initial_multipliers_ = NlpMultipliers{}; }
  bool has_initial_multipliers() const {
    return initial_multipliers_.lambda.size() > 0 || initial_multipliers_.z_lower.size() > 0;
  }
  /// The guess (empty vectors when none was set).
  const NlpMultipliers& initial_multipliers() const { return initial_multipliers_; }
  const std::string& variable_label(int j) const { return x_labels_[j]; }
  const std::string& constraint_label(int r) const { return g_labels_[r]; }
  const std::string& function_label(int f) const { return functions_[f].label; }

  /// Constraint Jacobian pattern (num_constraints x num_variables, CSC).
  const sparse::SparsityPattern& jacobian_pattern() const { return jac_pattern_; }
  /// Lower triangle of the Hessian of the Lagrangian (num_variables square, CSC).
  const sparse::SparsityPattern& hessian_pattern() const { return hess_pattern_; }
  /// Whether variable j was fixed (lower == upper) at Finalize: it has no Jacobian column and no
  /// Hessian row or column (the derivatives with respect to it are not computed).
  bool variable_fixed(int j) const { return fixed_[j] != 0; }
  /// True when every function provides second derivatives.
  bool has_hessian() const { return has_hessian_; }

  // ----------------------------------------------------------------------------------------
  // Evaluation (what solver backends call). All return false on numerical failure.

  bool EvalObjective(const double* x, double* obj);
  bool EvalGradient(const double* x, double* grad);  ///< dense, num_variables
  bool EvalConstraints(const double* x, double* g);  ///< num_constraints
  /// Jacobian values in jacobian_pattern() slot order (nnz). Uses the override if one is set.
  bool EvalJacobian(const double* x, double* values);
  /// Jacobian from the functions' own derivatives, ignoring any override.
  bool EvalJacobianExact(const double* x, double* values);
  /// J^T lambda (size num_variables) from the functions' own derivatives, including the
  /// components of variables fixed at Finalize, which have no column in jacobian_pattern()
  /// (e.g. for their bound multipliers from stationarity).
  bool EvalJacobianTransposeProduct(const double* x, const double* lambda, double* out);
  /// Hessian of obj_factor * f + lambda^T g, lower triangle in hessian_pattern() slot order.
  bool EvalHessian(const double* x, double obj_factor, const double* lambda, double* values);

  /// Replaces the Jacobian computation (e.g. by colored finite differences, see core/sparse).
  using JacobianOverride = std::function<bool(const double* x, double* values)>;
  void set_jacobian_override(JacobianOverride f) { jacobian_override_ = std::move(f); }
  bool has_jacobian_override() const { return static_cast<bool>(jacobian_override_); }

  /// Largest bound violation of constraints and variables at x, and the label of the worst row.
  struct Violation {
    double max = 0.0;
    std::string label;
  };
  Violation MaxViolation(const double* x);

  NlpEvalStats& stats() { return stats_; }

  /// The first evaluation that failed since the last clear: which function (its label), which
  /// output and value (or "returned false") and its inputs by variable label, e.g.
  /// "function 'phase 'p' / dynamics at node 3' output v = nan (value pass) at x = 1, v = 0.5,
  /// ...". Empty if none failed. NlpSolver::Solve clears it and appends it to a failed result's
  /// message.
  const std::string& evaluation_failure() const { return evaluation_failure_; }
  void clear_evaluation_failure() { evaluation_failure_.clear(); }

 private:
  struct FunctionEntry {
    std::shared_ptr<const NlpFunction> function;
    std::vector<int> inputs;
    std::string label;
    std::vector<std::string> output_names;
    int out_offset = 0;        // into out_ buffer
    int jac_offset = 0;        // into jac_ buffer (m*n)
    int hess_slot_offset = 0;  // into hess_slots_ (n*n, -1 above diagonal handled)
  };
  struct Term {
    int row;  // -1 = objective
    int function;
    int output;
    double coeff;
  };
  struct LinearTerm {
    int row;  // -1 = objective
    int variable;
    double coeff;
  };

  void CheckBuilding(const char* what) const;
  bool UpdateValues(const double* x);
  bool UpdateJacobians(const double* x);
  void Gather(int f, const double* x);
  // The Jacobian and Hessian patterns and scatter maps for the current modes (Finalize).
  void BuildPatterns();
  /// Records the failure of function `f` (its outputs `out` with the bad one, or nullptr if it
  /// returned false) in `pass` unless one is recorded already; returns false.
  bool NoteFailure(int f, const double* out, int bad_output, const char* pass);

  bool finalized_ = false;
  bool has_hessian_ = true;
  SparsityMode jac_mode_ = SparsityMode::kBlock, hess_mode_ = SparsityMode::kBlock;
  int hess_size_ = 0;  // sum of the functions' n*n
  Eigen::VectorXd x_lower_, x_upper_, x_initial_;
  NlpMultipliers initial_multipliers_;
  Eigen::VectorXd g_lower_, g_upper_;
  std::vector<std::string> x_labels_, g_labels_;
  std::vector<FunctionEntry> functions_;
  std::vector<Term> terms_;
  std::vector<LinearTerm> linear_terms_;
  double objective_constant_ = 0.0;
  bool maximization_ = false;

  // Set up by Finalize.
  sparse::SparsityPattern jac_pattern_, hess_pattern_;
  std::vector<int> term_jac_slot_begin_;  // per term, into term_jac_slots_
  std::vector<int> term_jac_slots_;       // slot per (term, local input), -1 if structural zero
  std::vector<int> linear_jac_slot_;      // per linear term (constraint rows only)
  std::vector<int> hess_slots_;           // per function: n*n local -> slot (lower triangle)
  std::vector<std::vector<bool>> structures_;
  std::vector<char> fixed_;  // per variable: fixed at Finalize
  std::vector<double> out_, jac_, z_, local_hess_, weights_;
  std::vector<double> value_x_, jac_x_;
  bool value_valid_ = false, jac_valid_ = false;
  JacobianOverride jacobian_override_;
  NlpEvalStats stats_;
  std::string evaluation_failure_;
};

}  // namespace sotp
