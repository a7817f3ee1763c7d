// The convex TP's limit rows: each row at a limit point as alpha a + beta b + gamma, the
// selection of the sides that can bind, and the vetting of a fixed cruise speed.
#include "convex_rows.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sotp/core/errors.h"

namespace sotp::recipes::internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The interval lower <= coef x + gamma <= upper of one variable x: lb <= x <= ub.
void IntervalOf(double coef, double gamma, double lower, double upper, double* lb, double* ub) {
  *lb = -kInf;
  *ub = kInf;
  if (coef > 0) {
    *ub = (upper - gamma) / coef;
    *lb = (lower - gamma) / coef;
  } else if (coef < 0) {
    *ub = (lower - gamma) / coef;
    *lb = (upper - gamma) / coef;
  }
}

// Keeps, of rows that bound one variable x (= coef(row) x + gamma), the sides that give the
// tightest bounds within a relative 1e-7: the others are implied by them. Of tied sides only
// the first is kept (`*ub_taken`, `*lb_taken` say whether one was, across calls on the same
// variable): tied rows on one variable are the same bound, and together they are degenerate
// (on the circle's cruise, of constant curvature, the tool-acceleration rows of every point
// tie).
template <typename Coef>
void KeepTightest1D(const std::vector<LimitRow>& rows, Coef coef, double lb_floor,
                    std::vector<char>* lo, std::vector<char>* hi, double tight_lb, double tight_ub,
                    bool* ub_taken, bool* lb_taken) {
  for (size_t r = 0; r < rows.size(); ++r) {
    if (!std::isfinite(rows[r].upper) && !std::isfinite(rows[r].lower)) continue;
    const double k = coef(rows[r]);
    double lb, ub;
    IntervalOf(k, rows[r].gamma, rows[r].lower, rows[r].upper, &lb, &ub);
    lb = std::max(lb, lb_floor);
    auto near = [](double v, double ref) {
      return std::isfinite(v) && std::abs(v - ref) <= 1e-7 * std::max(std::abs(ref), 1e-300);
    };
    const bool t_ub = !*ub_taken && near(ub, tight_ub);
    const bool t_lb = !*lb_taken && lb > lb_floor && near(lb, tight_lb);
    *ub_taken = *ub_taken || t_ub;
    *lb_taken = *lb_taken || t_lb;
    // Which side of the row bounds x from above depends on the sign of its coefficient.
    if (k > 0) {
      (*hi)[r] = t_ub;
      (*lo)[r] = t_lb;
    } else if (k < 0) {
      (*lo)[r] = t_ub;
      (*hi)[r] = t_lb;
    }
  }
}

}  // namespace

LimitRow RowAt(const ConvexSetup& cs, const LimitPoint& lp, int r) {
  const int n = cs.n;
  const PathPoint& p = lp.point;
  if (cs.JerkRow(r)) return {0.0, 0.0, 0.0, -kInf, kInf};  // nonlinear: not a polygon edge
  const double lo = cs.Lower(r, lp.scale[r]), hi = cs.Upper(r, lp.scale[r]);
  if (r < n) return {p.A[r], p.B[r], p.g[r], lo, hi};
  if (r < 2 * n) return {0.0, p.dq[r - n] * p.dq[r - n], 0.0, lo, hi};
  if (r < 3 * n) return {p.dq[r - 2 * n], p.ddq[r - 2 * n], 0.0, lo, hi};
  if (r == cs.arc_row) return {0.0, 1.0, 0.0, lo, hi};
  if (r == cs.tool_row) return {0.0, p.tool_t * p.tool_t, 0.0, lo, hi};
  const int j = r - cs.tool_row - 1;
  const double cj = ToolDirectionCos(j), sj = ToolDirectionSin(j);
  return {cj * p.tool_t, cj * p.tool_c1 + sj * p.tool_c2, 0.0, lo, hi};
}

