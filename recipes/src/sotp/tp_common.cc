#include "tp_common.h"

#include <algorithm>
#include <cmath>

namespace sotp::recipes::internal {

std::vector<PpCubic> PpCubics(const PhaseSolution& pp) {
  std::vector<PpCubic> out;
  for (int k = 0; k < pp.intervals(); ++k) {
    PpCubic cu;
    cu.s0 = pp.t[k];
    cu.s1 = pp.t[k + 1];
    const double h = cu.s1 - cu.s0;
    const Eigen::VectorXd fk = pp.f.col(k), f1 = pp.f.col(k + 1), fm = pp.fm.col(k);
    cu.c.resize(pp.nx(), 4);
    cu.c.col(0) = pp.x.col(k);
    cu.c.col(1) = fk;
    cu.c.col(2) = 0.5 * (-3.0 * fk + 4.0 * fm - f1) / h;
    cu.c.col(3) = (2.0 * fk - 4.0 * fm + 2.0 * f1) / (3.0 * h * h);
    out.push_back(std::move(cu));
  }
  return out;
}

void JointMotion(const PpCubic& cu, double s, double sd, double sdd, Eigen::VectorXd* q,
                 Eigen::VectorXd* qd, Eigen::VectorXd* qdd) {
  const int n = static_cast<int>(cu.c.rows());
  Eigen::VectorXd dq(n), ddq(n);
  q->resize(n);
  qd->resize(n);
  qdd->resize(n);
  EvalCubic(cu, s, q->data(), dq.data(), ddq.data());
  for (int i = 0; i < n; ++i) {
    (*qd)[i] = dq[i] * sd;
    (*qdd)[i] = ddq[i] * sd * sd + dq[i] * sdd;
  }
}

RampSplit SplitRamps(const std::vector<double>& key_s, double ramp_length_mm) {
  const int phases = static_cast<int>(key_s.size()) - 1;
  const double L = key_s.back();
  RampSplit r;
  while (r.start < phases && key_s[r.start] < ramp_length_mm - 1e-9) ++r.start;
  while (r.end < phases && key_s[phases - r.end] > L - ramp_length_mm + 1e-9) ++r.end;
  if (r.start + r.end > phases) {  // a short path: split it between the two ramps
    r.start = std::max(1, phases / 2);
    r.end = std::max(1, phases - r.start);
  }
  return r;
}

double TimeLawGuess::Speed(double s) const {
  s = std::clamp(s, 0.0, length);
  if (s < ramp_a) return v * std::sqrt(s / ramp_a);
  if (s > length - ramp_d) return v * std::sqrt((length - s) / ramp_d);
  return v;
}

double TimeLawGuess::Accel(double s) const {
  if (s < ramp_a) return v * v / (2 * ramp_a);
  if (s > length - ramp_d) return -v * v / (2 * ramp_d);
  return 0.0;
}

double TimeLawGuess::Time(double s) const {
  s = std::clamp(s, 0.0, length);
  const double ta = 2 * ramp_a / v, td = 2 * ramp_d / v;
  const double cruise = (length - ramp_a - ramp_d) / v;
  if (s <= ramp_a) return ta * std::sqrt(s / ramp_a);
  if (s <= length - ramp_d) return ta + (s - ramp_a) / v;
  return ta + cruise + td * (1.0 - std::sqrt((length - s) / ramp_d));
}

double TimeLawGuess::ArcLength(double t) const {
  const double ta = 2 * ramp_a / v, td = 2 * ramp_d / v;
  const double cruise = (length - ramp_a - ramp_d) / v;
  if (t <= 0) return 0.0;
  if (t <= ta) return ramp_a * (t / ta) * (t / ta);
  if (t <= ta + cruise) return ramp_a + (t - ta) * v;
  const double r = std::clamp(1.0 - (t - ta - cruise) / td, 0.0, 1.0);
  return length - ramp_d * r * r;
}

std::vector<PpCubic> C2JointPath(const std::vector<PpCubic>& pp, std::vector<double>* knots,
                                 const std::vector<int>& pieces) {
  const int n = static_cast<int>(pp.front().c.rows());
  std::vector<double> s;
  std::vector<Eigen::VectorXd> y;
  Eigen::VectorXd q(n), dq(n), ddq(n), d0(n), d1(n);
  for (size_t j = 0; j < pp.size(); ++j) {
    const int p = pieces.empty() ? 2 : std::max(1, pieces[j]);
    for (int m = 0; m < p; ++m) {
      const double x = pp[j].s0 + (pp[j].s1 - pp[j].s0) * m / p;
      EvalCubic(pp[j], x, q.data(), dq.data(), ddq.data());
      if (j == 0 && m == 0) d0 = dq;
      s.push_back(x);
      y.push_back(q);
    }
  }
  EvalCubic(pp.back(), pp.back().s1, q.data(), d1.data(), ddq.data());
  s.push_back(pp.back().s1);
  y.push_back(q);
  const int N = static_cast<int>(s.size()) - 1;
  std::vector<double> h(N);
  for (int k = 0; k < N; ++k) h[k] = s[k + 1] - s[k];
  // Second derivatives m_k of the clamped spline: a tridiagonal system per joint (Thomas).
  std::vector<Eigen::VectorXd> m(N + 1, Eigen::VectorXd::Zero(n));
  for (int i = 0; i < n; ++i) {
    std::vector<double> lo(N + 1, 0), di(N + 1, 0), up(N + 1, 0), rhs(N + 1, 0);
    di[0] = 2 * h[0], up[0] = h[0];
    rhs[0] = 6 * ((y[1][i] - y[0][i]) / h[0] - d0[i]);
    for (int k = 1; k < N; ++k) {
      lo[k] = h[k - 1], di[k] = 2 * (h[k - 1] + h[k]), up[k] = h[k];
      rhs[k] = 6 * ((y[k + 1][i] - y[k][i]) / h[k] - (y[k][i] - y[k - 1][i]) / h[k - 1]);
    }
    lo[N] = h[N - 1], di[N] = 2 * h[N - 1];
    rhs[N] = 6 * (d1[i] - (y[N][i] - y[N - 1][i]) / h[N - 1]);
    for (int k = 1; k <= N; ++k) {
      const double w = lo[k] / di[k - 1];
      di[k] -= w * up[k - 1];
      rhs[k] -= w * rhs[k - 1];
    }
    m[N][i] = rhs[N] / di[N];
    for (int k = N - 1; k >= 0; --k) m[k][i] = (rhs[k] - up[k] * m[k + 1][i]) / di[k];
  }
  std::vector<PpCubic> out(N);
  for (int k = 0; k < N; ++k) {
    out[k].s0 = s[k];
    out[k].s1 = s[k + 1];
    out[k].c.resize(n, 4);
    for (int i = 0; i < n; ++i) {
      out[k].c(i, 0) = y[k][i];
      out[k].c(i, 1) = (y[k + 1][i] - y[k][i]) / h[k] - h[k] * (2 * m[k][i] + m[k + 1][i]) / 6;
      out[k].c(i, 2) = m[k][i] / 2;
      out[k].c(i, 3) = (m[k + 1][i] - m[k][i]) / (6 * h[k]);
    }
  }
  *knots = s;
  return out;
}

C2PathFit FitC2JointPath(const std::vector<PpCubic>& pp,
                         const std::function<std::vector<double>(const C2PathFit&)>& ratio,
                         int max_rounds) {
  C2PathFit f;
  f.per_interval.assign(pp.size(), 2);
  for (;;) {
    f.pieces = C2JointPath(pp, &f.knots, f.per_interval);
    const std::vector<double> r = ratio(f);
    f.ratio = r.empty() ? 0.0 : *std::max_element(r.begin(), r.end());
    if (f.rounds == 0) f.first_ratio = f.ratio;
    if (f.ratio <= 1.0 || f.rounds == max_rounds) return f;
    // The spline's error comes from the PP cubics' q~'' jumps at the key nodes (and their
    // fourth derivative in between): both shrink with the piece length squared or faster, so
    // halving the pieces of every interval above its tolerance converges.
    for (size_t k = 0; k < pp.size(); ++k) {
      if (r[k] > 1.0) f.per_interval[k] *= 2;
    }
    ++f.rounds;
  }
}

TimeLawGuess MakeTimeLawGuess(const std::vector<PpCubic>& cubics, const JointLimits& limits,
                              double length, double ramp_start_mm, double ramp_end_mm) {
  double v = INFINITY;
  const int n = static_cast<int>(cubics.front().c.rows());
  std::vector<double> q(n), dq(n), ddq(n);
  for (const PpCubic& cu : cubics) {
    for (int j = 0; j <= 4; ++j) {
      const double s = cu.s0 + (cu.s1 - cu.s0) * j / 4.0;
      EvalCubic(cu, s, q.data(), dq.data(), ddq.data());
      for (int i = 0; i < n; ++i) {
        if (limits.velocity.size() == n && std::isfinite(limits.velocity[i]) &&
            std::abs(dq[i]) > 1e-12) {
          v = std::min(v, limits.velocity[i] / std::abs(dq[i]));
        }
        if (limits.acceleration.size() == n && std::isfinite(limits.acceleration[i]) &&
            std::abs(ddq[i]) > 1e-12) {
          v = std::min(v, std::sqrt(limits.acceleration[i] / std::abs(ddq[i])));
        }
      }
    }
  }
  TimeLawGuess g;
  g.length = length;
  g.v = std::isfinite(v) ? 0.5 * v : 100.0;
  g.ramp_a = std::max(1e-6, ramp_start_mm);
  g.ramp_d = std::max(1e-6, ramp_end_mm);
  return g;
}

ArcScale JerkArcScale(const TimeLawGuess& law) {
  // The guess's ramp acceleration and the jerk that reaches it in v / a.
  const double ramp = std::max(1e-9, std::min(law.ramp_a, law.ramp_d));
  const double v = std::max(law.v, 1e-9);
  ArcScale a;
  a.sdd = std::max(v * v / (2 * ramp), 1e-9);
  a.sddd = a.sdd * a.sdd / v;
  return a;
}

}  // namespace sotp::recipes::internal
