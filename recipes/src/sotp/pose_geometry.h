#pragma once
// Internal: the tool pose features phi(q) = [p(q) in mm (3), R(q) row-major (9)] of pose_features.h
// with closed-form first and second derivatives of the serial chain instead of nested Jets.
// With a_i the axis of joint i and o_i its origin in the base frame, p, R the tool pose:
//   revolute i:  dp/dq_i = a_i x (p - o_i),  dR/dq_i = [a_i]x R
//   prismatic i: dp/dq_i = a_i,              dR/dq_i = 0
// and for i <= j (joint i upstream of joint j):
//   j revolute, i revolute:   d2p = a_i x (a_j x (p - o_j)),  d2R = [a_i]x [a_j]x R
//   j prismatic, i revolute (i < j): d2p = a_i x a_j,          d2R = 0
//   otherwise (i prismatic):  0
// (Jacobi's identity turns the product rule's two terms into the one above). The weighted
// Hessian sum_k w_k d2phi_k costs O(n^2) 3-vector products; the nested-Jet forward kinematics it
// replaces was 61 % of the path-planning instructions on the circle. Checked against
// MakePoseFeatures (AD) in tests/recipes/path_planning_test.cc.

#include <memory>

#include "sotp/core/nlp_function.h"
#include "sotp/models/robot_model.h"

namespace sotp::recipes::internal {

/// phi(q) with exact analytic derivatives (n inputs, 12 outputs), a drop-in for MakePoseFeatures.
std::shared_ptr<NlpFunction> MakeAnalyticPoseFeatures(std::shared_ptr<const models::RobotModel> m);

}  // namespace sotp::recipes::internal
