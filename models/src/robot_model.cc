#include "sotp/models/robot_model.h"

#include <cmath>
#include <set>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "sotp/core/errors.h"

namespace sotp::models {
namespace {

std::string Num(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

bool AllFinite(const Eigen::MatrixXd& m) { return m.allFinite(); }

void ValidateTransform(const Transform& t, const std::string& what) {
  if (!AllFinite(t.R) || !AllFinite(t.p)) throw InputError(what + ": non-finite transform");
  const double ortho = (t.R * t.R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (ortho > 1e-9 || t.R.determinant() < 0.0)
    throw InputError(what + ": rotation is not a proper orthonormal matrix (deviation " +
                     Num(ortho) + ")");
}

void ValidateInertia(const Inertia& in, const std::string& what) {
  if (!std::isfinite(in.mass)) throw InputError(what + ": mass is not finite");
  if (in.mass < 0.0) throw InputError(what + ": negative mass " + Num(in.mass) + " kg");
  if (!AllFinite(in.com)) throw InputError(what + ": centre of mass is not finite");
  if (!AllFinite(in.rotational)) throw InputError(what + ": inertia is not finite");
  const Eigen::Matrix3d& I = in.rotational;
  const double scale = std::max(1e-12, I.cwiseAbs().maxCoeff());
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale)
    throw InputError(what + ": rotational inertia is not symmetric");
  const Eigen::Vector3d l = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  const double tol = 1e-12 * scale;
  if (l.minCoeff() < -tol) {
    throw InputError(what + ": rotational inertia is not positive definite (eigenvalues " +
                     Num(l(0)) + ", " + Num(l(1)) + ", " + Num(l(2)) + " kg m^2)");
  }
  // Not enforced: the triangle inequality l0 + l1 >= l2. Classic published parameter sets violate
  // it (Armstrong et al.'s Puma 560 link 3), and the dynamics stay well defined without it.
}

void ValidateJoint(const Joint& j, const std::string& what) {
  ValidateTransform(j.origin, what + " origin");
  if (j.type != JointType::kFixed) {
    if (!AllFinite(j.axis) || j.axis.norm() < 1e-12)
      throw InputError(what + ": joint axis is zero or not finite");
  }
  const JointLimits& l = j.limits;
  if (std::isnan(l.lower) || std::isnan(l.upper) || l.lower > l.upper)
    throw InputError(what + ": position limits lower " + Num(l.lower) + " > upper " + Num(l.upper));
  if (!(l.velocity >= 0.0)) throw InputError(what + ": negative velocity limit " + Num(l.velocity));
  if (!(l.acceleration >= 0.0))
    throw InputError(what + ": negative acceleration limit " + Num(l.acceleration));
  if (!(l.effort >= 0.0)) throw InputError(what + ": negative effort limit " + Num(l.effort));
  const JointDrive& d = j.drive;
  if (!(d.armature >= 0.0) || !std::isfinite(d.armature))
    throw InputError(what + ": armature must be finite and >= 0, got " + Num(d.armature));
  if (!(d.viscous >= 0.0) || !std::isfinite(d.viscous))
    throw InputError(what + ": viscous friction must be finite and >= 0, got " + Num(d.viscous));
  if (!(d.coulomb >= 0.0) || !std::isfinite(d.coulomb))
    throw InputError(what + ": Coulomb friction must be finite and >= 0, got " + Num(d.coulomb));
  if (!(d.coulomb_smoothing > 0.0))
    throw InputError(what + ": Coulomb smoothing must be > 0, got " + Num(d.coulomb_smoothing));
  ValidateInertia(j.inertia, what + " (link '" + j.link_name + "')");
}

}  // namespace

std::string ToString(JointType type) {
  switch (type) {
    case JointType::kRevolute: return "revolute";
    case JointType::kPrismatic: return "prismatic";
    case JointType::kFixed: return "fixed";
  }
  return "unknown";
}

JointType JointTypeFromString(const std::string& value, const std::string& what) {
  if (value == "revolute" || value == "continuous") return JointType::kRevolute;
  if (value == "prismatic") return JointType::kPrismatic;
  if (value == "fixed") return JointType::kFixed;
  throw InputError(what + ": unknown joint type '" + value +
                   "' (expected revolute, continuous, prismatic or fixed)");
}

Transform Transform::FromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Transform t;
  t.R = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
  t.p = xyz;
  return t;
}

Eigen::Vector3d Transform::Rpy() const {
  const double cp = std::hypot(R(0, 0), R(1, 0));
  const double pitch = std::atan2(-R(2, 0), cp);
  if (cp < 1e-12) {  // gimbal lock: only yaw - roll (or yaw + roll) is defined
    return {0.0, pitch, std::atan2(-R(0, 1), R(1, 1))};
  }
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

Inertia Inertia::Transformed(const Transform& link_in_F) const {
  Inertia out;
  out.mass = mass;
  out.com = link_in_F.R * com + link_in_F.p;
  out.rotational = link_in_F.R * rotational * link_in_F.R.transpose();
  return out;
}

Inertia Inertia::operator+(const Inertia& o) const {
  Inertia out;
  out.mass = mass + o.mass;
  out.com = out.mass > 0.0 ? ((mass * com + o.mass * o.com) / out.mass).eval()
                           : Eigen::Vector3d::Zero().eval();
  auto shift = [&](const Inertia& b) {
    const Eigen::Vector3d d = b.com - out.com;
    return (b.rotational +
            b.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()))
        .eval();
  };
  out.rotational = shift(*this) + shift(o);
  return out;
}

RobotModel::RobotModel(RobotModelSpec spec)
    : name_(std::move(spec.name)), description_(std::move(spec.description)),
      tool_name_(std::move(spec.tool_name)), base_name_(std::move(spec.base_name)),
      gravity_(spec.gravity), sources_(std::move(spec.sources)) {
  const std::string model = "model '" + name_ + "'";
  if (!AllFinite(gravity_)) throw InputError(model + ": gravity is not finite");
  ValidateTransform(spec.tool, model + " tool frame");
  std::set<std::string> names;
  Transform pending;  // from the current moving frame to the current (fixed) link frame
  for (size_t k = 0; k < spec.joints.size(); ++k) {
    Joint& j = spec.joints[k];
    const std::string what = model + " joint '" + j.name + "' (#" + std::to_string(k + 1) + ")";
    if (j.name.empty())
      throw InputError(model + ": joint #" + std::to_string(k + 1) + " has no name");
    if (!names.insert(j.name).second) throw InputError(what + ": duplicate joint name");
    ValidateJoint(j, what);
    if (j.type == JointType::kFixed) {
      pending = pending * j.origin;
      // A fixed link rides on the previous moving link; before the first joint it is the base.
      if (!joints_.empty())
        joints_.back().inertia = joints_.back().inertia + j.inertia.Transformed(pending);
      continue;
    }
    j.axis.normalize();
    j.origin = pending * j.origin;
    pending = Transform();
    joints_.push_back(std::move(j));
  }
  if (joints_.empty()) throw InputError(model + ": the chain has no moving joint");
  tool_ = pending * spec.tool;
}

Eigen::VectorXd RobotModel::position_lower() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v(i) = joints_[i].limits.lower;
  return v;
}
Eigen::VectorXd RobotModel::position_upper() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v(i) = joints_[i].limits.upper;
  return v;
}
Eigen::VectorXd RobotModel::velocity_limit() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v(i) = joints_[i].limits.velocity;
  return v;
}
Eigen::VectorXd RobotModel::acceleration_limit() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v(i) = joints_[i].limits.acceleration;
  return v;
}
Eigen::VectorXd RobotModel::torque_limit() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v(i) = joints_[i].limits.effort;
  return v;
}

