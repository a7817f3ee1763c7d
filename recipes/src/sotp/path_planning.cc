// Stage 1 of the SOTP scheme: path planning in arc length with mesh refinement (paper §2).
#include "sotp/recipes/path_planning.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "path_error.h"
#include "pose_constraint.h"
#include "projected_function.h"
#include "sotp/core/errors.h"
#include "sotp/core/point_function.h"
#include "sotp/models/ik.h"
#include "sotp/models/kinematics.h"
#include "sotp/solvers/registry.h"
#include "sotp/transcription/transcription.h"
#include "tp_functions.h"

namespace sotp::recipes {
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct JointRate {  // dq/ds = u
  int n;
  template <typename T>
  bool operator()(const T* /*x*/, const T* u, const T* /*p*/, const T& /*t*/, T* xdot) const {
    for (int i = 0; i < n; ++i) xdot[i] = u[i];
    return true;
  }
};

// Projects q onto the path at s (same branch); throws if it is far off.
Eigen::VectorXd SnapToPath(const models::RobotModel& model, const Path& path,
                           const std::optional<OrientationProfile>& orientation,
                           const Eigen::VectorXd& q, double s, const char* name) {
  const Eigen::Vector3d p = models::tool_position_mm(model, q);
  const double off = (p - path.position(s)).norm();
  if (off > 0.1) {
    char msg[256];
    std::snprintf(msg, sizeof(msg),
                  "%s puts the tool at (%.3f, %.3f, %.3f) mm, %.3f mm from the path at s = %.3f mm "
                  "(at most 0.1 mm accepted)",
                  name, p.x(), p.y(), p.z(), off, s);
    throw InputError(msg);
  }
  const models::Pose<double> pose = models::tool_pose<double>(model, q);
  models::IkOptions ik;
  const models::Pose<double> target = internal::PathTarget(path, orientation, pose.R, s);
  const auto r = models::SolveIk(model, target, q, ik, !orientation);
  if (!r.ok) throw InputError(std::string(name) + ": cannot be moved onto the path: " + r.message);
  return r.q;
}

void CheckLimits(const Eigen::VectorXd& q, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                 double s) {
  for (int i = 0; i < q.size(); ++i) {
    if (q[i] < lo[i] - 1e-9 || q[i] > hi[i] + 1e-9) {
      char msg[200];
      std::snprintf(msg, sizeof(msg),
                    "path leaves the joint limits at s = %.3f mm: joint %d = %.4f rad outside "
                    "[%.4f, %.4f]",
                    s, i + 1, q[i], lo[i], hi[i]);
      throw InputError(msg);
    }
  }
}

// The path constraint of the PP NLP. Eq. 16 asks for c(q, s) = 0 at every collocation point;
// with a full pose on a six-joint arm that pins q at the nodes *and* the midpoints, and the
// Hermite–Simpson rows (eqs. 14-15) then fix only the differences u_k - u_k+1 of the node slopes
// (eq. 15 with q_k, q_m, q_k+1 given): the slopes are a running sum of per-interval errors, the
// interpolant's error is O(h^3) and global (it drifts along the path; refining one interval
// cannot remove what the others accumulated). We impose instead c = 0 at the nodes and its
// rate along the path, dc/dq u + dc/ds = 0, at the nodes: q_k and u_k are then those of the
// ideal joint path, the midpoint follows from eq. 15, and q~ is the cubic Hermite interpolant
// of the ideal joint path (error h^4/384 max|q''''|, local). With fewer rows than joints
// (orientation: none) both leave the null-space motion to the cost, as eq. 16 did.
void AddPathRows(CollocationProblem& cp, Nlp& nlp, const std::shared_ptr<const NlpFunction>& pose,
                 const std::vector<std::string>& names, double L, bool fixed_end) {
  const int n = cp.problem().phases[0].nx, m = pose->num_outputs();
  const Mesh& mesh = cp.meshes()[0];
  const int K = mesh.intervals() + 1;
  for (int k = 0; k < K; ++k) {
    const double s = mesh.tau[k] * L;
    const int point = cp.node_point(k);
    const int xi = cp.state_index(0, point), ui = cp.control_index(0, point);
    std::vector<int> q(n), qu(2 * n);
    for (int i = 0; i < n; ++i) {
      q[i] = qu[i] = xi + i;
      qu[n + i] = ui + i;
    }
    const std::string at = "[node " + std::to_string(k) + "]";
    // At s = 0 (and s = L with qf) q is fixed by bounds: c there would be a redundant row.
    if (k > 0 && !(k == K - 1 && fixed_end)) {
      const int f = nlp.AddFunction(std::make_shared<internal::FixedArcLengthFunction>(pose, s), q,
                                    "path" + at);
      for (int i = 0; i < m; ++i) {
        nlp.AddTerm(nlp.AddConstraint(0.0, 0.0, "path" + at + "." + names[i]), f, i, 1.0);
      }
    }
    const int f = nlp.AddFunction(std::make_shared<internal::PathRateConstraint>(pose, s), qu,
                                  "path_rate" + at);
    for (int i = 0; i < m; ++i) {
      nlp.AddTerm(nlp.AddConstraint(0.0, 0.0, "path_rate" + at + "." + names[i]), f, i, 1.0);
    }
  }
}

}  // namespace

