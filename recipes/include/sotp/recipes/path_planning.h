#pragma once
/// @file path_planning.h
/// Stage 1 of the SOTP scheme (paper §2): path planning (PP) by Hermite–Simpson collocation in
/// arc length s, with the joint positions q as states and u = dq/ds as controls, the Cartesian
/// path c(q, s) = 0 and its rate along the path dc/dq u + dc/ds = 0 as constraints at the mesh
/// nodes (eq. 16 puts c at the midpoints too; with a full pose on six joints that makes the
/// node slopes a running sum and the error O(h^3) and global, see docs/sotp.md), and mesh
/// refinement by the paper's Algorithm 1 until the path discretization error is under the
/// tolerances:
///  - joint space: the mean joint deviation on interval k,
///      e_k = max_i (1/h_k) ∫_{s_k}^{s_k+1} |q~_i(s) - q̄_i(s)| ds   (rad),
///    with q̄(s) = iKine(R(s)) the ideal joint path (eq. 21) and q~ the Hermite–Simpson
///    interpolant (eq. 23); eq. 25 without the division is in rad·mm, which cannot be compared
///    with a tolerance in rad, so we divide by the interval length;
///  - Cartesian space: c_k = max over s in interval k of |fKine(q~(s)) - R(s)| (mm).
/// Nodes are added per interval by eq. 27 with the exponent of these pointwise-order errors
/// (O(h^4) for Hermite–Simpson): I_k is the smallest count with
/// max(e_k/δ1, c_k/δ2) (1 + I_k)^-4 <= 1.

#include <Eigen/Core>

#include <iosfwd>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sotp/core/nlp.h"
#include "sotp/models/robot_model.h"
#include "sotp/recipes/orientation.h"
#include "sotp/recipes/path.h"
#include "sotp/solvers/solver.h"
#include "sotp/transcription/solution.h"

namespace sotp::recipes {

struct PathPlanningOptions {
  /// Initial uniform intervals (paper: N = 19, i.e. 20 nodes). >= 1.
  int initial_intervals = 19;
  /// δ1: joint-space tolerance on the mean joint deviation per interval, rad (paper: 1e-3).
  double tol_joint_rad = 1e-3;
  /// δ2: Cartesian tolerance on the tool's deviation from the path between nodes, mm
  /// (paper: 2e-3 mm, a tenth of the ROCR6's 0.02 mm accuracy).
  double tol_cartesian_mm = 2e-3;
  /// Refinement iterations (NLP solves) at most, >= 1.
  int max_iterations = 12;
  /// Key nodes at most; refinement stops unconverged above this.
  int max_nodes = 2000;
  /// Initial guess: `ik` (inverse kinematics along the path, default) or `zero` (the paper's
  /// q = 0, u = 0, eqs. 71-72).
  enum class Guess { kIk, kZero } guess = Guess::kIk;
  /// Weight of the regularizing cost w ∫ |dq/ds|^2 ds (rad^2/mm). With a full-pose path on a
  /// six-axis arm the NLP is square and the cost only selects among round-off; with a
  /// position-only path it selects the shortest joint motion. Default 1.
  double regularization = 1.0;
  /// |q| <= qmax (rad, n); empty: the model's position limits.
  Eigen::VectorXd qmax;
  /// |dq/ds| <= umax (rad/mm, n); empty: unbounded (paper eq. 68).
  Eigen::VectorXd umax;
  /// Samples per interval for the Cartesian error (plus 8 Gauss–Legendre points).
  int error_samples = 16;
  std::string solver = "ipopt";
  SolverOptions solver_options;
  /// Wall time of the whole PlanPath call at most, s (> 0; +inf: none). Each NLP solve is
  /// limited to what is left (SolverOptions::max_wall_time_s) and refinement stops, not
  /// converged, once it is spent, with the iterations so far.
  double time_budget_s = std::numeric_limits<double>::infinity();
  /// Jacobian and Hessian patterns handed to the solver (Nlp::SetSparsity; docs/framework.md
  /// "Sparsity"): per-point blocks (faster with Ipopt's MUMPS) or the structural nonzeros only.
  SparsityMode sparsity = SparsityMode::kBlock;
  /// Empty if valid, otherwise a message naming the field.
  std::string Validate() const;
};

/// One refinement iteration (a row of the paper's Table 1).
struct PathPlanningIteration {
  int iteration = 0;
  int nodes = 0;
  double max_joint_error_rad = 0;
  double max_cartesian_error_mm = 0;
  std::vector<double> s_nodes;          ///< mesh, mm
  std::vector<double> joint_error;      ///< per interval, rad
  std::vector<double> cartesian_error;  ///< per interval, mm
  std::string solver_status;
  int solver_iterations = 0;
  double solve_time_s = 0;
};

struct PathPlanningResult {
  bool converged = false;  ///< both tolerances met
  bool solved = false;     ///< last NLP solve succeeded
  std::string message;
  std::vector<PathPlanningIteration> iterations;
  std::vector<double> key_s;  ///< key-node arc lengths, mm (K)
  Eigen::MatrixXd key_q;      ///< key-node joint positions, K x n
  PhaseSolution solution;     ///< the PP interpolant: t = s (mm), x = q, u = dq/ds
  double solve_time_s = 0;    ///< NLP solves only
  double total_time_s = 0;    ///< including IK, error estimation and set-up
  int total_solver_iterations = 0;
  /// The tolerances δ1 (rad) and δ2 (mm) the mesh was refined to (PlanPath copies them from its
  /// options). TP holds a joint path of its own (the C2 spline under a jerk limit) to them.
  double tol_joint_rad = 1e-3, tol_cartesian_mm = 2e-3;
};

/// Runs PP with refinement. `q0` (n) must put the tool on the path start (and orientation);
/// `qf` (optional) on its end. `orientation` empty = position-only path.
/// @throws sotp::InputError for bad options, a q0/qf off the path, a path that is unreachable
///   or leaves the joint limits (naming s and the joint).
PathPlanningResult PlanPath(std::shared_ptr<const models::RobotModel> model,
                            std::shared_ptr<const Path> path,
                            const std::optional<OrientationProfile>& orientation,
                            const Eigen::VectorXd& q0, const std::optional<Eigen::VectorXd>& qf,
                            const PathPlanningOptions& options, std::ostream* progress = nullptr);

/// The ideal joint path q̄(s) = iKine(R(s)) at the given s values, by continuation from q0.
/// @throws sotp::InputError naming s when unreachable or outside |q| <= qmax.
std::vector<Eigen::VectorXd> IdealJointPath(const models::RobotModel& model, const Path& path,
                                            const std::optional<OrientationProfile>& orientation,
                                            const Eigen::VectorXd& q0, const std::vector<double>& s,
                                            const Eigen::VectorXd& qmax);

}  // namespace sotp::recipes
