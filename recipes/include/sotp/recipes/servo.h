#pragma once
/// @file servo.h
/// The execution check's geometric half (issue 5, item 6): resample a planned trajectory at the
/// controller period the way a robot controller interpolates joint states (cubic Hermite on q with
/// the planned q̇ as end slopes), and measure the Cartesian deviation of the resampled motion from
/// the ideal path.
///
/// Matrices hold one sample per row and one joint per column (K × n).

#include <functional>

#include <Eigen/Core>

#include "sotp/recipes/path.h"

namespace sotp::recipes {

/// A trajectory sampled at the servo rate.
struct ServoTrajectory {
  Eigen::VectorXd t;    ///< K sample times, s; uniform step except possibly the last.
  Eigen::MatrixXd q;    ///< K × n joint positions, rad.
  Eigen::MatrixXd qd;   ///< K × n joint velocities, rad/s (Hermite first derivative).
  Eigen::MatrixXd qdd;  ///< K × n joint accelerations, rad/s² (Hermite second derivative; at a
                        ///< knot the value of the interval that starts there, at the end the last).
  Eigen::MatrixXd tau;  ///< K × n torques, N·m, linearly interpolated; empty if none was given.
};

/// Resamples (t_k, q_k, q̇_k) at times t_0 + j·period (j = 0, 1, ...) up to t_end, plus t_end itself
/// when it is not on the grid (so the last sample is the final state).
/// Between samples q is the cubic Hermite interpolant of (q_k, q̇_k, q_{k+1}, q̇_{k+1}); repeated
/// sample times (phase boundaries) are allowed and the zero-length interval is skipped.
/// @param t       K ≥ 2 sample times, s, non-decreasing, t_end > t_0.
/// @param q       K × n positions, rad.
/// @param qd      K × n velocities, rad/s.
/// @param period  controller period, s (> 0; default 4 ms).
/// @param tau     optional K × n torques, resampled piecewise linearly (nullptr: none).
/// @throws sotp::InputError for mismatched sizes, decreasing or non-finite times, period ≤ 0.
ServoTrajectory ResampleAtServoRate(const Eigen::VectorXd& t, const Eigen::MatrixXd& q,
                                    const Eigen::MatrixXd& qd, double period = 0.004,
                                    const Eigen::MatrixXd* tau = nullptr);

/// Tool position from joint positions: q (rad, n) -> position (mm).
using PositionKinematics = std::function<Eigen::Vector3d(const Eigen::VectorXd& q)>;

/// The nearest point of a path to a given point.
struct PathProjection {
  double s = 0.0;                                   ///< arc length of the nearest point, mm.
  double distance = 0.0;                            ///< distance to it, mm.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< the nearest path point ℛ(s), mm.
};

/// Nearest point of `path` to `p` by a safeguarded Newton search on s started at `s_seed`
/// (a local minimum of |ℛ(s) − p|; on a closed path s wraps around and the returned s is kept
/// within half a length of the seed, so it may lie slightly outside [0, L]).
/// @param max_step  largest Newton step in mm (≤ 0: a quarter of the path length).
PathProjection ProjectOntoPath(const Path& path, const Eigen::Vector3d& p, double s_seed,
                               double max_step = 0.0);

/// Nearest point of `path` to `p` over the whole path: a uniform scan (≈1 mm spacing, at least 256
/// points) followed by Newton from the best scan points.
PathProjection ProjectOntoPathGlobal(const Path& path, const Eigen::Vector3d& p);

/// Deviation of a joint motion from the ideal path, sample by sample.
struct PathDeviation {
  Eigen::VectorXd deviation;  ///< K distances from fk(q_k) to the path, mm.
  Eigen::VectorXd s;  ///< K arc lengths of the nearest points, mm (continuous for closed paths).
  double max = 0.0;   ///< max deviation, mm.
  double rms = 0.0;   ///< root-mean-square deviation, mm.
  double s_at_max = 0.0;          ///< s of the max deviation, mm.
  Eigen::Index index_at_max = 0;  ///< sample index of the max deviation.
};

/// Projects fk(q_k) onto `path` for every row q_k of `q`: the first sample by a global scan, each
/// next by Newton seeded from the previous sample's s (falling back to a global scan when the local
/// answer is farther than the previous deviation plus the tool's travel since the previous sample).
/// @param q   K × n joint positions (K ≥ 1), rad.
/// @param fk  tool position (mm) from q.
/// @throws sotp::InputError for an empty q; sotp::NumericalError if fk returns a non-finite value.
PathDeviation ComputePathDeviation(const Eigen::MatrixXd& q, const PositionKinematics& fk,
                                   const Path& path);

/// ComputePathDeviation on the positions of a resampled trajectory.
inline PathDeviation ComputePathDeviation(const ServoTrajectory& trajectory,
                                          const PositionKinematics& fk, const Path& path) {
  return ComputePathDeviation(trajectory.q, fk, path);
}

}  // namespace sotp::recipes
