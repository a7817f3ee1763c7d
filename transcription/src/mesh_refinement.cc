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

std::string ToString(RefinementMethod method) {
  switch (method) {
    case RefinementMethod::kH: return "h";
    case RefinementMethod::kHp: return "hp";
    default: return "default";
  }
}

RefinementMethod ParseRefinementMethod(const std::string& name) {
  if (name == "h") return RefinementMethod::kH;
  if (name == "hp") return RefinementMethod::kHp;
  throw InputError("mesh_refinement.method: unknown value '" + name +
                   "' (expected one of 'h', 'hp')");
}

RefinementMethod ResolveRefinementMethod(RefinementMethod method,
                                         const Transcription& transcription) {
  if (method != RefinementMethod::kDefault) return method;
  return transcription.PerIntervalDegrees() ? RefinementMethod::kHp : RefinementMethod::kH;
}

HpDecision HpFromErrors(const std::vector<double>& errors, const std::vector<int>& degrees,
                        double tolerance, int min_degree, int max_degree, int max_pieces,
                        const std::vector<bool>* split) {
  HpDecision d;
  d.pieces.assign(errors.size(), 1);
  d.degrees = degrees;
  for (size_t k = 0; k < errors.size(); ++k) {
    const double e = errors[k];
    if (!(e > tolerance) && !std::isnan(e)) continue;
    const int n = degrees[k];
    // P_k = ceil(log_{N_k}(e_k / tol)); an error that cannot be evaluated forces a split.
    int p = max_degree + 1;
    if (std::isfinite(e)) {
      const double base = std::log(std::max(n, 2));
      p = std::max(1, static_cast<int>(std::ceil(std::log(e / tolerance) / base)));
      p = std::min(p, 1000);  // no overflow; a split either way
    }
    if (n + p <= max_degree && !(split && (*split)[k])) {
      d.degrees[k] = n + p;
      continue;
    }
    const int b = std::max((n + p + min_degree - 1) / min_degree, 2);
    d.pieces[k] = std::min(b, std::max(max_pieces, 2));
    d.degrees[k] = min_degree;
  }
  return d;
}

