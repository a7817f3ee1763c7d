#pragma once
/// @file robot_data.h
/// The mutable workspace of the robot algorithms. Build one per model, scalar type and thread;
/// every algorithm that takes it runs without heap allocation. It also caches the model's
/// constants converted to the scalar type, so Jets are not rebuilt from doubles on every call.

#include <vector>

#include "sotp/models/internal/small_math.h"
#include "sotp/models/robot_model.h"
#include "sotp/models/scalar.h"

namespace sotp::models {

template <typename T>
struct RobotData {
  using V3 = internal::V3<T>;
  using M3 = internal::M3<T>;

  /// Sizes every buffer for `model`; the workspace must only be used with that model.
  explicit RobotData(const RobotModel& model);

  int dof = 0;

  // Model constants in T. Index i is joint i (0-based).
  std::vector<M3> origin_R;     ///< rotation of J_i in M_{i-1}
  std::vector<V3> origin_p;     ///< position of J_i in M_{i-1}, m
  std::vector<V3> axis;         ///< unit joint axis in J_i
  std::vector<M3> axis_K;       ///< [axis]x
  std::vector<M3> axis_K2;      ///< [axis]x^2
  std::vector<bool> revolute;   ///< true for revolute, false for prismatic
  std::vector<T> mass;          ///< kg
  std::vector<V3> com;          ///< m, in M_i
  std::vector<M3> inertia_com;  ///< kg m², about the COM, M_i axes
  std::vector<T> armature, viscous, coulomb, coulomb_smoothing;
  M3 tool_R;
  V3 tool_p;
  V3 gravity;

  // Kinematics: pose of M_i in M_{i-1} (rel) and in the base (world), filled by UpdateKinematics.
  std::vector<M3> rel_R, world_R;
  std::vector<V3> rel_p, world_p;
  M3 tool_world_R;
  V3 tool_world_p;

  // Recursive Newton-Euler buffers (body frame M_i).
  std::vector<V3> w, dw, acc;  ///< angular velocity, angular and linear (origin) acceleration
  std::vector<V3> force,
      moment;  ///< force and moment (about the origin of M_i) that M_{i-1} exerts
  // Composite-rigid-body buffers: mass, first moment m*c (m·kg) and inertia about the origin of
  // M_i.
  std::vector<T> comp_mass;
  std::vector<V3> comp_h;
  std::vector<M3> comp_I;
  // Dense n x n mass matrix (row-major) and vectors for forward dynamics.
  std::vector<T> M, b, x;
  Vec<T> bias;   ///< n, scratch for forward dynamics
  Vec<T> zeros;  ///< n zeros
};

template <typename T>
RobotData<T>::RobotData(const RobotModel& model) : dof(model.dof()) {
  const size_t n = static_cast<size_t>(dof);
  origin_R.reserve(n);
  for (const Joint& j : model.joints()) {
    origin_R.push_back(M3::From(j.origin.R));
    origin_p.push_back(V3::From(j.origin.p));
    axis.push_back(V3::From(j.axis));
    axis_K.push_back(M3::From(internal::Skew(j.axis)));
    axis_K2.push_back(M3::From(internal::Skew(j.axis) * internal::Skew(j.axis)));
    revolute.push_back(j.type == JointType::kRevolute);
    mass.push_back(Const<T>(j.inertia.mass));
    com.push_back(V3::From(j.inertia.com));
    inertia_com.push_back(M3::From(j.inertia.rotational));
    armature.push_back(Const<T>(j.drive.armature));
    viscous.push_back(Const<T>(j.drive.viscous));
    coulomb.push_back(Const<T>(j.drive.coulomb));
    coulomb_smoothing.push_back(Const<T>(j.drive.coulomb_smoothing));
  }
  tool_R = M3::From(model.tool().R);
  tool_p = V3::From(model.tool().p);
  gravity = V3::From(model.gravity());
  rel_R.assign(n, M3::Identity());
  world_R.assign(n, M3::Identity());
  rel_p.assign(n, V3::Zero());
  world_p.assign(n, V3::Zero());
  tool_world_R = M3::Identity();
  tool_world_p = V3::Zero();
  w.assign(n, V3::Zero());
  dw = acc = force = moment = w;
  comp_mass.assign(n, Const<T>(0.0));
  comp_h.assign(n, V3::Zero());
  comp_I.assign(n, M3::Zero());
  M.assign(n * n, Const<T>(0.0));
  b.assign(n, Const<T>(0.0));
  x.assign(n, Const<T>(0.0));
  bias.resize(dof);
  zeros.resize(dof);
  for (int i = 0; i < dof; ++i) bias(i) = zeros(i) = Const<T>(0.0);
}

}  // namespace sotp::models
