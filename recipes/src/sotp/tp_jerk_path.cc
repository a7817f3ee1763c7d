// The C2 joint path a jerk limit needs (issue 13), held to the PP's path-error guarantee: the
// spline through the PP path (C2JointPath) is measured with the PP's own definitions
// (MeasurePathErrors: mean joint deviation from iKine(R(s)) per interval, largest tool distance
// from R(s)) on the PP's key-node intervals, and the intervals above the PP's tolerances get
// more knots until none is.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "path_error.h"
#include "sotp/core/errors.h"
#include "sotp/models/kinematics.h"
#include "tp_internal.h"

namespace sotp::recipes::internal {

namespace {
// Refinements at most: 2 · 2^4 = 32 pieces per key-node interval.
constexpr int kMaxRounds = 4;
// Samples per interval for the Cartesian error besides the 8 Gauss points (the PP's default).
constexpr int kErrorSamples = 16;
}  // namespace

JerkPathReport UseC2JointPath(const PathPlanningResult& pp, TpContext* cp) {
  const auto start = std::chrono::steady_clock::now();
  TpContext& c = *cp;
  const int n = c.model->dof();
  JerkPathReport rep;
  rep.used = true;
  rep.tol_joint_rad = pp.tol_joint_rad;
  rep.tol_cartesian_mm = pp.tol_cartesian_mm;
  if (!pp.converged && !pp.iterations.empty()) {
    // An unconverged PP guarantees only what it reached: the spline may not be worse.
    rep.tol_joint_rad = std::max(rep.tol_joint_rad, pp.iterations.back().max_joint_error_rad);
    rep.tol_cartesian_mm =
        std::max(rep.tol_cartesian_mm, pp.iterations.back().max_cartesian_error_mm);
  }
  const Eigen::VectorXd q0 = c.key_q.row(0).transpose();
  const Eigen::Matrix3d R0 = models::tool_pose<double>(*c.model, q0).R;
  IntervalPathErrors last;
  auto ratio = [&](const C2PathFit& f) {
    auto q_of_s = [&](double s) {
      const auto it = std::upper_bound(f.knots.begin() + 1, f.knots.end() - 1, s);
      const PpCubic& cu = f.pieces[static_cast<size_t>(it - f.knots.begin()) - 1];
      Eigen::VectorXd q(n), d(n), dd(n);
      EvalCubic(cu, s, q.data(), d.data(), dd.data());
      return q;
    };
    last = MeasurePathErrors(*c.model, *c.path, c.orientation, R0, c.key_s, q_of_s, kErrorSamples);
    std::vector<double> r(last.joint.size());
    for (size_t k = 0; k < r.size(); ++k) {
      r[k] = std::max(last.joint[k] / rep.tol_joint_rad, last.cartesian[k] / rep.tol_cartesian_mm);
    }
    return r;
  };
  C2PathFit fit = FitC2JointPath(c.cubics, ratio, kMaxRounds);
  rep.pieces = static_cast<int>(fit.pieces.size());
  rep.refinements = fit.rounds;
  rep.cartesian_mm = last.max_cartesian;
  rep.joint_rad = last.max_joint;
  rep.first_ratio = fit.first_ratio;
  rep.ratio = fit.ratio;
  if (!(fit.ratio <= 1.0)) {
    size_t k = 0;
    double worst = -1;
    for (size_t i = 0; i < last.joint.size(); ++i) {
      const double r =
          std::max(last.joint[i] / rep.tol_joint_rad, last.cartesian[i] / rep.tol_cartesian_mm);
      if (!(r <= worst)) worst = r, k = i;
    }
    char msg[600];
    std::snprintf(msg, sizeof(msg),
                  "tp.limits.jerk: the C2 joint path a jerk limit needs stays %.3g mm / %.3g rad "
                  "from the path on the key-node interval s = %.4g..%.4g mm even with %d pieces "
                  "there, above the PP tolerances pp.tol_cartesian_mm = %.3g mm / "
                  "pp.tol_joint_rad = %.3g rad (raise them, or plan without the jerk limit)",
                  last.cartesian[k], last.joint[k], c.key_s[k], c.key_s[k + 1], fit.per_interval[k],
                  rep.tol_cartesian_mm, rep.tol_joint_rad);
    throw InputError(msg);
  }
  c.cubics = std::move(fit.pieces);
  c.key_s = fit.knots;
  c.key_q.resize(static_cast<int>(c.key_s.size()), n);
  Eigen::VectorXd q(n), d(n), dd(n);
  for (size_t k = 0; k < c.key_s.size(); ++k) {
    EvalCubic(c.cubics[std::min(k, c.cubics.size() - 1)], c.key_s[k], q.data(), d.data(),
              dd.data());
    c.key_q.row(static_cast<int>(k)) = q.transpose();
  }
  rep.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (c.progress) {
    char line[300];
    std::snprintf(line, sizeof(line),
                  "TP: jerk limit: C2 spline of %d pieces through the PP path (%d refinements), "
                  "path error %.3g mm / %.3g rad (PP tolerances %.3g mm / %.3g rad), %.3f s\n",
                  rep.pieces, rep.refinements, rep.cartesian_mm, rep.joint_rad,
                  rep.tol_cartesian_mm, rep.tol_joint_rad, rep.time_s);
    *c.progress << line;
  }
  return rep;
}

}  // namespace sotp::recipes::internal
