#include "path_point.h"

namespace sotp::recipes::internal {

DriveTerms::DriveTerms(const models::RobotModel& model) {
  for (int i = 0; i < model.dof(); ++i) {
    const models::JointDrive& d = model.joint(i).drive;
    armature.push_back(d.armature);
    friction = friction || d.viscous != 0.0 || d.coulomb != 0.0;
  }
}

PathPointEvaluator::PathPointEvaluator(const models::RobotModel& model,
                                       const std::vector<PpCubic>& cubics)
    : model_(model), cubics_(cubics), drive_(model), data_(model), q_(model.dof()),
      dq_(model.dof()), ddq_(model.dof()), zero_(Eigen::VectorXd::Zero(model.dof())) {}

PathPoint PathPointEvaluator::At(int phase, double s) {
  PathPoint p;
  p.s = s;
  EvalCubic(cubics_[phase], s, q_.data(), dq_.data(), ddq_.data());
  p.dq = dq_;
  p.ddq = ddq_;
  PathTorqueCoefficients(model_, drive_, data_, q_, dq_, ddq_, zero_, &p.A, &p.B, &p.g);
  return p;
}

}  // namespace sotp::recipes::internal
