// Framework-only consumer of the installed package: a minimum-time double integrator (bang-bang,
// tf* = 2) through SolveOcp, with a functor written as for double (constants, std::max).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sotp/core/point_function.h"
#include "sotp/solvers/ocp_solve.h"

struct Dynamics {
  template <typename T>
  bool operator()(const T* x, const T* u, const T*, const T&, T* xdot) const {
    xdot[0] = x[1];
    xdot[1] = std::max(u[0], -1.0) * T(1.0);
    return true;
  }
};

int main() {
  sotp::Phase ph("min-time", 2, 1);
  ph.tf = sotp::EndpointBounds::Free(0.5, 10.0);
  ph.tf_guess = 3.0;
  ph.u_lower[0] = -1.0;
  ph.u_upper[0] = 1.0;
  ph.x0_lower = ph.x0_upper = Eigen::Vector2d(0.0, 0.0);
  ph.xf_lower = ph.xf_upper = Eigen::Vector2d(1.0, 0.0);
  ph.xf_guess = Eigen::Vector2d(1.0, 0.0);
  ph.dynamics = sotp::MakePointFunction<2, 1, 0>(Dynamics{}, 2);
  ph.mayer = sotp::MakeFinalTime(ph);
  sotp::Problem problem;
  problem.phases.push_back(ph);
  sotp::OcpSolveOptions o;
  o.intervals = 40;
  const sotp::OcpSolveReport rep = sotp::SolveOcp(problem, o);
  std::printf("%s\ntf = %.9f, estimated error %.2e\n", rep.result.BriefReport().c_str(),
              rep.objective, rep.estimated_error);
  const bool ok = rep.success() && std::abs(rep.objective - 2.0) < 2e-3;
  std::printf("%s\n", ok ? "core consumer: OK" : "core consumer: FAILED");
  return ok ? 0 : 1;
}
