#include "convex_profile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "execution_internal.h"
#include "sotp/models/dynamics.h"

namespace sotp::recipes::internal {

int Grid::SegmentOf(double arc) const {
  const auto it = std::upper_bound(s.begin(), s.end(), arc);
  return std::clamp(static_cast<int>(it - s.begin()) - 1, 0, segments() - 1);
}

SegmentInputs Grid::Inputs(int i, double b_ref, double a_ref) const {
  SegmentInputs in;
  in.b_ref = b_ref;
  in.a_ref = a_ref;
  in.shape = Kind(i);
  in.ds = Length(i);
  const int v[4] = {bvar[i], bvar[i + 1], al[i] >= 0 ? num_b + al[i] : -1,
                    ar[i] >= 0 ? num_b + ar[i] : -1};
  for (int k = 0; k < 4; ++k) {
    if (v[k] < 0) continue;
    const auto it = std::find(in.vars.begin(), in.vars.end(), v[k]);
    in.slot[k] = static_cast<int>(it - in.vars.begin());
    if (it == in.vars.end()) in.vars.push_back(v[k]);
  }
  return in;
}

Grid MakeGrid(const TpContext& c, int per_phase) {
  Grid g;
  const int phases = static_cast<int>(c.key_s.size()) - 1;
  // With a jerk limit the phases are the C2 spline's pieces, two per key-node interval:
  // grid_per_phase still counts segments per key-node interval (rounded up to even).
  if (c.jerk) per_phase = std::max(1, (per_phase + 1) / 2);
  if (phases == 1) per_phase = std::max(per_phase, 2);  // a node off rest, so the arm can move
  // With a jerk limit the segments at rest carry the jerk-limited start s ∝ t^3 over their
  // whole length, exact only while the jerk limit is what limits the motion. Its length there
  // is estimated from the limits: joint i's jerk phase from rest lasts
  // t_i = min(qdd_max / j_max, sqrt(qd_max / j_max)) and covers (j_max / |q~_i'|) t_i^3 / 6 of
  // path; the shortest over the joints, at either end, is s_j. Where s_j is shorter than the
  // first (last) segment, that segment is split at s_j, 4 s_j, 16 s_j, ... (circle: the rest
  // segment's shape over 1.1 mm made the plan 2.7 % slower than over the graded ends).
  auto jerk_phase = [&](const PpCubic& cu, double at) {
    const JointLimits& lim = c.options.limits;
    const int n = static_cast<int>(cu.c.rows());
    std::vector<double> q(n), dq(n), ddq(n);
    EvalCubic(cu, at, q.data(), dq.data(), ddq.data());
    double sj = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n && c.jerk; ++i) {
      const double j = lim.jerk[i], d = std::abs(dq[i]);
      if (!std::isfinite(j) || d < 1e-12) continue;
      double t = std::numeric_limits<double>::infinity();
      if (lim.acceleration.size() == n) t = std::min(t, lim.acceleration[i] / j);
      if (lim.velocity.size() == n) t = std::min(t, std::sqrt(lim.velocity[i] / j));
      if (std::isfinite(t)) sj = std::min(sj, j / d * t * t * t / 6);
    }
    return sj;
  };
  const double sj0 = jerk_phase(c.cubics.front(), c.key_s.front());
  const double sj1 = jerk_phase(c.cubics.back(), c.key_s.back());
  for (int j = 0; j < phases; ++j) {
    g.key_node.push_back(static_cast<int>(g.s.size()));
    const double h = (c.key_s[j + 1] - c.key_s[j]) / per_phase;
    for (int k = 0; k < per_phase; ++k) {
      g.s.push_back(c.key_s[j] + h * k);
      g.phase.push_back(j);
      if (j == 0 && k == 0) {
        std::vector<double> cuts;
        for (double x = sj0; x < 0.75 * h; x *= 4) cuts.push_back(x);
        for (double x : cuts) g.s.push_back(c.key_s[j] + x), g.phase.push_back(j);
      }
      if (j == phases - 1 && k == per_phase - 1) {
        std::vector<double> cuts;
        for (double x = sj1; x < 0.75 * h; x *= 4) cuts.push_back(x);
        for (auto it = cuts.rbegin(); it != cuts.rend(); ++it) {
          g.s.push_back(c.key_s[j + 1] - *it), g.phase.push_back(j);
        }
      }
    }
  }
  g.key_node.push_back(static_cast<int>(g.s.size()));
  g.s.push_back(c.key_s.back());
  const int M = g.segments();
  // Under a constant profile the phases between the ramps cruise: one b, a = 0.
  g.bvar.assign(M + 1, -1);
  int cruise_var = -1;
  for (int i = 1; i < M; ++i) {
    const bool in_cruise = c.CruisePhase(g.phase[i - 1]) || c.CruisePhase(g.phase[i]);
    if (in_cruise && cruise_var >= 0) {
      g.bvar[i] = cruise_var;
      continue;
    }
    g.bvar[i] = g.num_b++;
    if (in_cruise) cruise_var = g.bvar[i];
  }
  g.al.assign(M, -1);
  g.ar.assign(M, -1);
  g.cruise.assign(M, 0);
  for (int i = 0; i < M; ++i) g.cruise[i] = c.CruisePhase(g.phase[i]);
  g.jerk = c.jerk;
  if (g.jerk) {
    // One a per node between two non-cruise segments; 0 at both ends and at a cruise's ends.
    std::vector<int> node(M + 1, -1);
    for (int i = 1; i < M; ++i) {
      if (!g.cruise[i - 1] && !g.cruise[i]) node[i] = g.num_a++;
    }
    for (int i = 0; i < M; ++i) {
      if (g.cruise[i]) continue;
      g.al[i] = node[i];
      g.ar[i] = node[i + 1];
    }
    return g;
  }
  for (int j = 0; j < phases; ++j) {
    if (c.CruisePhase(j)) continue;
    const int base = g.num_a;
    g.num_a += per_phase + 1;
    for (int k = 0; k < per_phase; ++k) {
      g.al[j * per_phase + k] = base + k;
      g.ar[j * per_phase + k] = base + k + 1;
    }
  }
  return g;
}

