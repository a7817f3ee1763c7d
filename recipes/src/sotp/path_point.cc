#include "path_point.h"

#include "sotp/models/dynamics.h"

namespace sotp::recipes::internal {

PathPointEvaluator::PathPointEvaluator(const models::RobotModel& model,
                                       const std::vector<PpCubic>& cubics)
    : model_(model), cubics_(cubics), n_(model.dof()), data_(model), q_(n_), dq_(n_), ddq_(n_),
      zero_(Eigen::VectorXd::Zero(n_)) {
  for (int i = 0; i < n_; ++i) {
    const models::JointDrive& d = model.joint(i).drive;
    armature_.push_back(d.armature);
    friction_ = friction_ || d.viscous != 0.0 || d.coulomb != 0.0;
  }
}

PathPoint PathPointEvaluator::At(int phase, double s) {
  PathPoint p;
  p.s = s;
  EvalCubic(cubics_[phase], s, q_.data(), dq_.data(), ddq_.data());
  p.dq = dq_;
  p.ddq = ddq_;
  // Drive terms on at qd = 0: the armature enters A, the friction vanishes.
  models::rnea(model_, data_, q_, zero_, dq_, p.A, models::DynamicsTerms{false, true});
  models::rnea(model_, data_, q_, dq_, ddq_, p.B, models::DynamicsTerms{false, false});
  for (int i = 0; i < n_; ++i) p.B[i] += armature_[i] * ddq_[i];
  models::rnea(model_, data_, q_, zero_, zero_, p.g, models::DynamicsTerms{true, false});
  return p;
}

}  // namespace sotp::recipes::internal
