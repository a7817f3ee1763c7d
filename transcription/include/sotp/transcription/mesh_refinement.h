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
///
/// hp refinement (RefinementMethod::kHp; the default for radau, whose intervals may each have
/// their own degree N_k, Mesh::degree) follows Patterson, Hager & Rao, "A ph mesh refinement
/// method for optimal control", Optim. Control Appl. Meth. 36 (2015) 398-421: for an interval
/// with e_k > tol, P_k = ceil(log_{N_k}(e_k / tol)) (the logarithm to base N_k, base 2 for
/// N_k = 1; P_k >= 1); if N_k + P_k <= max_degree the interval keeps its width and gets degree
/// N_k + P_k, else it is split into B_k = max(ceil((N_k + P_k) / min_degree), 2) equal intervals
/// of degree min_degree (at most 1 + max_new_points_per_interval of them). An interval whose
/// error cannot be evaluated is split. One addition to the paper: an interval whose degree was
/// raised at the previous iteration (N -> N + P) and whose error fell by less than half the
/// predicted factor N^P (in decades) is taken as not smooth and split as above, rather than
/// raised again (the idea of Liu, Hager & Rao's smoothness test; without it hp crawled one degree
/// per iteration at Bryson–Denham's corners). The verification solve halves every interval and
/// keeps its degree, as for h.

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

/// h: split intervals only (eq. 27); hp: raise the degree or split (Patterson–Hager–Rao, above).
/// kDefault: hp for a transcription with per-interval degrees (radau), h for the others.
enum class RefinementMethod { kDefault, kH, kHp };
/// "default" | "h" | "hp".
std::string ToString(RefinementMethod method);
/// "h" | "hp". @throws sotp::InputError naming the value.
RefinementMethod ParseRefinementMethod(const std::string& name);
/// The method RefineMesh uses for `method` and `transcription` (kDefault resolved).
RefinementMethod ResolveRefinementMethod(RefinementMethod method,
                                         const Transcription& transcription);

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
  RefinementMethod method = RefinementMethod::kDefault;
  int min_degree = 3;   ///< hp: N_min, the degree of the pieces of a split interval (>= 1)
  int max_degree = 10;  ///< hp: N_max, the highest degree an interval may get (<= 30)
};

struct MeshIteration {
  int iteration = 0;
  int intervals = 0;                      ///< total over phases
  int variables = 0;                      ///< NLP variables
  int min_degree = 0, max_degree = 0;     ///< over the intervals (0 for methods without a degree)
  std::vector<std::vector<int>> degrees;  ///< per phase per interval (empty without a degree)
  double max_error = 0.0;                 ///< in tolerance units as returned by the error function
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

/// The Patterson–Hager–Rao decision (file comment) for intervals of degrees `degrees` with
/// `errors`: per interval the pieces (1 = keep the width) and their degree.
struct HpDecision {
  std::vector<int> pieces, degrees;
};
/// `split` (may be null): intervals to split even where N_k + P_k <= max_degree.
HpDecision HpFromErrors(const std::vector<double>& errors, const std::vector<int>& degrees,
                        double tolerance, int min_degree, int max_degree, int max_pieces,
                        const std::vector<bool>* split = nullptr);

/// Runs the refinement loop. `progress` (may be null) gets one line per iteration.
MeshRefinementResult RefineMesh(const Problem& problem, const Transcription& transcription,
                                std::vector<Mesh> meshes, const NlpSolveFn& solve,
                                const MeshRefinementOptions& options,
                                const IntervalErrorFn& errors = nullptr,
                                std::ostream* progress = nullptr,
                                const Solution* warm_start = nullptr);

}  // namespace sotp
