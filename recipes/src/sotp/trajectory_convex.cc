// The convex trajectory-planning formulation: the NLP in (b, a) on a grid in s, the limit rows
// that can bind, and the exchange loop that certifies the limits between them; see tp_convex.h.
#include "tp_convex.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>
#include <string>

#include "convex_profile.h"
#include "convex_rows.h"
#include "limit_polygon.h"
#include "sotp/core/autodiff.h"
#include "sotp/core/errors.h"
#include "sotp/core/nlp.h"
#include "sotp/core/sparse/derivative_check.h"
#include "sotp/solvers/registry.h"

namespace sotp::recipes::internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Exact derivatives of a segment function by Jets of as many directions as it has inputs (one
// pass); `linear`: its Hessian is identically zero, so that pass is skipped.
template <int kN, typename F>
std::shared_ptr<NlpFunction> MakeAd(F f, int outputs, bool linear) {
  auto ad = std::make_shared<AutoDiffFunction<F, kN>>(std::move(f), kN, outputs);
  if (linear) ad->SetZeroHessianBlock(0, 0);
  return ad;
}
template <typename F>
std::shared_ptr<NlpFunction> Differentiate(F f, int inputs, int outputs, bool linear = false) {
  switch (inputs) {
    case 1: return MakeAd<1>(std::move(f), outputs, linear);
    case 2: return MakeAd<2>(std::move(f), outputs, linear);
    case 3: return MakeAd<3>(std::move(f), outputs, linear);
    default: return MakeAd<4>(std::move(f), outputs, linear);
  }
}

// The NLP of one round: variables b / b_ref (nodes off rest) and a / a_ref (non-cruise phase
// nodes), the continuity rows, the segment costs and the selected limit rows.
void BuildNlp(const ConvexSetup& cs, const std::vector<std::vector<LimitPoint>>& pts,
              const RowSelection& sel, const Eigen::VectorXd& x0, Nlp* nlp) {
  const Grid& g = cs.grid;
  const TpContext& c = *cs.c;
  const int M = g.segments(), R = cs.R;
  const int nv = g.num_b + g.num_a;
  Eigen::VectorXd lower = Eigen::VectorXd::Constant(nv, -kInf);
  Eigen::VectorXd upper = Eigen::VectorXd::Constant(nv, kInf);
  std::vector<std::string> names(nv);
  for (int i = 0; i <= M; ++i) {
    if (g.bvar[i] < 0 || !names[g.bvar[i]].empty()) continue;
    char buf[64];
    std::snprintf(buf, sizeof(buf), "b(s=%.6g mm)", g.s[i]);
    names[g.bvar[i]] = buf;
    lower[g.bvar[i]] = 0.0;
  }
  for (int i = 0; i < M; ++i) {
    char buf[64];
    if (g.al[i] >= 0) {
      std::snprintf(buf, sizeof(buf), "a(s=%.6g mm+)", g.s[i]);
      names[g.num_b + g.al[i]] = buf;
    }
    if (g.ar[i] >= 0) {
      std::snprintf(buf, sizeof(buf), "a(s=%.6g mm-)", g.s[i + 1]);
      names[g.num_b + g.ar[i]] = buf;
    }
  }
  if (cs.fixed_cruise_b > 0) {
    // tp.cruise_speed_mm_s: the cruise nodes' one b is fixed, and the ramps do not overshoot
    // the process speed at their nodes.
    for (int i = 0; i <= M; ++i) {
      if (g.bvar[i] >= 0) upper[g.bvar[i]] = cs.fixed_cruise_b / cs.b_ref;
    }
    for (int i = 0; i < M; ++i) {
      if (g.Cruise(i)) lower[g.bvar[i]] = cs.fixed_cruise_b / cs.b_ref;
    }
  }
  // From rest the arm can only accelerate, into rest only decelerate.
  if (g.al[0] >= 0) lower[g.num_b + g.al[0]] = 0.0;
  if (g.ar[M - 1] >= 0) upper[g.num_b + g.ar[M - 1]] = 0.0;
  nlp->AddVariables("convex", nv, lower, upper, x0, names);
  const double w_time = c.minimize_time ? 1.0 : 0.0, w_energy = c.energy_weight;
  for (int i = 0; i < M; ++i) {
    const SegmentInputs in = g.Inputs(i, cs.b_ref, cs.a_ref);
    const int ni = static_cast<int>(in.vars.size());
    const std::string seg =
        "phase " + std::to_string(g.phase[i]) + " / segment " + std::to_string(i);
    const SegmentKind kind = g.Kind(i);
    const double k = g.Length(i) * cs.a_ref / cs.b_ref;
    if (kind == SegmentKind::kJerkRestLeft || kind == SegmentKind::kJerkRestRight) {
      // a at the inner end is (2/3) b there / ds (with the sign of the motion), in units of b_ref.
      const bool left = kind == SegmentKind::kJerkRestLeft;
      const int av = left ? g.ar[i] : g.al[i], bv = left ? g.bvar[i + 1] : g.bvar[i];
      if (av >= 0 && bv >= 0) {
        const int row = nlp->AddConstraint(0.0, 0.0, seg + " / continuity");
        nlp->AddLinearTerm(row, g.num_b + av, k);
        nlp->AddLinearTerm(row, bv, left ? -2.0 / 3.0 : 2.0 / 3.0);
      }
    } else if (!g.Cruise(i)) {  // b_r - b_l - ds (a_l + a_r) = 0, in units of b_ref
      const int row = nlp->AddConstraint(0.0, 0.0, seg + " / continuity");
      if (g.bvar[i + 1] >= 0) nlp->AddLinearTerm(row, g.bvar[i + 1], 1.0);
      if (g.bvar[i] >= 0) nlp->AddLinearTerm(row, g.bvar[i], -1.0);
      if (g.al[i] >= 0) nlp->AddLinearTerm(row, g.num_b + g.al[i], -k);
      if (g.ar[i] >= 0) nlp->AddLinearTerm(row, g.num_b + g.ar[i], -k);
    }
    const int fid = nlp->AddFunction(Differentiate(cs.Cost(i), ni, 2), in.vars, seg + " / cost");
    if (w_time > 0) nlp->AddObjectiveTerm(fid, 0, w_time);
    if (w_energy > 0) nlp->AddObjectiveTerm(fid, 1, w_energy);
    for (size_t pt = 0; pt < pts[i].size(); ++pt) {
      const std::vector<char>& lo = sel.lower[i][pt];
      const std::vector<char>& hi = sel.upper[i][pt];
      if (std::none_of(lo.begin(), lo.end(), [](char v) { return v; }) &&
          std::none_of(hi.begin(), hi.end(), [](char v) { return v; })) {
        continue;
      }
      SegmentLimits f;
      f.in = in;
      f.ds = g.Length(i);
      f.theta = pts[i][pt].theta;
      f.at_rest = g.AtRest(i, f.theta);
      f.point = pts[i][pt].point;
      f.friction_model = cs.friction_model;
      f.arc_row = cs.arc_row;
      f.jerk_row = cs.jerk_row;
      char where[96];
      std::snprintf(where, sizeof(where), "phase %d / s = %.6g mm / ", g.phase[i], f.point.s);
      // Without friction the rows are linear in the variables.
      const int lid = nlp->AddFunction(
          Differentiate(f, ni, R, !cs.friction_model && cs.jerk_row < 0), in.vars, where);
      for (int r = 0; r < R; ++r) {
        if (!lo[r] && !hi[r]) continue;
        const double scale = pts[i][pt].scale[r];
        const int row =
            nlp->AddConstraint(lo[r] ? cs.Lower(r, scale) : -kInf,
                               hi[r] ? cs.Upper(r, scale) : kInf, where + cs.RowName(r));
        nlp->AddTerm(row, lid, r, 1.0);
      }
    }
  }
  nlp->SetSparsity(c.options.sparsity, c.options.sparsity);
  nlp->Finalize();
}

// The initial point: b from the trapezoidal speed guess, a from its secants (so that a segment
// that starts or ends at rest starts inside the domain of its time integrand, whatever the
// guess's own acceleration says; with one key-node interval the guess's two ramps overlap).
Eigen::VectorXd InitialPoint(const ConvexSetup& cs) {
  const Grid& g = cs.grid;
  const TimeLawGuess& law = cs.c->law;
  const int M = g.segments();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(g.num_b + g.num_a);
  std::vector<double> b(M + 1, 0.0);
  for (int i = 1; i < M; ++i) {
    const double v = law.Speed(g.s[i]);
    b[i] = std::max(v * v, 1e-6 * cs.b_ref);
    x[g.bvar[i]] = b[i] / cs.b_ref;
  }
  // Cruise nodes share one variable: the secants see its value.
  for (int i = 1; i < M; ++i) b[i] = x[g.bvar[i]] * cs.b_ref;
  std::vector<double> secant(M);
  for (int i = 0; i < M; ++i) secant[i] = (b[i + 1] - b[i]) / (2 * g.Length(i));
  for (int i = 0; i < M; ++i) {
    const bool first = i == 0 || g.phase[i - 1] != g.phase[i];
    const bool last = i == M - 1 || g.phase[i + 1] != g.phase[i];
    if (g.al[i] >= 0) {
      x[g.num_b + g.al[i]] = (first ? secant[i] : 0.5 * (secant[i - 1] + secant[i])) / cs.a_ref;
    }
    if (g.ar[i] >= 0 && last) x[g.num_b + g.ar[i]] = secant[i] / cs.a_ref;
  }
  return x;
}

// Row r broke its limit by `ratio` between the limit points of segment i, peaking at theta:
// divide its limit at the segment's points by the ratio x (1 + 1e-4) and impose it at the
// peak too (the constraint tightening, or back-off, of the reduced and full forms' check,
// local to the segment). The margin costs ~1e-5 of the duration; 1e-5 left a second re-solve
// on the circle, and 1e-3 after the first re-solve did not save the later ones at 320 nodes.
constexpr double kBackOffMargin = 1e-4;
void BackOff(const ConvexSetup& cs, int i, int r, double ratio, double theta,
             PathPointEvaluator& ev, std::vector<std::vector<LimitPoint>>* pts) {
  const Grid& g = cs.grid;
  std::vector<LimitPoint>& seg = (*pts)[i];
  double f = 1.0;
  bool present = false;
  // The arc-speed row of a fixed process speed is only added at the peak, never scaled: the
  // cruise's b equals its bound, and a scaled bound next to it would be infeasible.
  const bool exchange_only = r == cs.arc_row;
  for (LimitPoint& lp : seg) {
    if (!exchange_only) lp.scale[r] /= ratio * (1 + kBackOffMargin);
    f = std::min(f, lp.scale[r]);
    present = present || std::abs(lp.theta - theta) < 1e-12;
  }
  if (exchange_only) f = 1.0;
  if (!present) {
    LimitPoint lp{theta, ev.At(g.phase[i], g.At(i, theta)), std::vector<double>(cs.R, 1.0)};
    for (int k = 0; k < cs.R; ++k) {
      for (const LimitPoint& o : seg) lp.scale[k] = std::min(lp.scale[k], o.scale[k]);
    }
    lp.scale[r] = f;
    seg.push_back(std::move(lp));
  }
}

// Where the pointwise check found a limit broken between the limit points of a segment.
struct PointwiseCheck {
  double max_ratio = 0, worst_s = 0;
  int worst_row = 0, added = 0;
};

// Samples every segment at 16 fractions, refines each broken row's peak by golden section and
// (if allowed) adds a limit point there.
PointwiseCheck CheckPointwise(const ConvexSetup& cs, const Profile& prof, PathPointEvaluator& ev,
                              bool add, std::vector<std::vector<LimitPoint>>* pts) {
  const Grid& g = cs.grid;
  const int M = g.segments(), R = cs.R;
  constexpr int kChecks = ConvexSetup::kChecks;
  PointwiseCheck out;
  std::vector<double> ratio(R), best(R), best_th(R);
  // Per segment, the speed rows' largest ratio within 1e-3 below the limit and where.
  std::vector<std::vector<std::pair<double, double>>> near(M);
  for (int i = 0; i < M; ++i) {
    const SegmentState<double> v = prof.State(i);
    PathPoint fresh;
    auto ratios_at = [&](double th, const PathPoint* cached = nullptr) {
      if (!cached) fresh = ev.At(g.phase[i], g.At(i, th));
      const PathPoint& pt = cached ? *cached : fresh;
      const double sd = prof.Speed(i, th), a = v.A(th), b = sd * sd;
      double out3[4 * 16 + 2 + kToolDirections];
      cs.Terms(pt, a, b, sd, v.SJerk(g.Length(i), sd), out3);
      for (int r = 0; r < R; ++r) {
        const double val = cs.SpeedRow(r)   ? std::sqrt(std::max(out3[r], 0.0))
                           : cs.OneSided(r) ? std::max(out3[r], 0.0) / ToolPolygonFactor()
                                            : std::abs(out3[r]);
        ratio[r] = cs.Limited(r) ? val / cs.limits[r] : 0.0;
      }
    };
    std::fill(best.begin(), best.end(), 0.0);
    for (int q = 0; q <= kChecks; ++q) {
      const double th = static_cast<double>(q) / kChecks;
      ratios_at(th, &cs.check_points[i][q]);
      for (int r = 0; r < R; ++r) {
        if (ratio[r] > best[r]) best[r] = ratio[r], best_th[r] = th;
      }
    }
    near[i].assign(R, {0.0, 0.0});
    for (int r = 0; r < R; ++r) {
      double th = best_th[r], val = best[r];
      if (cs.SpeedRow(r) && val > 1 - 1e-3 && val <= 1 + kLimitRatioSlack) near[i][r] = {val, th};
      if (val > 1 + kLimitRatioSlack) {
        double lo = std::max(0.0, th - 1.0 / kChecks), hi = std::min(1.0, th + 1.0 / kChecks);
        constexpr double kG = 0.6180339887498949;
        for (int it = 0; it < 30; ++it) {
          const double m1 = hi - kG * (hi - lo), m2 = lo + kG * (hi - lo);
          ratios_at(m1);
          const double f1 = ratio[r];
          ratios_at(m2);
          if (f1 > ratio[r]) hi = m2;
          else lo = m1;
        }
        ratios_at(0.5 * (lo + hi));
        if (ratio[r] > val) val = ratio[r], th = 0.5 * (lo + hi);
        // A fixed cruise speed has nothing to back off (CheckFixedCruise vetted it).
        if (add && !(g.Cruise(i) && cs.fixed_cruise_b > 0)) {
          BackOff(cs, i, r, val, th, ev, pts);
          ++out.added;
        }
      }
      if (val > out.max_ratio) {
        out.max_ratio = val;
        out.worst_s = g.At(i, th);
        out.worst_row = r;
      }
    }
  }
  // A speed row at its limit along a stretch (a cruise at the velocity limit of a free profile)
  // bulges a few 1e-6 above it between the points of one segment after another: once a re-solve
  // is due, back off every segment that comes within 1e-3 of such a limit by the margin too
  // (one-joint double-S: 4 re-solves chasing 3e-6 -> 1).
  if (add && out.added > 0) {
    for (int i = 0; i < M; ++i) {
      if (g.Cruise(i) && cs.fixed_cruise_b > 0) continue;
      for (int r = 0; r < R; ++r) {
        if (near[i][r].first > 0) BackOff(cs, i, r, 1.0, near[i][r].second, ev, pts);
      }
    }
  }
  return out;
}

}  // namespace

