#pragma once
/// @file execution.h
/// The execution check of a planned trajectory (issue 5, item 6; the simulated counterpart of the
/// paper's experiment, Figs. 7–8):
///
///  1. **Servo check.** The plan is resampled at the controller period the way a robot controller
///     interpolates received joint states (cubic Hermite on q, q̇; servo.h). Along the resampled
///     motion it measures the Cartesian deviation of the tool from the ideal path ℛ(s), and the
///     ratios of |q|, |q̇|, |q̈| and of the inverse-dynamics torque τ = ID(q, q̇, q̈) (the torque the
///     drives need to follow the interpolated motion, with the model's full dynamics including
///     armature and friction) to the joint limits.
///  2. **Tracking simulation** (optional). The model's dynamics M(q) q̈ + h(q, q̇) = τ are integrated
///     with RK4 at `simulation_rate_hz` from the plan's initial state, under a computed-torque or a
///     PD-plus-feedforward tracking loop on the interpolated reference, and the tracking errors are
///     reported. The simulated plant may have scaled link masses (`mass_scale`) so that the
///     computed-torque controller does not trivially cancel the plant.
///
/// Units: time s, joint positions rad, velocities rad/s, accelerations rad/s², torques N·m,
/// Cartesian distances and arc lengths mm (paths are in mm). See docs/execution.md.

#include <string>

#include <Eigen/Core>

#include "sotp/models/robot_model.h"
#include "sotp/recipes/path.h"
#include "sotp/recipes/servo.h"
#include "sotp/recipes/trajectory.h"

namespace sotp::recipes {

/// Options of CheckExecution. Defaults follow the paper's controller (4 ms period) and a stiff
/// but realistic tracking loop.
struct ExecutionOptions {
  /// Tracking controller of the simulation.
  enum class Controller {
    /// τ = ID_model(q, q̇, q̈_ff + Kd (q̇_ref − q̇) + Kp (q_ref − q)), Kp = ω², Kd = 2ζω.
    kComputedTorque,
    /// τ = τ_ff + Kp,i (q_ref − q) + Kd,i (q̇_ref − q̇) per joint, Kp,i = M_ii(q_0) ω²,
    /// Kd,i = M_ii(q_0) 2ζω (decentralized PD with the planned torque as feedforward).
    kPd,
  };
  /// How the commanded torque evolves inside one simulation step.
  enum class TorqueUpdate {
    /// Computed once per step from the sampled state and held (a digital controller). The
    /// feedforward acceleration is the mean reference acceleration over the step.
    kZeroOrderHold,
    /// Re-evaluated at every RK4 stage (an ideal continuous-time controller).
    kContinuous,
  };

  /// Controller period, s. Default 4 ms (the paper's controller). Smaller resolves the planned
  /// motion more finely; the servo check has one sample per period.
  double servo_period_s = 0.004;
  /// Run the tracking simulation. Default true; false skips it (the servo check takes ~ms, the
  /// simulation ~4 dynamics evaluations per step).
  bool simulate = true;
  /// Rate of the simulated torque loop and of the RK4 integration, Hz. Default 1000.
  double simulation_rate_hz = 1000.0;
  /// Tracking controller. Default computed torque.
  Controller controller = Controller::kComputedTorque;
  /// Torque update inside a step. Default zero-order hold (realistic; adds an error of order
  /// τ̇·Δt/(2 Kp M) from the held torque); kContinuous gives near-exact nominal tracking.
  TorqueUpdate torque_update = TorqueUpdate::kZeroOrderHold;
  /// Tracking-loop bandwidth ω, rad/s. Default 40. Higher rejects model error better but the
  /// discrete loop goes unstable near ω·Δt ≈ 1.
  double natural_frequency_rad_s = 40.0;
  /// Damping ratio ζ of the tracking loop. Default 1 (critically damped).
  double damping_ratio = 1.0;
  /// Factor on every link's mass and rotational inertia (about its COM; COM positions unchanged)
  /// in the simulated plant only; the controller keeps the nominal model. Default 1 (perfect
  /// model); e.g. 1.1 is +10 %. Armature and friction are not scaled.
  double mass_scale = 1.0;
  /// The arm's stated path accuracy, mm, used for the within-accuracy verdict. Default 0.02
  /// (the paper's ROCR6).
  double accuracy_mm = 0.02;

