#pragma once
// Internal: one robot workspace per scalar type an AD functor is evaluated with (double, a Jet of
// kChunk directions and the second-order Jet), so repeated evaluations do not allocate.

#include <memory>
#include <type_traits>

#include "sotp/core/autodiff.h"
#include "sotp/models/dynamics.h"
#include "sotp/models/robot_data.h"

namespace sotp::recipes::internal {

template <int kChunk>
class ModelWorkspaces {
 public:
  using J1 = ad::Jet1<kChunk>;
  using J2 = ad::Jet2<kChunk>;

  explicit ModelWorkspaces(const models::RobotModel& m)
      : d0_(m), d1_(m), d2_(m), v0_(3, models::Vec<double>(m.dof())),
        v1_(3, models::Vec<J1>(m.dof())), v2_(3, models::Vec<J2>(m.dof())), tau0_(m.dof()),
        tau1_(m.dof()), tau2_(m.dof()) {}

  template <typename T>
  models::RobotData<T>& data() {
    if constexpr (std::is_same_v<T, double>) return d0_;
    else if constexpr (std::is_same_v<T, J1>) return d1_;
    else {
      static_assert(std::is_same_v<T, J2>, "unsupported scalar");
      return d2_;
    }
  }
  /// Three scratch joint vectors (q, qd, qdd) and the torque output, in T.
  template <typename T>
  std::vector<models::Vec<T>>& vectors() {
    if constexpr (std::is_same_v<T, double>) return v0_;
    else if constexpr (std::is_same_v<T, J1>) return v1_;
    else return v2_;
  }
  template <typename T>
  models::Vec<T>& tau() {
    if constexpr (std::is_same_v<T, double>) return tau0_;
    else if constexpr (std::is_same_v<T, J1>) return tau1_;
    else return tau2_;
  }

 private:
  models::RobotData<double> d0_;
  models::RobotData<J1> d1_;
  models::RobotData<J2> d2_;
  std::vector<models::Vec<double>> v0_;
  std::vector<models::Vec<J1>> v1_;
  std::vector<models::Vec<J2>> v2_;
  models::Vec<double> tau0_;
  models::Vec<J1> tau1_;
  models::Vec<J2> tau2_;
};

/// AD functor: RNEA(q, qd, a) with all model terms on z = [q, qd, a] (3n) -> tau (n), in the
/// workspaces of its scalar type. The full TP's fallback for models beyond the structured
/// derivatives (rnea_hessian.h), and the nested-Jet reference they are tested and timed against.
template <int kChunk>
struct RneaFunctor {
  static constexpr bool kFixedJetWidth = true;  // workspaces for the kChunk-wide Jets only
  std::shared_ptr<const models::RobotModel> model;
  std::shared_ptr<ModelWorkspaces<kChunk>> ws;
  template <typename T>
  bool operator()(const T* z, T* out) const {
    const int n = model->dof();
    auto& v = ws->template vectors<T>();
    for (int i = 0; i < n; ++i) {
      v[0](i) = z[i];
      v[1](i) = z[n + i];
      v[2](i) = z[2 * n + i];
    }
    auto& tau = ws->template tau<T>();
    models::rnea(*model, ws->template data<T>(), v[0], v[1], v[2], tau);
    for (int i = 0; i < n; ++i) out[i] = tau(i);
    return true;
  }
};

}  // namespace sotp::recipes::internal
