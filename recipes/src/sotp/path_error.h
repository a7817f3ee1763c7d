#pragma once
// Internal: the path discretization error of a joint path q(s) on a mesh, one definition for the
// PP's refinement (path_planning.cc) and the time-domain baseline (baseline.cc), so that "equal
// path accuracy" means the same on both sides:
//  - joint error e_k = max_i (1/h_k) ∫ |q_i(s) - q̄_i(s)| ds over interval k, by 8-point
//    Gauss–Legendre, q̄ = iKine(R(s)) seeded with q(s) (eq. 25 divided by h_k, rad);
//  - Cartesian error c_k = max |fKine(q(s)) - R(s)| over the 8 Gauss points and `samples`
//    uniform points (mm);
// and the node insertion of eq. 27 with the exponent 4 of these pointwise O(h^4) errors.

#include <Eigen/Core>

#include <functional>
#include <optional>
#include <vector>

#include "sotp/models/kinematics.h"
#include "sotp/models/robot_model.h"
#include "sotp/recipes/orientation.h"
#include "sotp/recipes/path.h"

namespace sotp::recipes::internal {

/// The tool pose the path asks for at s (position in m; `fallback_R` without an orientation).
models::Pose<double> PathTarget(const Path& path,
                                const std::optional<OrientationProfile>& orientation,
                                const Eigen::Matrix3d& fallback_R, double s);

struct IntervalPathErrors {
  std::vector<double> joint;      ///< per interval, rad (inf where the IK failed)
  std::vector<double> cartesian;  ///< per interval, mm
  double max_joint = 0, max_cartesian = 0;
};

/// Errors of q(s) on every interval of the mesh `s_nodes` (mm, increasing).
IntervalPathErrors MeasurePathErrors(const models::RobotModel& model, const Path& path,
                                     const std::optional<OrientationProfile>& orientation,
                                     const Eigen::Matrix3d& R0, const std::vector<double>& s_nodes,
                                     const std::function<Eigen::VectorXd(double)>& q_of_s,
                                     int samples);

/// Eq. 27: pieces per interval (1 = keep), I_k the smallest count with
/// max(e_k/δ1, c_k/δ2) (1 + I_k)^-4 <= 1, at most 10 new nodes per interval and iteration.
std::vector<int> RefinementPieces(const IntervalPathErrors& e, double tol_joint_rad,
                                  double tol_cartesian_mm);

}  // namespace sotp::recipes::internal
