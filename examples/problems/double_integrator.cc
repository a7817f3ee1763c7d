// Double integrator, maximum range: push a unit mass with |u| <= 1 for unit time, ending at
// rest, as far as possible. Bang-bang with a switch at t = 0.5; x(1)* = 0.25 (Dymos test suite).
#include "sotp/core/point_function.h"
#include "sotp/examples/problems.h"

namespace sotp::examples {
namespace {

struct Dynamics {
  template <typename T>
  bool operator()(const T* x, const T* u, const T* /*p*/, const T& /*t*/, T* xdot) const {
    xdot[0] = x[1];
    xdot[1] = u[0];
    return true;
  }
};

struct FinalPosition {
  template <typename T>
  bool operator()(const T* /*x0*/, const T& /*t0*/, const T* xf, const T& /*tf*/, const T* /*p*/,
                  T* out) const {
    out[0] = xf[0];
    return true;
  }
};

}  // namespace

BuiltinProblem MakeDoubleIntegrator() {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Phase ph("double-integrator", 2, 1);
  ph.state_names = {"x", "v"};
  ph.control_names = {"u"};
  ph.u_lower[0] = -1.0;
  ph.u_upper[0] = 1.0;
  ph.x0_lower = ph.x0_upper = Eigen::Vector2d(0.0, 0.0);
  ph.xf_lower = Eigen::Vector2d(-kInf, 0.0);
  ph.xf_upper = Eigen::Vector2d(kInf, 0.0);
  ph.xf_guess = Eigen::Vector2d(0.25, 0.0);
  ph.dynamics = MakePointFunction<2, 1, 0>(Dynamics{}, 2);
  ph.mayer = MakeEventFunction<2, 0>(FinalPosition{}, 1);

  BuiltinProblem b;
  b.name = "double-integrator";
  b.description = "maximum range of a double integrator with |u| <= 1 (Dymos test suite)";
  b.problem.name = b.name;
  b.problem.phases.push_back(ph);
  b.problem.maximize = true;
  b.reference = 0.25;
  b.reference_source = "analytic (bang-bang, switch at t = 0.5); Dymos test suite";
  b.reference_tolerance = 1e-3;
  b.default_intervals = 40;
  return b;
}

}  // namespace sotp::examples
