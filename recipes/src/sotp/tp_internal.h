#pragma once
// Internal: what the two TP formulations share: their inputs, and the solve-and-report step.

#include <chrono>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <iosfwd>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sotp/core/ocp.h"
#include "sotp/recipes/trajectory_planning.h"
#include "sotp/transcription/solution.h"
#include "sotp/transcription/transcription.h"
#include "tp_common.h"

namespace sotp::recipes::internal {

/// The plan's limit ratios between the collocation points: the trajectory sampled every
/// `period` with the method's interpolants, |tau|/tau_max and |qd|/qd_max at the samples and the
/// mean acceleration over each step, |Δqd|/Δt/qdd_max (which bounds the mean over any coarser
/// servo period), per phase, mesh interval and row of TpContext::Limits() ([tau, qd, qdd], and
/// the jerk by ForEachJerkRatio with a jerk limit).
struct LimitCheck {
  double period = 0.0;
  std::vector<Eigen::MatrixXd> ratio;  ///< per phase: intervals x 3n
  double max_ratio = 0.0;
  int max_phase = 0, max_interval = 0, max_row = 0;
};
/// The multipliers of a TP solve, with the labels of its constraint rows (a re-solve may have
/// more rows: the limit check's whole-interval limits).
struct TpMultipliers {
  NlpMultipliers nlp;
  std::vector<std::string> row_labels;
};
/// The multipliers `sr` returned for `nlp`, with its row labels (empty when it returned none).
TpMultipliers CaptureMultipliers(const Nlp& nlp, const SolveResult& sr);
/// Starts `nlp` (the same variables) from `guess`: where its rows are not the guess's own,
/// rows are matched by label and new rows start at 0 (a re-solve after the limit check added
/// or re-selected rows). No-op for an empty guess or other variables.
void SetInitialMultipliers(const TpMultipliers& guess, Nlp* nlp);
struct TpContext {
  std::shared_ptr<const models::RobotModel> model;
  std::shared_ptr<const Path> path;
  std::optional<OrientationProfile> orientation;
  std::vector<double> key_s;  // K
  Eigen::MatrixXd key_q;      // K x n
  std::vector<PpCubic> cubics;
  TrajectoryPlanningOptions options;
  bool constant_speed = true;
  /// tp.limits.jerk is set: the convex form keeps a continuous and bounds the joint jerk (the
  /// cubics are then a C2 spline, see C2JointPath).
  bool jerk = false;
  RampSplit ramps;
  /// Reduced and full forms: an upper bound on the arc speed sd per phase (kInf: none), from
  /// tp.cruise_speed_mm_s and tp.limits.tool_speed_mm_s (ArcSpeedCaps). Empty: none.
  std::vector<double> sd_upper;
  TimeLawGuess law;
  /// Guess of the time and arc speed at every key node (K each). From `law` by default; the
  /// full formulation may take them from a reduced solve instead (warm start).
  std::vector<double> guess_key_t, guess_key_v;
  double energy_weight = 0.0;  // weight of ∫|tau|^2 in the objective (0: none)
  bool minimize_time = true;
  std::ostream* progress = nullptr;
  /// Factors on the limits at each collocation point, per phase (points x rows of Limits()):
  /// 1 unless the a-posteriori limit check has tightened them. Empty: all 1.
  std::vector<Eigen::MatrixXd> limit_scale;
  /// Limits imposed on more of a mesh interval than its collocation points, per phase
  /// (intervals x rows of Limits(); nonzero: imposed). The full form's controls (tau, qdd): on
  /// the whole interval, exactly: their interpolant is the quadratic through the interval's
  /// three points, and it stays within +-bound on the interval when, besides the three values,
  /// the inner Bernstein coefficients of its two halves do (two linear rows per interval and
  /// limit). The reduced form, every row: at the interval's fractions
  /// kReducedBetweenFractions too, on the method's interpolants (ReducedFunctions::between).
  /// Empty: none.
  std::vector<Eigen::MatrixXi> whole_interval;
  /// Solution to start from (the same phases and meshes), or null for the built-in guess.
  const Solution* warm = nullptr;
  /// A reduced-form solution of the same phases and meshes (states [s, sd], control [sdd]), or
  /// null: the full form then takes its whole guess from it, (q, qd, qdd, tau) = the PP cubic's
  /// values along its (s, sd, sdd) at every collocation point, instead of a cubic time law
  /// through guess_key_t / guess_key_v.
  const Solution* reduced_guess = nullptr;
  /// Multiplier guess for the NLP (the same variables, e.g. a re-solve after the limit check
  /// tightened some bounds; rows matched by label where the row count differs), or null to
  /// start without one.
  const TpMultipliers* warm_multipliers = nullptr;
  /// If set, receives the solution of the NLP.
  Solution* solution_out = nullptr;
  /// If set, receives the multipliers the solver returned (emptied when it returned none).
  TpMultipliers* multipliers_out = nullptr;
  /// If set, receives the dense limit check of the solution (see LimitCheck).
  LimitCheck* check_out = nullptr;
  /// When PlanTrajectory started (options.time_budget_s counts from here).
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  /// `o` with max_wall_time_s cut to what is left of options.time_budget_s.
  SolverOptions Budgeted(const SolverOptions& o) const;
  /// The limit rows of the reduced and full forms, unscaled: [tau, qd, qdd] (3n), then the jerk
  /// qddd (n more) when `jerk` is set and the form is not convex (JerkRows()), then the full
  /// form's tool speed (one row, mm/s; ToolRow()), then the tool acceleration (one row, mm/s^2;
  /// ToolAccelerationRow()).
  Eigen::VectorXd Limits() const;
  /// The reduced and full forms carry the jerk rows [3n, 4n) of Limits().
  bool JerkRows() const { return jerk && options.formulation != TpFormulation::kConvex; }
  /// The full form's tool-speed row of Limits() (tp.limits.tool_speed_mm_s as the path
  /// constraint |J_p(q) qd| <= limit: its joint velocities are states of their own, so a bound
  /// on sd alone does not hold the tool; the reduced form bounds sd, ArcSpeedCaps), or -1.
  int ToolRow() const;
  /// The reduced form's tool-acceleration row of Limits() (tp.limits.tool_acceleration_mm_s2,
  /// mm/s^2: |p'(s) sdd + p''(s) sd^2| along its PP path, p(s) = fKine(q~(s)), by
  /// models::tool_acceleration), or -1 (none; the convex form has rows of its own, the full
  /// form refuses the key).
  int ToolAccelerationRow() const;
  /// Rows whose point functions output the square of the limited quantity (the tool rows: a
  /// norm is not differentiable at 0).
  bool SquaredRow(int row) const {
    return row >= 0 && (row == ToolRow() || row == ToolAccelerationRow());
  }
  /// Bounds on row `row`'s point-function output for the limit `b`: [-b, b], or [-inf, b^2] for
  /// a SquaredRow.
  std::pair<double, double> RowBounds(int row, double b) const {
    if (SquaredRow(row)) return {-std::numeric_limits<double>::infinity(), b * b};
    return {-b, b};
  }
  /// "tau3", "qd1", "qdd6", "qddd2", "tool_speed": the name of row `row` of Limits().
  std::string RowName(int row) const;
  /// Row `row` of Limits() bounds a control of the full form (tau, and qdd without a jerk
  /// limit or qddd with one), which can carry a whole-interval limit (whole_interval).
  bool FullControlRow(int row) const {
    const int block = row / model->dof();
    return block == 0 || block == (JerkRows() ? 3 : 2);
  }
  /// Phase j runs at constant speed (tp.speed_profile constant, not a ramp).
  bool CruisePhase(int j) const {
    return constant_speed && !ramps.IsRamp(j, static_cast<int>(key_s.size()) - 1);
  }
  /// Phase j is the first constant-speed phase. The reduced and full forms hold the arc
  /// acceleration at 0 on the cruise by a zero control (sdd, or with a jerk limit sddd), and
  /// impose sdd = 0 (jerk) and a fixed process speed only here, at its first point: the defects
  /// and links carry them on exactly. Fixing them at every cruise point left their defect rows
  /// with fixed variables only, more equality rows than free variables (the reduced jerk form
  /// on the 98 mm line: 402 against 331), which Ipopt meets by relaxing every fixed variable's
  /// bounds.
  bool FirstCruisePhase(int j) const { return CruisePhase(j) && (j == 0 || !CruisePhase(j - 1)); }
  /// limit_scale at point `pt` of phase j (1 when empty).
  double LimitScale(int j, int pt, int row) const {
    return limit_scale.empty() ? 1.0 : limit_scale[j](pt, row);
  }
};

/// The fractions of a reduced-form interval at which a limit flagged in
/// TpContext::whole_interval is imposed besides the points (0, 1/2, 1).
inline constexpr double kReducedBetweenFractions[] = {0.125, 0.25, 0.375, 0.625, 0.75, 0.875};

/// Calls f(phase, point, row, bound) for every limit (row of [tau, qd, qdd]) at a collocation
/// point that the limit check has tightened below its value; `bound` is the tightened value.
template <typename F>
void ForEachTightenedLimit(const TpContext& c, const CollocationProblem& cp, F f) {
  if (c.limit_scale.empty()) return;
  const Eigen::VectorXd limits = c.Limits();
  for (int j = 0; j < static_cast<int>(c.limit_scale.size()); ++j) {
    for (int pt = 0; pt < cp.num_points(j); ++pt) {
      for (int r = 0; r < limits.size(); ++r) {
        const double b = limits[r] * c.LimitScale(j, pt, r);
        if (b < limits[r]) f(j, pt, r, b);
      }
    }
  }
}

/// "tau3", "qd1", "qdd6": the name of limit row `row` of [tau, qd, qdd] for n joints.
std::string LimitRowName(int row, int n);

/// The limit ratios of a sampled plan, the definitions every TP check uses: calls
/// f(row, ratio, k, step) with |tau|/tau_max and |qd|/qd_max of sample k (step false) and the
/// mean |qdd| over the step from sample k - 1 to k, |Δqd|/Δt/qdd_max (step true; steps shorter
/// than 1e-12 s, at phase boundaries, are skipped); rows [tau, qd, qdd], unlimited rows skipped.
template <typename F>
void ForEachLimitRatio(const PlannedTrajectory& d, const Eigen::VectorXd& limits, F f) {
  const int n = static_cast<int>(d.q.cols());
  auto ratio = [&](int row, double value) { return std::abs(value) / limits[row]; };
  for (int k = 0; k < d.samples(); ++k) {
    for (int i = 0; i < n; ++i) {
      if (std::isfinite(limits[i])) f(i, ratio(i, d.tau(k, i)), k, false);
      if (std::isfinite(limits[n + i])) f(n + i, ratio(n + i, d.qd(k, i)), k, false);
    }
    const double dt = k > 0 ? d.t[k] - d.t[k - 1] : 0.0;
    if (!(dt > 1e-12)) continue;
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(limits[2 * n + i])) continue;
      f(2 * n + i, ratio(2 * n + i, (d.qd(k, i) - d.qd(k - 1, i)) / dt), k, true);
    }
  }
}

