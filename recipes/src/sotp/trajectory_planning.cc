// Stage 2 of the SOTP scheme: the TP options, the sampling and dense limit check the
// formulations share, and PlanTrajectory, which prepares the context and runs a formulation
// (the shared solve step is in tp_solve.cc).
#include "sotp/recipes/trajectory_planning.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "execution_internal.h"
#include "path_point.h"
#include "sotp/core/errors.h"
#include "sotp/models/dynamics.h"
#include "sotp/models/kinematics.h"
#include "sotp/transcription/transcription.h"
#include "tp_convex.h"
#include "tp_functions.h"
#include "tp_internal.h"

namespace sotp::recipes {

std::string ToString(TpFormulation f) {
  return f == TpFormulation::kFull ? "full" : f == TpFormulation::kReduced ? "reduced" : "convex";
}
std::string ToString(TpObjective o) {
  return o == TpObjective::kTimeEnergy ? "time-energy"
         : o == TpObjective::kTime     ? "time"
                                       : "energy";
}
std::string ToString(SpeedProfile p) { return p == SpeedProfile::kConstant ? "constant" : "free"; }

TpFormulation ParseTpFormulation(const std::string& s) {
  if (s == "full") return TpFormulation::kFull;
  if (s == "reduced") return TpFormulation::kReduced;
  if (s == "convex") return TpFormulation::kConvex;
  throw InputError("tp.formulation: unknown value '" + s +
                   "' (expected 'convex', 'reduced' or 'full')");
}
TpObjective ParseTpObjective(const std::string& s) {
  if (s == "time-energy") return TpObjective::kTimeEnergy;
  if (s == "time") return TpObjective::kTime;
  if (s == "energy") return TpObjective::kEnergy;
  throw InputError("tp.objective: unknown value '" + s +
                   "' (expected 'time-energy', 'time' or 'energy')");
}
SpeedProfile ParseSpeedProfile(const std::string& s) {
  if (s == "constant") return SpeedProfile::kConstant;
  if (s == "free") return SpeedProfile::kFree;
  throw InputError("tp.speed_profile: unknown value '" + s + "' (expected 'constant' or 'free')");
}

std::string TrajectoryPlanningOptions::Validate(int dof) const {
  if (intervals_per_phase < 1) return "tp.intervals_per_phase must be >= 1";
  if (grid_per_phase < 1) return "tp.grid_per_phase must be >= 1";
  if (limit_points_between < 0) return "tp.limit_points_between must be >= 0";
  if (limit_points_between > 0 && formulation != TpFormulation::kReduced) {
    return "tp.limit_points_between applies to the reduced formulation only (the convex and "
           "full ones check the limits between their points themselves), got " +
           std::to_string(limit_points_between) + " with tp.formulation " + ToString(formulation);
  }
  if (limit_rounds < 0) return "tp.limit_rounds must be >= 0";
  if (!std::isfinite(cruise_speed_mm_s) || cruise_speed_mm_s < 0) {
    return "tp.cruise_speed_mm_s must be a finite speed > 0 (or 0: optimized), got " +
           std::to_string(cruise_speed_mm_s);
  }
  if (cruise_speed_mm_s > 0 && speed_profile != SpeedProfile::kConstant) {
    return "tp.cruise_speed_mm_s needs tp.speed_profile: constant (the fixed speed is that of "
           "the constant-speed phases)";
  }
  for (const auto& [name, v] :
       {std::pair<const char*, double>{"tool_speed_mm_s", limits.tool_speed_mm_s},
        {"tool_acceleration_mm_s2", limits.tool_acceleration_mm_s2}}) {
    if (!(v > 0)) {
      return std::string("tp.limits.") + name + " must be positive (or none), got " +
             std::to_string(v);
    }
  }
  // tp.cruise_speed_mm_s, tp.limits.tool_speed_mm_s and tp.limits.jerk: every form (the reduced
  // and full ones bound sd on the whole of every interval; the full form also bounds the tool
  // speed |J_p(q) qd| itself, its joint velocities being states of their own).
  // tp.limits.tool_acceleration_mm_s2: convex and reduced (TpContext::ToolAccelerationRow). Two
  // full-form rows were built and tried: |J_p qdd + (dJ_p/dt) qd| itself stopped the 98 mm line
  // at Ipopt's 3000 iterations (291 s); |p'(s) sdd + p''(s) sd^2| on its arc variables solves
  // fast, but its own qdd wiggles between the points put the sampled tool acceleration 12-17 %
  // above it, and the limit check's tightening ended the circle 9.4 % slower than the reduced
  // plan and still 2.7 % over the limit (docs/sotp.md).
  if (std::isfinite(limits.tool_acceleration_mm_s2) && formulation == TpFormulation::kFull) {
    return "tp.limits.tool_acceleration_mm_s2 is supported by tp.formulation: convex and reduced "
           "only (the full form's joint accelerations meet the path only through the "
           "collocation of q), got full";
  }
  if (cruise_speed_mm_s > 0 && cruise_speed_mm_s > limits.tool_speed_mm_s) {
    return "tp.limits.tool_speed_mm_s (" + std::to_string(limits.tool_speed_mm_s) +
           " mm/s) is below the fixed tp.cruise_speed_mm_s (" + std::to_string(cruise_speed_mm_s) +
           " mm/s)";
  }
  if (limits.jerk.size() > 0) {
    if (limits.jerk.array().isFinite().any() && formulation == TpFormulation::kFull) {
      // Built and tried (qdd a state, the jerk a control, the sampled-jerk rows of the reduced
      // form): the one-joint double-S came within 0.23 %, but the 98 mm ROCR6 line stopped at
      // Ipopt's 3000 iterations after 386 s; docs/sotp.md.
      return "tp.limits.jerk is supported by tp.formulation: convex and reduced only (the full "
             "form has no jerk variable), got full";
    }
    if (limits.jerk.size() != dof) {
      return "tp.limits.jerk must have " + std::to_string(dof) + " values";
    }
    for (int i = 0; i < dof; ++i) {
      if (!(limits.jerk[i] > 0)) {
        return "tp.limits.jerk[" + std::to_string(i) + "] must be positive (or none), got " +
               std::to_string(limits.jerk[i]);
      }
    }
  }
  if (!(check_period_s > 0)) return "tp.check_period_s must be > 0";
  if (!(time_budget_s > 0)) {
    return "time_budget_s must be > 0 (or +inf), got " + std::to_string(time_budget_s);
  }
  if (!(max_samples >= 1)) return "max_samples must be >= 1, got " + std::to_string(max_samples);
  if (!(energy_weight >= 0)) return "tp.energy_weight must be >= 0";
  if (objective == TpObjective::kTimeEnergy && energy_weight == 0) {
    return "tp.energy_weight must be > 0 for objective time-energy (use objective: time)";
  }
  auto check = [&](const Eigen::VectorXd& v, const char* name, bool positive) -> std::string {
    if (v.size() != dof) {
      return std::string("tp.limits.") + name + " must have " + std::to_string(dof) + " values";
    }
    for (int i = 0; i < dof; ++i) {
      if (std::isnan(v[i]) || (positive && !(v[i] > 0))) {
        return std::string("tp.limits.") + name + "[" + std::to_string(i) +
               "] must be positive (or none), got " + std::to_string(v[i]);
      }
    }
    return "";
  };
  for (auto e :
       {check(limits.velocity, "velocity", true), check(limits.acceleration, "acceleration", true),
        check(limits.torque, "torque", true), check(limits.position_lower, "position_lower", false),
        check(limits.position_upper, "position_upper", false)}) {
    if (!e.empty()) return e;
  }
  return solver_options.Validate();
}

namespace internal {

SolverOptions TpContext::Budgeted(const SolverOptions& o) const {
  return WithDeadline(o, options.time_budget_s, start);
}

void CheckSamples(const TpContext& c, double duration_s, double period_s, const char* key) {
  if (!(period_s > 0)) return;  // the collocation points only
  const double samples = duration_s / period_s;
  if (std::isfinite(samples) && samples <= c.options.max_samples) return;
  char msg[400];
  std::snprintf(msg, sizeof(msg),
                "%s = %g s: the %.6g s trajectory would need %.3g samples, above the cap of %.3g "
                "(a limit far too low for the path, e.g. tp.limits.velocity, makes the motion "
                "this slow); nothing sampled",
                key, period_s, duration_s, samples, c.options.max_samples);
  throw SampleBudgetExceeded(msg);
}

std::vector<double> PhaseSampleTimes(const PhaseSolution& ps, double period, bool first) {
  std::vector<double> t;
  if (period <= 0) {
    for (int k = 0; k <= ps.intervals(); ++k) {
      if (k > 0) t.push_back(0.5 * (ps.t[k - 1] + ps.t[k]));
      if (k > 0 || first) t.push_back(ps.t[k]);
    }
    return t;
  }
  return GridSampleTimes(ps.t0, ps.tf, period, first);
}

void SamplePhases(const TpContext& c, const Solution& sol, double period, int speed_state,
                  const std::function<TrajectorySample(int, const PhaseSolution&, double)>& sample,
                  PlannedTrajectory* traj, std::vector<double>* key_times,
                  std::vector<double>* key_speeds, double* cruise_speed) {
  std::vector<double> ts, ss;
  std::vector<Eigen::VectorXd> qs, qds, taus;
  const int phases = static_cast<int>(sol.phases.size());
  *cruise_speed = 0.0;
  key_times->clear();
  key_speeds->clear();
  for (int j = 0; j < phases; ++j) {
    const PhaseSolution& ps = sol.phases[j];
    key_times->push_back(ps.t0);
    key_speeds->push_back(ps.x(speed_state, 0));
    if (c.CruisePhase(j) && *cruise_speed == 0.0) {
      *cruise_speed = ps.x(speed_state, 0);
    }
    for (double t : PhaseSampleTimes(ps, period, j == 0)) {
      TrajectorySample k = sample(j, ps, t);
      ts.push_back(t);
      ss.push_back(k.s);
      qs.push_back(std::move(k.q));
      qds.push_back(std::move(k.qd));
      taus.push_back(std::move(k.tau));
    }
  }
  const PhaseSolution& last = sol.phases.back();
  key_times->push_back(last.tf);
  key_speeds->push_back(last.x(speed_state, last.intervals()));
  FillTrajectory(ts, ss, qs, qds, taus, traj);
}

std::vector<double> GridSampleTimes(double t0, double tf, double period, bool first) {
  // On the global grid k * period (so a controller sampling at that period from t = 0 meets
  // the plan's own samples), plus the span's ends.
  std::vector<double> t;
  constexpr double kEps = 1e-9;
  if (!std::isfinite(t0) || !std::isfinite(tf) || !(period > 0)) return t;
  if (first) t.push_back(t0);
  for (long k = static_cast<long>(std::floor(t0 / period + kEps)) + 1;
       k * period < tf - kEps * period; ++k) {
    if (k * period > t0 + kEps * period) t.push_back(k * period);
  }
  t.push_back(tf);
  return t;
}

void FillTrajectory(const std::vector<double>& t, const std::vector<double>& s,
                    const std::vector<Eigen::VectorXd>& q, const std::vector<Eigen::VectorXd>& qd,
                    const std::vector<Eigen::VectorXd>& tau, PlannedTrajectory* out) {
  const int k = static_cast<int>(t.size()), n = k ? static_cast<int>(q[0].size()) : 0;
  out->t = Eigen::Map<const Eigen::VectorXd>(t.data(), k);
  out->s = Eigen::Map<const Eigen::VectorXd>(s.data(), k);
  out->q.resize(k, n);
  out->qd.resize(k, n);
  out->tau.resize(k, n);
  for (int i = 0; i < k; ++i) {
    out->q.row(i) = q[i].transpose();
    out->qd.row(i) = qd[i].transpose();
    out->tau.row(i) = tau[i].transpose();
  }
}

Eigen::VectorXd TpContext::Limits() const {
  const JointLimits& lim = options.limits;
  const Eigen::Index n = lim.torque.size();
  const Eigen::Index rows = (JerkRows() ? 4 * n : 3 * n) + (ToolRow() >= 0 ? 1 : 0) +
                            (ToolAccelerationRow() >= 0 ? 1 : 0);
  Eigen::VectorXd l(rows);
  l.head(3 * n) << lim.torque, lim.velocity, lim.acceleration;
  if (JerkRows()) l.segment(3 * n, n) = lim.jerk;
  if (ToolRow() >= 0) l[ToolRow()] = lim.tool_speed_mm_s;
  if (ToolAccelerationRow() >= 0) l[ToolAccelerationRow()] = lim.tool_acceleration_mm_s2;
  return l;
}

int TpContext::ToolRow() const {
  if (options.formulation != TpFormulation::kFull) return -1;
  if (!std::isfinite(options.limits.tool_speed_mm_s)) return -1;
  const int n = static_cast<int>(options.limits.torque.size());
  return JerkRows() ? 4 * n : 3 * n;
}

int TpContext::ToolAccelerationRow() const {
  if (options.formulation != TpFormulation::kReduced) return -1;
  if (!std::isfinite(options.limits.tool_acceleration_mm_s2)) return -1;
  const int n = static_cast<int>(options.limits.torque.size());
  return (JerkRows() ? 4 * n : 3 * n) + (ToolRow() >= 0 ? 1 : 0);
}

std::string TpContext::RowName(int row) const {
  const int n = model->dof();
  if (row == ToolRow()) return "tool_speed";
  if (row == ToolAccelerationRow()) return "tool_acceleration";
  if (JerkRows() && row >= 3 * n) return "qddd" + std::to_string(row - 3 * n + 1);
  return LimitRowName(row, n);
}

std::vector<double> ArcSpeedCaps(const TpContext& c) {
  const int phases = static_cast<int>(c.key_s.size()) - 1;
  const double v_tool = c.options.limits.tool_speed_mm_s;
  std::vector<double> caps(
      phases, c.options.cruise_speed_mm_s > 0 ? c.options.cruise_speed_mm_s : INFINITY);
  if (!std::isfinite(v_tool)) return caps;
  PathPointEvaluator ev(*c.model, c.cubics);
  ev.EnableTool();
  constexpr int kPoints = 32;
  for (int j = 0; j < phases; ++j) {
    double top = 0;  // max |p'| over the phase
    for (int k = 0; k <= kPoints; ++k) {
      top =
          std::max(top, ev.At(j, c.key_s[j] + (c.key_s[j + 1] - c.key_s[j]) * k / kPoints).tool_t);
    }
    if (top > 0) caps[j] = std::min(caps[j], v_tool / top);
  }
  return caps;
}

void AddArcSpeedHullRows(const TpContext& c, const CollocationProblem& cp, Nlp& nlp,
                         const std::function<int(int, int, int)>& sd_index, double sdd_scale) {
  const int phases = static_cast<int>(c.key_s.size()) - 1;
  for (int j = 0; j < phases && j < static_cast<int>(c.sd_upper.size()); ++j) {
    const bool fixed = c.options.cruise_speed_mm_s > 0 && c.CruisePhase(j);
    if (fixed || !std::isfinite(c.sd_upper[j])) continue;
    const Mesh& mesh = cp.meshes()[j];
    for (int k = 0; k < mesh.intervals(); ++k) {
      std::vector<int> in;
      for (int pt : {2 * k, 2 * k + 1, 2 * k + 2}) {
        for (int w = 0; w < 3; ++w) in.push_back(sd_index(j, pt, w));
      }
      in.push_back(cp.t0_index(j));
      in.push_back(cp.tf_index(j));
      const std::string where =
          "phase " + std::to_string(j) + " / interval " + std::to_string(k) + " / arc speed cap";
      const int fid = nlp.AddFunction(MakeArcSpeedHull(mesh.width(k), sdd_scale), in, where);
      for (int r = 0; r < 4; ++r) {
        const int row = nlp.AddConstraint(-INFINITY, c.sd_upper[j],
                                          where + (r < 2 ? " (first half)" : " (second half)"));
        nlp.AddTerm(row, fid, r, 1.0);
      }
    }
  }
}

LimitCheck CheckLimitsDense(const TpContext& c, const PlannedTrajectory& dense,
                            const std::vector<double>& key_times) {
  const Eigen::VectorXd lim = c.Limits();
  const int n = c.model->dof(), phases = static_cast<int>(key_times.size()) - 1;
  const int N = c.options.intervals_per_phase;
  LimitCheck check;
  check.period = c.options.check_period_s;
  check.ratio.assign(phases, Eigen::MatrixXd::Zero(N, lim.size()));
  // Global interval index (phase * N + interval) of time t.
  auto interval_of = [&](double t) {
    const auto it = std::upper_bound(key_times.begin() + 1, key_times.end() - 1, t);
    const int j = static_cast<int>(it - key_times.begin()) - 1;
    const double D = key_times[j + 1] - key_times[j];
    const int k = D > 0 ? static_cast<int>(std::floor((t - key_times[j]) / D * N)) : 0;
    return j * N + std::clamp(k, 0, N - 1);
  };
  const auto record = [&](int row, double ratio, int k, bool step) {
    // A step's mean acceleration belongs to every interval the step overlaps.
    const int ga = step ? interval_of(dense.t[k - 1] + 1e-12) : interval_of(dense.t[k]);
    const int gb = step ? interval_of(dense.t[k] - 1e-12) : ga;
    for (int g = ga; g <= gb; ++g) {
      double& r = check.ratio[g / N](g % N, row);
      r = std::max(r, ratio);
    }
  };
  ForEachLimitRatio(dense, lim.head(3 * n), record);
  if (c.JerkRows()) {
    ForEachJerkRatio(dense, lim.segment(3 * n, n),
                     [&](int i, double ratio, int k) { record(3 * n + i, ratio, k, true); });
  }
  // The tool speed at the samples and its mean acceleration over each step (the execution
  // check's definitions, MeasureTool).
  const int tv = c.ToolRow(), ta = c.ToolAccelerationRow();
  if (tv >= 0 || ta >= 0) {
    const Eigen::MatrixXd v = ToolVelocitiesMmS(*c.model, dense.q, dense.qd);
    for (int k = 0; k < dense.samples(); ++k) {
      if (tv >= 0) record(tv, v.row(k).norm() / lim[tv], k, false);
      const double dt = k > 0 ? dense.t[k] - dense.t[k - 1] : 0.0;
      if (ta >= 0 && dt > 1e-12) {
        record(ta, (v.row(k) - v.row(k - 1)).norm() / dt / lim[ta], k, true);
      }
    }
  }
  for (int j = 0; j < phases; ++j) {
    Eigen::Index k = 0, row = 0;
    const double m = check.ratio[j].maxCoeff(&k, &row);
    if (m > check.max_ratio) {
      check.max_ratio = m;
      check.max_phase = j;
      check.max_interval = static_cast<int>(k);
      check.max_row = static_cast<int>(row);
    }
  }
  return check;
}

}  // namespace internal

namespace {
// The formulation's solve (and the reduced warm start of the full one) on a prepared context.
TrajectoryPlanningResult PlanFormulation(const PathPlanningResult& pp, internal::TpContext* cp);
}  // namespace

TrajectoryPlanningResult PlanTrajectory(std::shared_ptr<const models::RobotModel> model,
                                        std::shared_ptr<const Path> path,
                                        const std::optional<OrientationProfile>& orientation,
                                        const PathPlanningResult& pp,
                                        const TrajectoryPlanningOptions& options,
                                        std::ostream* progress) {
  const auto start = std::chrono::steady_clock::now();
  if (const std::string e = options.Validate(model->dof()); !e.empty()) throw InputError(e);
  if (pp.key_s.size() < 2) throw InputError("trajectory planning needs at least two key nodes");
  // Holding the arm still on the path needs the gravity torque, whatever the time law: a torque
  // limit below it is infeasible, and saying so now beats an NLP that fails after minutes.
  for (size_t k = 0; k < pp.key_s.size(); ++k) {
    const Eigen::VectorXd q = pp.key_q.row(static_cast<int>(k)).transpose();
    const Eigen::VectorXd g = models::gravity_torques<double>(*model, q);
    for (int i = 0; i < model->dof(); ++i) {
      if (std::abs(g[i]) > options.limits.torque[i]) {
        char msg[256];
        std::snprintf(
            msg, sizeof(msg),
            "tp.limits.torque: joint %d needs %.3f N m to hold the arm against gravity at "
            "s = %.3f mm, above its limit %.3f N m: no time law can respect it",
            i + 1, std::abs(g[i]), pp.key_s[k], options.limits.torque[i]);
        throw InputError(msg);
      }
    }
  }
  internal::TpContext c;
  c.model = std::move(model);
  c.path = std::move(path);
  c.orientation = orientation;
  c.key_s = pp.key_s;
  c.key_q = pp.key_q;
  c.cubics = internal::PpCubics(pp.solution);
  c.options = options;
  c.progress = progress;
  c.constant_speed = options.speed_profile == SpeedProfile::kConstant;
  c.jerk = options.limits.jerk.size() > 0 && options.limits.jerk.array().isFinite().any();
  // A C2 joint path through the PP path, within the PP's tolerances of the path.
  JerkPathReport jerk_path;
  if (c.jerk) jerk_path = internal::UseC2JointPath(pp, &c);
  const double L = c.key_s.back();
  const double ramp = options.ramp_length_mm > 0 ? options.ramp_length_mm : 0.1 * L;
  c.ramps = internal::SplitRamps(c.key_s, ramp);
  const int phases = static_cast<int>(c.key_s.size()) - 1;
  const double ramp_a = c.key_s[c.ramps.start];
  const double ramp_d = L - c.key_s[phases - c.ramps.end];
  c.law = internal::MakeTimeLawGuess(c.cubics, options.limits, L, ramp_a, ramp_d);
  if (options.cruise_speed_mm_s > 0) c.law.v = options.cruise_speed_mm_s;
  if (options.formulation != TpFormulation::kConvex) {
    c.sd_upper = internal::ArcSpeedCaps(c);
    // Start from a guess within the caps (the fixed cruise speed stays as it is).
    if (options.cruise_speed_mm_s <= 0) {
      for (double cap : c.sd_upper) c.law.v = std::min(c.law.v, cap);
    }
  }
  c.minimize_time = options.objective != TpObjective::kEnergy;
  c.energy_weight = options.objective == TpObjective::kTime     ? 0.0
                    : options.objective == TpObjective::kEnergy ? 1.0
                                                                : options.energy_weight;
  for (double s : c.key_s) {
    c.guess_key_t.push_back(c.law.Time(s));
    c.guess_key_v.push_back(c.law.Speed(s));
  }
  c.start = start;
  TrajectoryPlanningResult r;
  try {
    r = PlanFormulation(pp, &c);
  } catch (const internal::SampleBudgetExceeded& e) {
    r = TrajectoryPlanningResult();
    r.formulation = options.formulation;
    r.status = "sample-budget";
    r.message = e.what();
  }
  r.jerk_path = jerk_path;
  r.total_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

namespace {
// The reduced form's Ipopt defaults (for its plan and the full form's warm start): MUMPS with
// AMD ordering, as the convex form; on the reduced form's KKT systems (many inequality rows on
// few variables per point) Ipopt's automatic choice cost 1.07-1.62x the TP time (docs/sotp.md,
// "MUMPS ordering in the reduced form"); options the user set win. (Not for the full form: no
// gain there, "Speed: the full formulation".)
void AddReducedIpoptDefaults(internal::TpContext* c) {
  internal::AddIpoptDefaults(&c->options, {{"mumps_pivot_order", "0"}});
}

TrajectoryPlanningResult PlanFormulation(const PathPlanningResult& pp, internal::TpContext* cp) {
  internal::TpContext& c = *cp;
  const TrajectoryPlanningOptions& options = c.options;
  TrajectoryPlanningResult r;
  if (options.formulation == TpFormulation::kConvex) {
    r = internal::PlanConvex(c);
  } else if (options.formulation == TpFormulation::kReduced) {
    if (options.cruise_speed_mm_s > 0) internal::CheckFixedCruiseSpeed(c);
    AddReducedIpoptDefaults(&c);
    r = internal::SolveWithLimitCheck(c, internal::PlanReduced);
  } else {
    if (options.cruise_speed_mm_s > 0) internal::CheckFixedCruiseSpeed(c);
    double warm_s = 0.0;
    Solution reduced;
    if (options.warm_start_full) {
      // The reduced problem is two orders cheaper and has the same optimum up to the ramp
      // time-law family: its key-node times and speeds make the full problem's guess.
      internal::TpContext cr = c;
      cr.options.formulation = TpFormulation::kReduced;
      AddReducedIpoptDefaults(&cr);
      cr.solution_out = &reduced;
      const TrajectoryPlanningResult red = internal::PlanReduced(cr);
      warm_s = red.total_time_s;
      if (red.solved && red.key_times.size() == pp.key_s.size()) {
        c.guess_key_t = red.key_times;
        c.guess_key_v = red.key_speeds;
        c.reduced_guess = &reduced;
      }
    }
    // The full problem reaches its optimum's objective to 1e-5 long before Ipopt's tol = 1e-8
    // on the scaled KKT error: its path constraint pins q at every collocation point (a
    // high-index DAE in the states q, qd), and the last digits of dual infeasibility crawl
    // (98 mm line: 147 iterations to Ipopt's default "acceptable", 33 with these, the same
    // duration and objective to 2e-5; circle: 279 instead of > 2000). Stop, as "acceptable",
    // once the objective changes by less than 1e-5 (relative) over 5 iterations with the scaled
    // KKT error below 1e-4 and the constraints within 1e-6; options the user set win.
    // MUMPS's workspace: Ipopt asks for 1000 % above MUMPS's estimate by default, and zeroing
    // that at every factorization cost a quarter of the circle's solve (CPU 7.2 -> 5.4 s, the
    // same iterates); 100 % is ample here, and Ipopt enlarges it and refactors if not.
    // Full dual steps (alpha_for_y full): the end game's filter line search cuts the primal step
    // to 1/16-1/128, and with it, by default, the step of the multipliers, so the dual
    // infeasibility crawled: the circle's first solve with its 26 predicted whole-interval rows
    // stopped at 3000 iterations (377 s, tp-failed); with full dual steps it is acceptable in
    // 109 (9.3 s), at the same duration; the helix and polyline likewise (108, 94 iterations).
    // They are not always better: the one-joint 200 mm case at 8 intervals per phase ends
    // locally infeasible with them. So a failed solve (not one the time budget stopped) is
    // repeated once with Ipopt's primal dual steps, unless the user chose alpha_for_y.
    const bool user_alpha = internal::HasBackendOption(c.options, "alpha_for_y");
    internal::AddIpoptDefaults(&c.options, {{"acceptable_obj_change_tol", "1e-5"},
                                            {"acceptable_iter", "5"},
                                            {"acceptable_tol", "1e-4"},
                                            {"acceptable_constr_viol_tol", "1e-6"},
                                            {"mumps_mem_percent", "100"},
                                            {"alpha_for_y", "full"}});
    r = internal::SolveWithLimitCheck(c, internal::PlanFull);
    if (!r.solved && !user_alpha && c.options.solver == "ipopt" && r.status != "max-time") {
      if (c.progress) {
        *c.progress << "TP (full): " << r.status
                    << " with full dual steps (Ipopt alpha_for_y full); solving again with "
                       "Ipopt's primal ones\n";
      }
      internal::TpContext again = c;
      again.options.solver_options.backend_options.emplace_back("alpha_for_y", "primal");
      const TrajectoryPlanningResult first = r;
      r = internal::SolveWithLimitCheck(again, internal::PlanFull);
      r.iterations += first.iterations;
      r.solves += first.solves;
      r.solve_time_s += first.solve_time_s;
      r.eval_time_s += first.eval_time_s;
      r.message += (r.message.empty() ? "" : "; ") +
                   std::string("after a first solve with full "
                               "dual steps ended ") +
                   first.status;
    }
    r.warm_start_time_s = warm_s;
  }
  if (!r.solved && options.cruise_speed_mm_s > 0 && r.status == "infeasible" &&
      options.formulation != TpFormulation::kConvex) {
    // The cruise was vetted (CheckFixedCruiseSpeed): the ramps cannot reach the fixed speed.
    throw InputError("tp.cruise_speed_mm_s: " + std::to_string(options.cruise_speed_mm_s) +
                     " mm/s cannot be reached from rest within the ramps (tp.ramp_length_mm, "
                     "rounded out to whole key-node intervals) under the limits; the solver's "
                     "worst constraint: " +
                     r.max_violation_label);
  }
  return r;
}
}  // namespace

}  // namespace sotp::recipes
