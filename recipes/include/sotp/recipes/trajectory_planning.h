#pragma once
/// @file trajectory_planning.h
/// Stage 2 of the SOTP scheme (paper §3): the time law along the key nodes found by path
/// planning, under the robot's dynamics and limits.
///
/// Three formulations give the same answer:
///  - convex (the default of `sotp plan`): b = (ds/dt)^2 on a grid in s along the PP joint path,
///    with d2s/dt2 linear on each grid segment and b' = 2 d2s/dt2 exactly (after Verscheure et
///    al. 2009). Every torque, velocity and acceleration limit is linear in (b, d2s/dt2) for a
///    rigid arm, time and energy are convex, and the NLP has two variables per grid node (one
///    for the whole cruise); only the limit rows that can bind enter it, and the limits between
///    the rows are certified densely (see `grid_per_phase`, `limit_rounds`);
///  - full (the paper's eqs. 42-53): a multiphase Hermite–Simpson problem in time with one phase
///    per pair of adjacent key nodes, states (q, dq/dt), controls (tau, d2q/dt2) with the
///    dynamics in implicit (inverse-dynamics) form ID(q, qd, qdd) = tau as a path equality,
///    the key nodes as phase boundary conditions (eqs. 47-48), velocity continuity (eq. 50) and
///    the path constraint at the interior collocation points (eq. 45);
///  - reduced: the same phases, but states (s, ds/dt) and control d2s/dt2 along the PP joint
///    path q~(s), with tau = ID(q~(s), q~'(s) sd, q~''(s) sd^2 + q~'(s) sdd): 2 states per
///    node instead of 2n.
///
/// Rest-to-rest (eq. 49) and constant arc speed (eq. 53) contradict each other: a speed that is
/// constant from t0 to tf cannot start or end at rest. We keep both where they are physical:
/// with speed_profile = constant, the arc speed is constant on every phase except the ramp
/// phases covering `ramp_length_mm` of path at each end, where the tool accelerates from rest and
/// decelerates to rest along the path; speed_profile = free drops the constant-speed condition.
/// Within a phase the arc length follows a cubic Hermite law in the phase's normalized time
/// whose end tangents are phase parameters; the arc speed is continuous across key nodes, and
/// fixing the tangents to the phase length makes the law linear (the paper's eq. 53).

#include <Eigen/Core>

#include <iosfwd>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sotp/models/robot_model.h"
#include "sotp/recipes/orientation.h"
#include "sotp/recipes/path.h"
#include "sotp/recipes/path_planning.h"
#include "sotp/recipes/trajectory.h"
#include "sotp/solvers/solver.h"