/// The jerk ratios of a sampled plan, the execution check's definition (MeasureJerk): the change
/// of the mean acceleration |Δqd|/Δt between consecutive steps over the distance of their
/// midpoints, over jerk[i]; calls f(joint, ratio, k) for the step pair ending at sample k.
/// Steps shorter than 1e-5 s (phase boundaries) are skipped; unlimited joints too.
template <typename F>
void ForEachJerkRatio(const PlannedTrajectory& d, const Eigen::VectorXd& jerk, F f) {
  const int n = static_cast<int>(d.q.cols());
  Eigen::VectorXd prev_mean;
  double prev_mid = 0;
  for (int k = 1; k < d.samples(); ++k) {
    const double dt = d.t[k] - d.t[k - 1];
    if (!(dt > 1e-5)) continue;
    const Eigen::VectorXd mean = (d.qd.row(k) - d.qd.row(k - 1)).transpose() / dt;
    const double mid = 0.5 * (d.t[k] + d.t[k - 1]);
    if (prev_mean.size() > 0) {
      for (int i = 0; i < n; ++i) {
        if (std::isfinite(jerk[i])) {
          f(i, std::abs(mean[i] - prev_mean[i]) / (mid - prev_mid) / jerk[i], k);
        }
      }
    }
    prev_mean = mean;
    prev_mid = mid;
  }
}

