// Robot arm, minimum time (COPS benchmark set, Dolan, Moré & Munson; Dymos robot_arm test):
// a rotating, telescoping arm of length L = 5 moves its gripper (rho, theta, phi) between two
// rest configurations with |u_i| <= 1. tf* = 9.14138 s.
#include <cmath>
#include <limits>

#include "sotp/core/point_function.h"
#include "sotp/examples/problems.h"

namespace sotp::examples {
namespace {

constexpr double kLength = 5.0;

// States [rho, theta, phi, rho', theta', phi'], controls [u_rho, u_theta, u_phi].
struct Dynamics {
  template <typename T>
  bool operator()(const T* x, const T* u, const T* /*p*/, const T& /*t*/, T* xdot) const {
    using std::sin;
    const T rho = x[0], phi = x[2];
    const T a = kLength - rho;
    const T inertia = a * a * a + rho * rho * rho;  // 3 * I_phi
    const T s = sin(phi);
    xdot[0] = x[3];
    xdot[1] = x[4];
    xdot[2] = x[5];
    xdot[3] = u[0] / kLength;
    xdot[4] = 3.0 * u[1] / (inertia * s * s);
    xdot[5] = 3.0 * u[2] / inertia;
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

BuiltinProblem MakeRobotArm() {
  Phase ph("robot-arm", 6, 3);
  ph.state_names = {"rho", "theta", "phi", "rho_dot", "theta_dot", "phi_dot"};
  ph.control_names = {"u_rho", "u_theta", "u_phi"};
  ph.x_lower.head(3) = Eigen::Vector3d(0.0, -M_PI, 0.0);
  ph.x_upper.head(3) = Eigen::Vector3d(kLength, M_PI, M_PI);
  ph.u_lower.setConstant(-1.0);
  ph.u_upper.setConstant(1.0);
  ph.tf = EndpointBounds::Free(1.0, 50.0);
  Eigen::VectorXd start(6), end(6);
  start << 4.5, 0.0, M_PI / 4, 0.0, 0.0, 0.0;
  end << 4.5, 2.0 * M_PI / 3, M_PI / 4, 0.0, 0.0, 0.0;
  ph.x0_lower = ph.x0_upper = start;
  ph.xf_lower = ph.xf_upper = end;
  ph.x0_guess = start;
  ph.xf_guess = end;
  ph.tf_guess = 9.0;
  ph.dynamics = MakePointFunction<6, 3, 0>(Dynamics{}, 6);
  ph.mayer = MakeEventFunction<6, 0>(FinalTime{}, 1);

  BuiltinProblem b;
  b.name = "robot-arm";
  b.description = "minimum-time motion of a telescoping robot arm (COPS)";
  b.problem.name = b.name;
  b.problem.phases.push_back(ph);
  b.reference = 9.14138;
  b.reference_source = "COPS benchmark set (Dolan, Moré, Munson); Dymos robot_arm test";
  b.reference_tolerance = 1e-3;
  b.default_intervals = 50;
  return b;
}

}  // namespace sotp::examples
