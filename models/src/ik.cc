#include "sotp/models/ik.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include <Eigen/Dense>

#include "sotp/core/errors.h"
#include "sotp/models/kinematics.h"

namespace sotp::models {
namespace {

std::string Mm(const Eigen::Vector3d& p) {
  std::ostringstream os;
  os.precision(6);
  os << "(" << 1000 * p.x() << ", " << 1000 * p.y() << ", " << 1000 * p.z() << ") mm";
  return os.str();
}

struct Residual {
  Eigen::Matrix<double, 6, 1> e;  // position (m), weighted rotation (m)
  double pos = 0.0, rot = 0.0;
  double cost = 0.0;
};

Residual Evaluate(const Pose<double>& target, const Pose<double>& pose, double w,
                  bool position_only) {
  Residual r;
  r.e.head<3>() = target.p - pose.p;
  r.pos = r.e.head<3>().norm();
  if (position_only) {
    r.e.tail<3>().setZero();
  } else {
    const Eigen::AngleAxisd aa(Eigen::Matrix3d(target.R * pose.R.transpose()));
    const Eigen::Vector3d rv = aa.angle() * aa.axis();
    r.rot = std::abs(aa.angle());
    r.e.tail<3>() = w * rv;
  }
  r.cost = r.e.squaredNorm();
  return r;
}

// The kinematic workspace of SolveIk, kept per thread and rebuilt only when the model's
// kinematics differ from the ones it was built for (every constant forward kinematics and the
// Jacobian read is compared, so a different model at a reused address cannot be mistaken for
// the cached one). Building RobotData allocates ~20 vectors; the PP's error estimate calls
// SolveIk about a thousand times per refinement iteration.
bool SameKinematics(const RobotData<double>& d, const RobotModel& model) {
  if (d.dof != model.dof()) return false;
  const auto& joints = model.joints();
  for (int i = 0; i < d.dof; ++i) {
    const Joint& j = joints[i];
    if (d.revolute[i] != (j.type == JointType::kRevolute)) return false;
    for (int r = 0; r < 3; ++r) {
      if (d.origin_p[i][r] != j.origin.p[r] || d.axis[i][r] != j.axis[r]) return false;
      for (int c = 0; c < 3; ++c) {
        if (d.origin_R[i](r, c) != j.origin.R(r, c)) return false;
      }
    }
  }
  for (int r = 0; r < 3; ++r) {
    if (d.tool_p[r] != model.tool().p[r]) return false;
    for (int c = 0; c < 3; ++c) {
      if (d.tool_R(r, c) != model.tool().R(r, c)) return false;
    }
  }
  return true;
}

RobotData<double>& IkWorkspace(const RobotModel& model) {
  thread_local std::unique_ptr<RobotData<double>> d;
  if (!d || !SameKinematics(*d, model)) d = std::make_unique<RobotData<double>>(model);
  return *d;
}

// Smallest singular value of Jw (m x n, m <= 6) from the eigenvalues of its min(m, n)-square
// Gram matrix: absolute accuracy ~1e-8 sigma_max, ample against singular_value_threshold (1e-4),
// and several times cheaper than a JacobiSVD of the dynamic matrix.
double MinSingularValue(const Eigen::MatrixXd& Jw) {
  using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  if (Jw.rows() == 0 || Jw.cols() == 0) return 0.0;
  const Small G = Jw.rows() <= Jw.cols() ? Small(Jw * Jw.transpose()) : Small(Jw.transpose() * Jw);
  const Eigen::SelfAdjointEigenSolver<Small> eig(G, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(eig.eigenvalues()[0], 0.0));
}

}  // namespace

std::string IkOptions::Validate() const {
  if (max_iterations < 1)
    return "max_iterations must be >= 1, got " + std::to_string(max_iterations);
  if (!(position_tolerance > 0)) return "position_tolerance must be > 0";
  if (!(rotation_tolerance > 0)) return "rotation_tolerance must be > 0";
  if (!(rotation_weight > 0)) return "rotation_weight must be > 0";
  if (!(initial_damping >= 0)) return "initial_damping must be >= 0";
  if (!(singular_value_threshold >= 0)) return "singular_value_threshold must be >= 0";
  if (!(max_joint_step > 0)) return "max_joint_step must be > 0";
  return "";
}

IkResult SolveIk(const RobotModel& model, const Pose<double>& target, const Eigen::VectorXd& seed,
                 const IkOptions& options, bool position_only) {
  CheckSize(model, seed.size(), "IK seed");
  if (const std::string err = options.Validate(); !err.empty())
    throw InputError("IkOptions: " + err);
  const int m = position_only ? 3 : 6;
  const double w = options.rotation_weight;
  const Eigen::VectorXd lo = model.position_lower(), hi = model.position_upper();
  RobotData<double>& d = IkWorkspace(model);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J;
  IkResult res;
  res.q = seed;
  if (options.respect_limits) res.q = res.q.cwiseMax(lo).cwiseMin(hi);
  Residual r = Evaluate(target, tool_pose(model, d, res.q), w, position_only);
  double lambda = options.initial_damping;
  auto reached = [&](const Residual& x) {
    return x.pos <= options.position_tolerance && x.rot <= options.rotation_tolerance;
  };
  int it = 0;
  for (; it < options.max_iterations && !reached(r); ++it) {
    tool_jacobian(model, d, res.q, J);
    Eigen::MatrixXd Jw = J.topRows(m);
    if (!position_only) Jw.bottomRows(3) *= w;
    const Eigen::VectorXd e = r.e.head(m);
    bool improved = false;
    for (int tries = 0; tries < 30 && !improved; ++tries) {
      Eigen::MatrixXd A = Jw * Jw.transpose();
      A.diagonal().array() += lambda * lambda;
      Eigen::VectorXd dq = Jw.transpose() * A.ldlt().solve(e);
      Eigen::VectorXd q_new = res.q + dq;
      if (options.respect_limits) q_new = q_new.cwiseMax(lo).cwiseMin(hi);
      const Residual r_new = Evaluate(target, tool_pose(model, d, q_new), w, position_only);
      if (r_new.cost < r.cost) {
        res.q = q_new;
        r = r_new;
        improved = true;
        lambda = std::max(lambda * 0.1, 1e-12);
      } else {
        lambda = std::max(lambda * 10.0, 1e-9);
      }
    }
    if (!improved) break;  // no descent step exists at this precision
  }
  res.iterations = it;
  res.position_error_m = r.pos;
  res.rotation_error_rad = position_only ? 0.0 : r.rot;
  tool_jacobian(model, d, res.q, J);
  Eigen::MatrixXd Jw = J.topRows(m);
  if (!position_only) Jw.bottomRows(3) *= w;
  res.min_singular_value = MinSingularValue(Jw);
  std::ostringstream os;
  os.precision(4);
  const std::string what = "IK target " + Mm(target.p) + (position_only ? " (position only)" : "");
  if (!reached(r)) {
    os << what << " not reached after " << it << " iterations: position error " << r.pos * 1000
       << " mm, rotation error " << res.rotation_error_rad << " rad";
    if (res.min_singular_value < options.singular_value_threshold)
      os << " at a singular configuration (smallest singular value " << res.min_singular_value
         << ")";
    else if (options.respect_limits &&
             ((res.q - lo).minCoeff() <= 0.0 || (hi - res.q).minCoeff() <= 0.0))
      os << " with a joint at its position limit (target outside the limited workspace?)";
    else os << " (unreachable, or the seed is too far)";
    res.message = os.str();
    return res;
  }
  if (res.min_singular_value < options.singular_value_threshold) {
    os << what << " reached at a singular configuration (smallest singular value "
       << res.min_singular_value << " < " << options.singular_value_threshold << ")";
    res.message = os.str();
    return res;
  }
  res.ok = true;
  res.message = "converged";
  return res;
}

std::vector<Eigen::VectorXd> FollowPath(const RobotModel& model,
                                        const std::function<Pose<double>(double)>& path,
                                        const std::vector<double>& samples,
                                        const Eigen::VectorXd& seed, const IkOptions& options,
                                        bool position_only) {
  CheckSize(model, seed.size(), "path-following seed");
  if (!path) throw InputError("FollowPath: empty path function");
  const Eigen::VectorXd lo = model.position_lower(), hi = model.position_upper();
  std::vector<Eigen::VectorXd> out;
  out.reserve(samples.size());
  for (size_t k = 0; k < samples.size(); ++k) {
    const double s = samples[k];
    std::ostringstream at;
    at.precision(10);
    at << "path sample " << k << " (s = " << s << ")";
    Eigen::VectorXd guess = seed;
    if (k == 1) guess = out[0];
    if (k >= 2) guess = 2.0 * out[k - 1] - out[k - 2];
    const Pose<double> target = path(s);
    IkResult r = SolveIk(model, target, guess, options, position_only);
    if (!r.ok && k >= 2) r = SolveIk(model, target, out[k - 1], options, position_only);
    if (!r.ok) throw InputError(at.str() + ": " + r.message);
    if (k > 0) {
      Eigen::Index j = 0;
      const double step = (r.q - out[k - 1]).cwiseAbs().maxCoeff(&j);
      if (step > options.max_joint_step) {
        std::ostringstream os;
        os << at.str() << ", target " << Mm(target.p) << ": joint " << j + 1 << " jumps by " << step
           << " (> max_joint_step " << options.max_joint_step
           << "): the IK left its branch or the path is sampled too coarsely";
        throw InputError(os.str());
      }
    }
    for (int i = 0; i < model.dof(); ++i) {
      if (r.q(i) < lo(i) || r.q(i) > hi(i)) {
        std::ostringstream os;
        os << at.str() << ", target " << Mm(target.p) << ": joint " << i + 1 << " = " << r.q(i)
           << " is outside its limits [" << lo(i) << ", " << hi(i) << "]";
        throw InputError(os.str());
      }
    }
    out.push_back(r.q);
  }
  return out;
}

}  // namespace sotp::models
