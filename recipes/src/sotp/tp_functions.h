#pragma once
// Internal: the point functions of the two trajectory-planning formulations.
//
// Full formulation, point inputs z = [x, u, t] with states x = [q, qd, s, sd] and controls
// u = [tau, qdd, sdd] (FullPointLayout):
//   MakeStateRate:          [qd, qdd, sd, sdd]            (linear; exact zero Hessian)
//   MakeDynamicsResidual:   ID(q, qd, qdd) - tau          (implicit dynamics, = 0)
//   MakeToolSpeedSquared:   |J_p(q) qd|^2                 (tp.limits.tool_speed_mm_s)
// Reduced formulation, point inputs z = [s, sd, sdd, t] on one key-node interval (with a jerk
// limit z = [s, sd, sdd, sddd, t]: sdd is a state, the jerk sddd the control):
//   MakeReducedFunctions:   [tau, qd, qdd (, qddd) (, |a_tool|^2)] along q~(s) (bounded by
//                           the limits) and w |tau|^2

#include <functional>
#include <memory>

#include "sotp/core/nlp_function.h"
#include "sotp/models/robot_model.h"
#include "tp_common.h"

namespace sotp::recipes::internal {

/// Input indices of the full formulation's point functions.
struct FullPointLayout {
  int n = 0;
  int q = 0, qd = 0, s = 0, sd = 0;  // states
  int tau = 0, qdd = 0, sdd = 0;     // controls
  int nx = 0, nu = 0;                // 2n + 2 states, 2n + 1 controls
  int num_inputs = 0;                // nx + nu + 1 (t)
  static FullPointLayout Make(int n);
};

std::shared_ptr<NlpFunction> MakeStateRate(const FullPointLayout& layout);
std::shared_ptr<NlpFunction> MakeDynamicsResidual(std::shared_ptr<const models::RobotModel> model,
                                                  const FullPointLayout& layout);
/// The tool-point speed squared |J_p(q) qd|^2 in (mm/s)^2 on the full point inputs (the
/// execution check's tool speed, ToolVelocitiesMmS): the full form's tp.limits.tool_speed_mm_s.
std::shared_ptr<NlpFunction> MakeToolSpeedSquared(std::shared_ptr<const models::RobotModel> model,
                                                  const FullPointLayout& layout);
/// Point function w * sum_{i < count} u_i^2 (a Lagrange integrand), any phase shape.
std::shared_ptr<NlpFunction> MakeControlEnergy(int nx, int nu, int np, int count, double weight);
/// Event function tf (a Mayer term for minimum time).
std::shared_ptr<NlpFunction> MakeFinalTime(int nx, int np);

/// The arc speed's Hermite–Simpson interpolant on one interval of normalized width h, from
/// z = [s, sd, sdd] at node k, the midpoint and node k+1, then t0, tf (11 inputs): the inner
/// Bernstein coefficients of its two halves (4 outputs). With them and the points' own sd
/// within a bound, sd stays within it on the whole interval.
/// `sdd_scale` multiplies the sdd inputs (the jerk form's scaled state, see ArcScale in
/// tp_common.h).
std::shared_ptr<NlpFunction> MakeArcSpeedHull(double h, double sdd_scale = 1.0);

struct ReducedFunctions {
  /// [tau, qd, qdd] (3n; with jerk + qddd, 4n; with the tool acceleration + |a_tool|^2)
  std::shared_ptr<NlpFunction> joint_terms;
  std::shared_ptr<NlpFunction> energy;  ///< w |tau|^2, null if energy_weight == 0
  /// joint_terms at fraction `a` of a Hermite–Simpson interval of normalized width `h`, from
  /// the interval's NLP variables z = [x_k, u_k, x_m, u_m, x_k+1, u_k+1, t0, tf] (x = [s, sd],
  /// u = [sdd]; with jerk x = [s, sd, sdd], u = [sddd]) through the method's own
  /// interpolants: lets the limits hold between the collocation points too.
  std::function<std::shared_ptr<NlpFunction>(double a, double h)> between;
  /// With jerk: qddd (n) at the start [0] and end [1] of a Hermite–Simpson interval as its
  /// sampled motion has it (the slope of the arc speed's interpolant, not the control), from
  /// [s, sd, sdd] of that end point and the interval's three controls u_k, u_m, u_1.
  std::shared_ptr<NlpFunction> jerk_at_end[2];
};
/// With `jerk`, the time law has states (s, sd, sdd / scale.sdd) and control
/// sddd / scale.sddd, and the joint terms carry the jerk qddd (the cubic must then be a piece
/// of a C2 path for qdd to be continuous). With `tool_acceleration` the joint terms end with
/// the squared tool-point acceleration |p'(s) sdd + p''(s) sd^2|^2, (mm/s^2)^2, p(s) =
/// fKine(q~(s)) (exact first and second derivatives, as tau's).
ReducedFunctions MakeReducedFunctions(std::shared_ptr<const models::RobotModel> model,
                                      const PpCubic& cubic, double energy_weight, bool jerk = false,
                                      const ArcScale& scale = {}, bool tool_acceleration = false);

}  // namespace sotp::recipes::internal