  /// Empty if valid, otherwise a message naming the bad field and value.
  std::string Validate() const;
};

/// "computed-torque" | "pd".
std::string ToString(ExecutionOptions::Controller controller);
/// Inverse of ToString. @throws sotp::InputError naming the value and the accepted ones.
ExecutionOptions::Controller ControllerFromString(const std::string& value);
/// "zero-order-hold" | "continuous".
std::string ToString(ExecutionOptions::TorqueUpdate update);
/// Inverse of ToString. @throws sotp::InputError naming the value and the accepted ones.
ExecutionOptions::TorqueUpdate TorqueUpdateFromString(const std::string& value);

/// What CheckExecution measured. Joint indices are 0-based; a ratio is 0 when the limit is +inf.
struct ExecutionReport {
  // --- Servo check: along the trajectory resampled at the controller period. -------------------
  int servo_samples = 0;                    ///< number of servo samples J
  double max_cartesian_deviation_mm = 0.0;  ///< max distance of fk(q) to ℛ, mm
  double rms_cartesian_deviation_mm = 0.0;  ///< root mean square of it over the samples, mm
  double s_at_max_deviation_mm = 0.0;       ///< arc length of the nearest path point there, mm
  double t_at_max_deviation_s = 0.0;        ///< time of the max deviation, s
  bool within_accuracy = true;              ///< max_cartesian_deviation_mm ≤ accuracy_mm

  /// max over joints i and samples k of |τ_ik| / τmax_i, τ = ID(q, q̇, q̈) at the servo samples.
  double max_torque_ratio = 0.0;
  int torque_ratio_joint = 0;        ///< joint of that maximum
  double torque_ratio_time_s = 0.0;  ///< time of that maximum, s
  double max_velocity_ratio = 0.0;   ///< max |q̇_ik| / q̇max_i (Hermite derivative)
  int velocity_ratio_joint = 0;
  double velocity_ratio_time_s = 0.0;
  /// max |q̈_ik| / q̈max_i. The Hermite q̈ is piecewise linear and jumps at the plan's samples, so
  /// this can exceed the plan's own acceleration bound slightly.
  /// Peak of the controller's cubic-Hermite q'' over the limit. The Hermite's second derivative
  /// jumps at every sample and overshoots where the planned q'' is discontinuous (key nodes,
  /// ramp ends), so this peak is reported but not used for `within_limits`.
  double max_acceleration_ratio = 0.0;
  /// The acceleration the drive actually has to deliver between two servo samples,
  /// |qd(t_k+1) - qd(t_k)| / period, over the limit: the mean of q'' over each period, bounded
  /// by the planned q'' wherever that respects the limit. Used for `within_limits`.
  double max_mean_acceleration_ratio = 0.0;
  int mean_acceleration_ratio_joint = 0;
  int acceleration_ratio_joint = 0;
  double acceleration_ratio_time_s = 0.0;
  /// Position ratio against the bound on the side of zero where q lies: q/upper for q > 0,
  /// q/lower for q < 0 (so |q|/qmax for symmetric limits; ≤ 1 exactly when inside). When the
  /// range [lower, upper] does not contain 0 it is |q − c|/r with centre c and half-width r (for a
  /// one-sided such range: 0 inside, > 1 outside).
  double max_position_ratio = 0.0;
  int position_ratio_joint = 0;
  double position_ratio_time_s = 0.0;
  /// Jerk over the servo periods: with ā_k = (q̇(t_k+1) − q̇(t_k)) / (t_k+1 − t_k) the mean
  /// acceleration of period k, the jerk between consecutive periods is (ā_k+1 − ā_k) divided by
  /// the distance of their midpoints (the period). If |q⃛| ≤ j_max everywhere, |ā_k+1 − ā_k| ≤
  /// j_max · period, so the ratio below is ≤ 1 for a motion that respects a jerk limit.
  double max_jerk = 0.0;  ///< max over joints and periods, rad/s³
  int jerk_joint = 0;
  double jerk_time_s = 0.0;     ///< start of the later period of that maximum, s
  double max_jerk_ratio = 0.0;  ///< max jerk / j_max (0 without a jerk limit)
  int jerk_ratio_joint = 0;
  /// The largest acceleration step |ā_k+1 − ā_k| between consecutive servo periods, rad/s²
  /// (a step of the command at t = 0 counts: ā_-1 = 0, the arm is at rest before the plan).
  double max_acceleration_step = 0.0;
  int acceleration_step_joint = 0;
  double acceleration_step_time_s = 0.0;
  /// Tool-point speed |J_p(q) q̇| at the servo samples (mm/s), its maximum, the time of the
  /// maximum and its ratio to JointLimits::tool_speed_mm_s (0 without that limit).
  Eigen::VectorXd servo_tool_speed_mm_s;
  double max_tool_speed_mm_s = 0.0;
  double tool_speed_time_s = 0.0;
  double max_tool_speed_ratio = 0.0;
  /// Tool-point acceleration as the mean over each servo period, |v(t_k+1) − v(t_k)| / period
  /// (mm/s², the Cartesian counterpart of max_mean_acceleration_ratio), its maximum, time and
  /// ratio to JointLimits::tool_acceleration_mm_s2.
  double max_tool_acceleration_mm_s2 = 0.0;
  double tool_acceleration_time_s = 0.0;
  double max_tool_acceleration_ratio = 0.0;
  /// The verdict: torque, velocity, mean-per-period acceleration and position ratios, and the
  /// jerk and tool ratios where those limits are set, all ≤ 1 + kLimitRatioSlack. The Hermite peak
  /// acceleration (max_acceleration_ratio) is set by the controller's interpolant rather than the
  /// plan and is reported only.
  bool within_limits = true;

