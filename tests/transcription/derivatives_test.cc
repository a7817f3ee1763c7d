// Exact derivatives of the transcribed NLP against central finite differences
// (sparse::CheckDerivatives), where the built-in problems do not reach: dynamics, integrand and
// path constraints that depend on time, with both t0 and tf free, so that every term of the
// time scaling F = (tf - t0) f(x, u, p, t0 + sigma (tf - t0)) and its Hessian is exercised;
// static parameters; Mayer and boundary functions of both ends; a general (non-continuity)
// linkage; run-time dimensions whose packed inputs need several Jet chunks; and a function
// with hand-written derivatives. tests/sparse checks the built-in problems themselves.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "sotp/core/autodiff.h"
#include "sotp/core/point_function.h"
#include "sotp/core/sparse/derivative_check.h"
#include "sotp/transcription/transcription.h"

namespace sotp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Phase A: nx = 2, nu = 1, np = 1, compile-time dimensions (one Jet pass).
struct DynA {
  template <typename T>
  bool operator()(const T* x, const T* u, const T* p, const T& t, T* xdot) const {
    using std::cos;
    using std::sin;
    xdot[0] = x[1] * sin(t) + p[0] * u[0];
    xdot[1] = cos(t * x[0]) + u[0] * u[0] * t + p[0] * t * t;
    return true;
  }
};
struct LagA {
  template <typename T>
  bool operator()(const T* x, const T* u, const T* p, const T& t, T* out) const {
    using std::exp;
    out[0] = (u[0] * u[0] + x[0] * x[0]) * exp(0.3 * t) + p[0] * t;
    return true;
  }
};
struct PathA {
  template <typename T>
  bool operator()(const T* x, const T* u, const T*, const T& t, T* out) const {
    out[0] = x[0] * t + u[0] * t * t;
    out[1] = x[1] * x[1] - t;
    return true;
  }
};
struct MayerA {
  template <typename T>
  bool operator()(const T* x0, const T& t0, const T* xf, const T& tf, const T* p, T* out) const {
    out[0] = tf * tf + xf[0] * t0 + p[0] * p[0] * x0[1];
    return true;
  }
};
struct BoundaryA {
  template <typename T>
  bool operator()(const T* x0, const T& t0, const T* xf, const T& tf, const T* p, T* out) const {
    out[0] = x0[0] * tf - xf[1] * t0;
    out[1] = xf[0] * xf[1] + p[0] * (tf - t0);
    return true;
  }
};

// Phase B: nx = 5, nu = 2, np = 1 with run-time dimensions: point functions take 9 inputs and
// event functions 13, more than one chunk of 8 Jet directions.
struct DynB {
  template <typename T>
  bool operator()(const T* x, const T* u, const T* p, const T& t, T* xdot) const {
    using std::sin;
    xdot[0] = x[1] + t * x[4];
    xdot[1] = u[0] * x[2] - sin(x[3] * t);
    xdot[2] = x[0] * x[1] * u[1] + p[0];
    xdot[3] = u[1] * t * t - x[2];
    xdot[4] = p[0] * x[3] * u[0] + t;
    return true;
  }
};
struct LagB {
  template <typename T>
  bool operator()(const T* x, const T* u, const T* p, const T& t, T* out) const {
    out[0] = u[0] * u[1] * t + x[4] * x[0] * p[0] + x[2] * x[2] * x[3];
    return true;
  }
};
struct MayerB {
  template <typename T>
  bool operator()(const T* x0, const T& t0, const T* xf, const T& tf, const T* p, T* out) const {
    out[0] = xf[2] * xf[3] * tf + x0[4] * t0 * t0 + p[0] * xf[0];
    return true;
  }
};

// Linkage z = [xf_a (2), tf_a, p_a, x0_b (5), t0_b, p_b] (11 inputs).
struct Link {
  template <typename T>
  bool operator()(const T* z, T* out) const {
    out[0] = z[0] * z[2] - z[4] * z[9];  // xf_a[0] tf_a - x0_b[0] t0_b
    out[1] = z[1] - z[5] * z[3];         // xf_a[1] - x0_b[1] p_a
    out[2] = z[2] - z[9];                // tf_a - t0_b
    out[3] = z[10] * z[10] - z[3];       // p_b^2 - p_a
    return true;
  }
};

