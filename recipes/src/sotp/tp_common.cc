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

}  // namespace sotp::recipes::internal
