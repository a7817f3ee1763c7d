#pragma once
/// @file sparse_test_problems.h
/// Hand-built NLPs for the tests and benchmarks of core/sparse: a Hermite-Simpson transcription
/// of the cart-pole swing-up (the banded, block-structured Jacobian of a collocation method) and
/// small functions with planted derivative and pattern errors.

#include <Eigen/Core>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "sotp/core/autodiff.h"
#include "sotp/core/nlp.h"

namespace sotp::sparse::testing {

/// Cart-pole dynamics qdot = f(q, u), q = (cart position, pole angle, cart velocity, pole rate).
/// Masses 1 kg (cart) and 0.3 kg (pole), pole length 0.5 m, g = 9.81 m/s^2.
template <typename T>
void CartPoleDynamics(const T* q, const T& u, T* qdot) {
  using std::cos;
  using std::sin;
  const double mc = 1.0, mp = 0.3, l = 0.5, g = 9.81;
  const T s = sin(q[1]), c = cos(q[1]);
  const T den = mc + mp * s * s;
  qdot[0] = q[2];
  qdot[1] = q[3];
  qdot[2] = (u + mp * s * (l * q[3] * q[3] + g * c)) / den;
  qdot[3] = (-u * c - mp * l * q[3] * q[3] * c * s - (mc + mp) * g * s) / (l * den);
}

/// Compressed Hermite-Simpson defect of one interval of length h, on
/// z = (q_k[4], u_k, q_{k+1}[4], u_{k+1}, u_mid): 4 outputs.
struct HermiteSimpsonDefect {
  double h;
  template <typename T>
  bool operator()(const T* z, T* out) const {
    const T* qk = z;
    const T* qn = z + 5;
    T fk[4], fn[4], qm[4], fm[4];
    CartPoleDynamics(qk, z[4], fk);
    CartPoleDynamics(qn, z[9], fn);
    for (int i = 0; i < 4; ++i) qm[i] = 0.5 * (qk[i] + qn[i]) + (h / 8.0) * (fk[i] - fn[i]);
    CartPoleDynamics(qm, z[10], fm);
    for (int i = 0; i < 4; ++i) out[i] = qn[i] - qk[i] - (h / 6.0) * (fk[i] + 4.0 * fm[i] + fn[i]);
    return true;
  }
};

/// Simpson quadrature of u^2 over one interval, on z = (u_k, u_mid, u_{k+1}).
struct EffortQuadrature {
  double h;
  template <typename T>
  bool operator()(const T* z, T* out) const {
    out[0] = (h / 6.0) * (z[0] * z[0] + 4.0 * z[1] * z[1] + z[2] * z[2]);
    return true;
  }
};

/// A path inequality per node: cart velocity^2 + (u / 10)^2 <= 9, on z = (qdot_k, u_k).
struct SpeedLimit {
  template <typename T>
  bool operator()(const T* z, T* out) const {
    out[0] = z[0] * z[0] + 0.01 * z[1] * z[1];
    return true;
  }
};

/// Extra rows to plant in the cart-pole NLP.
struct CartPoleExtras {
  bool duplicate_defect = false;  ///< row "duplicate of defect[10].theta" (same terms)
  bool summed_defect = false;     ///< row "defect[3].x + defect[4].x"
};

/// Cart-pole swing-up, final time 2 s, N intervals of Hermite-Simpson (6N + 5 variables,
/// 4N + 8 equalities, N + 1 inequalities). The initial point is a poor guess: states linear
/// from rest to the upright target, controls zero. Variables are labelled "node k.q.x" etc.
inline std::unique_ptr<Nlp> MakeCartPoleNlp(int num_intervals, CartPoleExtras extras = {}) {
  auto nlp = std::make_unique<Nlp>();
  const int N = num_intervals;
  const double T = 2.0, h = T / N, inf = INFINITY;
  const Eigen::Vector4d q_final(1.0, M_PI, 0.0, 0.0);
  std::vector<int> q(N + 1), u(N + 1), um(N);
  for (int k = 0; k <= N; ++k) {
    const double s = static_cast<double>(k) / N;
    q[k] = nlp->AddVariables(
        "node " + std::to_string(k) + ".q", 4, Eigen::Vector4d(-2.0, -inf, -inf, -inf),
        Eigen::Vector4d(2.0, inf, inf, inf), s * q_final, {"x", "theta", "xdot", "thetadot"});
    u[k] =
        nlp->AddVariables("node " + std::to_string(k) + ".u", 1, Eigen::VectorXd::Constant(1, -20),
                          Eigen::VectorXd::Constant(1, 20), Eigen::VectorXd::Zero(1), {"force"});
  }
  for (int k = 0; k < N; ++k) {
    um[k] = nlp->AddVariables("interval " + std::to_string(k) + ".u_mid", 1,
                              Eigen::VectorXd::Constant(1, -20), Eigen::VectorXd::Constant(1, 20),
                              Eigen::VectorXd::Zero(1), {"force"});
  }
  const char* names[4] = {"x", "theta", "xdot", "thetadot"};
  auto defect = MakeAutoDiff<11>(HermiteSimpsonDefect{h}, 11, 4);
  auto effort = MakeAutoDiff<3>(EffortQuadrature{h}, 3, 1);
  auto speed = MakeAutoDiff<2>(SpeedLimit{}, 2, 1);
  std::vector<std::vector<int>> defect_rows(N, std::vector<int>(4));
  std::vector<int> defect_fn(N);
  for (int k = 0; k < N; ++k) {
    std::vector<int> in;
    for (int i = 0; i < 4; ++i) in.push_back(q[k] + i);
    in.push_back(u[k]);
    for (int i = 0; i < 4; ++i) in.push_back(q[k + 1] + i);
    in.push_back(u[k + 1]);
    in.push_back(um[k]);
    const std::string tag = "interval " + std::to_string(k);
    defect_fn[k] = nlp->AddFunction(defect, in, tag + " dynamics");
    for (int i = 0; i < 4; ++i) {
      defect_rows[k][i] =
          nlp->AddConstraint(0.0, 0.0, "defect[" + std::to_string(k) + "]." + names[i]);
      nlp->AddTerm(defect_rows[k][i], defect_fn[k], i, 1.0);
    }
    const int fe = nlp->AddFunction(effort, {u[k], um[k], u[k + 1]}, tag + " effort");
    nlp->AddObjectiveTerm(fe, 0, 1.0);
  }
  for (int k = 0; k <= N; ++k) {
    const int fs =
        nlp->AddFunction(speed, {q[k] + 2, u[k]}, "node " + std::to_string(k) + " speed");
    const int r = nlp->AddConstraint(-inf, 9.0, "speed limit[" + std::to_string(k) + "]");
    nlp->AddTerm(r, fs, 0, 1.0);
  }
  for (int i = 0; i < 4; ++i) {
    const int r0 = nlp->AddConstraint(0.0, 0.0, std::string("initial.") + names[i]);
    nlp->AddLinearTerm(r0, q[0] + i, 1.0);
    const int r1 = nlp->AddConstraint(q_final[i], q_final[i], std::string("final.") + names[i]);
    nlp->AddLinearTerm(r1, q[N] + i, 1.0);
  }
  if (extras.duplicate_defect && N > 10) {
    const int r = nlp->AddConstraint(0.0, 0.0, "duplicate of defect[10].theta");
    nlp->AddTerm(r, defect_fn[10], 1, 1.0);
  }
  if (extras.summed_defect && N > 4) {
    const int r = nlp->AddConstraint(0.0, 0.0, "defect[3].x + defect[4].x");
    nlp->AddTerm(r, defect_fn[3], 0, 1.0);
    nlp->AddTerm(r, defect_fn[4], 0, 1.0);
  }
  nlp->Finalize();
  return nlp;
}

/// A deterministic point near the initial guess (so derivatives are generic, not at zeros).
inline Eigen::VectorXd PerturbedPoint(const Nlp& nlp, double amplitude = 0.1) {
  Eigen::VectorXd x = nlp.initial_point();
  for (int j = 0; j < x.size(); ++j) x[j] += amplitude * std::sin(1.0 + 0.7 * j);
  return x.cwiseMax(nlp.variable_lower()).cwiseMin(nlp.variable_upper());
}

/// g(z) = (z0 z1 + sin z2, exp(0.1 z0) z2) with optional planted errors: a wrong Jacobian entry
/// d g1 / d z2 (times 1.1), a wrong Hessian entry (d^2 g0 / dz0 dz1 reported as 2 instead of 1),
/// or a structure that hides d g0 / d z2.
class PlantedFunction final : public NlpFunction {
 public:
  struct Errors {
    bool jacobian = false;
    bool hessian = false;
    bool structure = false;
  };
  explicit PlantedFunction(Errors errors) : errors_(errors) {}
  int num_inputs() const override { return 3; }
  int num_outputs() const override { return 2; }
  bool Evaluate(const double* z, double* out) const override {
    out[0] = z[0] * z[1] + std::sin(z[2]);
    out[1] = std::exp(0.1 * z[0]) * z[2];
    return true;
  }
  bool EvaluateJacobian(const double* z, double* out, double* jac) const override {
    Evaluate(z, out);
    const double e = std::exp(0.1 * z[0]);
    jac[0] = z[1];
    jac[1] = z[0];
    jac[2] = errors_.structure ? 0.0 : std::cos(z[2]);
    jac[3] = 0.1 * e * z[2];
    jac[4] = 0.0;
    jac[5] = errors_.jacobian ? 1.1 * e : e;
    return true;
  }
  bool HasHessian() const override { return true; }
  bool EvaluateHessian(const double* z, const double* w, double* hess) const override {
    const double e = std::exp(0.1 * z[0]);
    const double h01 = errors_.hessian ? 2.0 : 1.0;
    const double H[9] = {
        w[1] * 0.01 * e * z[2], w[0] * h01, w[1] * 0.1 * e,        w[0] * h01, 0.0, 0.0,
        w[1] * 0.1 * e,         0.0,        -w[0] * std::sin(z[2])};
    std::copy(H, H + 9, hess);
    return true;
  }
  std::vector<bool> JacobianStructure() const override {
    return {true, true, !errors_.structure, true, false, true};
  }

 private:
  Errors errors_;
};

/// Nlp with variables v = (a, b, c) and rows "plant.first", "plant.second" from PlantedFunction,
/// the objective being the first output.
inline std::unique_ptr<Nlp> MakePlantedNlp(PlantedFunction::Errors errors) {
  auto nlp = std::make_unique<Nlp>();
  const double inf = INFINITY;
  nlp->AddVariables("v", 3, Eigen::Vector3d::Constant(-inf), Eigen::Vector3d::Constant(inf),
                    Eigen::Vector3d(0.3, -0.7, 1.2), {"a", "b", "c"});
  const int f = nlp->AddFunction(std::make_shared<PlantedFunction>(errors), {0, 1, 2}, "plant");
  const int r0 = nlp->AddConstraint(0.0, 0.0, "plant.first");
  const int r1 = nlp->AddConstraint(-1.0, 1.0, "plant.second");
  nlp->AddTerm(r0, f, 0, 1.0);
  nlp->AddTerm(r1, f, 1, 1.0);
  nlp->AddObjectiveTerm(f, 0, 1.0);
  nlp->Finalize();
  return nlp;
}

}  // namespace sotp::sparse::testing
