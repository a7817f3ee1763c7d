// Brachistochrone: the curve of fastest descent from (0, 10) to (10, 5) under gravity, as the
// Dymos test suite states it; the wire angle theta is the control. tf* = 1.8016 s.
#include <cmath>

#include "sotp/core/point_function.h"
#include "sotp/examples/problems.h"

namespace sotp::examples {
namespace {

constexpr double kG = 9.80665;

struct Dynamics {  // x' = v sin(theta), y' = -v cos(theta), v' = g cos(theta)
  template <typename T>
  bool operator()(const T* x, const T* u, const T* /*p*/, const T& /*t*/, T* xdot) const {
    using std::cos;
    using std::sin;
    xdot[0] = x[2] * sin(u[0]);
    xdot[1] = -x[2] * cos(u[0]);
    xdot[2] = kG * cos(u[0]);
    return true;
  }
};

struct FinalTime {
  template <typename T>
  bool operator()(const T* /*x0*/, const T& /*t0*/, const T* /*xf*/, const T& tf, const T* /*p*/,
                  T* out) const {
    out[0] = tf;
    return true;
  }
};

}  // namespace

BuiltinProblem MakeBrachistochrone() {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Phase ph("brachistochrone", 3, 1);
  ph.state_names = {"x", "y", "v"};
  ph.control_names = {"theta"};
  ph.u_lower[0] = 0.01 * M_PI / 180.0;
  ph.u_upper[0] = 179.9 * M_PI / 180.0;
  ph.t0 = EndpointBounds::Fixed(0.0);
  ph.tf = EndpointBounds::Free(0.5, 10.0);
  ph.x0_lower = ph.x0_upper = Eigen::Vector3d(0.0, 10.0, 0.0);
  ph.xf_lower = Eigen::Vector3d(10.0, 5.0, -kInf);
  ph.xf_upper = Eigen::Vector3d(10.0, 5.0, kInf);
  ph.x0_guess = Eigen::Vector3d(0.0, 10.0, 0.0);
  ph.xf_guess = Eigen::Vector3d(10.0, 5.0, 9.9);
  ph.u_guess = Eigen::VectorXd::Constant(1, M_PI / 2);
  ph.tf_guess = 2.0;
  ph.dynamics = MakePointFunction<3, 1, 0>(Dynamics{}, 3);
  ph.mayer = MakeEventFunction<3, 0>(FinalTime{}, 1);

  BuiltinProblem b;
  b.name = "brachistochrone";
  b.description = "minimum-time descent along a wire (Dymos test suite)";
  b.problem.name = b.name;
  b.problem.phases.push_back(ph);
  b.reference = 1.8016;
  b.reference_source = "Dymos test suite (OpenMDAO/dymos, examples/brachistochrone)";
  b.reference_tolerance = 1e-4;
  b.default_intervals = 30;
  return b;
}

}  // namespace sotp::examples
