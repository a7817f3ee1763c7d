#include "sotp/models/kinematics.h"

namespace sotp::models {

Eigen::Matrix<double, 6, Eigen::Dynamic> tool_jacobian(const RobotModel& model,
                                                       const Eigen::VectorXd& q) {
  RobotData<double> d(model);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J;
  tool_jacobian(model, d, q, J);
  return J;
}

Eigen::Vector3d tool_acceleration(const RobotModel& model, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  RobotData<double> d(model);
  Eigen::Vector3d a;
  tool_acceleration(model, d, q, qd, qdd, a);
  return a;
}

Eigen::Vector3d tool_position_mm(const RobotModel& model, const Eigen::VectorXd& q) {
  return 1000.0 * tool_pose(model, q).p;
}

}  // namespace sotp::models