Profile MakeProfile(const Grid& grid, const Eigen::VectorXd& x, double b_ref, double a_ref) {
  Profile p;
  p.grid = &grid;
  const int M = grid.segments();
  p.b.assign(M + 1, 0.0);
  p.al.assign(M, 0.0);
  p.ar.assign(M, 0.0);
  for (int i = 0; i <= M; ++i) {
    if (grid.bvar[i] >= 0) p.b[i] = std::max(0.0, x[grid.bvar[i]] * b_ref);
  }
  for (int i = 0; i < M; ++i) {
    if (grid.al[i] >= 0) p.al[i] = x[grid.num_b + grid.al[i]] * a_ref;
    if (grid.ar[i] >= 0) p.ar[i] = x[grid.num_b + grid.ar[i]] * a_ref;
  }
  p.t.assign(M + 1, 0.0);
  for (int i = 0; i < M; ++i) p.t[i + 1] = p.t[i] + p.TimeTo(i, 1.0);
  return p;
}

namespace {
// ∫_0^x f with 8-point Gauss–Legendre.
template <typename F>
double Integrate(double x, F f) {
  using G = GaussLegendre8;
  double sum = 0;
  for (int k = 0; k < G::kPoints; ++k) sum += G::kWeights[k] * f(0.5 * x * (1.0 + G::kNodes[k]));
  return 0.5 * x * sum;
}
constexpr double kTiny = 1e-300;
}  // namespace

double Profile::Speed(int i, double th) const {
  const SegmentState<double> v = State(i);
  const double ds = grid->Length(i);
  switch (grid->Kind(i)) {
    case SegmentKind::kRegular:
    case SegmentKind::kJerkRestLeft:
    case SegmentKind::kJerkRestRight: return std::sqrt(std::max(v.B(ds, th), 0.0));
    case SegmentKind::kRestLeft: {
      const double u = std::sqrt(std::max(th, 0.0));
      return u * std::sqrt(std::max(v.RestC2(SegmentKind::kRestLeft, ds, u), 0.0));
    }
    case SegmentKind::kRestRight: {
      const double u = std::sqrt(std::max(1.0 - th, 0.0));
      return u * std::sqrt(std::max(v.RestC2(SegmentKind::kRestRight, ds, u), 0.0));
    }
  }
  return 0.0;
}