  ServoTrajectory servo;  ///< the resampled trajectory (J samples; tau = planned, linear)
  Eigen::VectorXd servo_deviation_mm;  ///< J Cartesian deviations, mm
  Eigen::VectorXd servo_s_mm;          ///< J arc lengths of the nearest path points, mm
  Eigen::MatrixXd servo_tau;           ///< J × n inverse-dynamics torques, N·m

  // --- Tracking simulation (if options.simulate). ------------------------------------------------
  bool simulated = false;          ///< the simulation ran (to the end or until it failed)
  bool simulation_ok = true;       ///< false: diverged or non-finite state (see message)
  std::string simulation_message;  ///< "ok" or why it stopped, with the time
  double sim_max_cartesian_deviation_mm = 0.0;  ///< max distance of the simulated tool to ℛ, mm
  /// max distance of the simulated tool to the reference tool position at the same time, mm.
  double sim_max_tracking_error_mm = 0.0;
  double sim_max_joint_error_rad = 0.0;  ///< max |q_sim − q_ref| over joints and time, rad
  /// max |τ_cmd,i| / τmax_i of the commanded torque incl. feedback; torques are NOT saturated in
  /// the simulation, so a ratio > 1 means the real drives would have clipped.
  double sim_max_torque_ratio = 0.0;
  int sim_torque_ratio_joint = 0;
  Eigen::VectorXd sim_t;                  ///< S simulation times (one per step, both ends), s
  Eigen::MatrixXd sim_q;                  ///< S × n simulated joint positions, rad
  Eigen::MatrixXd sim_tau;                ///< S × n commanded torques at each step's start, N·m
  Eigen::VectorXd sim_deviation_mm;       ///< S distances of the simulated tool to ℛ, mm
  Eigen::VectorXd sim_tracking_error_mm;  ///< S distances to the reference tool position, mm

  /// One line: servo deviation, ratios and (if run) the simulated tracking error.
  std::string OneLine() const;
};

/// Runs the execution check of `plan` on `model` along `path`.
/// @param model    the robot (n joints); the plan's q, q̇, τ have n columns.
/// @param path     the ideal Cartesian path ℛ(s), mm; the tool position fk(q) is compared to it.
/// @param plan     K ≥ 2 samples, t non-decreasing with positive duration; `s` has K entries or
///                 none (it is not used), `tau` K × n or empty (then the PD feedforward is the
///                 inverse dynamics of the reference).
/// @param limits   each vector has n entries or none (none = no limit); entries > 0, +inf allowed;
///                 position_lower ≤ position_upper.
/// @param options  see ExecutionOptions.
/// @throws sotp::InputError naming the field for mismatched sizes, an empty or decreasing time
///         vector, non-finite samples, bad limits, or invalid options. A failed simulation is not
///         an exception: it is reported in `simulation_ok` / `simulation_message`.
ExecutionReport CheckExecution(const models::RobotModel& model, const Path& path,
                               const PlannedTrajectory& plan, const JointLimits& limits,
                               const ExecutionOptions& options = {});

}  // namespace sotp::recipes
