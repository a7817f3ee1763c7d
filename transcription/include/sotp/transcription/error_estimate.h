#pragma once
/// @file error_estimate.h
/// Discretization error of a collocation solution, relative, so that one tolerance means the
/// same on every problem (Betts 2010 §4.7; Kelly 2017 §5). Two parts, both measured between the
/// collocation points with 8-point Gauss–Legendre quadrature on the method's own interpolants:
///
///  - dynamics: per interval k and state i, the integrated residual
///      eta_ik = ∫_{t_k}^{t_k+1} |dx~_i/dt - f_i(x~, u~, p, t)| dt,
///    relative to the state's scale, eps_k = max_i eta_ik / (1 + w_i), w_i the largest |x~_i| or
///    |dx~_i/dt| at the nodes of the phase (Betts eq. 4.185). It vanishes at the collocation points
///    and sees a trajectory that does not satisfy the dynamics in between (a boundary layer
///    resolved by too few intervals).
///  - objective: per interval, the difference between the Lagrange integral of the interpolated
///    trajectory and the method's quadrature of it, relative to |J| (or to the integral of |L|
///    where that is larger, so a J that nearly cancels does not make every error huge). It sees
///    what the dynamics residual cannot: with dynamics that the interpolant satisfies exactly (x' =
///    u under Hermite–Simpson), J still carries the quadrature and control discretization error.
///
/// estimate = max(max_k eps_k, sum_k objective_k). Refinement accepts a mesh when the estimate is
/// under the tolerance and splits the intervals whose larger of eps_k and objective_k · D / h_k
/// (D the summed duration of the phases: each interval's share of the objective's tolerance) is
/// above it; if the estimate is above the tolerance, at least one interval is.

#include <vector>

#include "sotp/core/ocp.h"
#include "sotp/transcription/solution.h"

namespace sotp {

class Transcription;

struct DiscretizationError {
  /// Per phase per interval, in tolerance units (see the file comment): refine where > tol.
  std::vector<std::vector<double>> intervals;
  /// Per phase per interval, the relative dynamics residual eps_k.
  std::vector<std::vector<double>> dynamics_intervals;
  double dynamics = 0.0;         ///< max over intervals of eps_k
  double objective = 0.0;        ///< relative quadrature error of J, summed over intervals
  double estimate = 0.0;         ///< max(dynamics, objective): the solve's estimated_error
  double objective_scale = 1.0;  ///< max(|J|, ∫|L| dt): what "relative" means for J
};

/// The estimate of `solution` (a reconstruction of a `transcription` NLP of `problem`). A point
/// where a function cannot be evaluated makes that interval's error infinite.
DiscretizationError EstimateDiscretizationError(const Problem& problem, const Solution& solution,
                                                const Transcription& transcription);

/// Absolute integrated dynamics residuals max_i eta_ik (result[phase][interval]), the unscaled
/// measure of earlier releases.
std::vector<std::vector<double>> DynamicsResidualErrors(const Problem& problem,
                                                        const Solution& solution);

}  // namespace sotp