namespace {
// The set-up's grid, rows and limits for c, before any point (`ev` gets the tool terms when a
// tool limit is set).
void InitSetup(const TpContext& c, PathPointEvaluator* ev, ConvexSetup* cs) {
  const models::RobotModel& model = *c.model;
  cs->c = &c;
  cs->n = model.dof();
  if (cs->n > 16) throw InputError("tp.formulation: convex supports up to 16 joints");
  cs->grid = MakeGrid(c, c.options.grid_per_phase);
  const JointLimits& lim = c.options.limits;
  const bool tool =
      std::isfinite(lim.tool_speed_mm_s) || std::isfinite(lim.tool_acceleration_mm_s2);
  cs->R = 3 * cs->n;
  if (tool) cs->tool_row = cs->R, cs->R += 1 + kToolDirections;
  if (c.options.cruise_speed_mm_s > 0) cs->arc_row = cs->R++;
  if (c.jerk) cs->jerk_row = cs->R, cs->R += cs->n;
  cs->limits = Eigen::VectorXd::Constant(cs->R, lim.tool_acceleration_mm_s2);
  cs->limits.head(3 * cs->n) = c.Limits().head(3 * cs->n);
  if (c.jerk) cs->limits.segment(cs->jerk_row, cs->n) = lim.jerk;
  if (tool) cs->limits[cs->tool_row] = lim.tool_speed_mm_s;
  if (cs->arc_row >= 0) cs->limits[cs->arc_row] = c.options.cruise_speed_mm_s;
  if (tool) ev->EnableTool();
  cs->fixed_cruise_b = c.options.cruise_speed_mm_s > 0
                           ? c.options.cruise_speed_mm_s * c.options.cruise_speed_mm_s
                           : -1.0;
  const Grid& g = cs->grid;
  if (cs->fixed_cruise_b > 0 &&
      std::none_of(g.al.begin(), g.al.end(), [](int v) { return v < 0; })) {
    throw InputError("tp.cruise_speed_mm_s: the path has no constant-speed phase (the ramps of "
                     "tp.ramp_length_mm cover it all); shorten the ramps or drop the fixed speed");
  }
  cs->friction_model = ev->friction() ? &model : nullptr;
}
}  // namespace