// Hand-written derivatives: out = [x0 * t^2 + u0^2] on z = [x (2), u (1), p (1), t].
class AnalyticPath final : public NlpFunction {
 public:
  int num_inputs() const override { return 5; }
  int num_outputs() const override { return 1; }
  bool Evaluate(const double* z, double* out) const override {
    out[0] = z[0] * z[4] * z[4] + z[2] * z[2];
    return true;
  }
  bool EvaluateJacobian(const double* z, double* out, double* jac) const override {
    Evaluate(z, out);
    jac[0] = z[4] * z[4];
    jac[1] = 0.0;
    jac[2] = 2.0 * z[2];
    jac[3] = 0.0;
    jac[4] = 2.0 * z[0] * z[4];
    return true;
  }
  bool HasHessian() const override { return true; }
  bool EvaluateHessian(const double* z, const double* w, double* hess) const override {
    for (int i = 0; i < 25; ++i) hess[i] = 0.0;
    hess[0 * 5 + 4] = hess[4 * 5 + 0] = w[0] * 2.0 * z[4];
    hess[2 * 5 + 2] = w[0] * 2.0;
    hess[4 * 5 + 4] = w[0] * 2.0 * z[0];
    return true;
  }
  std::vector<bool> JacobianStructure() const override { return {true, false, true, false, true}; }
};

Problem TimeDependentProblem() {
  Problem p;
  p.name = "time-dependent";
  Phase a("a", 2, 1, 1);
  a.t0 = EndpointBounds::Free(-1.0, 1.0);
  a.tf = EndpointBounds::Free(0.5, 3.0);
  a.t0_guess = -0.3;
  a.tf_guess = 1.4;
  a.p_lower = Eigen::VectorXd::Constant(1, -5.0);
  a.p_upper = Eigen::VectorXd::Constant(1, 5.0);
  a.p_guess = Eigen::VectorXd::Constant(1, 0.7);
  a.x0_lower = a.x0_upper = Eigen::Vector2d(0.2, -0.4);
  a.x0_guess = Eigen::Vector2d(0.2, -0.4);
  a.xf_guess = Eigen::Vector2d(0.9, 0.6);
  a.u_guess = Eigen::VectorXd::Constant(1, 0.3);
  a.dynamics = MakePointFunction<2, 1, 1>(DynA{}, 2);
  a.lagrange = MakePointFunction<2, 1, 1>(LagA{}, 1);
  a.mayer = MakeEventFunction<2, 1>(MayerA{}, 1);
  a.path.push_back({"path",
                    MakePointFunction<2, 1, 1>(PathA{}, 2),
                    Eigen::Vector2d(-10, -10),
                    Eigen::Vector2d(10, 10),
                    {"mixed", "speed"}});
  a.path.push_back({"analytic",
                    std::make_shared<AnalyticPath>(),
                    Eigen::VectorXd::Constant(1, -kInf),
                    Eigen::VectorXd::Constant(1, 50.0),
                    {}});
  a.boundary.push_back({"ends",
                        MakeEventFunction<2, 1>(BoundaryA{}, 2),
                        Eigen::Vector2d(-3, -3),
                        Eigen::Vector2d(3, 3),
                        {}});

  Phase b("b", 5, 2, 1);
  b.t0 = EndpointBounds::Free(0.5, 3.0);
  b.tf = EndpointBounds::Free(1.0, 6.0);
  b.t0_guess = 1.4;
  b.tf_guess = 2.9;
  b.p_guess = Eigen::VectorXd::Constant(1, -0.4);
  b.x0_guess = Eigen::VectorXd::LinSpaced(5, 0.1, 0.9);
  b.xf_guess = Eigen::VectorXd::LinSpaced(5, -0.5, 1.3);
  b.u_guess = Eigen::Vector2d(0.25, -0.6);
  b.dynamics = MakePointFunction(DynB{}, 5, 2, 1, 5);
  b.lagrange = MakePointFunction(LagB{}, 5, 2, 1, 1);
  b.mayer = MakeEventFunction(MayerB{}, 5, 1, 1);

  p.phases = {a, b};
  Linkage l;
  l.continuity = false;
  l.function = {"link",
                MakeAutoDiff<0>(Link{}, 11, 4),
                Eigen::VectorXd::Zero(4),
                Eigen::VectorXd::Zero(4),
                {}};
  p.linkages.push_back(l);
  return p;
}

// A point off the guess, inside the bounds, with every variable moved by a different amount.
Eigen::VectorXd Scrambled(const Nlp& nlp, double amplitude) {
  Eigen::VectorXd x = nlp.initial_point();
  for (int j = 0; j < x.size(); ++j) x[j] += amplitude * std::cos(0.37 + 1.3 * j * j);
  return x.cwiseMax(nlp.variable_lower()).cwiseMin(nlp.variable_upper());
}

class TimeDependentDerivatives : public ::testing::TestWithParam<TranscriptionKind> {};

