#include "path_error.h"

#include <algorithm>
#include <cmath>

#include "sotp/core/quadrature.h"
#include "sotp/models/ik.h"
#include "sotp/models/robot_data.h"
#include "sotp/transcription/mesh_refinement.h"

namespace sotp::recipes::internal {

models::Pose<double> PathTarget(const Path& path,
                                const std::optional<OrientationProfile>& orientation,
                                const Eigen::Matrix3d& fallback_R, double s) {
  models::Pose<double> pose;
  pose.p = path.position(s) / 1000.0;
  pose.R = orientation ? orientation->rotation(s) : fallback_R;
  return pose;
}

IntervalPathErrors MeasurePathErrors(const models::RobotModel& model, const Path& path,
                                     const std::optional<OrientationProfile>& orientation,
                                     const Eigen::Matrix3d& R0, const std::vector<double>& s_nodes,
                                     const std::function<Eigen::VectorXd(double)>& q_of_s,
                                     int samples) {
  IntervalPathErrors e;
  const models::IkOptions ik;
  const int n = model.dof();
  models::RobotData<double> d(model);
  auto deviation = [&](const Eigen::VectorXd& q, double s) {  // mm
    models::update_kinematics(model, d, q);
    const Eigen::Vector3d p(d.tool_world_p[0], d.tool_world_p[1], d.tool_world_p[2]);
    return (1000.0 * p - path.position(s)).norm();
  };
  for (size_t k = 0; k + 1 < s_nodes.size(); ++k) {
    const double a = s_nodes[k], b = s_nodes[k + 1], h = b - a;
    Eigen::VectorXd dev = Eigen::VectorXd::Zero(n);
    double cart = 0.0;
    for (int g = 0; g < GaussLegendre8::kPoints; ++g) {
      const double s = 0.5 * (a + b) + 0.5 * h * GaussLegendre8::kNodes[g];
      const Eigen::VectorXd q = q_of_s(s);
      const auto ideal =
          models::SolveIk(model, PathTarget(path, orientation, R0, s), q, ik, !orientation);
      if (!ideal.ok) {
        dev.setConstant(INFINITY);
        break;
      }
      dev += (0.5 * GaussLegendre8::kWeights[g]) * (q - ideal.q).cwiseAbs();
      cart = std::max(cart, deviation(q, s));
    }
    for (int j = 0; j < samples; ++j) {
      const double s = a + h * (j + 0.5) / samples;
      cart = std::max(cart, deviation(q_of_s(s), s));
    }
    e.joint.push_back(dev.maxCoeff());
    e.cartesian.push_back(cart);
    e.max_joint = std::max(e.max_joint, e.joint.back());
    e.max_cartesian = std::max(e.max_cartesian, cart);
  }
  return e;
}

std::vector<int> RefinementPieces(const IntervalPathErrors& e, double tol_joint_rad,
                                  double tol_cartesian_mm) {
  std::vector<double> ratio(e.joint.size());
  for (size_t k = 0; k < ratio.size(); ++k) {
    ratio[k] = std::max(e.joint[k] / tol_joint_rad, e.cartesian[k] / tol_cartesian_mm);
  }
  // Order 3 gives PiecesFromErrors' exponent p + 1 = 4: our errors are pointwise, O(h^4).
  return PiecesFromErrors(ratio, 1.0, 3, 10);
}

}  // namespace sotp::recipes::internal
