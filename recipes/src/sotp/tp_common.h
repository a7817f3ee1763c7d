#pragma once
// Internal helpers shared by the full and reduced trajectory-planning formulations: the PP
// joint path as per-interval cubics, a feasible-ish time-law guess, and the ramp split.

#include <Eigen/Core>

#include <functional>
#include <vector>

#include "sotp/recipes/path_planning.h"
#include "sotp/recipes/trajectory_planning.h"

namespace sotp::recipes::internal {

/// PP interpolant on one key-node interval: q(s) = c0 + c1 r + c2 r^2 + c3 r^3, r = s - s0.
struct PpCubic {
  double s0 = 0, s1 = 0;
  Eigen::MatrixXd c;  // n x 4
};
std::vector<PpCubic> PpCubics(const PhaseSolution& pp);

/// A C2 joint path for a jerk limit (issue 13): the clamped cubic spline through the PP path's
/// values at `pieces[k]` equal parts of every key-node interval k (empty: 2 each, the key nodes
/// and the midpoints), with the PP slopes at both ends. The PP's Hermite cubics are only C1
/// (q~'' jumps at key nodes, and so would q'' = q~'' sd^2 + q~' sdd whenever sd != 0). Returns
/// the pieces; `knots` receives their arc lengths (sum of pieces + 1).
std::vector<PpCubic> C2JointPath(const std::vector<PpCubic>& pp, std::vector<double>* knots,
                                 const std::vector<int>& pieces = {});

/// A C2 joint path held to the PP's path-error tolerances (FitC2JointPath).
struct C2PathFit {
  std::vector<PpCubic> pieces;
  std::vector<double> knots;
  std::vector<int> per_interval;  ///< spline pieces per key-node interval
  double first_ratio = 0;         ///< largest error / tolerance of the first spline (2 pieces each)
  double ratio = 0;               ///< the same of the returned spline
  int rounds = 0;                 ///< refinements made
};
/// C2JointPath with 2 pieces per key-node interval, then, while `ratio` (per key-node interval:
/// the spline's path error over its tolerance) exceeds 1 somewhere, those intervals' pieces
/// doubled, at most `max_rounds` times. The caller decides what a ratio above 1 at the end means.
C2PathFit FitC2JointPath(const std::vector<PpCubic>& pp,
                         const std::function<std::vector<double>(const C2PathFit&)>& ratio,
                         int max_rounds);

/// q, dq/ds, d2q/ds2 of a cubic at s, for any scalar type T (n entries each).
template <typename T>
void EvalCubic(const PpCubic& cu, const T& s, T* q, T* dq, T* ddq) {
  const T r = s - cu.s0;
  for (int i = 0; i < cu.c.rows(); ++i) {
    const double c0 = cu.c(i, 0), c1 = cu.c(i, 1), c2 = cu.c(i, 2), c3 = cu.c(i, 3);
    q[i] = ((r * c3 + c2) * r + c1) * r + c0;
    dq[i] = (r * (3.0 * c3) + 2.0 * c2) * r + c1;
    ddq[i] = r * (6.0 * c3) + 2.0 * c2;
  }
}

/// The joint motion of the arc-length law (s, sd, sdd) along cubic `cu`: q = q~(s),
/// qd = q~'(s) sd, qdd = q~''(s) sd^2 + q~'(s) sdd (each resized to n).
void JointMotion(const PpCubic& cu, double s, double sd, double sdd, Eigen::VectorXd* q,
                 Eigen::VectorXd* qd, Eigen::VectorXd* qdd);

/// Which phases are ramps (accelerate from / decelerate to rest) under a constant profile.
struct RampSplit {
  int start = 1;  ///< phases [0, start) accelerate
  int end = 1;    ///< the last `end` phases decelerate
  bool IsRamp(int j, int phases) const { return j < start || j >= phases - end; }
};
RampSplit SplitRamps(const std::vector<double>& key_s, double ramp_length_mm);

/// A trapezoidal arc-speed law: constant acceleration over the ramps, constant speed between.
struct TimeLawGuess {
  double length = 0, v = 0, ramp_a = 0, ramp_d = 0;  // mm, mm/s, mm, mm
  double Speed(double s) const;
  double Accel(double s) const;
  double Time(double s) const;
  double Duration() const { return Time(length); }
  double ArcLength(double t) const;  // inverse of Time
};
/// The jerk form's variable scaling: its states are (s, sd, sdd / A) and its control
/// sddd / J (A = `sdd` in mm/s^2, J = `sddd` in mm/s^3), so the NLP sees variables of like
/// magnitude (unscaled, the arc jerk of order 1e5-1e6 mm/s^3 next to s of order 1e2 mm took Ipopt
/// 460-980 iterations on the 98 mm line). Its dynamics are then [sd, A x2, (J / A) u].
struct ArcScale {
  double sdd = 1.0, sddd = 1.0;
};
/// A = v^2 / (2 ramp) and J = A^2 / v from the guess's speed v and shorter ramp length.
ArcScale JerkArcScale(const TimeLawGuess& law);

/// Speed from half the velocity and acceleration limits along the PP path.
TimeLawGuess MakeTimeLawGuess(const std::vector<PpCubic>& cubics, const JointLimits& limits,
                              double length, double ramp_start_mm, double ramp_end_mm);

}  // namespace sotp::recipes::internal
