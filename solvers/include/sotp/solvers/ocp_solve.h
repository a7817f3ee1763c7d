#pragma once
/// @file ocp_solve.h
/// One call from an OCP to its solution: transcribe on a mesh, choose the derivative mode,
/// optionally project the guess onto the equality constraints, solve with a named backend,
/// optionally refine the mesh, and reconstruct the trajectories. `sotp solve`, `sotp bench` and
/// the SOTP recipe all go through here. Library `sotp::solve` (core, transcription and solvers
/// only: no robot models, no YAML).

#include <Eigen/Core>

#include <iosfwd>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "sotp/core/nlp.h"
#include "sotp/core/ocp.h"
#include "sotp/solvers/solver.h"
#include "sotp/transcription/mesh_refinement.h"
#include "sotp/transcription/transcription.h"

namespace sotp {

enum class DerivativeMode { kAd, kFdColored };
/// "ad" | "fd-colored". Parse throws sotp::InputError naming the value.
std::string ToString(DerivativeMode mode);
DerivativeMode ParseDerivativeMode(const std::string& name);

enum class WarmStartMode { kNone, kProject };
/// "none" | "project".
std::string ToString(WarmStartMode mode);
WarmStartMode ParseWarmStartMode(const std::string& name);

struct OcpSolveOptions {
  TranscriptionKind transcription = TranscriptionKind::kHermiteSimpson;
  /// Radau's polynomial degree K (collocation points per interval); 0 for kDefaultRadauDegree.
  int transcription_degree = 0;
  /// Uniform intervals per phase (used when `meshes` is empty), >= 1.
  int intervals = 20;
  /// Explicit meshes, one per phase; overrides `intervals`.
  std::vector<Mesh> meshes;
  std::string solver = "ipopt";
  SolverOptions solver_options;
  /// ad: the functions' exact derivatives; fd-colored: CPR finite differences (Jacobian only;
  /// the Hessian then falls back to limited memory).
  DerivativeMode derivatives = DerivativeMode::kAd;
  /// project: Gauss–Newton projection of the guess onto the equality constraints first.
  WarmStartMode warm_start = WarmStartMode::kNone;
  /// Patterns of the Jacobian and Hessian handed to the solver (Nlp::SetSparsity): block (every
  /// function's local block; fastest with Ipopt/MUMPS) or exact (structural nonzeros only).
  SparsityMode sparsity = SparsityMode::kBlock;
  bool refine = false;
  MeshRefinementOptions refinement;
  /// Wall time of the whole SolveOcp call at most, s (> 0; +inf: none). Each NLP solve is
  /// limited to what is left (SolverOptions::max_wall_time_s), so a spent budget ends the
  /// solve, or the refinement at its next solve, with status max-time and the point so far.
  double time_budget_s = std::numeric_limits<double>::infinity();
  /// One line per mesh-refinement iteration (may be null).
  std::ostream* progress = nullptr;
  /// Warm start from a previous solution of the same problem shape (may be null).
  const Solution* initial_solution = nullptr;
};

struct OcpSolveReport {
  SolveResult result;             ///< the last NLP solve
  int total_iterations = 0;       ///< over all refinement iterations
  double total_solve_time_s = 0;  ///< wall time of all NLP solves
  double total_eval_time_s = 0;   ///< of which in function/derivative evaluation
  int colors = 0;                 ///< colors of the CPR coloring (fd-colored only)
  double projection_initial_violation = 0, projection_final_violation = 0;
  int projection_iterations = 0;
  bool refined = false;
  bool refinement_converged = false;
  std::string refinement_message;
  std::vector<MeshIteration> refinement;
  std::unique_ptr<CollocationProblem> problem;  ///< the last NLP
  Eigen::VectorXd x;                            ///< its solution
  Solution solution;                            ///< reconstructed trajectories
  double objective = 0;                         ///< the problem's own objective
  double max_defect = 0;
  /// Relative discretization error of the solution (EstimateDiscretizationError().estimate),
  /// also in result.estimated_error. With refinement, converged means it is <= the tolerance.
  double estimated_error = 0;
  bool success() const { return result.success(); }
};

/// Validates the options (solver name and options, intervals) without solving.
/// @throws sotp::InputError naming the field.
void ValidateOcpSolveOptions(const OcpSolveOptions& options);

/// Solves. Bad input throws sotp::InputError; a failed solve returns a report whose
/// result.status says how it failed.
OcpSolveReport SolveOcp(const Problem& problem, const OcpSolveOptions& options);

}  // namespace sotp