RowSelection SelectRows(const ConvexSetup& cs, const std::vector<std::vector<LimitPoint>>& pts) {
  const Grid& g = cs.grid;
  const int M = g.segments(), R = cs.R, n = cs.n;
  RowSelection sel;
  sel.lower.resize(M);
  sel.upper.resize(M);
  // Cruise: one variable b and a = 0, so every row is an interval for b; only the tightest
  // ends over the whole cruise can bind. With friction the torque rows are not linear in b
  // and are all kept.
  double cruise_ub = kInf, cruise_lb = 0;
  for (int i = 0; i < M; ++i) {
    if (!g.Cruise(i)) continue;
    for (const LimitPoint& lp : pts[i]) {
      for (int r = 0; r < R; ++r) {
        if (!cs.Limited(r) || (cs.friction_model && r < n)) continue;
        const LimitRow row = RowAt(cs, lp, r);
        double lb, ub;
        IntervalOf(row.beta, row.gamma, row.lower, row.upper, &lb, &ub);
        cruise_ub = std::min(cruise_ub, ub);
        cruise_lb = std::max(cruise_lb, lb);
      }
    }
  }
  // The jerk on the cruise is q~''' b^(3/2) (a = 0): a bound b <= (J / |q~'''|)^(2/3) per row;
  // only the tightest row over the whole cruise is kept.
  int jerk_i = -1, jerk_k = -1, jerk_r = -1;
  for (int i = 0; i < M && cs.jerk_row >= 0; ++i) {
    if (!g.Cruise(i)) continue;
    for (size_t k = 0; k < pts[i].size(); ++k) {
      for (int r = cs.jerk_row; r < cs.jerk_row + n; ++r) {
        const double d3 = std::abs(pts[i][k].point.dddq[r - cs.jerk_row]);
        if (!cs.Limited(r) || d3 == 0) continue;
        const double ub = std::pow(cs.Upper(r, pts[i][k].scale[r]) / d3, 2.0 / 3.0);
        if (ub < cruise_ub * (1 + 1e-12) || jerk_i < 0) {
          cruise_ub = std::min(cruise_ub, ub);
          jerk_i = i, jerk_k = static_cast<int>(k), jerk_r = r;
        }
      }
    }
  }
  if (cs.fixed_cruise_b <= 0 && cruise_lb > cruise_ub * (1 + 1e-9)) {
    throw InputError(
        "tp.limits: no constant cruise speed respects the limits along the path (a lower bound "
        "on the squared speed exceeds an upper one); use tp.speed_profile: free or relax them");
  }
  bool cruise_ub_taken = false, cruise_lb_taken = false;
  for (int i = 0; i < M; ++i) {
    const double ds = g.Length(i);
    sel.lower[i].resize(pts[i].size());
    sel.upper[i].resize(pts[i].size());
    for (size_t k = 0; k < pts[i].size(); ++k) {
      const LimitPoint& lp = pts[i][k];
      std::vector<char>& lo = sel.lower[i][k];
      std::vector<char>& hi = sel.upper[i][k];
      lo.assign(R, 0);
      hi.assign(R, 0);
      // The velocity rows at a node belong to the segment that ends there; b = 0 at rest.
      const bool node_start = lp.theta == 0.0;
      const bool rest = g.AtRest(i, lp.theta);
      std::vector<LimitRow> rows(R);
      for (int r = 0; r < R; ++r) {
        rows[r] = RowAt(cs, lp, r);
        if (!cs.Limited(r)) rows[r].lower = -kInf, rows[r].upper = kInf;
      }
      auto beta = [](const LimitRow& row) { return row.beta; };
      auto alpha = [](const LimitRow& row) { return row.alpha; };
      // Rows that are constants here select nothing: all of them on a fixed-speed cruise (checked
      // by CheckFixedCruise), all but the jerk at rest with a jerk limit (a = b = 0 there).
      const bool constant_rows = g.Cruise(i) ? cs.fixed_cruise_b > 0 : rest && g.jerk;
      if (constant_rows) {
        // nothing to keep
      } else if (g.Cruise(i)) {
        KeepTightest1D(rows, beta, 0.0, &lo, &hi, cruise_lb, cruise_ub, &cruise_ub_taken,
                       &cruise_lb_taken);
      } else if (rest) {
        // b = 0: every row bounds a alone; keep the tightest sides.
        double a_lb = -kInf, a_ub = kInf;
        for (const LimitRow& row : rows) {
          double lb, ub;
          IntervalOf(row.alpha, row.gamma, row.lower, row.upper, &lb, &ub);
          a_lb = std::max(a_lb, lb);
          a_ub = std::min(a_ub, ub);
        }
        if (a_lb > a_ub) {
          char msg[200];
          std::snprintf(msg, sizeof(msg),
                        "tp.limits: no acceleration from rest respects the limits at s = %.4f mm",
                        lp.point.s);
          throw InputError(msg);
        }
        bool ub_taken = false, lb_taken = false;
        KeepTightest1D(rows, alpha, -kInf, &lo, &hi, a_lb, a_ub, &ub_taken, &lb_taken);
      } else {
        const double a_box = 1e4 * std::max(cs.b_ref / ds, cs.a_ref);
        const double b_box = 1e4 * cs.b_ref;
        const SupportingRows sr = FindSupportingRows(rows, a_box, b_box);
        if (!sr.feasible) {
          char msg[200];
          std::snprintf(msg, sizeof(msg),
                        "tp.limits: no motion along the path respects the torque, velocity and "
                        "acceleration limits at s = %.4f mm",
                        lp.point.s);
          throw InputError(msg);
        }
        for (int r = 0; r < R; ++r) {
          lo[r] = sr.lower[r];
          hi[r] = sr.upper[r];
        }
      }
      if (g.jerk && node_start && i > 0) {  // the previous segment's end has these rows
        std::fill(lo.begin(), lo.end(), 0);
        std::fill(hi.begin(), hi.end(), 0);
      }
      for (int r = cs.jerk_row; r >= 0 && r < cs.jerk_row + n; ++r) {
        const bool keep =
            cs.Limited(r) &&
            (!g.Cruise(i) || (i == jerk_i && static_cast<int>(k) == jerk_k && r == jerk_r));
        lo[r] = hi[r] = keep;
      }
      // With friction the torque is not linear in b (off rest): keep every torque row.
      for (int r = 0; r < n && cs.friction_model && !rest && !(g.jerk && node_start && i > 0);
           ++r) {
        if (cs.Limited(r)) lo[r] = hi[r] = 1;
      }
      const bool skip_velocity = (node_start && i > 0) || rest;
      for (int r = n; r < R; ++r) {
        if (!cs.OneSided(r)) continue;
        lo[r] = 0;  // qd^2, |v|^2, the tool polygon: no lower side
        if (skip_velocity && cs.SpeedRow(r)) hi[r] = 0;
      }
      for (int r = 0; r < R; ++r) {
        if (!cs.Limited(r) || (cs.SpeedRow(r) && skip_velocity)) continue;
        sel.candidates += cs.OneSided(r) ? 1 : 2;
        sel.kept += lo[r] + hi[r];
      }
    }
  }
  return sel;
}