LimitCheck CheckLimitsDense(const TpContext& c, const PlannedTrajectory& dense,
                            const std::vector<double>& key_times);

/// Turns a solution into trajectory samples, key-node times and the cruise speed. With
/// period <= 0 the samples are the collocation points (node, midpoint, node, ...); otherwise
/// each phase is sampled every `period` seconds with the method's own interpolants.
using TpExtractor = std::function<void(const Solution&, double period, PlannedTrajectory*,
                                       std::vector<double>* key_times,
                                       std::vector<double>* key_speeds, double* cruise_speed)>;

/// A sampled trajectory would exceed options.max_samples (PlanTrajectory reports it as an
/// unsolved TP with status sample-budget).
struct SampleBudgetExceeded : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// Throws SampleBudgetExceeded, naming `key` and the estimate, when duration_s / period_s
/// exceeds c.options.max_samples (period_s <= 0: the collocation points, never).
void CheckSamples(const TpContext& c, double duration_s, double period_s, const char* key);

/// Sample times of one phase: its collocation points, or every `period` s; the phase start is
/// skipped for all but the first phase (it equals the previous phase's end).
std::vector<double> PhaseSampleTimes(const PhaseSolution& ps, double period, bool first);
/// The same for a time span [t0, tf] and period > 0: the global grid k * period inside it, then
/// tf, and t0 first if `first`.
std::vector<double> GridSampleTimes(double t0, double tf, double period, bool first);