TEST_P(TimeDependentDerivatives, JacobianAndHessianMatchFiniteDifferences) {
  const Problem problem = TimeDependentProblem();
  auto cp = MakeTranscription(GetParam())
                ->Build(problem, {Mesh::FromPoints({0, 0.3, 0.5, 1}), Mesh::Uniform(3)});
  Nlp& nlp = cp->nlp();
  ASSERT_TRUE(nlp.has_hessian());
  for (const Eigen::VectorXd& x : {nlp.initial_point(), Scrambled(nlp, 0.2)}) {
    const sparse::DerivativeCheckReport report = sparse::CheckDerivatives(nlp, x);
    SCOPED_TRACE(report.ToString());
    EXPECT_TRUE(report.passed(1e-6));
    EXPECT_TRUE(report.hessian_checked);
    EXPECT_GT(report.num_jacobian_entries, 0);
    EXPECT_GT(report.num_hessian_entries, 0);
    EXPECT_EQ(report.num_pattern_errors_jacobian, 0);
    EXPECT_EQ(report.num_pattern_errors_hessian, 0);
  }
}

TEST_P(TimeDependentDerivatives, CheckerCatchesAWrongHessian) {
  // The check above must be able to fail: a function whose Hessian is off by a factor.
  class WrongHessian final : public NlpFunction {
   public:
    int num_inputs() const override { return 5; }
    int num_outputs() const override { return 1; }
    bool Evaluate(const double* z, double* out) const override {
      out[0] = z[0] * z[0] * z[4];
      return true;
    }
    bool EvaluateJacobian(const double* z, double* out, double* jac) const override {
      Evaluate(z, out);
      jac[0] = 2 * z[0] * z[4];
      jac[1] = jac[2] = jac[3] = 0.0;
      jac[4] = z[0] * z[0];
      return true;
    }
    bool HasHessian() const override { return true; }
    bool EvaluateHessian(const double* z, const double* w, double* hess) const override {
      for (int i = 0; i < 25; ++i) hess[i] = 0.0;
      hess[0] = w[0] * 2.2 * z[4];  // should be 2 z[4]
      hess[4] = hess[20] = w[0] * 2 * z[0];
      return true;
    }
  };
  Problem problem = TimeDependentProblem();
  problem.phases[0].path.push_back({"wrong",
                                    std::make_shared<WrongHessian>(),
                                    Eigen::VectorXd::Constant(1, -kInf),
                                    Eigen::VectorXd::Constant(1, kInf),
                                    {}});
  auto cp = MakeTranscription(GetParam())->Build(problem, {Mesh::Uniform(3), Mesh::Uniform(3)});
  const sparse::DerivativeCheckReport report =
      sparse::CheckDerivatives(cp->nlp(), Scrambled(cp->nlp(), 0.2));
  EXPECT_LT(report.max_rel_error_jacobian, 1e-6) << report.ToString();
  EXPECT_GT(report.max_rel_error_hessian, 1e-3) << report.ToString();
}

// Radau on hp meshes: every interval its own degree (1 to 6), in both phases, with the path
// constraints, the free times, the Lagrange quadrature per degree and the last node's
// extrapolated control of a degree-1 and a degree-4 last interval.
TEST(MixedDegreeDerivatives, JacobianAndHessianMatchFiniteDifferences) {
  const Problem problem = TimeDependentProblem();
  Mesh a = Mesh::FromPoints({0, 0.3, 0.5, 0.6, 1});
  a.degree = {2, 5, 3, 1};
  Mesh b = Mesh::Uniform(3);
  b.degree = {6, 1, 4};
  auto cp = MakeTranscription(TranscriptionKind::kRadau)->Build(problem, {a, b});
  Nlp& nlp = cp->nlp();
  EXPECT_EQ(cp->num_points(0), 2 + 5 + 3 + 1 + 1);
  EXPECT_EQ(cp->num_points(1), 6 + 1 + 4 + 1);
  for (const Eigen::VectorXd& x : {nlp.initial_point(), Scrambled(nlp, 0.2)}) {
    const sparse::DerivativeCheckReport report = sparse::CheckDerivatives(nlp, x);
    SCOPED_TRACE(report.ToString());
    EXPECT_TRUE(report.passed(1e-6));
    EXPECT_TRUE(report.hessian_checked);
    EXPECT_EQ(report.num_pattern_errors_jacobian, 0);
    EXPECT_EQ(report.num_pattern_errors_hessian, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, TimeDependentDerivatives,
                         ::testing::ValuesIn(TranscriptionKinds()), [](const auto& param_info) {
                           std::string n = ToString(param_info.param);
                           for (char& c : n) {
                             if (c == '-') c = '_';
                           }
                           return n;
                         });

}  // namespace
}  // namespace sotp
