// Baselines of the SOTP paper: time-domain mesh refinement and the uniform mesh.
#include "sotp/recipes/baseline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "path_error.h"
#include "sotp/models/kinematics.h"
#include "sotp/transcription/mesh.h"

namespace sotp::recipes {
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Key nodes and a cubic joint path through them straight from IK (no PP optimization): the
// nodes, midpoints and dq/ds by central differences of IK. This is all a time-domain method
// starts from; it also gives the TP its initial guess.
PathPlanningResult IkNodes(const models::RobotModel& model, const Path& path,
                           const std::optional<OrientationProfile>& orientation,
                           const Eigen::VectorXd& q0, const std::vector<double>& s_nodes,
                           const Eigen::VectorXd& qmax) {
  const int nodes = static_cast<int>(s_nodes.size()), n = model.dof();
  const double h = 1e-3;  // mm
  std::vector<double> s;
  for (int k = 0; k < nodes; ++k) {
    for (int d = -1; d <= 1; ++d) s.push_back(std::clamp(s_nodes[k] + d * h, 0.0, path.length()));
    if (k + 1 < nodes) {
      const double m = 0.5 * (s_nodes[k] + s_nodes[k + 1]);
      for (int d = -1; d <= 1; ++d) s.push_back(m + d * h);
    }
  }
  const auto q = IdealJointPath(model, path, orientation, q0, s, qmax);
  PathPlanningResult pp;
  PhaseSolution& ps = pp.solution;
  ps.kind = TranscriptionKind::kHermiteSimpson;
  ps.t0 = 0.0;
  ps.tf = path.length();
  ps.t = Eigen::Map<const Eigen::VectorXd>(s_nodes.data(), nodes);
  ps.x.resize(n, nodes);
  ps.f.resize(n, nodes);
  ps.u.resize(n, nodes);
  ps.xm.resize(n, nodes - 1);
  ps.fm.resize(n, nodes - 1);
  ps.um.resize(n, nodes - 1);
  auto rate = [&](int i) {
    const double ds = s[i + 1] - s[i - 1];
    return Eigen::VectorXd((q[i + 1] - q[i - 1]) / (ds > 0 ? ds : 1.0));
  };
  for (int k = 0, i = 1; k < nodes; ++k) {
    ps.x.col(k) = q[i];
    ps.f.col(k) = ps.u.col(k) = rate(i);
    i += 3;
    if (k + 1 < nodes) {
      ps.xm.col(k) = q[i];
      ps.fm.col(k) = ps.um.col(k) = rate(i);
      i += 3;
    }
  }
  pp.key_s = s_nodes;
  pp.key_q = ps.x.transpose();
  pp.converged = pp.solved = true;
  return pp;
}

}  // namespace