namespace sotp::recipes {

enum class TpFormulation { kFull, kReduced, kConvex };
enum class TpObjective { kTimeEnergy, kTime, kEnergy };
enum class SpeedProfile { kConstant, kFree };
std::string ToString(TpFormulation f);
std::string ToString(TpObjective o);
std::string ToString(SpeedProfile p);
/// Parsers throw sotp::InputError naming the value and the accepted words.
TpFormulation ParseTpFormulation(const std::string& s);
TpObjective ParseTpObjective(const std::string& s);
SpeedProfile ParseSpeedProfile(const std::string& s);

struct TrajectoryPlanningOptions {
  TpFormulation formulation = TpFormulation::kFull;
  /// time-energy: T + w ∫|tau|^2 dt (eq. 42); time: T; energy: ∫|tau|^2 dt.
  TpObjective objective = TpObjective::kTimeEnergy;
  /// w in T + w ∫|tau|^2 dt, s/(N·m)^2/s. Paper: 1. Larger trades time for lower torques.
  double energy_weight = 1.0;
  SpeedProfile speed_profile = SpeedProfile::kConstant;
  /// Path length at each end over which the tool accelerates from / decelerates to rest, mm
  /// (constant profile; rounded out to whole phases, at least one each). <= 0: 10 % of the path.
  double ramp_length_mm = 0.0;
  /// Hermite–Simpson intervals per phase (paper: N = 3), >= 1. Full and reduced formulations.
  int intervals_per_phase = 3;
  /// Convex formulation: grid segments per key-node interval (>= 1), each with a constant
  /// d2s/dt2. More segments move the duration toward the continuous optimum along q~(s).
  int grid_per_phase = 4;
  /// Reduced formulation: the torque, velocity and acceleration limits are also imposed at this
  /// many equally spaced points inside each half-interval (between a node and the midpoint),
  /// through the method's interpolants, so they hold between the collocation points too.
  /// 0 = at the collocation points only (default). On the ROCR6 circle, 1 (the quarter points)
  /// brings the servo-period acceleration from 1.05 to 1.005 times its limit for ~4x the TP time.
  int limit_points_between = 0;
  /// A-posteriori limit check. The limits are constraints at the collocation points only, and
  /// the interpolated motion can exceed them slightly in between. After a solve the plan is
  /// sampled every `check_period_s` with the method's interpolants; wherever |tau|, |qd| or the
  /// mean |qdd| over a sample step exceeds its limit, the bounds at the collocation points of
  /// that mesh interval are divided by the exceedance (x (1 + 1e-5)) and the problem re-solved
  /// from the last solution, at most `limit_rounds` times (0: no re-solve; the check is still
  /// reported). Default 5. ROCR6 circle: acceleration 1.057 -> 0.999996 x its limit in 3
  /// re-solves (7-9 Ipopt iterations each), duration +0.01 %.
  int limit_rounds = 5;
  /// Sample step of that check, s (> 0). Default 1 ms: the mean acceleration over any coarser
  /// servo period is then bounded by the checked one.
  double check_period_s = 0.001;
  /// Fixed process speed, mm/s: the constant-speed phases run at exactly this arc speed
  /// (speed_profile constant; convex or reduced formulation), the ramps reach it from rest and
  /// return.
  /// <= 0 (default): the cruise speed is optimized. A speed some limit forbids on the cruise is
  /// an InputError naming the limit (joint) and s.
  double cruise_speed_mm_s = 0.0;
  /// Limits the trajectory must respect (n each; +inf for none). JointLimits::jerk and
  /// tool_acceleration_mm_s2 need the convex or the reduced formulation; tool_speed_mm_s (like
  /// cruise_speed_mm_s) works in every formulation (Validate refuses the others).
  /// With a jerk limit the TP follows a C2 spline through the PP path (key nodes, midpoints and
  /// more knots where needed to stay within the PP tolerances) instead of the PP cubics, and
  /// the result's phases and key times are those of its pieces.
  JointLimits limits;
  std::string solver = "ipopt";
  SolverOptions solver_options;
  /// Output sampling of the trajectory, s: every phase is sampled at this period with the
  /// collocation method's own interpolants (the controller then interpolates between samples
  /// at least this dense). <= 0: the collocation points only. Default 4 ms.
  double sample_period_s = 0.004;
  /// Full formulation only: solve the reduced problem first and take its key-node times and
  /// arc speeds as the full problem's initial guess. Default true.
  bool warm_start_full = true;
  /// Check the TP NLP's derivatives against central differences at the initial guess and
  /// print the worst entries to the progress stream (slow; for diagnosis).
  bool check_derivatives = false;
  /// Wall time of the whole PlanTrajectory call at most, s (> 0; +inf: none). Every NLP solve
  /// is limited to what is left of it (SolverOptions::max_wall_time_s), so a spent budget ends
  /// the TP as a failed solve (status max-time) with the plan so far.
  double time_budget_s = std::numeric_limits<double>::infinity();
  /// Jacobian and Hessian patterns of the TP NLP, as PathPlanningOptions::sparsity.
  SparsityMode sparsity = SparsityMode::kBlock;
  /// Samples of one sampled trajectory at most (the limit check every check_period_s, the
  /// output every sample_period_s), >= 1: duration / period above it ends the TP unsolved with
  /// status `sample-budget` and a message naming the period and the estimate, instead of
  /// sampling a trajectory that does not fit in memory (a 1e9 s plan at 4 ms). Default 1e6.
  double max_samples = 1e6;
  /// Empty if valid, otherwise a message naming the field.
  std::string Validate(int dof) const;
};

/// With tp.limits.jerk: the C2 joint path that replaces the PP cubics (C2JointPath), measured
/// with the PP's own path-error definitions on the PP's key-node intervals and refined until it
/// meets the PP's tolerances.
struct JerkPathReport {
  bool used = false;
  int pieces = 0;               ///< spline pieces (the TP's phases)
  int refinements = 0;          ///< rounds that added knots
  double cartesian_mm = 0;      ///< largest Cartesian error c_k of the spline, mm
  double joint_rad = 0;         ///< largest joint error e_k of the spline, rad
  double first_ratio = 0;       ///< max(e_k/δ1, c_k/δ2) of the first spline (2 pieces each)
  double ratio = 0;             ///< the same of the spline used (<= 1)
  double tol_cartesian_mm = 0;  ///< δ2 it was held to
  double tol_joint_rad = 0;     ///< δ1 it was held to
  double time_s = 0;            ///< building and measuring it (in total_time_s)
};

struct TrajectoryPlanningResult {
  bool solved = false;
  std::string status;   ///< solver status
  std::string message;  ///< solver message and, on failure, the worst constraint
  TpFormulation formulation = TpFormulation::kFull;
  double duration_s = 0;         ///< T
  double objective = 0;          ///< the chosen objective's value
  double energy = 0;             ///< ∫|tau|^2 dt, (N·m)^2 s
  double cruise_speed_mm_s = 0;  ///< arc speed on the constant-speed phases (0 if none)
  int phases = 0;
  int ramp_phases_start = 0, ramp_phases_end = 0;
  int variables = 0, constraints = 0;
  /// Nonzeros of the last NLP's Jacobian and Hessian (lower triangle) patterns, as handed to the
  /// solver.
  int jacobian_nonzeros = 0, hessian_nonzeros = 0;
  int iterations = 0;
  double solve_time_s = 0;  ///< NLP solve
  double eval_time_s = 0;   ///< of which in function and derivative evaluation
  double total_time_s = 0;  ///< including set-up and the guess
  double max_violation = 0;
  std::string max_violation_label;
  double derivative_error = 0;     ///< max relative error of the check (check_derivatives)
  std::vector<double> key_times;   ///< time at each key node, s
  std::vector<double> key_speeds;  ///< arc speed at each key node, mm/s
  double warm_start_time_s = 0;    ///< full formulation: the reduced pre-solve (in total_time_s)
  /// The limit check: NLP solves made (1 + re-solves; iterations and times above are summed
  /// over them), its sample step, the largest ratio to a limit on the final plan and where.
  int solves = 1;
  double check_period_s = 0;
  double max_limit_ratio = 0;
  std::string max_limit_label;   ///< e.g. "qdd3 in phase 0"
  double limit_scale_min = 1;    ///< smallest factor a bound was tightened to (1: none)
  PlannedTrajectory trajectory;  ///< samples every sample_period_s (see the options)
  JerkPathReport jerk_path;
};

/// Plans the time law along the PP result. @throws sotp::InputError for invalid options or
/// limits that make the guess impossible to build (e.g. a zero velocity limit).
TrajectoryPlanningResult PlanTrajectory(std::shared_ptr<const models::RobotModel> model,
                                        std::shared_ptr<const Path> path,
                                        const std::optional<OrientationProfile>& orientation,
                                        const PathPlanningResult& pp,
                                        const TrajectoryPlanningOptions& options,
                                        std::ostream* progress = nullptr);

}  // namespace sotp::recipes