std::string PathPlanningOptions::Validate() const {
  if (initial_intervals < 1) return "pp.intervals must be >= 1";
  if (!(tol_joint_rad > 0)) return "pp.tol_joint_rad must be > 0";
  if (!(tol_cartesian_mm > 0)) return "pp.tol_cartesian_mm must be > 0";
  if (max_iterations < 1) return "pp.max_iterations must be >= 1";
  if (!(time_budget_s > 0)) return "time_budget_s must be > 0 (or +inf)";
  if (max_nodes < initial_intervals + 1) return "pp.max_nodes must exceed the initial nodes";
  if (!(regularization >= 0)) return "pp.regularization must be >= 0";
  if (error_samples < 1) return "pp.error_samples must be >= 1";
  return solver_options.Validate();
}

std::vector<Eigen::VectorXd> IdealJointPath(const models::RobotModel& model, const Path& path,
                                            const std::optional<OrientationProfile>& orientation,
                                            const Eigen::VectorXd& q0, const std::vector<double>& s,
                                            const Eigen::VectorXd& qmax) {
  const Eigen::Matrix3d R0 = models::tool_pose<double>(model, q0).R;
  models::IkOptions ik;
  ik.max_joint_step = 0.5;
  auto q = models::FollowPath(
      model, [&](double si) { return internal::PathTarget(path, orientation, R0, si); }, s, q0, ik,
      !orientation);
  if (qmax.size() == model.dof()) {
    for (size_t k = 0; k < s.size(); ++k) CheckLimits(q[k], -qmax, qmax, s[k]);
  }
  return q;
}

