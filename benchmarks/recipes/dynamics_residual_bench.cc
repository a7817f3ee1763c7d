// Time per call of the full TP's dynamics residual derivatives on a model (default ROCR6):
// "nested" is AutoDiffFunction over models::rnea exactly as DynamicsResidual used it before
// (Jet<double, n> Jacobian in three chunks; Jet<Jet<double, n>, n> Hessian over the chunk pairs
// with the (a, a) and (a, qd) blocks skipped), "new" is MakeDynamicsResidual (rnea_hessian.h).
//
//   sotp_dynamics_residual_bench [model] [seconds per row]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "model_workspaces.h"
#include "sotp/core/autodiff.h"
#include "sotp/models/dynamics.h"
#include "sotp/models/registry.h"
#include "tp_functions.h"

namespace {

using namespace sotp;
using namespace sotp::recipes::internal;

// Mean microseconds per call over about `seconds`, cycling through the inputs.
double Time(double seconds, int count, const std::function<void(int)>& call) {
  using Clock = std::chrono::steady_clock;
  for (int k = 0; k < count; ++k) call(k);  // warm up
  long calls = 0;
  const auto t0 = Clock::now();
  double elapsed = 0.0;
  while (elapsed < seconds) {
    for (int k = 0; k < count; ++k) call(k);
    calls += count;
    elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  return 1e6 * elapsed / static_cast<double>(calls);
}

template <int kChunk>
int Run(const std::shared_ptr<const models::RobotModel>& model, double seconds) {
  const int n = model->dof(), ny = 3 * n;
  AutoDiffFunction<RneaFunctor<kChunk>, kChunk> old(
      RneaFunctor<kChunk>{model, std::make_shared<ModelWorkspaces<kChunk>>(*model)}, ny, n);
  if (kChunk == n) {
    old.SetZeroHessianBlock(2, 2);
    old.SetZeroHessianBlock(2, 1);
  }
  const FullPointLayout l = FullPointLayout::Make(n);
  const auto f = MakeDynamicsResidual(model, l);
  const int ni = l.num_inputs;

  constexpr int kPoints = 64;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::vector<double>> z(kPoints, std::vector<double>(ni)), y(kPoints),
      w(kPoints, std::vector<double>(n));
  for (int k = 0; k < kPoints; ++k) {
    for (double& x : z[k]) x = 2.0 * u(rng);
    for (double& x : w[k]) x = u(rng);
    for (int j = 0; j < n; ++j) y[k].push_back(z[k][l.q + j]);
    for (int j = 0; j < n; ++j) y[k].push_back(z[k][l.qd + j]);
    for (int j = 0; j < n; ++j) y[k].push_back(z[k][l.qdd + j]);
  }
  std::vector<double> out(n), jac(n * ni), hess(ni * ni), jac_y(n * ny), hess_y(ny * ny);
  const double old_j = Time(seconds, kPoints, [&](int k) {
    old.EvaluateJacobian(y[k].data(), out.data(), jac_y.data());
  });
  const double new_j = Time(
      seconds, kPoints, [&](int k) { f->EvaluateJacobian(z[k].data(), out.data(), jac.data()); });
  const double old_h = Time(seconds, kPoints, [&](int k) {
    old.EvaluateHessian(y[k].data(), w[k].data(), hess_y.data());
  });
  const double new_h = Time(
      seconds, kPoints, [&](int k) { f->EvaluateHessian(z[k].data(), w[k].data(), hess.data()); });
  std::printf("dynamics residual of %s (n = %d), us per call\n", model->name().c_str(), n);
  std::printf("%-10s %12s %12s %8s\n", "", "nested AD", "new", "ratio");
  std::printf("%-10s %12.2f %12.2f %7.1fx\n", "Jacobian", old_j, new_j, old_j / new_j);
  std::printf("%-10s %12.2f %12.2f %7.1fx\n", "Hessian", old_h, new_h, old_h / new_h);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "rocr6";
  const double seconds = argc > 2 ? std::atof(argv[2]) : 1.0;
  const auto model = sotp::models::MakeModel(name);
  if (model->dof() == 6) return Run<6>(model, seconds);
  return Run<8>(model, seconds);
}
