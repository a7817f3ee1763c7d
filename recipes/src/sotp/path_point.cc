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
      dq_(model.dof()), ddq_(model.dof()), zero_(Eigen::VectorXd::Zero(model.dof())),
      jet_data_(model) {}

PathPoint PathPointEvaluator::At(int phase, double s) {
  PathPoint p;
  p.s = s;
  EvalCubic(cubics_[phase], s, q_.data(), dq_.data(), ddq_.data());
  p.dq = dq_;
  p.ddq = ddq_;
  p.dddq = 6.0 * cubics_[phase].c.col(3);
  PathTorqueCoefficients(model_, drive_, data_, q_, dq_, ddq_, zero_, &p.A, &p.B, &p.g);
  if (tool_) {
    // p' = J_p q~' and p'' = J_p q~'' + (dJ_p/ds) q~' (mm), dJ_p/ds by a Jet along q~'.
    using J1 = ceres::Jet<double, 1>;
    const int n = model_.dof();
    models::Vec<J1> qj(n);
    for (int i = 0; i < n; ++i) qj(i) = J1(q_(i), 0), qj(i).v[0] = dq_(i);
    Eigen::Matrix<J1, 6, Eigen::Dynamic> jac;
    models::tool_jacobian(model_, jet_data_, qj, jac);
    Eigen::Vector3d dp = Eigen::Vector3d::Zero(), ddp = Eigen::Vector3d::Zero();
    for (int r = 0; r < 3; ++r) {
      for (int i = 0; i < n; ++i) {
        dp[r] += 1000.0 * jac(r, i).a * dq_(i);
        ddp[r] += 1000.0 * (jac(r, i).a * ddq_(i) + jac(r, i).v[0] * dq_(i));
      }
    }
    p.tool = true;
    p.tool_t = dp.norm();
    const Eigen::Vector3d e1 =
        p.tool_t > 0 ? Eigen::Vector3d(dp / p.tool_t) : Eigen::Vector3d::UnitX();
    p.tool_c1 = ddp.dot(e1);
    p.tool_c2 = (ddp - p.tool_c1 * e1).norm();
  }
  return p;
}

}  // namespace sotp::recipes::internal
