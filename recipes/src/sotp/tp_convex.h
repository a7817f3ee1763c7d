#pragma once
// Internal: the convex trajectory-planning formulation (tp.formulation: convex).
//
// Along the fixed PP joint path q~(s) the time law is parameterized by b(s) = (ds/dt)^2 on a
// grid in s (the key nodes, each key-node interval cut into `grid_per_phase` segments), with
// a = d2s/dt2 = b'/2 constant on each segment (Verscheure et al., IEEE TAC 2009). Then
//   qd = q~' sqrt(b),  qdd = q~'' b + q~' a,  tau = A(s) a + B(s) b + g(s) (+ friction),
// so every torque, velocity and acceleration limit is linear in b (rigid arms), the segment
// time 2 ds / (sqrt(b_i) + sqrt(b_i+1)) is convex, and the NLP has one variable per grid node
// (one for the whole cruise under a constant speed profile). Only the limit rows that can bind
// enter the NLP (limit_polygon.h); the limits between the rows' points are certified on a dense
// pointwise check and a 1 ms sampling of the plan, and where broken, the exact row at the
// worst arc length is added and the problem re-solved from the last solution (an exchange
// method for the semi-infinite constraint).

#include "tp_internal.h"

namespace sotp::recipes::internal {

TrajectoryPlanningResult PlanConvex(const TpContext& c);

/// tp.cruise_speed_mm_s (set) against every limit on the constant-speed phases of c's joint
/// path, on the convex form's grid and check points (CheckFixedCruise): the reduced and full
/// forms vet the fixed speed with it before their solve. @throws InputError naming the limit,
/// the joint and s.
void CheckFixedCruiseSpeed(const TpContext& c);

}  // namespace sotp::recipes::internal
