// Stage 2 of the SOTP scheme: the solve step the reduced and full formulations share (SolveTp),
// its warm start by multipliers, and the dense limit check with re-solves (SolveWithLimitCheck).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <unordered_map>

#include "sotp/core/sparse/derivative_check.h"
#include "sotp/core/sparse/rank.h"
#include "sotp/solvers/registry.h"
#include "sotp/transcription/transcription.h"
#include "tp_internal.h"

namespace sotp::recipes::internal {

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
  nlp.SetSparsity(c.options.sparsity, c.options.sparsity);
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
  // A failed solve's iterate may be arbitrarily slow: when sampling it would exceed the budget,
  // the result keeps the solver's status and says so instead of becoming a sample-budget error.
  auto sample = [&] {
    if (c.check_out) {
      CheckSamples(c, duration, c.options.check_period_s, "tp.check_period_s");
      PlannedTrajectory dense;
      std::vector<double> kt, kv;
      double cruise = 0.0;
      extract(sol, c.options.check_period_s, &dense, &kt, &kv, &cruise);
      *c.check_out = CheckLimitsDense(c, dense, kt);
    }
    CheckSamples(c, duration, c.options.sample_period_s,
                 "sample_period_s (sotp plan: execution.servo_period_s)");
    extract(sol, c.options.sample_period_s, &r.trajectory, &r.key_times, &r.key_speeds,
            &r.cruise_speed_mm_s);
  };
  PlannedTrajectory tr;  // at the collocation points: node, midpoint, node, ...
  std::vector<double> key_times, key_speeds;
  extract(sol, 0.0, &tr, &key_times, &key_speeds, &r.cruise_speed_mm_s);
  if (r.solved) {
    sample();
  } else {
    try {
      sample();
    } catch (const SampleBudgetExceeded& e) {
      r.message += "; its iterate was not sampled: " + std::string(e.what());
      r.trajectory = tr;
      r.key_times = key_times;
      r.key_speeds = key_speeds;
    }
  }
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

bool HasBackendOption(const TrajectoryPlanningOptions& options, const std::string& key) {
  const auto& bo = options.solver_options.backend_options;
  return std::any_of(bo.begin(), bo.end(), [&](const auto& kv) { return kv.first == key; });
}

void AddIpoptDefaults(TrajectoryPlanningOptions* options,
                      std::initializer_list<std::pair<const char*, const char*>> defaults) {
  if (options->solver != "ipopt") return;
  auto& bo = options->solver_options.backend_options;
  for (const auto& [key, value] : defaults) {
    // Later entries (the user's) win anyway.
    if (!HasBackendOption(*options, key)) bo.insert(bo.begin(), {key, value});
  }
}

std::string LimitRowName(int row, int n) {
  static const char* kinds[] = {"tau", "qd", "qdd"};
  if (row >= 3 * n) return row == 3 * n ? "tool_speed" : "tool_acceleration";
  return kinds[row / n] + std::to_string(row % n + 1);
}

TrajectoryPlanningResult SolveWithLimitCheck(TpContext c,
                                             TrajectoryPlanningResult (*plan)(const TpContext&)) {
  const int phases = static_cast<int>(c.key_s.size()) - 1;
  constexpr double kSlack = kLimitRatioSlack;  // the ratio a check passes with
  constexpr double kMargin = 1e-5;             // extra tightening, so one round usually suffices
  const int N = c.options.intervals_per_phase;
  const int R = static_cast<int>(c.Limits().size());  // limit rows: [tau, qd, qdd (, qddd)]
  c.limit_scale.assign(phases, Eigen::MatrixXd::Ones(2 * N + 1, R));
  // The full form's controls (tau, qdd) can carry a limit on the whole interval
  // (TpContext::whole_interval): start with it wherever the reduced plan it was warm-started
  // from comes within kPredictFraction of a limit, and add it where the check finds an excess
  // (with limit_rounds 0, the check only reports: the plain formulation is solved).
  const bool whole = c.options.formulation == TpFormulation::kFull;
  const bool reduced = c.options.formulation == TpFormulation::kReduced;
  constexpr double kPredictFraction = 0.97;
  c.whole_interval.assign(phases, Eigen::MatrixXi::Zero(N, R));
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
  // Per interval and row: exceeded after an earlier solve already (the reduced form then adds
  // the rows between the points).
  std::vector<Eigen::MatrixXi> exceeded(phases, Eigen::MatrixXi::Zero(N, R));
  // An excess above this after a scaling is one the scaling does not cure (the reduced form's
  // rows between the points are for it); below, a bulge of the solver's tolerance (the one-joint
  // cruise at its velocity limit, 1e-5) is left to the scaling.
  constexpr double kPersistent = 1e-3;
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
    int tightened = 0, between_rows = 0;
    // The largest excess per row among the intervals whose point bounds get scaled.
    Eigen::VectorXd scaled_excess = Eigen::VectorXd::Zero(R);
    std::vector<Eigen::MatrixXi> done(phases, Eigen::MatrixXi::Zero(N, R));
    for (int j = 0; j < phases; ++j) {
      for (int k = 0; k < N; ++k) {
        for (int row = 0; row < R; ++row) {
          const double ratio = check.ratio[j](k, row);
          if (!(ratio > 1 + kSlack)) continue;
          done[j](k, row) = 1;
          // A control limit of the full form not yet on the whole interval gets it (exact, no
          // margin to guess), a reduced-form limit that a scaling of its point bounds did not
          // cure (kPersistent) its rows between the points (kReducedBetweenFractions: the circle at
          // a fixed 100 mm/s shrank its excess by a third per scaling, 1.029 ... 1.0032 after 5,
          // while flagging at the first excess doubled the default circle's TP time); otherwise (a
          // state limit of the full form, a first excess) the point bounds are scaled down.
          const bool between = whole ? c.FullControlRow(row)
                                     : reduced && c.options.limit_points_between <= 0 &&
                                           exceeded[j](k, row) > 0 && ratio > 1 + kPersistent;
          exceeded[j](k, row) = 1;
          if (between && !c.whole_interval[j](k, row)) {
            c.whole_interval[j](k, row) = 1;
            if (reduced) ++between_rows;
            // (The reduced form keeps the point scaling it has: starting the interval's points
            // and new rows from the limit again let the excess come back, the circle with a jerk
            // limit ended at 1.0011 after 6 solves.)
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
        for (int row = 0; row < R; ++row) {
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
                    c.RowName(check.max_row).c_str(), check.max_ratio, check.max_phase,
                    check.max_interval, tightened);
      *c.progress << line;
      if (between_rows > 0) {
        *c.progress << "TP limit check (reduced): " << between_rows
                    << " of them persist and get rows between the points\n";
      }
      *c.progress << std::flush;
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
  r.max_limit_label = phases > 0 ? c.RowName(check.max_row) + " in phase " +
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

}  // namespace sotp::recipes::internal
