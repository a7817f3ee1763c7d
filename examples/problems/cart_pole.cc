// Cart-pole swing-up (Kelly 2017 §6): a force on a cart swings a pendulum from hanging to
// upright while the cart moves by d, with minimum control effort. No published J*: tests use
// self-convergence.
#include <cmath>

#include "sotp/core/point_function.h"
#include "sotp/examples/problems.h"

namespace sotp::examples {
namespace {

constexpr double kCartMass = 1.0, kPoleMass = 0.3, kPoleLength = 0.5, kG = 9.81;
constexpr double kDistance = 1.0, kMaxDistance = 2.0, kMaxForce = 20.0, kDuration = 2.0;

// States [q1 (cart position), q2 (pole angle), q1', q2'], control u (force). Kelly 2017 eq. 6.
struct Dynamics {
  template <typename T>
  bool operator()(const T* x, const T* u, const T* /*p*/, const T& /*t*/, T* xdot) const {
    using std::cos;
    using std::sin;
    const T s = sin(x[1]), c = cos(x[1]);
    const T w2 = x[3] * x[3];
    const T den = kCartMass + kPoleMass * (1.0 - c * c);
    xdot[0] = x[2];
    xdot[1] = x[3];
    xdot[2] = (kPoleLength * kPoleMass * s * w2 + u[0] + kPoleMass * kG * c * s) / den;
    xdot[3] =
        -(kPoleLength * kPoleMass * c * s * w2 + u[0] * c + (kCartMass + kPoleMass) * kG * s) /
        (kPoleLength * den);
    return true;
  }
};

struct Effort {
  template <typename T>
  bool operator()(const T* /*x*/, const T* u, const T* /*p*/, const T& /*t*/, T* out) const {
    out[0] = u[0] * u[0];
    return true;
  }
};

}  // namespace

BuiltinProblem MakeCartPole() {
  Phase ph("cart-pole", 4, 1);
  ph.state_names = {"q1", "q2", "q1_dot", "q2_dot"};
  ph.control_names = {"u"};
  ph.x_lower[0] = -kMaxDistance;
  ph.x_upper[0] = kMaxDistance;
  ph.u_lower[0] = -kMaxForce;
  ph.u_upper[0] = kMaxForce;
  ph.tf = EndpointBounds::Fixed(kDuration);
  const Eigen::Vector4d start(0.0, 0.0, 0.0, 0.0), end(kDistance, M_PI, 0.0, 0.0);
  ph.x0_lower = ph.x0_upper = start;
  ph.xf_lower = ph.xf_upper = end;
  ph.x0_guess = start;
  ph.xf_guess = end;
  ph.tf_guess = kDuration;
  ph.dynamics = MakePointFunction<4, 1, 0>(Dynamics{}, 4);
  ph.lagrange = MakePointFunction<4, 1, 0>(Effort{}, 1);

  BuiltinProblem b;
  b.name = "cart-pole";
  b.description = "cart-pole swing-up, minimum effort (Kelly 2017 §6)";
  b.problem.name = b.name;
  b.problem.phases.push_back(ph);
  b.reference_source = "none published; self-convergence (N vs 2N)";
  b.default_intervals = 50;
  return b;
}

}  // namespace sotp::examples
