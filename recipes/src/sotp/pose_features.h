#pragma once
// Internal: the tool pose as an AD-differentiable function of the joints,
//   phi(q) = [p(q) in mm (3), R(q) row-major (9)],
// with one robot workspace per scalar type, so evaluations do not allocate.

#include <memory>
#include <type_traits>

#include "sotp/core/autodiff.h"
#include "sotp/models/kinematics.h"

namespace sotp::recipes::internal {

constexpr int kPoseChunk = 8;
using PoseJet1 = ad::Jet1<kPoseChunk>;
using PoseJet2 = ad::Jet2<kPoseChunk>;

struct PoseFeatures {
  static constexpr bool kFixedJetWidth = true;  // workspaces for the kPoseChunk-wide Jets only
  struct Workspaces {
    explicit Workspaces(const models::RobotModel& m)
        : d0(m), d1(m), d2(m), q0(m.dof()), q1(m.dof()), q2(m.dof()) {}
    models::RobotData<double> d0;
    models::RobotData<PoseJet1> d1;
    models::RobotData<PoseJet2> d2;
    models::Vec<double> q0;
    models::Vec<PoseJet1> q1;
    models::Vec<PoseJet2> q2;
  };

  explicit PoseFeatures(std::shared_ptr<const models::RobotModel> m)
      : model(std::move(m)), ws(std::make_shared<Workspaces>(*model)) {}

  template <typename T>
  bool operator()(const T* q, T* out) const {
    models::RobotData<T>* d;
    models::Vec<T>* qv;
    if constexpr (std::is_same_v<T, double>) {
      d = &ws->d0;
      qv = &ws->q0;
    } else if constexpr (std::is_same_v<T, PoseJet1>) {
      d = &ws->d1;
      qv = &ws->q1;
    } else {
      static_assert(std::is_same_v<T, PoseJet2>, "unsupported scalar");
      d = &ws->d2;
      qv = &ws->q2;
    }
    for (int i = 0; i < model->dof(); ++i) (*qv)(i) = q[i];
    models::update_kinematics(*model, *d, *qv);
    for (int r = 0; r < 3; ++r) out[r] = d->tool_world_p[r] * 1000.0;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) out[3 + 3 * r + c] = d->tool_world_R(r, c);
    }
    return true;
  }

  std::shared_ptr<const models::RobotModel> model;
  std::shared_ptr<Workspaces> ws;
};

/// phi(q) with exact first and second derivatives (12 outputs, n inputs).
inline std::shared_ptr<NlpFunction> MakePoseFeatures(std::shared_ptr<const models::RobotModel> m) {
  const int n = m->dof();
  return std::make_shared<AutoDiffFunction<PoseFeatures, kPoseChunk>>(PoseFeatures(std::move(m)), n,
                                                                      12);
}

}  // namespace sotp::recipes::internal