double Profile::TimeTo(int i, double th) const {
  const SegmentState<double> v = State(i);
  const double ds = grid->Length(i);
  const SegmentKind kind = grid->Kind(i);
  auto rest = [&](double u) {  // ds ∫_0^u 2 / c
    return ds * Integrate(u, [&](double w) {
             return 2.0 / std::sqrt(std::max(v.RestC2(kind, ds, w), kTiny));
           });
  };
  switch (kind) {
    case SegmentKind::kRegular:
      return ds *
             Integrate(th, [&](double x) { return 1.0 / std::sqrt(std::max(v.B(ds, x), kTiny)); });
    case SegmentKind::kRestLeft: return rest(std::sqrt(std::max(th, 0.0)));
    case SegmentKind::kRestRight: return rest(1.0) - rest(std::sqrt(std::max(1.0 - th, 0.0)));
    case SegmentKind::kJerkRestLeft:  // ds ∫ dθ / (sqrt(b_r) θ^(2/3)) = 3 ds θ^(1/3) / sqrt(b_r)
      return 3.0 * ds * std::cbrt(std::max(th, 0.0)) / std::sqrt(std::max(v.br, kTiny));
    case SegmentKind::kJerkRestRight:
      return 3.0 * ds * (1.0 - std::cbrt(std::max(1.0 - th, 0.0))) /
             std::sqrt(std::max(v.bl, kTiny));
  }
  return 0.0;
}

void Profile::At(int i, double tau, double* theta, double* sd, double* sdd) const {
  // Solve TimeTo(i, theta(x)) = tau for x in [0, 1]: x = theta on a regular segment, u on one
  // with an end at rest (theta = u^2 or 1 - u^2), where the time is smooth in x. Newton's
  // method safeguarded by bisection.
  const SegmentKind kind = grid->Kind(i);
  const double ds = grid->Length(i), T = t[i + 1] - t[i];
  const SegmentState<double> v = State(i);
  if (kind == SegmentKind::kJerkRestLeft || kind == SegmentKind::kJerkRestRight) {
    // The closed form of TimeTo inverted: θ^(1/3) = τ / T (left), (1 - θ)^(1/3) = 1 - τ / T.
    const double x = T > 0 ? std::clamp(tau / T, 0.0, 1.0) : 0.0;
    *theta = kind == SegmentKind::kJerkRestLeft ? x * x * x : 1.0 - (1 - x) * (1 - x) * (1 - x);
    *sd = Speed(i, *theta);
    *sdd = v.A(*theta);
    return;
  }
  auto th_of = [&](double x) {
    return kind == SegmentKind::kRegular ? x : kind == SegmentKind::kRestLeft ? x * x : 1 - x * x;
  };
  auto f = [&](double x) { return TimeTo(i, th_of(x)) - tau; };
  auto df = [&](double x) {
    if (kind == SegmentKind::kRegular) return ds / std::sqrt(std::max(v.B(ds, x), kTiny));
    const double d = 2 * ds / std::sqrt(std::max(v.RestC2(kind, ds, x), kTiny));
    return kind == SegmentKind::kRestLeft ? d : -d;
  };
  const bool increasing = kind != SegmentKind::kRestRight;
  double lo = 0, hi = 1, x = T > 0 ? std::clamp(tau / T, 0.0, 1.0) : 0.0;
  if (!increasing) x = std::sqrt(std::max(0.0, 1.0 - x));
  for (int it = 0; it < 60; ++it) {
    const double fx = f(x);
    if (std::abs(fx) <= 1e-15 * std::max(T, 1e-12)) break;
    if ((fx < 0) == increasing) lo = x;
    else hi = x;
    double next = x - fx / df(x);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) < 1e-16) break;
    x = next;
  }
  *theta = std::clamp(th_of(x), 0.0, 1.0);
  *sd = Speed(i, *theta);
  *sdd = v.A(*theta);
}