PathPlanningResult PlanPath(std::shared_ptr<const models::RobotModel> model,
                            std::shared_ptr<const Path> path,
                            const std::optional<OrientationProfile>& orientation,
                            const Eigen::VectorXd& q0_in,
                            const std::optional<Eigen::VectorXd>& qf_in,
                            const PathPlanningOptions& options, std::ostream* progress) {
  const auto start = Clock::now();
  if (const std::string e = options.Validate(); !e.empty()) throw InputError(e);
  const int n = model->dof();
  const double L = path->length();
  if (q0_in.size() != n) {
    throw InputError("q0 has " + std::to_string(q0_in.size()) + " values, the model has " +
                     std::to_string(n) + " joints");
  }
  if (qf_in && qf_in->size() != n) {
    throw InputError("qf has " + std::to_string(qf_in->size()) + " values, the model has " +
                     std::to_string(n) + " joints");
  }
  if (options.qmax.size() != 0 && options.qmax.size() != n) {
    throw InputError("qmax must have " + std::to_string(n) + " values");
  }
  if (options.umax.size() != 0 && options.umax.size() != n) {
    throw InputError("pp.umax must have " + std::to_string(n) + " values");
  }
  Eigen::VectorXd qlo = model->position_lower(), qhi = model->position_upper();
  if (options.qmax.size() == n) {
    qlo = qlo.cwiseMax(-options.qmax);
    qhi = qhi.cwiseMin(options.qmax);
  }
  CheckLimits(q0_in, qlo, qhi, 0.0);
  const Eigen::VectorXd q0 = SnapToPath(*model, *path, orientation, q0_in, 0.0, "q0");

  // The ideal joint path, densely: reachability, limits, and the IK guess.
  const int dense = std::max(400, 8 * options.initial_intervals);
  std::vector<double> s_dense(dense + 1);
  for (int k = 0; k <= dense; ++k) s_dense[k] = L * k / dense;
  const std::vector<Eigen::VectorXd> q_dense = [&] {
    auto q = IdealJointPath(*model, *path, orientation, q0, s_dense, Eigen::VectorXd());
    for (int k = 0; k <= dense; ++k) CheckLimits(q[k], qlo, qhi, s_dense[k]);
    return q;
  }();
  std::optional<Eigen::VectorXd> qf;
  if (qf_in) {
    CheckLimits(*qf_in, qlo, qhi, L);
    qf = SnapToPath(*model, *path, orientation, *qf_in, L, "qf");
    if ((*qf - q_dense.back()).cwiseAbs().maxCoeff() > 1e-3) {
      throw InputError("qf is not on the inverse-kinematics branch that follows the path from q0 "
                       "(the path reaches q = [" +
                       [&] {
                         std::string s;
                         for (int i = 0; i < n; ++i) {
                           char b[32];
                           std::snprintf(b, sizeof(b), "%s%.4f", i ? ", " : "", q_dense.back()[i]);
                           s += b;
                         }
                         return s;
                       }() +
                       "] at s = " + std::to_string(L) + " mm)");
    }
  }

  // The OCP in s.
  Phase ph("pp", n, n);
  for (int i = 0; i < n; ++i) {
    ph.state_names.push_back("q" + std::to_string(i + 1));
    ph.control_names.push_back("dq" + std::to_string(i + 1) + "/ds");
  }
  ph.t0 = EndpointBounds::Fixed(0.0);
  ph.tf = EndpointBounds::Fixed(L);
  ph.tf_guess = L;
  ph.x_lower = qlo;
  ph.x_upper = qhi;
  if (options.umax.size() == n) {
    ph.u_lower = -options.umax;
    ph.u_upper = options.umax;
  }
  ph.x0_lower = ph.x0_upper = q0;
  if (qf) ph.xf_lower = ph.xf_upper = *qf;
  ph.dynamics = MakePointFunction(JointRate{n}, n, n, 0, n);
  if (options.regularization > 0) {
    ph.lagrange = internal::MakeControlEnergy(n, n, 0, n, options.regularization);
  }
  // The path constraint c(q, s) = 0 (eq. 16) on inputs [q, s].
  std::shared_ptr<const NlpFunction> pose = std::make_shared<internal::PoseConstraint>(
      model, path, orientation, n + 1, std::make_shared<internal::AffineArcLength>(n, 0.0, 1.0));
  {
    // Fewer joints than constraint rows (e.g. one joint on a line): keep the rows along which
    // the tool can move. The IK continuation above has already checked the path is reachable.
    Eigen::VectorXd z0 = Eigen::VectorXd::Zero(n + 1);
    z0.head(n) = q0;
    pose = internal::ProjectOntoMotionSpace(pose, z0, n);
  }
  const std::vector<std::string> pose_names = internal::PoseComponentNames(*pose);
  if (options.guess == PathPlanningOptions::Guess::kIk) {
    ph.guess.t.resize(dense + 1);
    ph.guess.x.resize(n, dense + 1);
    ph.guess.u.resize(n, dense + 1);
    for (int k = 0; k <= dense; ++k) {
      ph.guess.t[k] = s_dense[k];
      ph.guess.x.col(k) = q_dense[k];
      const int a = std::max(0, k - 1), b = std::min(dense, k + 1);
      ph.guess.u.col(k) = (q_dense[b] - q_dense[a]) / (s_dense[b] - s_dense[a]);
    }
  }  // else: zero guess (the paper's eqs. 71-72), the Phase default.
  Problem problem;
  problem.name = "path-planning";
  problem.phases.push_back(ph);

  const auto transcription = MakeTranscription(TranscriptionKind::kHermiteSimpson);
  const auto solver = MakeSolver(options.solver);
  solver->ValidateOptions(options.solver_options);
  // MUMPS scaling off unless set: the PP's KKT systems are well scaled (unit rows of the defects,
  // mm and rad path rows), and its scaling passes were 10-11 % of the PP's instructions on the
  // circle and the polyline, with the same iterates (docs/sotp.md, "Speed: path planning").
  SolverOptions solver_options = options.solver_options;
  if (options.solver == "ipopt") {
    for (const char* key : {"mumps_permuting_scaling", "mumps_scaling"}) {
      bool set = false;
      for (const auto& kv : solver_options.backend_options) set = set || kv.first == key;
      if (!set) solver_options.backend_options.emplace_back(key, "0");
    }
  }
  const Eigen::Matrix3d R0 = models::tool_pose<double>(*model, q0).R;

  PathPlanningResult result;
  result.tol_joint_rad = options.tol_joint_rad;
  result.tol_cartesian_mm = options.tol_cartesian_mm;
  Mesh mesh = Mesh::Uniform(options.initial_intervals);
  Solution previous;
  bool have_previous = false;
  for (int it = 1; it <= options.max_iterations; ++it) {
    // Eq. 16 at the nodes, and its rate dc/dq u + dc/ds = 0 there (see AddPathRows).
    auto cp = transcription->Build(problem, {mesh}, have_previous ? &previous : nullptr,
                                   [&](CollocationProblem& c, Nlp& nlp) {
                                     AddPathRows(c, nlp, pose, pose_names, L, qf.has_value());
                                   });
    cp->nlp().SetSparsity(options.sparsity, options.sparsity);
    const SolveResult r =
        solver->Solve(cp->nlp(), WithDeadline(solver_options, options.time_budget_s, start));
    result.solve_time_s += r.wall_time_s;
    result.total_solver_iterations += r.iterations;
    result.solved = r.success();
    const Eigen::VectorXd x = r.x.size() ? r.x : cp->nlp().initial_point();
    Solution sol = cp->Reconstruct(x);
    const PhaseSolution& ps = sol.phases[0];

    PathPlanningIteration rec;
    rec.iteration = it;
    rec.nodes = mesh.intervals() + 1;
    rec.solver_status = ToString(r.status);
    rec.solver_iterations = r.iterations;
    rec.solve_time_s = r.wall_time_s;
    for (double tau : mesh.tau) rec.s_nodes.push_back(tau * L);
    const internal::IntervalPathErrors err = internal::MeasurePathErrors(
        *model, *path, orientation, R0, rec.s_nodes,
        [&](double s) { return Eigen::VectorXd(ps.State(s)); }, options.error_samples);
    rec.joint_error = err.joint;
    rec.cartesian_error = err.cartesian;
    rec.max_joint_error_rad = err.max_joint;
    rec.max_cartesian_error_mm = err.max_cartesian;
    if (progress) {
      char line[256];
      std::snprintf(line, sizeof(line),
                    "PP iteration %2d: %4d nodes, max joint error %.3e rad (tol %.1e), max "
                    "Cartesian error %.3e mm (tol %.1e), %s in %d iterations, %.3f s\n",
                    it, rec.nodes, rec.max_joint_error_rad, options.tol_joint_rad,
                    rec.max_cartesian_error_mm, options.tol_cartesian_mm, rec.solver_status.c_str(),
                    rec.solver_iterations, rec.solve_time_s);
      *progress << line << std::flush;
    }
    result.iterations.push_back(rec);
    result.solution = ps;
    if (!r.success()) {
      result.message = "PP solve failed at iteration " + std::to_string(it) + ": " + r.message +
                       " (worst constraint: " + r.max_violation_label + ")";
      break;
    }
    if (rec.max_joint_error_rad <= options.tol_joint_rad &&
        rec.max_cartesian_error_mm <= options.tol_cartesian_mm) {
      result.converged = true;
      result.message = "converged in " + std::to_string(it) + " iterations with " +
                       std::to_string(rec.nodes) + " key nodes";
      break;
    }
    if (Since(start) >= options.time_budget_s) {
      result.message = "stopped: the time budget of " + std::to_string(options.time_budget_s) +
                       " s is spent after " + std::to_string(it) + " iterations";
      break;
    }
    if (it == options.max_iterations) {
      result.message = "not converged after " + std::to_string(it) + " iterations";
      break;
    }
    // Algorithm 1 / eq. 27: I_k new nodes so that ratio_k (1 + I_k)^-4 <= 1.
    const std::vector<int> pieces =
        internal::RefinementPieces(err, options.tol_joint_rad, options.tol_cartesian_mm);
    int total = 1;
    for (int p : pieces) total += p;
    if (total > options.max_nodes) {
      result.message = "stopped: refinement would need " + std::to_string(total) +
                       " nodes (pp.max_nodes = " + std::to_string(options.max_nodes) + ")";
      break;
    }
    mesh = mesh.Split(pieces);
    previous = std::move(sol);
    have_previous = true;
  }
  const PhaseSolution& ps = result.solution;
  result.key_s.assign(ps.t.data(), ps.t.data() + ps.t.size());
  result.key_q = ps.x.transpose();
  result.total_time_s = Since(start);
  return result;
}

}  // namespace sotp::recipes
