#pragma once
/// @file mesh_refinement.h
/// A generic mesh-refinement driver (the paper's Algorithm 1, eqs. 25-27): solve, estimate the
/// error of every interval, and split the intervals whose error exceeds the tolerance into
/// 1 + I_k equal parts, I_k the smallest count with e_k (1 + I_k)^-r <= tol (eq. 27 with
/// r = p + 1, p = Transcription::refinement_order()), warm-starting each new NLP from the
/// interpolated previous solution. Solving is a callback, so this layer does not depend on any
/// solver backend.
///
/// The default error is EstimateDiscretizationError (relative: dynamics residual and objective
/// quadrature, error_estimate.h). Where the solution is not smooth (a switch, a singular arc) the
/// error falls more slowly than h^(p+1); the driver then measures the rate r it observed on the
/// pieces of each split interval, r = log(e_parent / e_piece) / log(pieces) (Betts 2010 §4.7.3,
/// order reduction), and splits those pieces again with that r, so it does not crawl by one
/// point per iteration. When the error stops falling it says so in the message.

#include <Eigen/Core>

#include <functional>
#include <iosfwd>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "sotp/transcription/transcription.h"

namespace sotp {

/// What the driver needs back from a solve.
struct NlpSolveOutcome {
  bool success = false;
  Eigen::VectorXd x;
  std::string status;
  int iterations = 0;
  double seconds = 0.0;
};
using NlpSolveFn = std::function<NlpSolveOutcome(CollocationProblem& problem)>;

/// Per-interval errors of a solution, in the same units as the tolerance.
using IntervalErrorFn =
    std::function<std::vector<std::vector<double>>(const CollocationProblem&, const Solution&)>;

struct MeshRefinementOptions {
  double tolerance = 1e-6;               ///< accept when every interval's error <= tolerance
  int max_iterations = 10;               ///< solves at most (the first solve counts as iteration 1)
  int max_intervals = 5000;              ///< per phase; refinement stops (not converged) above this
  int max_new_points_per_interval = 10;  ///< cap on I_k per iteration
  /// With the default error estimate: once every interval is under the tolerance, solve once
  /// more on the mesh with every interval halved and accept only if J changed by at most the
  /// tolerance (relative); the finer solution is returned and its estimated error is the larger
  /// of its own estimate and that change. Otherwise refinement goes on with a tolerance
  /// tightened by the ratio. The check solve counts as an iteration.
  bool verify = true;
};

struct MeshIteration {
  int iteration = 0;
  int intervals = 0;       ///< total over phases
  double max_error = 0.0;  ///< in tolerance units as returned by the error function
  /// The solve's estimated discretization error (EstimateDiscretizationError().estimate; equal
  /// to max_error when a custom error function is used).
  double estimated_error = 0.0;
  /// A verification solve on the halved mesh: the relative change of J against the previous
  /// (coarser) solution; NaN for ordinary iterations.
  double objective_change = std::numeric_limits<double>::quiet_NaN();
  bool solved = false;
  std::string solver_status;
  int solver_iterations = 0;
  double solve_seconds = 0.0;
  std::vector<std::vector<double>> errors;  ///< per phase per interval
};

struct MeshRefinementResult {
  bool converged = false;  ///< every interval under tolerance
  bool solved = false;     ///< last NLP solve succeeded
  std::string message;
  std::vector<MeshIteration> iterations;
  std::unique_ptr<CollocationProblem> problem;  ///< the last NLP (its mesh is the final mesh)
  Eigen::VectorXd x;                            ///< the last NLP solution
  Solution solution;
  double estimated_error = 0.0;  ///< of the last solution (MeshIteration's)
};

/// New number of pieces for every interval by eq. 27 (1 = keep), with the convergence rate
/// order + 1, or per interval `rates[k]` where given (observed rates, see the file comment).
std::vector<int> PiecesFromErrors(const std::vector<double>& errors, double tolerance, int order,
                                  int max_new_points, const std::vector<double>* rates = nullptr);

/// Runs the refinement loop. `progress` (may be null) gets one line per iteration.
MeshRefinementResult RefineMesh(const Problem& problem, const Transcription& transcription,
                                std::vector<Mesh> meshes, const NlpSolveFn& solve,
                                const MeshRefinementOptions& options,
                                const IntervalErrorFn& errors = nullptr,
                                std::ostream* progress = nullptr,
                                const Solution* warm_start = nullptr);

}  // namespace sotp
