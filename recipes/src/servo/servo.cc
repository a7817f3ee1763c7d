/// @file servo.cc
/// The execution check's geometry: servo-rate resampling by cubic Hermite interpolation on (q, q̇)
/// (what a robot controller does between received joint states), nearest-point projection onto a
/// path, and the Cartesian deviation of a joint motion from the path.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "../paths/internal/checks.h"
#include "../paths/internal/hermite.h"
#include "sotp/recipes/servo.h"

namespace sotp::recipes {
namespace {

using internal::Num;

void CheckInputs(const Eigen::VectorXd& t, const Eigen::MatrixXd& q, const Eigen::MatrixXd& qd,
                 double period, const Eigen::MatrixXd* tau) {
  const Eigen::Index K = t.size();
  if (K < 2) internal::Fail("t", std::to_string(K) + " samples", "need at least 2");
  if (q.rows() != K || qd.rows() != K || qd.cols() != q.cols())
    throw InputError("q/qd: expected " + std::to_string(K) +
                     " rows (one per time) and equal "
                     "columns, got q " +
                     std::to_string(q.rows()) + "x" + std::to_string(q.cols()) + ", qd " +
                     std::to_string(qd.rows()) + "x" + std::to_string(qd.cols()));
  if (tau && (tau->rows() != K || tau->cols() != q.cols()))
    throw InputError("tau: expected " + std::to_string(K) + "x" + std::to_string(q.cols()) +
                     ", got " + std::to_string(tau->rows()) + "x" + std::to_string(tau->cols()));
  internal::RequirePositive("period", period);
  for (Eigen::Index k = 0; k < K; ++k) {
    internal::RequireFinite("t[" + std::to_string(k) + "]", t[k]);
    if (k > 0 && t[k] < t[k - 1])
      internal::Fail(
          "t[" + std::to_string(k) + "]", Num(t[k]),
          "times must not decrease (t[" + std::to_string(k - 1) + "] = " + Num(t[k - 1]) + ")");
  }
  if (!(t[K - 1] > t[0]))
    internal::Fail("t", "[" + Num(t[0]) + ", " + Num(t[K - 1]) + "]",
                   "the trajectory must have positive duration");
  if (!q.allFinite() || !qd.allFinite() || (tau && !tau->allFinite()))
    throw InputError("q/qd/tau: non-finite sample values");
}

}  // namespace

ServoTrajectory ResampleAtServoRate(const Eigen::VectorXd& t, const Eigen::MatrixXd& q,
                                    const Eigen::MatrixXd& qd, double period,
                                    const Eigen::MatrixXd* tau) {
  CheckInputs(t, q, qd, period, tau);
  const Eigen::Index K = t.size(), n = q.cols();
  const double t0 = t[0], t_end = t[K - 1];
  // Grid t0 + j·period; a last point within 1e-9 periods of t_end is snapped onto it.
  const auto steps = static_cast<Eigen::Index>(std::floor((t_end - t0) / period + 1e-9));
  std::vector<double> times;
  times.reserve(static_cast<size_t>(steps) + 2);
  for (Eigen::Index j = 0; j <= steps; ++j) times.push_back(std::min(t0 + j * period, t_end));
  if (t_end - times.back() > 1e-9 * period) times.push_back(t_end);
  else times.back() = t_end;

  ServoTrajectory out;
  const auto J = static_cast<Eigen::Index>(times.size());
  out.t = Eigen::Map<const Eigen::VectorXd>(times.data(), J);
  out.q.resize(J, n);
  out.qd.resize(J, n);
  out.qdd.resize(J, n);
  if (tau) out.tau.resize(J, n);

  Eigen::Index k = 0;  // current interval [t_k, t_{k+1}] with t_{k+1} > t_k
  for (Eigen::Index j = 0; j < J; ++j) {
    const double tj = out.t[j];
    // Advance to the interval that starts at or before tj and has positive length; at t_end stay
    // on the last non-degenerate interval.
    while (k + 1 < K - 1 && (t[k + 1] <= tj || t[k + 1] == t[k])) ++k;
    while (t[k + 1] == t[k] && k > 0) --k;  // only reachable when the last interval is degenerate
    const double h = t[k + 1] - t[k];
    const double x = std::clamp((tj - t[k]) / h, 0.0, 1.0);
    double b[4], db[4], ddb[4];
    internal::HermiteBasis(x, b, db, ddb);
    const auto q0 = q.row(k), q1 = q.row(k + 1), v0 = qd.row(k), v1 = qd.row(k + 1);
    out.q.row(j) = b[0] * q0 + h * b[1] * v0 + b[2] * q1 + h * b[3] * v1;
    out.qd.row(j) = (db[0] * q0 + db[2] * q1) / h + db[1] * v0 + db[3] * v1;
    out.qdd.row(j) = (ddb[0] * q0 + ddb[2] * q1) / (h * h) + (ddb[1] * v0 + ddb[3] * v1) / h;
    if (tau) out.tau.row(j) = (1.0 - x) * tau->row(k) + x * tau->row(k + 1);
  }
  return out;
}

PathProjection ProjectOntoPath(const Path& path, const Eigen::Vector3d& p, double s_seed,
                               double max_step) {
  const double L = path.length();
  const bool closed = path.closed();
  if (!(max_step > 0.0)) max_step = 0.25 * L;
  auto at = [&](double s) { return path.Evaluate(closed ? path.WrapArcLength(s) : s); };
  auto fit = [&](double s) { return closed ? s : std::clamp(s, 0.0, L); };
  double s = fit(std::isfinite(s_seed) ? s_seed : 0.0);
  PathPoint pt = at(s);
  double g = 0.5 * (pt.position - p).squaredNorm();
  // Safeguarded Newton on g(s) = ½|ℛ(s) − p|²: g' = (ℛ − p)·ℛ', g'' = 1 + (ℛ − p)·ℛ'' (|ℛ'| = 1).
  for (int it = 0; it < 60; ++it) {
    const Eigen::Vector3d r = pt.position - p;
    const double f = r.dot(pt.d_position);
    const double fp = 1.0 + r.dot(pt.dd_position);
    double step = fp > 1e-3 ? -f / fp : (f > 0 ? -max_step : max_step);
    step = std::clamp(step, -max_step, max_step);
    double s_new = fit(s + step);
    PathPoint pt_new = at(s_new);
    double g_new = 0.5 * (pt_new.position - p).squaredNorm();
    for (int ls = 0; ls < 40 && g_new > g; ++ls) {  // backtrack until g does not increase
      step *= 0.5;
      s_new = fit(s + step);
      pt_new = at(s_new);
      g_new = 0.5 * (pt_new.position - p).squaredNorm();
    }
    if (g_new > g) break;  // no descent possible: at a minimum to rounding
    const double moved = std::abs(s_new - s);
    s = s_new;
    pt = pt_new;
    g = g_new;
    if (moved <= 1e-13 * (1.0 + L) || std::abs(f) <= 1e-15 * (1.0 + L)) break;
  }
  return {s, (pt.position - p).norm(), pt.position};
}

PathProjection ProjectOntoPathGlobal(const Path& path, const Eigen::Vector3d& p) {
  const double L = path.length();
  const int n = static_cast<int>(std::clamp(std::ceil(L), 256.0, 100000.0));
  std::vector<double> d(static_cast<size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) d[static_cast<size_t>(i)] = (path.position(L * i / n) - p).norm();
  // Refine the two best local minima of the scan (a second branch close in distance can win
  // after refinement, e.g. near the middle of a U).
  std::vector<int> minima;
  for (int i = 0; i <= n; ++i) {
    const double left = i > 0 ? d[static_cast<size_t>(i - 1)] : INFINITY;
    const double right = i < n ? d[static_cast<size_t>(i) + 1] : INFINITY;
    if (d[static_cast<size_t>(i)] <= left && d[static_cast<size_t>(i)] <= right)
      minima.push_back(i);
  }
  std::sort(minima.begin(), minima.end(),
            [&](int a, int b) { return d[static_cast<size_t>(a)] < d[static_cast<size_t>(b)]; });
  PathProjection best;
  best.distance = INFINITY;
  for (size_t k = 0; k < minima.size() && k < 2; ++k) {
    PathProjection pr = ProjectOntoPath(path, p, L * minima[k] / n, 2.0 * L / n);
    if (pr.distance < best.distance) best = pr;
  }
  if (path.closed()) {
    best.s = path.WrapArcLength(best.s);
    if (best.s > L * (1.0 - 1e-12)) best.s = 0.0;
  }
  return best;
}

PathDeviation ComputePathDeviation(const Eigen::MatrixXd& q, const PositionKinematics& fk,
                                   const Path& path) {
  const Eigen::Index K = q.rows();
  if (K < 1) throw InputError("q: need at least one sample to measure the path deviation");
  const double L = path.length();
  PathDeviation out;
  out.deviation.resize(K);
  out.s.resize(K);
  Eigen::Vector3d prev_p = Eigen::Vector3d::Zero();
  double sum2 = 0.0;
  for (Eigen::Index k = 0; k < K; ++k) {
    const Eigen::Vector3d p = fk(q.row(k).transpose());
    if (!p.allFinite())
      throw NumericalError("forward kinematics returned a non-finite position at sample " +
                           std::to_string(k));
    PathProjection pr;
    if (k == 0) {
      pr = ProjectOntoPathGlobal(path, p);
    } else {
      const double s_prev = out.s[k - 1];
      pr = ProjectOntoPath(path, p, s_prev);
      // Triangle inequality: the true distance is at most the previous one plus the travel.
      const double bound = out.deviation[k - 1] + (p - prev_p).norm();
      if (pr.distance > bound + 1e-9 * (1.0 + L)) {
        PathProjection gl = ProjectOntoPathGlobal(path, p);
        if (path.closed()) gl.s += L * std::round((s_prev - gl.s) / L);  // keep s continuous
        if (gl.distance < pr.distance) pr = gl;
      }
    }
    out.deviation[k] = pr.distance;
    out.s[k] = pr.s;
    sum2 += pr.distance * pr.distance;
    if (k == 0 || pr.distance > out.max) {
      out.max = pr.distance;
      out.s_at_max = pr.s;
      out.index_at_max = k;
    }
    prev_p = p;
  }
  out.rms = std::sqrt(sum2 / static_cast<double>(K));
  return out;
}

}  // namespace sotp::recipes