// tp.cruise_speed_mm_s against every limit row on the cruise, at its check points (17 per
// segment): each row bounds the one b there; the tightest bound and where it is.
void CheckFixedCruise(const ConvexSetup& cs) {
  const Grid& g = cs.grid;
  double ub = kInf, lb = 0;
  int ub_row = 0, lb_row = 0;
  double ub_s = 0, lb_s = 0;
  for (int i = 0; i < g.segments(); ++i) {
    if (!g.Cruise(i)) continue;
    for (const PathPoint& p : cs.check_points[i]) {
      const LimitPoint lp{0.0, p, std::vector<double>(cs.R, 1.0)};
      for (int r = 0; r < cs.R; ++r) {
        if (!cs.Limited(r)) continue;
        double row_lb, row_ub;
        if (cs.JerkRow(r)) {  // a = 0: |q~'''| b^(3/2) <= j_max
          const double d3 = std::abs(p.dddq[r - cs.jerk_row]);
          row_lb = 0;
          row_ub = d3 > 0 ? std::pow(cs.limits[r] / d3, 2.0 / 3.0) : kInf;
        } else if (cs.friction_model && r < cs.n) {
          // With friction: the torque at the fixed speed itself against its limit.
          const double sd = std::sqrt(cs.fixed_cruise_b);
          std::vector<double> out(cs.R);
          cs.Terms(p, 0.0, cs.fixed_cruise_b, sd, 0.0, out.data());
          if (std::abs(out[r]) <= cs.limits[r] * (1 + kLimitRatioSlack)) continue;
          row_lb = row_ub = -1;  // infeasible at this point
        } else {
          const LimitRow row = RowAt(cs, lp, r);
          IntervalOf(row.beta, row.gamma, row.lower, row.upper, &row_lb, &row_ub);
        }
        if (row_ub < ub) ub = row_ub, ub_row = r, ub_s = p.s;
        if (row_lb > lb) lb = row_lb, lb_row = r, lb_s = p.s;
      }
    }
  }
  const double b = cs.fixed_cruise_b;
  auto fail = [&](int r, double s, double bound, const char* side) {
    const std::string what =
        r < 3 * cs.n       ? LimitRowName(r, cs.n) + " (joint " + std::to_string(r % cs.n + 1) + ")"
        : cs.JerkRow(r)    ? "tp.limits.jerk (joint " + std::to_string(r - cs.jerk_row + 1) + ")"
        : r == cs.tool_row ? std::string("tp.limits.tool_speed_mm_s")
                           : std::string("tp.limits.tool_acceleration_mm_s2");
    char msg[400];
    std::snprintf(msg, sizeof(msg),
                  "tp.cruise_speed_mm_s: %.6g mm/s is %s what the limits allow on the "
                  "constant-speed phases: %s limits it at s = %.4f mm%s%.6g mm/s)",
                  std::sqrt(b), side, what.c_str(), s,
                  bound >= 0 ? " (to " : " (no constant speed there; asked ",
                  bound >= 0 ? std::sqrt(bound) : std::sqrt(b));
    throw InputError(msg);
  };
  if (b > ub * (1 + 1e-9)) fail(ub_row, ub_s, ub, "above");
  if (b < lb * (1 - 1e-9)) fail(lb_row, lb_s, lb, "below");
}

}  // namespace sotp::recipes::internal