BaselineResult RunBaseline(std::shared_ptr<const models::RobotModel> model,
                           std::shared_ptr<const Path> path,
                           const std::optional<OrientationProfile>& orientation,
                           const Eigen::VectorXd& q0, const BaselineOptions& options,
                           std::ostream* progress) {
  BaselineResult result;
  // One deadline for both variants: the run's own (options.tp.time_budget_s, what the caller
  // has left) counts from here; every TP solve gets what is left of it.
  const auto run_start = Clock::now();
  auto left = [&] { return options.tp.time_budget_s - Since(run_start); };
  const double L = path->length();
  const Eigen::Matrix3d R0 = models::tool_pose<double>(*model, q0).R;
  auto uniform = [&](int nodes) {
    std::vector<double> s(nodes);
    for (int k = 0; k < nodes; ++k) s[k] = L * k / (nodes - 1);
    return s;
  };
  auto solve = [&](const std::vector<double>& nodes, BaselineIteration* rec,
                   internal::IntervalPathErrors* errors) {
    const auto t0 = Clock::now();
    const PathPlanningResult pp = IkNodes(*model, *path, orientation, q0, nodes, options.qmax);
    TrajectoryPlanningOptions tp_options = options.tp;
    tp_options.time_budget_s = std::max(1e-3, left());
    const TrajectoryPlanningResult tp =
        PlanTrajectory(model, path, orientation, pp, tp_options, nullptr);
    // The path error of the joint path the TP follows, by the PP's definition at the PP's points
    // (path_error.h): with the reduced TP that is the executed path itself.
    const internal::IntervalPathErrors e = internal::MeasurePathErrors(
        *model, *path, orientation, R0, nodes,
        [&](double s) { return Eigen::VectorXd(pp.solution.State(s)); }, options.error_samples);
    *errors = e;
    rec->nodes = static_cast<int>(nodes.size());
    rec->tp_status = tp.status;
    rec->duration_s = tp.duration_s;
    rec->tp_time_s = Since(t0);
    rec->max_joint_error_rad = e.max_joint;
    rec->max_cartesian_error_mm = e.max_cartesian;
    if (progress) {
      char line[256];
      std::snprintf(line, sizeof(line),
                    "baseline: %4d nodes, TP %s in %.2f s, duration %.4f s, max joint error "
                    "%.3e rad, max Cartesian error %.3e mm\n",
                    rec->nodes, rec->tp_status.c_str(), rec->tp_time_s, rec->duration_s,
                    rec->max_joint_error_rad, rec->max_cartesian_error_mm);
      *progress << line << std::flush;
    }
    return tp.solved;
  };

  internal::IntervalPathErrors errors;
  // (b) one solve on a uniform mesh of fewer than 20 nodes.
  {
    const auto t0 = Clock::now();
    solve(uniform(options.uniform_nodes), &result.uniform, &errors);
    result.uniform_time_s = Since(t0);
  }
  // (a) time-domain refinement: solve the whole TP, measure, refine, solve again.
  const auto start = Clock::now();
  std::vector<double> nodes = uniform(options.initial_nodes);
  for (int it = 1; it <= options.max_iterations; ++it) {
    BaselineIteration rec;
    const bool solved = solve(nodes, &rec, &errors);
    result.iterations.push_back(rec);
    result.nodes = rec.nodes;
    result.duration_s = rec.duration_s;
    if (solved && rec.max_joint_error_rad <= options.tol_joint_rad &&
        rec.max_cartesian_error_mm <= options.tol_cartesian_mm) {
      result.converged = true;
      result.message = "converged in " + std::to_string(it) + " TP solves";
      break;
    }
    if (Since(start) > options.max_time_s || left() <= 0) {
      result.message = "stopped: time budget of " +
                       std::to_string(std::min(options.max_time_s, options.tp.time_budget_s)) +
                       " s used after " + std::to_string(it) + " TP solves";
      break;
    }
    if (it == options.max_iterations) {
      result.message = "not converged after " + std::to_string(it) + " TP solves";
      break;
    }
    const std::vector<int> pieces =
        internal::RefinementPieces(errors, options.tol_joint_rad, options.tol_cartesian_mm);
    const bool over = std::any_of(pieces.begin(), pieces.end(), [](int p) { return p > 1; });
    if (!over) {  // the TP failed on a mesh that is fine enough: refining cannot help
      result.message = "stopped: TP " + rec.tp_status + " after " + std::to_string(it) +
                       " TP solves, on a mesh of " + std::to_string(rec.nodes) +
                       " nodes that meets the path tolerances";
      break;
    }
    const Mesh next = Mesh::FromPoints(nodes).Split(pieces);
    if (static_cast<int>(next.tau.size()) > options.max_nodes) {
      result.message = "stopped: refinement would need " + std::to_string(next.tau.size()) +
                       " nodes, above max_nodes = " + std::to_string(options.max_nodes) +
                       ", after " + std::to_string(it) + " TP solves";
      break;
    }
    nodes.resize(next.tau.size());
    for (size_t k = 0; k < nodes.size(); ++k) nodes[k] = next.tau[k] * L;
  }
  result.total_time_s = Since(start);
  return result;
}

}  // namespace sotp::recipes