/// Transcribes (Hermite–Simpson, intervals_per_phase per phase), solves and reports.
TrajectoryPlanningResult SolveTp(const TpContext& c, const Problem& problem,
                                 const TpExtractor& extract,
                                 const Transcription::Extension& extend = nullptr);

/// One trajectory sample: arc length, joint positions, velocities and torques.
struct TrajectorySample {
  double s = 0.0;
  Eigen::VectorXd q, qd, tau;
};

/// The extraction the reduced and full forms share: key-node times and path speeds (state
/// `speed_state` of each phase), the cruise speed (the first constant-speed phase's), and
/// `traj` from `sample(j, ps, t)` at PhaseSampleTimes of every phase j.
void SamplePhases(const TpContext& c, const Solution& sol, double period, int speed_state,
                  const std::function<TrajectorySample(int, const PhaseSolution&, double)>& sample,
                  PlannedTrajectory* traj, std::vector<double>* key_times,
                  std::vector<double>* key_speeds, double* cruise_speed);

/// Packs samples into a PlannedTrajectory (rows = samples).
void FillTrajectory(const std::vector<double>& t, const std::vector<double>& s,
                    const std::vector<Eigen::VectorXd>& q, const std::vector<Eigen::VectorXd>& qd,
                    const std::vector<Eigen::VectorXd>& tau, PlannedTrajectory* out);

/// The user set backend option `key` (solver.options.<key>).
bool HasBackendOption(const TrajectoryPlanningOptions& options, const std::string& key);
/// Adds Ipopt backend options the user has not set (no-op for other solvers).
void AddIpoptDefaults(TrajectoryPlanningOptions* options,
                      std::initializer_list<std::pair<const char*, const char*>> defaults);

/// Plans with `plan`, checks the limits densely (CheckLimitsDense) and, while a ratio exceeds
/// 1 + kLimitRatioSlack and rounds are left (options.limit_rounds), divides the bounds of every
/// exceeded mesh interval and row by its ratio and re-solves from the last solution. A failed
/// re-solve keeps the previous plan.
TrajectoryPlanningResult SolveWithLimitCheck(TpContext c,
                                             TrajectoryPlanningResult (*plan)(const TpContext&));

/// The whole-interval limits (TpContext::whole_interval) that a full solve near the reduced
/// solution `reduced` (same phases and meshes) is likely to reach: every interval and control
/// limit (tau, qdd) where the reduced plan's values at the three points, or the inner Bernstein
/// coefficients of their quadratic, reach `fraction` of the limit.
std::vector<Eigen::MatrixXi> PredictWholeIntervalLimits(const TpContext& c, const Solution& reduced,
                                                        double fraction);

/// The reduced and full forms' arc-speed caps per phase (TpContext::sd_upper): sd <= v_c with a
/// fixed tp.cruise_speed_mm_s (the ramps do not overshoot the process speed), and the tool speed
/// |p'(s)| sd <= tp.limits.tool_speed_mm_s, p = fKine(q~(s)), as sd <= v_max / max |p'| over the
/// phase (33 points of its cubic; |p'| = 1 up to the PP's path-error slope, 1e-4 on the circle).
std::vector<double> ArcSpeedCaps(const TpContext& c);

/// The caps TpContext::sd_upper on the whole of every Hermite–Simpson interval, not only at its
/// points (the state interpolant bulges between them: 1.8 % above a fixed 100 mm/s on the
/// circle's ramps): four rows per interval on MakeArcSpeedHull. `sd_index(j, pt, which)` is the
/// NLP index of s (which 0), sd (1) or sdd (2) at point pt of phase j. Phases whose sd is fixed
/// (a fixed cruise) or uncapped get none.
void AddArcSpeedHullRows(const TpContext& c, const CollocationProblem& cp, Nlp& nlp,
                         const std::function<int(int, int, int)>& sd_index, double sdd_scale = 1.0);

/// With a jerk limit: replaces c's PP cubics, key nodes and key q by a C2 spline through the PP
/// path (FitC2JointPath) whose own path errors (MeasurePathErrors on the PP's key-node
/// intervals) are within the PP's tolerances pp.tol_joint_rad and pp.tol_cartesian_mm (or the
/// PP's own largest errors, if its refinement did not converge). @throws InputError naming
/// tp.limits.jerk when refinement cannot get there.
JerkPathReport UseC2JointPath(const PathPlanningResult& pp, TpContext* c);

TrajectoryPlanningResult PlanFull(const TpContext& c);
TrajectoryPlanningResult PlanReduced(const TpContext& c);

}  // namespace sotp::recipes::internal
