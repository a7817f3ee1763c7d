// Block-move (Kelly 2017 §2) written against the installed sotp headers: a phase with templated
// functors, Hermite–Simpson transcription, Ipopt, reconstruction. Exit 0 iff J = 12 within 1e-6.
#include <cmath>
#include <cstdio>

#include "sotp/core/ocp.h"
#include "sotp/core/point_function.h"
#include "sotp/solvers/registry.h"
#include "sotp/transcription/transcription.h"

namespace {

struct Dynamics {  // x' = v, v' = u
  template <typename T>
  bool operator()(const T* x, const T* u, const T*, const T&, T* xdot) const {
    xdot[0] = x[1];
    xdot[1] = u[0];
    return true;
  }
};

struct Effort {  // L = u^2
  template <typename T>
  bool operator()(const T*, const T* u, const T*, const T&, T* out) const {
    out[0] = u[0] * u[0];
    return true;
  }
};

}  // namespace

int main() {
  sotp::Phase phase("block", 2, 1);
  phase.x0_lower = phase.x0_upper = Eigen::Vector2d(0.0, 0.0);
  phase.xf_lower = phase.xf_upper = Eigen::Vector2d(1.0, 0.0);
  phase.x0_guess = Eigen::Vector2d(0.0, 0.0);
  phase.xf_guess = Eigen::Vector2d(1.0, 0.0);
  phase.dynamics = sotp::MakePointFunction<2, 1, 0>(Dynamics{}, 2);
  phase.lagrange = sotp::MakePointFunction<2, 1, 0>(Effort{}, 1);
  sotp::Problem problem;
  problem.phases.push_back(phase);

  auto nlp = sotp::MakeTranscription(sotp::TranscriptionKind::kHermiteSimpson)
                 ->Build(problem, {sotp::Mesh::Uniform(20)});
  const sotp::SolveResult result = sotp::MakeSolver("ipopt")->Solve(nlp->nlp(), {});
  const sotp::Solution solution = nlp->Reconstruct(result.x);
  const double j = nlp->Objective(result.x);
  const double x_half = solution.phases[0].State(0.5)[0];
  std::printf("%s\nJ = %.12g, x(0.5) = %.12g\n", result.BriefReport().c_str(), j, x_half);
  const bool ok =
      result.success() && std::abs(j - 12.0) <= 12.0 * 1e-6 && std::abs(x_half - 0.5) <= 1e-8;
  std::printf("%s\n", ok ? "consumer: OK" : "consumer: FAILED");
  return ok ? 0 : 1;
}