void CheckFixedCruiseSpeed(const TpContext& c) {
  ConvexSetup cs;
  PathPointEvaluator ev(*c.model, c.cubics);
  InitSetup(c, &ev, &cs);
  const Grid& g = cs.grid;
  cs.check_points.resize(g.segments());
  for (int i = 0; i < g.segments(); ++i) {
    if (!g.Cruise(i)) continue;
    for (int q = 0; q <= ConvexSetup::kChecks; ++q) {
      const double th = static_cast<double>(q) / ConvexSetup::kChecks;
      cs.check_points[i].push_back(ev.At(g.phase[i], g.At(i, th)));
    }
  }
  CheckFixedCruise(cs);
}

TrajectoryPlanningResult PlanConvex(const TpContext& c) {
  const auto start = std::chrono::steady_clock::now();
  const models::RobotModel& model = *c.model;
  ConvexSetup cs;
  PathPointEvaluator ev(model, c.cubics);
  InitSetup(c, &ev, &cs);
  const JointLimits& lim = c.options.limits;
  const Grid& g = cs.grid;
  const int M = g.segments(), phases = static_cast<int>(c.key_s.size()) - 1;
  cs.b_ref = c.law.v * c.law.v;
  cs.a_ref = cs.b_ref / (2 * std::max(c.law.ramp_a, 1e-3 * c.law.length));

  // Quadrature points and the first limit points: the midpoint and end of every segment, and
  // the start of every phase (where q~'' and a may jump; elsewhere a segment's start is the
  // previous one's end).
  std::vector<std::vector<LimitPoint>> pts(M);
  cs.quad.resize(M);
  cs.quad_points.resize(M);
  cs.check_points.resize(M);
  for (int i = 0; i < M; ++i) {
    cs.quad[i] = SegmentQuadrature(g.Kind(i));
    for (const QuadraturePoint& q : cs.quad[i]) {
      cs.quad_points[i].push_back(ev.At(g.phase[i], g.At(i, q.theta)));
    }
    for (int q = 0; q <= ConvexSetup::kChecks; ++q) {
      const double th = static_cast<double>(q) / ConvexSetup::kChecks;
      cs.check_points[i].push_back(ev.At(g.phase[i], g.At(i, th)));
    }
    // The limit points are check points too (fractions 0, 1/2, 1): reuse them.
    const bool phase_start = i == g.key_node[g.phase[i]];
    for (int q : {0, ConvexSetup::kChecks / 2, ConvexSetup::kChecks}) {
      // With a jerk limit the jerk jumps at every node (da/ds does), so every segment's start
      // is a limit point (for the jerk rows only: a, b and q~'' are continuous there).
      if (q == 0 && !phase_start && !c.jerk) continue;
      pts[i].push_back({static_cast<double>(q) / ConvexSetup::kChecks, cs.check_points[i][q],
                        std::vector<double>(cs.R, 1.0)});
    }
  }
  if (cs.fixed_cruise_b > 0) CheckFixedCruise(cs);

  TrajectoryPlanningResult r;
  r.formulation = TpFormulation::kConvex;
  r.phases = phases;
  r.ramp_phases_start = c.constant_speed ? c.ramps.start : 0;
  r.ramp_phases_end = c.constant_speed ? c.ramps.end : 0;
  r.check_period_s = c.options.check_period_s;
  const auto solver = MakeSolver(c.options.solver);
  // MUMPS with AMD ordering: on these banded systems 12 % fewer instructions per TP than
  // Ipopt's automatic choice (callgrind, circle); options the user set win.
  TrajectoryPlanningOptions options = c.options;
  AddIpoptDefaults(&options, {{"mumps_pivot_order", "0"}});
  const Sampler sampler(model, g, c.cubics);
  ToolLimitCheck tool_check;
  if (cs.tool_row >= 0) {
    tool_check.model = &model;
    tool_check.tool_row = cs.tool_row;
    tool_check.speed_mm_s = lim.tool_speed_mm_s;
    tool_check.acceleration_mm_s2 = lim.tool_acceleration_mm_s2;
  }
  if (cs.jerk_row >= 0) {
    tool_check.jerk_row = cs.jerk_row;
    tool_check.jerk = lim.jerk;
  }
  Eigen::VectorXd x = InitialPoint(cs);
  Profile prof;
  bool solved = false;
  // The last solve's multipliers with its row labels (a re-solve keeps the variables; its rows
  // are re-selected).
  TpMultipliers last_multipliers;

  for (int round = 0;; ++round) {
    const RowSelection sel = SelectRows(cs, pts);
    Nlp nlp;
    BuildNlp(cs, pts, sel, x, &nlp);
    r.variables = nlp.num_variables();
    r.constraints = nlp.num_constraints();
    r.jacobian_nonzeros = nlp.jacobian_pattern().nnz();
    r.hessian_nonzeros = nlp.hessian_pattern().nnz();
    if (c.progress && round == 0) {
      *c.progress << "TP (convex): " << phases << " phases, " << M << " grid segments, "
                  << r.variables << " variables, " << r.constraints << " constraints (" << sel.kept
                  << " of " << sel.candidates << " limit rows can bind), solver "
                  << c.options.solver << "\n"
                  << std::flush;
    }
    if (c.options.check_derivatives && round == 0) {
      const sparse::DerivativeCheckReport check =
          sparse::CheckDerivatives(nlp, nlp.initial_point());
      r.derivative_error = std::max(check.max_rel_error_jacobian, check.max_rel_error_hessian);
      if (c.progress) *c.progress << "TP derivative check at the guess:\n" << check.ToString();
    }
    SetInitialMultipliers(last_multipliers, &nlp);
    const SolveResult sr = solver->Solve(nlp, c.Budgeted(options.solver_options));
    if (TpMultipliers m = CaptureMultipliers(nlp, sr); m.nlp.z_lower.size() > 0) {
      last_multipliers = std::move(m);
    }
    r.iterations += sr.iterations;
    r.solve_time_s += sr.wall_time_s;
    r.eval_time_s += sr.eval_time_s;
    r.max_violation = sr.max_violation;
    r.max_violation_label = sr.max_violation_label;
    if (!sr.success()) {
      const std::string why = sr.message + " (worst constraint: " + sr.max_violation_label + ")";
      if (!solved && cs.fixed_cruise_b > 0 && sr.status == SolveStatus::kInfeasible) {
        // The cruise was vetted (CheckFixedCruise): the ramps cannot reach the fixed speed.
        throw InputError("tp.cruise_speed_mm_s: " + std::to_string(c.options.cruise_speed_mm_s) +
                         " mm/s cannot be reached from rest within the ramps (tp.ramp_length_mm, "
                         "rounded out to whole key-node intervals) under the limits; the "
                         "solver's worst constraint: " +
                         sr.max_violation_label);
      }
      if (!solved) {  // the first solve failed: report it
        r.status = ToString(sr.status);
        r.message = why;
        r.solves = round + 1;
        if (sr.x.size() == nlp.num_variables()) x = sr.x;
        prof = MakeProfile(g, x, cs.b_ref, cs.a_ref);
        break;
      }
      // A re-solve with more limit points failed: the previous plan solves the problem as
      // posed, only closer to the limits between the points; keep it and say so.
      r.message += " (limit check: re-solve " + std::to_string(round) + " ended " +
                   ToString(sr.status) + ", previous plan kept)";
      if (c.progress) *c.progress << "TP (convex): " << r.message << "\n";
      break;
    }
    x = sr.x;
    solved = true;
    r.status = ToString(sr.status);
    r.message = sr.message;
    r.objective = sr.objective;
    r.solves = round + 1;
    prof = MakeProfile(g, x, cs.b_ref, cs.a_ref);

    // The limits between the points: pointwise on every segment, then the certificate (the
    // plan sampled every check_period_s, as the other forms' check and the controller see it).
    const bool may_add = round < c.options.limit_rounds;
    PointwiseCheck pw = CheckPointwise(cs, prof, ev, may_add, &pts);
    CheckSamples(c, prof.t.back(), c.options.check_period_s, "tp.check_period_s");
    const LimitCertificate cert =
        Certify(sampler.Sample(prof, c.options.check_period_s), cs.limits, c.key_s, tool_check);
    if (const int i = g.SegmentOf(cert.s); cert.ratio > 1 + kLimitRatioSlack && may_add &&
                                           pw.added == 0 &&
                                           !(g.Cruise(i) && cs.fixed_cruise_b > 0)) {
      const double th = std::clamp((cert.s - g.s[i]) / g.Length(i), 0.0, 1.0);
      // The certificate's tool acceleration is the norm: back off every polygon row.
      const int last = cs.PolygonRow(cert.row) ? cs.tool_row + kToolDirections : cert.row;
      for (int row = cert.row; row <= last; ++row) {
        BackOff(cs, i, row, cert.ratio, th, ev, &pts);
      }
      ++pw.added;
    }
    r.max_limit_ratio = cert.ratio;
    r.max_limit_label = cert.label;
    if (c.progress) {
      char line[512];
      std::snprintf(
          line, sizeof(line),
          "TP (convex) solve %d: %s in %d iterations, %.4f s; duration %.6f s; limits: "
          "pointwise %.7f (%s at s = %.4f mm), every %.4g s %.7f (%s)%s\n",
          round + 1, r.status.c_str(), sr.iterations, sr.wall_time_s, prof.t.back(), pw.max_ratio,
          cs.RowName(pw.worst_row).c_str(), pw.worst_s, c.options.check_period_s, cert.ratio,
          cert.label.c_str(),
          pw.added ? (", adding " + std::to_string(pw.added) + " limit points").c_str() : "");
      *c.progress << line << std::flush;
    }
    if (pw.added == 0) break;
    // Re-solve from this solution's primal-dual point (rows matched by label), starting the
    // barrier near the optimum: circle re-solves 17 + 11 Ipopt iterations (1e-3: 19 + 16; the
    // primal point alone with mu_init 1e-5: 18 + 15).
    if (round == 0) {
      AddIpoptDefaults(&options, {{"mu_init", "1e-5"},
                                  {"warm_start_bound_push", "1e-5"},
                                  {"warm_start_bound_frac", "1e-5"},
                                  {"warm_start_slack_bound_push", "1e-5"},
                                  {"warm_start_slack_bound_frac", "1e-5"},
                                  {"warm_start_mult_bound_push", "1e-5"}});
    }
  }
  r.solved = solved;
  // The smallest factor the check's back-off put on a limit (1: none).
  r.limit_scale_min = 1.0;
  for (const std::vector<LimitPoint>& seg : pts) {
    for (const LimitPoint& lp : seg) {
      for (double f : lp.scale) r.limit_scale_min = std::min(r.limit_scale_min, f);
    }
  }

  // Report: key-node times and speeds, cruise speed, energy, samples.
  for (int j = 0; j <= phases; ++j) {
    const int i = g.key_node[j];
    r.key_times.push_back(prof.t[i]);
    r.key_speeds.push_back(std::sqrt(prof.b[i]));
  }
  if (c.constant_speed && c.ramps.start < phases - c.ramps.end) {
    r.cruise_speed_mm_s = r.key_speeds[c.ramps.start];
  }
  r.duration_s = prof.t.back();
  for (int i = 0; i < M; ++i) {
    const SegmentCost cost = cs.Cost(i);
    std::vector<double> z;
    for (int v : cost.in.vars) z.push_back(x[v]);
    double out[2] = {0, 0};
    if (cost(z.data(), out)) r.energy += out[1];
  }
  if (!solved) r.objective = (c.minimize_time ? r.duration_s : 0.0) + c.energy_weight * r.energy;
  if (!prof.t.empty() && std::isfinite(prof.t.back())) {
    CheckSamples(c, prof.t.back(), c.options.sample_period_s,
                 "sample_period_s (sotp plan: execution.servo_period_s)");
  }
  r.trajectory = sampler.Sample(prof, c.options.sample_period_s);
  r.total_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (c.progress) {
    char line[256];
    std::snprintf(line, sizeof(line),
                  "TP (convex): %s, %d solve%s, %d iterations, %.4f s (%.4f s evaluating); "
                  "duration %.4f s, energy %.4g (N m)^2 s\n",
                  r.status.c_str(), r.solves, r.solves == 1 ? "" : "s", r.iterations,
                  r.solve_time_s, r.eval_time_s, r.duration_s, r.energy);
    *c.progress << line << std::flush;
  }
  return r;
}

}  // namespace sotp::recipes::internal