namespace {

// Degrees of every interval of `mesh` under `transcription`.
std::vector<int> DegreesOf(const Transcription& transcription, const Mesh& mesh) {
  std::vector<int> d(mesh.intervals());
  for (int k = 0; k < mesh.intervals(); ++k) d[k] = transcription.IntervalDegree(mesh, k);
  return d;
}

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
  const bool hp = ResolveRefinementMethod(options.method, transcription) == RefinementMethod::kHp;
  const bool has_degree = transcription.PerIntervalDegrees();
  if (hp) {
    if (!has_degree) {
      throw InputError("mesh_refinement.method: hp needs a transcription with a degree per "
                       "interval (radau), got " +
                       transcription.name());
    }
    if (options.min_degree < 1 || options.min_degree > kMaxRadauDegree) {
      throw InputError("mesh_refinement.min_degree: must be an integer in [1, " +
                       std::to_string(kMaxRadauDegree) + "], got " +
                       std::to_string(options.min_degree));
    }
    if (options.max_degree < options.min_degree || options.max_degree > kMaxRadauDegree) {
      throw InputError("mesh_refinement.max_degree: must be an integer in [min_degree = " +
                       std::to_string(options.min_degree) + ", " + std::to_string(kMaxRadauDegree) +
                       "], got " + std::to_string(options.max_degree));
    }
    for (size_t j = 0; j < meshes.size(); ++j) {
      for (int d : DegreesOf(transcription, meshes[j])) {
        if (d > options.max_degree) {
          throw InputError("mesh_refinement.max_degree: " + std::to_string(options.max_degree) +
                           " is below the degree " + std::to_string(d) +
                           " of the initial mesh (transcription.degree)");
        }
      }
    }
  }
  MeshRefinementResult result;
  Solution previous;
  const Solution* guess = warm_start;
  // Rate at which an interval's error falls when it is split: order + 1 of its degree.
  auto nominal_rates = [&](const Mesh& mesh) {
    std::vector<double> r(mesh.intervals());
    for (int k = 0; k < mesh.intervals(); ++k) {
      r[k] = transcription.RefinementOrderForDegree(transcription.IntervalDegree(mesh, k)) + 1.0;
    }
    return r;
  };
  // Per phase per interval of the current mesh: the error of the interval it was cut from on
  // the previous mesh and into how many pieces (1: not split), and the rate to split it with.
  std::vector<std::vector<double>> parent_error(meshes.size()), rates(meshes.size());
  std::vector<std::vector<int>> parent_pieces(meshes.size());
  // hp: the degree of that interval (below the current one: its degree was raised).
  std::vector<std::vector<int>> parent_degree(meshes.size());
  for (size_t j = 0; j < meshes.size(); ++j) {
    rates[j] = nominal_rates(meshes[j]);
    parent_pieces[j].assign(meshes[j].intervals(), 1);
    parent_degree[j] = DegreesOf(transcription, meshes[j]);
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
    rec.variables = result.problem->nlp().num_variables();
    if (has_degree) {
      for (const Mesh& m : meshes) rec.degrees.push_back(DegreesOf(transcription, m));
      rec.min_degree = kMaxRadauDegree;
      for (const auto& d : rec.degrees) {
        for (int v : d) {
          rec.min_degree = std::min(rec.min_degree, v);
          rec.max_degree = std::max(rec.max_degree, v);
        }
      }
    }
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
      rates[j] = nominal_rates(meshes[j]);
      rates[j].resize(n, transcription.refinement_order() + 1.0);
      for (int k = 0; k < n && k < static_cast<int>(parent_pieces[j].size()); ++k) {
        if (parent_pieces[j][k] < 2) continue;
        const double e = rec.errors[j][k], ep = parent_error[j][k];
        if (!(e > tolerance) || !std::isfinite(ep) || !(e > 0.0)) continue;
        const double observed = std::log(ep / e) / std::log(parent_pieces[j][k]);
        rates[j][k] = std::clamp(observed, 0.5, std::max(rates[j][k], 0.5));
      }
    }
    if (progress) {
      char line[256];
      std::snprintf(line, sizeof(line), "mesh refinement %2d: %5d intervals", it, rec.intervals);
      *progress << line;
      if (has_degree) {
        std::snprintf(line, sizeof(line), ", degrees %d-%d, %d variables", rec.min_degree,
                      rec.max_degree, rec.variables);
        *progress << line;
      }
      std::snprintf(line, sizeof(line),
                    ", max error %.3e (tol %.1e), estimated error %.3e, solver %s, %d "
                    "iterations, %.3f s",
                    rec.max_error, tolerance, rec.estimated_error, out.status.c_str(),
                    out.iterations, out.seconds);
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
        parent_degree[j] = DegreesOf(transcription, meshes[j]);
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
      std::vector<int> pieces;
      const std::vector<int> degrees = DegreesOf(transcription, meshes[j]);
      if (hp) {
        // A degree raised last time whose error fell by less than half the predicted decades
        // (N^P, N the old degree and P the raise) is not smooth there: split it instead.
        std::vector<bool> split(degrees.size(), false);
        for (size_t k = 0; k < degrees.size() && k < parent_degree[j].size() &&
                           k < parent_error[j].size() && k < parent_pieces[j].size();
             ++k) {
          const int old = parent_degree[j][k];
          const double e = rec.errors[j][k], ep = parent_error[j][k];
          if (parent_pieces[j][k] != 1 || old >= degrees[k] || !(e > tolerance) ||
              !std::isfinite(ep) || !(ep > 0.0)) {
            continue;
          }
          const double predicted = (degrees[k] - old) * std::log(std::max(old, 2));
          split[k] = std::log(ep / e) < 0.5 * predicted;
        }
        const HpDecision d =
            HpFromErrors(rec.errors[j], degrees, tolerance, options.min_degree, options.max_degree,
                         1 + options.max_new_points_per_interval, &split);
        pieces = d.pieces;
        meshes[j] = meshes[j].Split(d.pieces, d.degrees);
      } else {
        pieces = PiecesFromErrors(rec.errors[j], tolerance, transcription.refinement_order(),
                                  options.max_new_points_per_interval, &rates[j]);
        meshes[j] = meshes[j].Split(pieces);
      }
      parent_error[j].clear();
      parent_pieces[j].clear();
      parent_degree[j].clear();
      for (size_t k = 0; k < pieces.size(); ++k) {
        for (int c = 0; c < pieces[k]; ++c) {
          parent_error[j].push_back(rec.errors[j][k]);
          parent_pieces[j].push_back(pieces[k]);
          parent_degree[j].push_back(degrees[k]);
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
