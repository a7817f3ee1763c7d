#include "sotp/transcription/mesh_refinement.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "sotp/core/errors.h"
#include "sotp/transcription/error_estimate.h"

namespace sotp {

std::vector<int> PiecesFromErrors(const std::vector<double>& errors, double tolerance, int order,
                                  int max_new_points, const std::vector<double>* rates) {
  std::vector<int> pieces(errors.size(), 1);
  for (size_t k = 0; k < errors.size(); ++k) {
    // A NaN error (the interpolant could not be evaluated) is refined like an infinite one.
    if (!(errors[k] > tolerance) && !std::isnan(errors[k])) continue;
    const double rate = rates ? (*rates)[k] : order + 1.0;
    int added = 1;
    if (std::isfinite(errors[k])) {
      // Algorithm 1: add nodes one at a time until eta_k = e_k / (1 + I_k)^r <= tol.
      while (added < max_new_points && errors[k] * std::pow(1.0 + added, -rate) > tolerance) {
        ++added;
      }
    } else {
      added = max_new_points;
    }
    pieces[k] = 1 + added;
  }
  return pieces;
}

namespace {

// Why a loop that ran out of iterations did not converge: where the largest error sits and how
// fast the error fell over the last iterations.
std::string StallReason(const std::vector<MeshIteration>& its, double tolerance) {
  if (its.empty()) return "";
  const MeshIteration& last = its.back();
  char buffer[320];
  std::snprintf(buffer, sizeof(buffer), ": largest error %.3e (tol %.1e) on %d intervals",
                last.max_error, tolerance, last.intervals);
  std::string why = buffer;
  if (its.size() >= 3) {
    const double before = its[its.size() - 3].max_error;
    if (before > 0.0 && last.max_error > 0.0 && std::isfinite(before)) {
      const double factor = before / last.max_error;
      std::snprintf(buffer, sizeof(buffer),
                    "; it fell only by a factor %.3g over the last 2 iterations%s", factor,
                    factor < 10.0 ? " (the solution is probably not smooth there, e.g. a switch "
                                    "or a singular arc: raise max_iterations or "
                                    "max_new_points_per_interval, or loosen the tolerance)"
                                  : "");
      why += buffer;
    }
  }
  return why;
}

}  // namespace

MeshRefinementResult RefineMesh(const Problem& problem, const Transcription& transcription,
                                std::vector<Mesh> meshes, const NlpSolveFn& solve,
                                const MeshRefinementOptions& options, const IntervalErrorFn& errors,
                                std::ostream* progress, const Solution* warm_start) {
  if (!(options.tolerance > 0.0)) {
    throw InputError("mesh_refinement.tolerance must be positive, got " +
                     std::to_string(options.tolerance));
  }
  if (options.max_iterations < 1) {
    throw InputError("mesh_refinement.max_iterations must be at least 1, got " +
                     std::to_string(options.max_iterations));
  }
  MeshRefinementResult result;
  Solution previous;
  const Solution* guess = warm_start;
  const double nominal_rate = transcription.refinement_order() + 1.0;
  // Per phase per interval of the current mesh: the error of the interval it was cut from on
  // the previous mesh and into how many pieces (1: not split), and the rate to split it with.
  std::vector<std::vector<double>> parent_error(meshes.size()), rates(meshes.size());
  std::vector<std::vector<int>> parent_pieces(meshes.size());
  for (size_t j = 0; j < meshes.size(); ++j) {
    rates[j].assign(meshes[j].intervals(), nominal_rate);
    parent_pieces[j].assign(meshes[j].intervals(), 1);
  }
  const bool verify = options.verify && !errors;
  double tolerance = options.tolerance;  // tightened when a verification solve fails
  bool verifying = false;                // this iteration solves the halved mesh
  double coarse_objective = 0.0;
  for (int it = 1; it <= options.max_iterations; ++it) {
    result.problem = transcription.Build(problem, meshes, guess);
    NlpSolveOutcome out = solve(*result.problem);
    MeshIteration rec;
    rec.iteration = it;
    rec.intervals = result.problem->total_intervals();
    rec.solved = out.success;
    rec.solver_status = out.status;
    rec.solver_iterations = out.iterations;
    rec.solve_seconds = out.seconds;
    result.x = out.x;
    result.solved = out.success;
    result.solution = result.problem->Reconstruct(out.x);
    result.solution.objective = result.problem->Objective(out.x);
    double estimate = -1.0, local_estimate = -1.0;
    if (errors) {
      rec.errors = errors(*result.problem, result.solution);
    } else {
      DiscretizationError de = EstimateDiscretizationError(problem, result.solution, transcription);
      rec.errors = std::move(de.intervals);
      estimate = local_estimate = de.estimate;
      if (verifying) {
        rec.objective_change =
            std::abs(result.solution.objective - coarse_objective) / de.objective_scale;
        estimate = std::max(estimate, rec.objective_change);
      }
    }
    rec.max_error = 0.0;
    for (const auto& e : rec.errors) {
      for (double v : e) rec.max_error = std::max(rec.max_error, std::isnan(v) ? INFINITY : v);
    }
    rec.estimated_error = estimate >= 0.0 ? estimate : rec.max_error;
    // Under the tolerance: every interval for a custom error function; the whole estimate (the
    // largest dynamics residual and the summed objective error) for the default one.
    const bool locally_ok = (local_estimate >= 0.0 ? local_estimate : rec.max_error) <= tolerance;
    // Observed rates on the pieces of the intervals split last time (order reduction).
    for (size_t j = 0; j < meshes.size() && j < rec.errors.size(); ++j) {
      const int n = static_cast<int>(rec.errors[j].size());
      rates[j].assign(n, nominal_rate);
      for (int k = 0; k < n && k < static_cast<int>(parent_pieces[j].size()); ++k) {
        if (parent_pieces[j][k] < 2) continue;
        const double e = rec.errors[j][k], ep = parent_error[j][k];
        if (!(e > tolerance) || !std::isfinite(ep) || !(e > 0.0)) continue;
        const double observed = std::log(ep / e) / std::log(parent_pieces[j][k]);
        rates[j][k] = std::clamp(observed, 0.5, nominal_rate);
      }
    }
    if (progress) {
      char line[256];
      std::snprintf(line, sizeof(line),
                    "mesh refinement %2d: %5d intervals, max error %.3e (tol %.1e), estimated "
                    "error %.3e, solver %s, %d iterations, %.3f s",
                    it, rec.intervals, rec.max_error, tolerance, rec.estimated_error,
                    out.status.c_str(), out.iterations, out.seconds);
      *progress << line;
      if (verifying) {
        std::snprintf(line, sizeof(line), " (check on the halved mesh: J changed by %.3e)",
                      rec.objective_change);
        *progress << line;
      }
      *progress << "\n" << std::flush;
    }
    result.estimated_error = rec.estimated_error;
    result.iterations.push_back(rec);
    if (!out.success) {
      result.message =
          "solver failed at refinement iteration " + std::to_string(it) + ": " + out.status;
      return result;
    }
    const bool was_verifying = verifying;
    verifying = false;
    if (locally_ok && (!verify || (was_verifying && rec.objective_change <= options.tolerance))) {
      result.converged = true;
      result.message = "converged in " + std::to_string(it) + " iterations";
      if (was_verifying) {
        char buffer[128];
        std::snprintf(buffer, sizeof(buffer),
                      " (J changed by %.2e on the halved mesh, within the tolerance)",
                      rec.objective_change);
        result.message += buffer;
      }
      return result;
    }
    if (was_verifying && rec.objective_change > options.tolerance) {
      // The local estimate was optimistic: tighten it by the ratio seen and go on.
      tolerance *= std::clamp(0.5 * options.tolerance / rec.objective_change, 0.01, 0.5);
    }
    if (locally_ok && verify) {
      if (it == options.max_iterations) break;
      // Every interval is under the tolerance: check on the mesh with every interval halved.
      bool too_big = false;
      for (size_t j = 0; j < meshes.size(); ++j) {
        meshes[j] = meshes[j].Split(std::vector<int>(meshes[j].intervals(), 2));
        parent_error[j].assign(meshes[j].intervals(), 0.0);
        parent_pieces[j].assign(meshes[j].intervals(), 1);
        too_big = too_big || meshes[j].intervals() > options.max_intervals;
      }
      if (too_big) {
        result.message = "stopped: the check on the halved mesh would exceed max_intervals (" +
                         std::to_string(options.max_intervals) + ")";
        return result;
      }
      verifying = true;
      coarse_objective = result.solution.objective;
      previous = result.solution;
      guess = &previous;
      continue;
    }
    if (it == options.max_iterations) break;
    bool too_big = false;
    for (size_t j = 0; j < meshes.size(); ++j) {
      const auto pieces =
          PiecesFromErrors(rec.errors[j], tolerance, transcription.refinement_order(),
                           options.max_new_points_per_interval, &rates[j]);
      meshes[j] = meshes[j].Split(pieces);
      parent_error[j].clear();
      parent_pieces[j].clear();
      for (size_t k = 0; k < pieces.size(); ++k) {
        for (int c = 0; c < pieces[k]; ++c) {
          parent_error[j].push_back(rec.errors[j][k]);
          parent_pieces[j].push_back(pieces[k]);
        }
      }
      too_big = too_big || meshes[j].intervals() > options.max_intervals;
    }
    if (too_big) {
      result.message = "stopped: the refined mesh would exceed max_intervals (" +
                       std::to_string(options.max_intervals) + ")";
      return result;
    }
    previous = result.solution;
    guess = &previous;
  }
  result.message = "not converged after " + std::to_string(options.max_iterations) + " iterations" +
                   StallReason(result.iterations, options.tolerance);
  return result;
}

}  // namespace sotp
