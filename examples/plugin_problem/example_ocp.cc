// libsotp_example_ocp.so: an example problem plugin (sotp/examples/problem_plugin.h) with two
// problems of known optimum, written against the installed C++ API exactly like the built-in
// ones. Use it from a config as
//   problem: {plugin: build/lib/libsotp_example_ocp.so, name: min-time-double-integrator}
#include <vector>

#include "sotp/core/point_function.h"
#include "sotp/examples/problem_plugin.h"

namespace {

struct Integrator {  // x' = u
  template <typename T>
  bool operator()(const T* /*x*/, const T* u, const T* /*p*/, const T& /*t*/, T* xdot) const {
    xdot[0] = u[0];
    return true;
  }
};

struct Effort {  // L = u^2
  template <typename T>
  bool operator()(const T* /*x*/, const T* u, const T* /*p*/, const T& /*t*/, T* out) const {
    out[0] = u[0] * u[0];
    return true;
  }
};

struct DoubleIntegrator {  // x' = v, v' = u
  template <typename T>
  bool operator()(const T* x, const T* u, const T* /*p*/, const T& /*t*/, T* xdot) const {
    xdot[0] = x[1];
    xdot[1] = u[0];
    return true;
  }
};

struct FinalTime {  // Mayer term tf
  template <typename T>
  bool operator()(const T* /*x0*/, const T& /*t0*/, const T* /*xf*/, const T& tf, const T* /*p*/,
                  T* out) const {
    out[0] = tf;
    return true;
  }
};

// min int_0^1 u^2 dt, x' = u, x(0) = 0, x(1) = 1: u* = 1, J* = 1.
sotp::examples::BuiltinProblem ScalarEffort() {
  sotp::Phase ph("move", 1, 1);
  ph.state_names = {"x"};
  ph.control_names = {"u"};
  ph.t0 = sotp::EndpointBounds::Fixed(0.0);
  ph.tf = sotp::EndpointBounds::Fixed(1.0);
  ph.x0_lower = ph.x0_upper = Eigen::VectorXd::Constant(1, 0.0);
  ph.xf_lower = ph.xf_upper = Eigen::VectorXd::Constant(1, 1.0);
  ph.dynamics = sotp::MakePointFunction<1, 1, 0>(Integrator{}, 1);
  ph.lagrange = sotp::MakePointFunction<1, 1, 0>(Effort{}, 1);
  sotp::examples::BuiltinProblem b;
  b.name = "scalar-effort";
  b.description = "x' = u from 0 to 1 in unit time with minimum effort (J* = 1, u* = 1)";
  b.problem.name = b.name;
  b.problem.phases.push_back(ph);
  b.reference = 1.0;
  b.reference_source = "analytic (u* = 1)";
  b.reference_tolerance = 1e-8;
  b.default_intervals = 10;
  return b;
}

// Rest-to-rest move of a unit mass by 1 with |u| <= 1 in minimum time: bang-bang, tf* = 2.
sotp::examples::BuiltinProblem MinTimeDoubleIntegrator() {
  sotp::Phase ph("move", 2, 1);
  ph.state_names = {"x", "v"};
  ph.control_names = {"u"};
  ph.t0 = sotp::EndpointBounds::Fixed(0.0);
  ph.tf = sotp::EndpointBounds::Free(0.5, 10.0);
  ph.tf_guess = 3.0;
  ph.x0_lower = ph.x0_upper = Eigen::Vector2d(0.0, 0.0);
  ph.xf_lower = ph.xf_upper = Eigen::Vector2d(1.0, 0.0);
  ph.x0_guess = Eigen::Vector2d(0.0, 0.0);
  ph.xf_guess = Eigen::Vector2d(1.0, 0.0);
  ph.u_lower << -1.0;
  ph.u_upper << 1.0;
  ph.dynamics = sotp::MakePointFunction<2, 1, 0>(DoubleIntegrator{}, 2);
  ph.mayer = sotp::MakeEventFunction<2, 0>(FinalTime{}, 1);
  sotp::examples::BuiltinProblem b;
  b.name = "min-time-double-integrator";
  b.description = "rest-to-rest move by 1 with |u| <= 1 in minimum time (bang-bang, tf* = 2)";
  b.problem.name = b.name;
  b.problem.phases.push_back(ph);
  b.reference = 2.0;
  b.reference_source = "analytic (bang-bang, switch at t = 1)";
  b.reference_tolerance = 1e-3;
  b.default_intervals = 20;
  return b;
}

std::vector<sotp::examples::BuiltinProblem> Problems() {
  return {ScalarEffort(), MinTimeDoubleIntegrator()};
}

}  // namespace

SOTP_PROBLEM_PLUGIN(Problems)
