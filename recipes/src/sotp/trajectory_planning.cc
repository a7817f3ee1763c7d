// Stage 2 of the SOTP scheme: shared set-up, solve and report of the TP formulations.
#include "sotp/recipes/trajectory_planning.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <unordered_map>

#include "sotp/core/errors.h"
#include "sotp/core/sparse/derivative_check.h"
#include "sotp/core/sparse/rank.h"
#include "sotp/models/dynamics.h"
#include "sotp/models/kinematics.h"
#include "sotp/solvers/registry.h"
#include "sotp/transcription/transcription.h"
#include "tp_convex.h"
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
  const bool convex = formulation == TpFormulation::kConvex;
  if (cruise_speed_mm_s > 0 && speed_profile != SpeedProfile::kConstant) {
    return "tp.cruise_speed_mm_s needs tp.speed_profile: constant (the fixed speed is that of "
           "the constant-speed phases)";
  }
  if (cruise_speed_mm_s > 0 && !convex) {
    return "tp.cruise_speed_mm_s is supported by tp.formulation: convex only, got " +
           ToString(formulation);
  }
  for (const auto& [name, v] :
       {std::pair<const char*, double>{"tool_speed_mm_s", limits.tool_speed_mm_s},
        {"tool_acceleration_mm_s2", limits.tool_acceleration_mm_s2}}) {
    if (!(v > 0)) {
      return std::string("tp.limits.") + name + " must be positive (or none), got " +
             std::to_string(v);
    }
    if (std::isfinite(v) && !convex) {
      return std::string("tp.limits.") + name +
             " is supported by tp.formulation: convex only, got " + ToString(formulation);
    }
  }
  if (cruise_speed_mm_s > 0 && cruise_speed_mm_s > limits.tool_speed_mm_s) {
    return "tp.limits.tool_speed_mm_s (" + std::to_string(limits.tool_speed_mm_s) +
           " mm/s) is below the fixed tp.cruise_speed_mm_s (" + std::to_string(cruise_speed_mm_s) +
           " mm/s)";
  }
  if (limits.jerk.size() > 0) {
    if (limits.jerk.size() != dof) {
      return "tp.limits.jerk must have " + std::to_string(dof) + " values";
    }
    for (int i = 0; i < dof; ++i) {
      if (!(limits.jerk[i] > 0)) {
        return "tp.limits.jerk[" + std::to_string(i) + "] must be positive (or none), got " +
               std::to_string(limits.jerk[i]);
      }
    }
    if (limits.jerk.array().isFinite().any() && !convex) {
      return "tp.limits.jerk is supported by tp.formulation: convex only (the reduced and full "
             "forms have no jerk variable), got " +
             ToString(formulation);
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
  SolverOptions b = o;
  const double used =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // At least a millisecond: a spent budget still ends in a (failed, max-time) solve result.
  b.max_wall_time_s = std::min(o.max_wall_time_s, std::max(1e-3, options.time_budget_s - used));
  return b;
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

void WalkPhaseSamples(const TpContext& c, const Solution& sol, double period, int speed_state,
                      const std::function<void(int, const PhaseSolution&, double)>& sample,
                      std::vector<double>* key_times, std::vector<double>* key_speeds,
                      double* cruise_speed) {
  const int phases = static_cast<int>(sol.phases.size());
  *cruise_speed = 0.0;
  key_times->clear();
  key_speeds->clear();
  for (int j = 0; j < phases; ++j) {
    const PhaseSolution& ps = sol.phases[j];
    key_times->push_back(ps.t0);
    key_speeds->push_back(ps.x(speed_state, 0));
    if (c.constant_speed && !c.ramps.IsRamp(j, phases) && *cruise_speed == 0.0) {
      *cruise_speed = ps.x(speed_state, 0);
    }
    for (double t : PhaseSampleTimes(ps, period, j == 0)) sample(j, ps, t);
  }
  const PhaseSolution& last = sol.phases.back();
  key_times->push_back(last.tf);
  key_speeds->push_back(last.x(speed_state, last.intervals()));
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
  Eigen::VectorXd l(3 * lim.torque.size());
  l << lim.torque, lim.velocity, lim.acceleration;
  return l;
}

LimitCheck CheckLimitsDense(const TpContext& c, const PlannedTrajectory& dense,
                            const std::vector<double>& key_times) {
  const Eigen::VectorXd lim = c.Limits();
  const int n = c.model->dof(), phases = static_cast<int>(key_times.size()) - 1;
  const int N = c.options.intervals_per_phase;
  LimitCheck check;
  check.period = c.options.check_period_s;
  check.ratio.assign(phases, Eigen::MatrixXd::Zero(N, 3 * n));
  // Global interval index (phase * N + interval) of time t.
  auto interval_of = [&](double t) {
    const auto it = std::upper_bound(key_times.begin() + 1, key_times.end() - 1, t);
    const int j = static_cast<int>(it - key_times.begin()) - 1;
    const double D = key_times[j + 1] - key_times[j];
    const int k = D > 0 ? static_cast<int>(std::floor((t - key_times[j]) / D * N)) : 0;
    return j * N + std::clamp(k, 0, N - 1);
  };
  ForEachLimitRatio(dense, lim, [&](int row, double ratio, int k, bool step) {
    // A step's mean acceleration belongs to every interval the step overlaps.
    const int ga = step ? interval_of(dense.t[k - 1] + 1e-12) : interval_of(dense.t[k]);
    const int gb = step ? interval_of(dense.t[k] - 1e-12) : ga;
    for (int g = ga; g <= gb; ++g) {
      double& r = check.ratio[g / N](g % N, row);
      r = std::max(r, ratio);
    }
  });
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

TpMultipliers CaptureMultipliers(const Nlp& nlp, const SolveResult& sr) {
  TpMultipliers m;
  if (sr.lambda.size() != nlp.num_constraints() || sr.z_lower.size() != nlp.num_variables() ||
      sr.z_upper.size() != nlp.num_variables()) {
    return m;
  }
  m.nlp = NlpMultipliers{sr.lambda, sr.z_lower, sr.z_upper};
  for (int i = 0; i < nlp.num_constraints(); ++i) m.row_labels.push_back(nlp.constraint_label(i));
  return m;
}

void SetInitialMultipliers(const TpMultipliers& guess, Nlp* nlp) {
  const int m = nlp->num_constraints(), nv = nlp->num_variables();
  const int rows = static_cast<int>(guess.row_labels.size());
  if (guess.nlp.z_lower.size() != nv || guess.nlp.z_upper.size() != nv ||
      guess.nlp.lambda.size() != rows) {
    return;
  }
  bool same_rows = rows == m;
  for (int i = 0; i < m && same_rows; ++i)
    same_rows = guess.row_labels[i] == nlp->constraint_label(i);
  NlpMultipliers start = guess.nlp;
  if (!same_rows) {
    std::unordered_map<std::string, double> by_label;
    for (int i = 0; i < rows; ++i) by_label[guess.row_labels[i]] = guess.nlp.lambda[i];
    start.lambda = Eigen::VectorXd::Zero(m);
    for (int i = 0; i < m; ++i) {
      const auto it = by_label.find(nlp->constraint_label(i));
      if (it != by_label.end()) start.lambda[i] = it->second;
    }
  }
  nlp->set_initial_multipliers(start);
}

TrajectoryPlanningResult SolveTp(const TpContext& c, const Problem& problem,
                                 const TpExtractor& extract,
                                 const Transcription::Extension& extend) {
  const auto start = std::chrono::steady_clock::now();
  const auto transcription = MakeTranscription(TranscriptionKind::kHermiteSimpson);
  const std::vector<Mesh> meshes(problem.phases.size(),
                                 Mesh::Uniform(c.options.intervals_per_phase));
  auto cp = transcription->Build(problem, meshes, c.warm, extend);
  Nlp& nlp = cp->nlp();
  TrajectoryPlanningResult r;
  r.formulation = c.options.formulation;
  r.phases = static_cast<int>(problem.phases.size());
  r.ramp_phases_start = c.constant_speed ? c.ramps.start : 0;
  r.ramp_phases_end = c.constant_speed ? c.ramps.end : 0;
  r.variables = nlp.num_variables();
  r.constraints = nlp.num_constraints();
  r.jacobian_nonzeros = nlp.jacobian_pattern().nnz();
  r.hessian_nonzeros = nlp.hessian_pattern().nnz();
  if (c.progress) {
    *c.progress << "TP (" << ToString(c.options.formulation) << "): " << r.phases << " phases, "
                << r.variables << " variables, " << r.constraints << " constraints, solver "
                << c.options.solver << "\n"
                << std::flush;
  }
  if (c.options.check_derivatives) {
    const sparse::DerivativeCheckReport check = sparse::CheckDerivatives(nlp, nlp.initial_point());
    r.derivative_error = std::max(check.max_rel_error_jacobian, check.max_rel_error_hessian);
    if (c.progress) {
      *c.progress << "TP derivative check at the guess:\n"
                  << check.ToString() << "\n"
                  << "TP equality-constraint rank at the guess:\n"
                  << sparse::DiagnoseEqualityRank(nlp, nlp.initial_point()).ToString() << "\n";
    }
  }
  if (c.warm_multipliers) SetInitialMultipliers(*c.warm_multipliers, &nlp);
  const auto solver = MakeSolver(c.options.solver);
  const SolveResult sr = solver->Solve(nlp, c.Budgeted(c.options.solver_options));
  if (c.multipliers_out) *c.multipliers_out = CaptureMultipliers(nlp, sr);
  r.solved = sr.success();
  r.status = ToString(sr.status);
  r.message = sr.message;
  r.iterations = sr.iterations;
  r.solve_time_s = sr.wall_time_s;
  r.eval_time_s = sr.eval_time_s;
  r.max_violation = sr.max_violation;
  r.max_violation_label = sr.max_violation_label;
  if (!r.solved) r.message += " (worst constraint: " + sr.max_violation_label + ")";
  const Eigen::VectorXd x = sr.x.size() == nlp.num_variables() ? sr.x : nlp.initial_point();
  const Solution sol = cp->Reconstruct(x);
  r.objective = cp->Objective(x);
  const double duration = sol.phases.empty() ? 0.0 : sol.phases.back().tf - sol.phases[0].t0;
  if (c.check_out) {
    CheckSamples(c, duration, c.options.check_period_s, "tp.check_period_s");
    PlannedTrajectory dense;
    std::vector<double> kt, kv;
    double cruise = 0.0;
    extract(sol, c.options.check_period_s, &dense, &kt, &kv, &cruise);
    *c.check_out = CheckLimitsDense(c, dense, kt);
  }
  PlannedTrajectory tr;  // at the collocation points: node, midpoint, node, ...
  std::vector<double> key_times, key_speeds;
  extract(sol, 0.0, &tr, &key_times, &key_speeds, &r.cruise_speed_mm_s);
  CheckSamples(c, duration, c.options.sample_period_s,
               "sample_period_s (sotp plan: execution.servo_period_s)");
  extract(sol, c.options.sample_period_s, &r.trajectory, &r.key_times, &r.key_speeds,
          &r.cruise_speed_mm_s);
  r.duration_s = r.trajectory.duration();
  // Energy by Simpson's rule over each interval's node, midpoint, node.
  for (int i = 0; i + 2 < tr.samples(); i += 2) {
    const double h = tr.t[i + 2] - tr.t[i];
    r.energy += h / 6 *
                (tr.tau.row(i).squaredNorm() + 4 * tr.tau.row(i + 1).squaredNorm() +
                 tr.tau.row(i + 2).squaredNorm());
  }
  if (c.solution_out) *c.solution_out = sol;
  r.total_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (c.progress) {
    char line[256];
    std::snprintf(line, sizeof(line),
                  "TP (%s): %s in %d iterations, %.3f s (%.3f s evaluating); duration %.4f s, "
                  "energy %.4g (N m)^2 s\n",
                  ToString(c.options.formulation).c_str(), r.status.c_str(), r.iterations,
                  r.solve_time_s, r.eval_time_s, r.duration_s, r.energy);
    *c.progress << line << std::flush;
  }
  return r;
}

void AddIpoptDefaults(TrajectoryPlanningOptions* options,
                      std::initializer_list<std::pair<const char*, const char*>> defaults) {
  if (options->solver != "ipopt") return;
  auto& bo = options->solver_options.backend_options;
  for (const auto& entry : defaults) {
    const std::string key = entry.first;  // (a structured binding cannot be captured in C++17)
    const bool user =
        std::any_of(bo.begin(), bo.end(), [&](const auto& kv) { return kv.first == key; });
    if (!user) bo.insert(bo.begin(), {key, entry.second});  // later entries (the user's) win anyway
  }
}

std::string LimitRowName(int row, int n) {
  static const char* kinds[] = {"tau", "qd", "qdd"};
  if (row >= 3 * n) return row == 3 * n ? "tool_speed" : "tool_acceleration";
  return kinds[row / n] + std::to_string(row % n + 1);
}

TrajectoryPlanningResult SolveWithLimitCheck(TpContext c,
                                             TrajectoryPlanningResult (*plan)(const TpContext&)) {
  const int n = c.model->dof(), phases = static_cast<int>(c.key_s.size()) - 1;
  constexpr double kSlack = kLimitRatioSlack;  // the ratio a check passes with
  constexpr double kMargin = 1e-5;             // extra tightening, so one round usually suffices
  const int N = c.options.intervals_per_phase;
  c.limit_scale.assign(phases, Eigen::MatrixXd::Ones(2 * N + 1, 3 * n));
  // The full form's controls (tau, qdd) can carry a limit on the whole interval
  // (TpContext::whole_interval): start with it wherever the reduced plan it was warm-started
  // from comes within kPredictFraction of a limit, and add it where the check finds an excess
  // (with limit_rounds 0, the check only reports: the plain formulation is solved).
  const bool whole = c.options.formulation == TpFormulation::kFull;
  constexpr double kPredictFraction = 0.97;
  c.whole_interval.assign(phases, Eigen::MatrixXi::Zero(N, 3 * n));
  if (whole && c.reduced_guess && c.options.limit_rounds > 0) {
    c.whole_interval = PredictWholeIntervalLimits(c, *c.reduced_guess, kPredictFraction);
  }
  const auto whole_count = [&] {
    int count = 0;
    for (const Eigen::MatrixXi& w : c.whole_interval) count += w.sum();
    return count;
  };
  if (whole && c.progress && c.options.limit_rounds > 0) {
    *c.progress << "TP limit check (full): " << whole_count()
                << " interval limits imposed on the whole interval from the start (where the "
                   "reduced plan reaches "
                << kPredictFraction << " of a limit)\n";
  }
  Solution last, warm;
  TpMultipliers last_multipliers, warm_multipliers;
  LimitCheck check;
  c.solution_out = &last;
  c.multipliers_out = &last_multipliers;
  c.check_out = &check;
  TrajectoryPlanningResult r, kept;
  LimitCheck kept_check;
  std::vector<Eigen::MatrixXd> kept_scale;
  std::vector<Eigen::MatrixXi> kept_whole;
  double solve_s = 0, eval_s = 0;
  int iterations = 0, round = 0;
  for (;; ++round) {
    r = plan(c);
    solve_s += r.solve_time_s;
    eval_s += r.eval_time_s;
    iterations += r.iterations;
    if (!r.solved && round > 0) {
      // A re-solve with tightened bounds failed: the previous plan is still a solution of the
      // problem as posed, only closer to the limits between points; keep it and say so.
      if (c.progress) {
        *c.progress << "TP limit check (" << ToString(c.options.formulation) << "): re-solve "
                    << round << " ended " << r.status << "; keeping the previous plan\n";
      }
      r = kept;
      r.message +=
          " (limit check: re-solve " + std::to_string(round) + " failed, " + "previous plan kept)";
      check = kept_check;
      c.limit_scale = kept_scale;
      c.whole_interval = kept_whole;
      break;
    }
    if (!r.solved || check.max_ratio <= 1 + kSlack || round >= c.options.limit_rounds) break;
    kept = r;
    kept_check = check;
    kept_scale = c.limit_scale;
    kept_whole = c.whole_interval;
    int tightened = 0;
    // The largest excess per row among the intervals whose point bounds get scaled.
    Eigen::VectorXd scaled_excess = Eigen::VectorXd::Zero(3 * n);
    std::vector<Eigen::MatrixXi> done(phases, Eigen::MatrixXi::Zero(N, 3 * n));
    for (int j = 0; j < phases; ++j) {
      for (int k = 0; k < N; ++k) {
        for (int row = 0; row < 3 * n; ++row) {
          const double ratio = check.ratio[j](k, row);
          if (!(ratio > 1 + kSlack)) continue;
          done[j](k, row) = 1;
          // A control limit not yet on the whole interval gets it (exact, no margin to guess);
          // otherwise (a state limit, or an excess within the solver's tolerances) the bounds
          // at the interval's points are scaled down.
          if (whole && row / n != 1 && !c.whole_interval[j](k, row)) {
            c.whole_interval[j](k, row) = 1;
            ++tightened;
            continue;
          }
          for (int pt = 2 * k; pt <= 2 * k + 2; ++pt) {
            c.limit_scale[j](pt, row) /= ratio * (1 + kMargin);
          }
          scaled_excess[row] = std::max(scaled_excess[row], ratio);
          ++tightened;
        }
      }
    }
    // A limit held along an arc (the one-joint cruise at the velocity limit) breaks between
    // the points of every interval of the arc by the same tiny bulge of the interpolant; scaling
    // only the offending one moves the excess to its neighbour at every round. Scale, by the
    // row's largest excess, every interval that comes within kNear of that limit too (the full
    // form; the reduced form's rounds are left as they were measured).
    constexpr double kNear = 1e-3;
    for (int j = 0; j < phases; ++j) {
      for (int k = 0; k < N; ++k) {
        for (int row = 0; row < 3 * n; ++row) {
          if (!whole || scaled_excess[row] == 0 || done[j](k, row) ||
              check.ratio[j](k, row) < 1 - kNear) {
            continue;
          }
          for (int pt = 2 * k; pt <= 2 * k + 2; ++pt) {
            c.limit_scale[j](pt, row) /= scaled_excess[row] * (1 + kMargin);
          }
          ++tightened;
        }
      }
    }
    if (c.progress) {
      char line[320];
      std::snprintf(line, sizeof(line),
                    "TP limit check (%s, every %.4g s): %s reaches %.6f x its limit in phase %d, "
                    "interval %d, between the collocation points; tightening the bounds of %d "
                    "interval limits and re-solving from this solution\n",
                    ToString(c.options.formulation).c_str(), check.period,
                    LimitRowName(check.max_row, n).c_str(), check.max_ratio, check.max_phase,
                    check.max_interval, tightened);
      *c.progress << line << std::flush;
    }
    warm = last;
    c.warm = &warm;
    if (whole) {
      // The full form re-solves from the last primal-dual point (without the multipliers,
      // Ipopt re-centres and the re-solve costs as much as the first solve), starting its
      // barrier at 1e-4 with pushes of 1e-4 (1e-6 and 1e-5 crawled; measured in docs/sotp.md).
      warm_multipliers = last_multipliers;
      c.warm_multipliers = &warm_multipliers;
      if (round == 0) {
        AddIpoptDefaults(&c.options, {{"mu_init", "1e-4"},
                                      {"warm_start_bound_push", "1e-4"},
                                      {"warm_start_bound_frac", "1e-4"},
                                      {"warm_start_slack_bound_push", "1e-4"},
                                      {"warm_start_slack_bound_frac", "1e-4"},
                                      {"warm_start_mult_bound_push", "1e-4"}});
      }
    }
    if (round == 0 && c.options.formulation == TpFormulation::kReduced) {
      // Start near the last optimum rather than re-centring (Ipopt pushes the start into the
      // interior by bound_push and begins at mu_init = 0.1): circle re-solves 19 -> 9, 7, 5
      // iterations. Not for the full problem: there it ended locally infeasible (1e-6, 34 mm
      // line) or crawled (1e-3, circle: 1087 iterations against 57 with Ipopt's defaults).
      AddIpoptDefaults(&c.options,
                       {{"mu_init", "1e-6"}, {"bound_push", "1e-6"}, {"bound_frac", "1e-6"}});
    }
  }
  r.solves = round + 1;
  r.iterations = iterations;
  r.solve_time_s = solve_s;
  r.eval_time_s = eval_s;
  r.check_period_s = check.period;
  r.max_limit_ratio = check.max_ratio;
  r.max_limit_label = phases > 0 ? LimitRowName(check.max_row, n) + " in phase " +
                                       std::to_string(check.max_phase) + ", interval " +
                                       std::to_string(check.max_interval)
                                 : "";
  r.limit_scale_min = 1.0;
  for (const Eigen::MatrixXd& m : c.limit_scale) {
    r.limit_scale_min = std::min(r.limit_scale_min, m.minCoeff());
  }
  if (c.progress && c.options.limit_rounds > 0) {
    char line[256];
    std::snprintf(line, sizeof(line),
                  "TP limit check (%s, every %.4g s): max ratio %.7f (%s) after %d solve%s\n",
                  ToString(c.options.formulation).c_str(), check.period, check.max_ratio,
                  r.max_limit_label.c_str(), r.solves, r.solves == 1 ? "" : "s");
    *c.progress << line << std::flush;
  }
  return r;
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
  if (c.jerk) {
    // A C2 joint path through the key nodes and the PP path's midpoints; how far its tool
    // point strays from the PP path's (8 points per piece).
    std::vector<double> knots;
    std::vector<internal::PpCubic> spline = internal::C2JointPath(c.cubics, &knots);
    double dev = 0;
    const int n = c.model->dof();
    Eigen::VectorXd q1(n), q2(n), d(n), dd(n);
    for (size_t k = 0; k < spline.size(); ++k) {
      const size_t j = k / 2;  // two pieces per key-node interval
      for (int m = 1; m < 8; ++m) {
        const double x = spline[k].s0 + (spline[k].s1 - spline[k].s0) * m / 8.0;
        internal::EvalCubic(spline[k], x, q1.data(), d.data(), dd.data());
        internal::EvalCubic(c.cubics[j], x, q2.data(), d.data(), dd.data());
        dev = std::max(
            dev, (models::tool_position_mm(*c.model, q1) - models::tool_position_mm(*c.model, q2))
                     .norm());
      }
    }
    c.cubics = std::move(spline);
    c.key_s = knots;
    c.key_q.resize(static_cast<int>(knots.size()), n);
    for (size_t k = 0; k < knots.size(); ++k) {
      const internal::PpCubic& cu = c.cubics[std::min(k, c.cubics.size() - 1)];
      internal::EvalCubic(cu, knots[k], q1.data(), d.data(), dd.data());
      c.key_q.row(static_cast<int>(k)) = q1.transpose();
    }
    if (progress) {
      char line[200];
      std::snprintf(line, sizeof(line),
                    "TP: jerk limit: C2 spline through the %zu key nodes and midpoints, tool "
                    "within %.3g mm of the PP path\n",
                    knots.size(), dev);
      *progress << line;
    }
  }
  const double L = c.key_s.back();
  const double ramp = options.ramp_length_mm > 0 ? options.ramp_length_mm : 0.1 * L;
  c.ramps = internal::SplitRamps(c.key_s, ramp);
  const int phases = static_cast<int>(c.key_s.size()) - 1;
  const double ramp_a = c.key_s[c.ramps.start];
  const double ramp_d = L - c.key_s[phases - c.ramps.end];
  c.law = internal::MakeTimeLawGuess(c.cubics, options.limits, L, ramp_a, ramp_d);
  if (options.cruise_speed_mm_s > 0) c.law.v = options.cruise_speed_mm_s;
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
  r.total_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

namespace {
TrajectoryPlanningResult PlanFormulation(const PathPlanningResult& pp, internal::TpContext* cp) {
  internal::TpContext& c = *cp;
  const TrajectoryPlanningOptions& options = c.options;
  TrajectoryPlanningResult r;
  if (options.formulation == TpFormulation::kConvex) {
    r = internal::PlanConvex(c);
  } else if (options.formulation == TpFormulation::kReduced) {
    r = internal::SolveWithLimitCheck(c, internal::PlanReduced);
  } else {
    double warm_s = 0.0;
    Solution reduced;
    if (options.warm_start_full) {
      // The reduced problem is two orders cheaper and has the same optimum up to the ramp
      // time-law family: its key-node times and speeds make the full problem's guess.
      internal::TpContext cr = c;
      cr.options.formulation = TpFormulation::kReduced;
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
    internal::AddIpoptDefaults(&c.options, {{"acceptable_obj_change_tol", "1e-5"},
                                            {"acceptable_iter", "5"},
                                            {"acceptable_tol", "1e-4"},
                                            {"acceptable_constr_viol_tol", "1e-6"},
                                            {"mumps_mem_percent", "100"}});
    r = internal::SolveWithLimitCheck(c, internal::PlanFull);
    r.warm_start_time_s = warm_s;
  }
  return r;
}
}  // namespace

}  // namespace sotp::recipes