bool RobotModel::has_drive_terms() const {
  for (const Joint& j : joints_) {
    if (j.drive.armature != 0.0 || j.drive.viscous != 0.0 || j.drive.coulomb != 0.0) return true;
  }
  return false;
}

RobotModelSpec RobotModel::ToSpec() const {
  RobotModelSpec spec;
  spec.name = name_;
  spec.description = description_;
  spec.joints = joints_;
  spec.tool = tool_;
  spec.tool_name = tool_name_;
  spec.base_name = base_name_;
  spec.gravity = gravity_;
  spec.sources = sources_;
  return spec;
}

RobotModel RobotModel::WithoutDriveTerms() const {
  RobotModelSpec spec = ToSpec();
  for (Joint& j : spec.joints) {
    const double smoothing = j.drive.coulomb_smoothing;
    j.drive = JointDrive();
    j.drive.coulomb_smoothing = smoothing;
  }
  return RobotModel(std::move(spec));
}

RobotModel RobotModel::WithGravity(const Eigen::Vector3d& gravity) const {
  RobotModelSpec spec = ToSpec();
  spec.gravity = gravity;
  return RobotModel(std::move(spec));
}

void CheckSize(const RobotModel& model, Eigen::Index size, const std::string& what) {
  if (size != model.dof()) {
    throw InputError(what + " has " + std::to_string(size) + " entries but model '" + model.name() +
                     "' has " + std::to_string(model.dof()) + " joints");
  }
}

}  // namespace sotp::models