PlannedTrajectory Sampler::Sample(const Profile& p, double period) const {
  PlannedTrajectory out;
  if (p.t.empty() || !std::isfinite(p.t.back())) return out;  // no motion (a failed solve)
  std::vector<double> t, s;
  std::vector<Eigen::VectorXd> q, qd, tau;
  const int n = model_.dof();
  models::RobotData<double> data(model_);
  Eigen::VectorXd qv, qdv, qddv, tv(n);
  const int phases = static_cast<int>(grid_.key_node.size()) - 1;
  for (int j = 0; j < phases; ++j) {
    const int first = grid_.key_node[j], last = grid_.key_node[j + 1];
    std::vector<double> times;
    if (period <= 0) {
      for (int i = j == 0 ? first : first + 1; i <= last; ++i) times.push_back(p.t[i]);
    } else {
      times = GridSampleTimes(p.t[first], p.t[last], period, j == 0);
    }
    for (double tt : times) {
      const auto it = std::upper_bound(p.t.begin() + first, p.t.begin() + last, tt);
      const int i = std::clamp(static_cast<int>(it - p.t.begin()) - 1, first, last - 1);
      double th, sd, sdd;
      p.At(i, std::clamp(tt - p.t[i], 0.0, p.t[i + 1] - p.t[i]), &th, &sd, &sdd);
      const double si = grid_.At(i, th);
      JointMotion(cubics_[j], si, sd, sdd, &qv, &qdv, &qddv);
      models::rnea(model_, data, qv, qdv, qddv, tv);
      t.push_back(tt);
      s.push_back(si);
      q.push_back(qv);
      qd.push_back(qdv);
      tau.push_back(tv);
    }
  }
  FillTrajectory(t, s, q, qd, tau, &out);
  return out;
}

LimitCertificate Certify(const PlannedTrajectory& d, const Eigen::VectorXd& limits,
                         const std::vector<double>& key_s, const ToolLimitCheck& tool) {
  const int n = static_cast<int>(d.q.cols());
  LimitCertificate c;
  int worst_row = 0;
  auto take = [&](int row, double ratio, int k, bool step) {
    if (ratio <= c.ratio) return;
    c.ratio = ratio;
    c.s = step ? 0.5 * (d.s[k] + d.s[k - 1]) : d.s[k];
    worst_row = row;
  };
  ForEachLimitRatio(d, limits, take);
  if (tool.tool_row >= 0) {
    const Eigen::MatrixXd v = ToolVelocitiesMmS(*tool.model, d.q, d.qd);
    for (int k = 0; k < d.samples(); ++k) {
      take(tool.tool_row, v.row(k).norm() / tool.speed_mm_s, k, false);
      const double dt = k > 0 ? d.t[k] - d.t[k - 1] : 0.0;
      if (!(dt > 1e-12)) continue;
      take(tool.tool_row + 1, (v.row(k) - v.row(k - 1)).norm() / dt / tool.acceleration_mm_s2, k,
           true);
    }
  }
  if (tool.jerk_row >= 0) {
    ForEachJerkRatio(d, tool.jerk,
                     [&](int i, double ratio, int k) { take(tool.jerk_row + i, ratio, k, true); });
  }
  const auto it = std::upper_bound(key_s.begin(), key_s.end(), c.s);
  const int phase =
      std::clamp(static_cast<int>(it - key_s.begin()) - 1, 0, static_cast<int>(key_s.size()) - 2);
  char buf[96];
  const std::string name = tool.jerk_row >= 0 && worst_row >= tool.jerk_row
                               ? "qddd" + std::to_string(worst_row - tool.jerk_row + 1)
                               : LimitRowName(worst_row, n);
  std::snprintf(buf, sizeof(buf), "%s in phase %d at s = %.4f mm", name.c_str(), phase, c.s);
  c.label = buf;
  c.row = worst_row;
  return c;
}

}  // namespace sotp::recipes::internal
