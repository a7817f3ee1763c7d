// The transcriptions added after trapezoidal and separated Hermite–Simpson:
//  - hermite-simpson-compressed: the same NLP solution as the separated form (the two are the
//    same equations with the midpoint state substituted), on fewer variables and rows, so the
//    same fourth order at the collocation points;
//  - radau of degree K: LGR quadrature exact to degree 2K - 2 and no further, Lagrange
//    interpolants exact on polynomials of degree K, order 2K - 1 at the nodes on lq-scalar
//    (x* = sinh(1 - t) / sinh 1), exponential convergence of J in K on a fixed mesh;
//  - both: a path constraint (Bryson–Denham's state limit written as one) reaches J* = 4.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fitted_order.h"
#include "sotp/core/errors.h"
#include "sotp/core/point_function.h"
#include "sotp/examples/problems.h"
#include "sotp/solvers/registry.h"
#include "sotp/transcription/error_estimate.h"
#include "sotp/transcription/transcription.h"

namespace sotp {
namespace {

constexpr TranscriptionKind kRadau = TranscriptionKind::kRadau;
constexpr TranscriptionKind kHSC = TranscriptionKind::kHermiteSimpsonCompressed;

struct MethodRun {
  double objective = 0.0;
  Solution solution;
  SolveResult result;
  int variables = 0, constraints = 0;
};

MethodRun SolveWith(const Problem& problem, TranscriptionKind kind, int degree,
                    const std::vector<Mesh>& meshes) {
  auto cp = MakeTranscription(kind, degree)->Build(problem, meshes);
  SolverOptions options;
  options.tolerance = 1e-13;
  options.constraint_tolerance = 1e-13;
  MethodRun run;
  run.result = MakeSolver("ipopt")->Solve(cp->nlp(), options);
  EXPECT_TRUE(run.result.success()) << run.result.FullReport();
  run.objective = cp->Objective(run.result.x);
  run.solution = cp->Reconstruct(run.result.x);
  run.variables = cp->nlp().num_variables();
  run.constraints = cp->nlp().num_constraints();
  return run;
}

using testing_support::FittedOrder;

double MaxNodeError(const PhaseSolution& ps) {
  double worst = 0.0;
  for (int k = 0; k <= ps.intervals(); ++k) {
    worst = std::max(worst, std::abs(ps.x(0, k) - examples::LqScalarExactState(ps.t[k])));
  }
  return worst;
}

TEST(Radau, QuadratureIsExactToDegree2KMinus2Only) {
  for (int K = 1; K <= 8; ++K) {
    const auto tr = MakeTranscription(kRadau, K);
    EXPECT_EQ(tr->degree(), K);
    EXPECT_EQ(tr->order(), 2 * K - 1);
    std::vector<double> s{0.0};
    for (double v : tr->InteriorPoints()) s.push_back(v);
    s.push_back(1.0);
    const std::vector<double> w = tr->QuadratureWeights(1.0);
    ASSERT_EQ(w.size(), s.size());
    EXPECT_EQ(w.back(), 0.0);  // the interval's end is not a collocation point
    for (int d = 0; d <= 2 * K - 1; ++d) {
      double q = 0.0;
      for (size_t j = 0; j < s.size(); ++j) q += w[j] * std::pow(s[j], d);
      if (d <= 2 * K - 2) {
        EXPECT_NEAR(q, 1.0 / (d + 1), 1e-14) << "K " << K << " degree " << d;
      } else {
        EXPECT_GT(std::abs(q - 1.0 / (d + 1)), 1e-12) << "K " << K << " degree " << d;
      }
    }
    for (size_t j = 1; j < s.size(); ++j) EXPECT_GT(s[j], s[j - 1]);
  }
  // The published 3-point LGR nodes on [-1, 1]: -1, (1 - sqrt 6)/5, (1 + sqrt 6)/5.
  const auto tr = MakeTranscription(kRadau, 3);
  const std::vector<double> in = tr->InteriorPoints();
  EXPECT_NEAR(2 * in[0] - 1, (1 - std::sqrt(6.0)) / 5, 1e-15);
  EXPECT_NEAR(2 * in[1] - 1, (1 + std::sqrt(6.0)) / 5, 1e-15);
}

TEST(Radau, DegreeIsValidated) {
  EXPECT_THROW(MakeTranscription(kRadau, -1), InputError);
  EXPECT_THROW(MakeTranscription(kRadau, 31), InputError);
  EXPECT_EQ(MakeTranscription(kRadau, 0)->degree(), kDefaultRadauDegree);
  EXPECT_EQ(MakeTranscription(TranscriptionKind::kHermiteSimpson, 7)->degree(), 0);
}

TEST(Radau, LastNodeControlIsTheExtrapolationWithoutBounds) {
  // double-integrator has |u| <= 1: every collocated control keeps the bound, the phase's last
  // node (no collocation point) is a row tying it to the last interval's polynomial.
  const examples::BuiltinProblem bp = examples::MakeDoubleIntegrator();
  const auto cp = MakeTranscription(kRadau, 3)->Build(bp.problem, {Mesh::Uniform(4)});
  const Nlp& nlp = cp->nlp();
  const int last = cp->num_points(0) - 1;
  EXPECT_EQ(last, 4 * 3);
  EXPECT_EQ(cp->node_point(4), last);
  for (int pt = 0; pt < last; ++pt) {
    EXPECT_EQ(nlp.variable_upper()[cp->control_index(0, pt)], bp.problem.phases[0].u_upper[0]);
  }
  EXPECT_TRUE(std::isinf(nlp.variable_upper()[cp->control_index(0, last)]));
  // At the solution the end control is the quadratic through the last interval's 3 LGR
  // controls, evaluated at its end.
  const MethodRun run = SolveWith(bp.problem, kRadau, 3, {Mesh::Uniform(4)});
  const PhaseSolution& ps = run.solution.phases[0];
  const std::vector<double> s = {0.0, ps.interior[0], ps.interior[1]};
  const std::vector<double> v = {ps.u(0, 3), ps.uc(0, 6), ps.uc(0, 7)};
  double end = 0.0;
  for (int j = 0; j < 3; ++j) {
    double l = 1.0;
    for (int m = 0; m < 3; ++m) {
      if (m != j) l *= (1.0 - s[m]) / (s[j] - s[m]);
    }
    end += l * v[j];
  }
  EXPECT_NEAR(ps.u(0, 4), end, 1e-8);
}

TEST(Radau, InterpolantsReproduceADegreeKPolynomial) {
  // Samples of x(t) = sum c_i t^i (degree K) at the nodes and interior points of a nonuniform
  // mesh on [0.5, 2.5]: State, StateRate, StateAcceleration and Control are exact.
  const int K = 4;
  const auto tr = MakeTranscription(kRadau, K);
  const std::vector<double> c = {0.3, -1.0, 0.7, 0.25, -0.4};
  auto x = [&](double t, int d) {
    double v = 0.0;
    for (int i = d; i <= K; ++i) {
      double f = 1.0;
      for (int j = 0; j < d; ++j) f *= i - j;
      v += c[i] * f * std::pow(t, i - d);
    }
    return v;
  };
  PhaseSolution ps;
  ps.kind = kRadau;
  ps.mesh = Mesh::FromPoints({0.0, 0.2, 0.7, 1.0});
  ps.t0 = 0.5;
  ps.tf = 2.5;
  ps.interior = tr->InteriorPoints();
  const int n = ps.mesh.intervals(), m = K - 1;
  ps.t.resize(n + 1);
  ps.x.resize(1, n + 1);
  ps.u.resize(1, n + 1);
  ps.f.resize(1, n + 1);
  ps.xc.resize(1, n * m);
  ps.uc.resize(1, n * m);
  ps.fc.resize(1, n * m);
  for (int k = 0; k <= n; ++k) {
    ps.t[k] = ps.t0 + ps.mesh.tau[k] * (ps.tf - ps.t0);
    ps.x(0, k) = ps.u(0, k) = x(ps.t[k], 0);
  }
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < m; ++j) {
      const double t = ps.t[k] + ps.interior[j] * (ps.t[k + 1] - ps.t[k]);
      ps.xc(0, k * m + j) = ps.uc(0, k * m + j) = x(t, 0);
    }
  }
  for (int i = 0; i <= 200; ++i) {
    const double t = ps.t0 + i / 200.0 * (ps.tf - ps.t0);
    EXPECT_NEAR(ps.State(t)[0], x(t, 0), 1e-12) << t;
    EXPECT_NEAR(ps.Control(t)[0], x(t, 0), 1e-12) << t;
    EXPECT_NEAR(ps.StateRate(t)[0], x(t, 1), 1e-10) << t;
    EXPECT_NEAR(ps.StateAcceleration(t)[0], x(t, 2), 1e-8) << t;
  }
}

// Measured on this build (Ipopt, tol 1e-13), max node error on lq-scalar:
//   K = 1, N = 10, 20, 40, 80: 4.4e-5, 1.1e-5, 2.8e-6, 6.9e-7      fitted order 2.00
//   K = 2, N = 4, 8, 16, 32:   3.7e-7, 2.4e-8, 1.5e-9, 9.4e-11     fitted order 3.98
//   K = 3, N = 2, 4, 8:        6.3e-9, 9.9e-11, 1.6e-12            fitted order 5.98
//   (K = 4 reaches 4.5e-12 at N = 2 and round-off at N = 4: no order can be fitted)
// Radau IIA collocation of an ODE is of order 2K - 1 at the nodes; on this linear-quadratic
// problem the discrete optimality system converges one order faster (2K) -- measured, not
// assumed: the test asserts at least 2K - 1 and at most 2K (each +-0.5).
struct RadauOrderCase {
  int K;
  std::vector<int> meshes;
};

class RadauOrder : public ::testing::TestWithParam<RadauOrderCase> {};

TEST_P(RadauOrder, NodeErrorFallsLikeH2KMinus1OnLqScalar) {
  const RadauOrderCase c = GetParam();
  const examples::BuiltinProblem bp = examples::MakeLqScalar();
  std::vector<double> errors;
  std::string table;
  for (int n : c.meshes) {
    const MethodRun run = SolveWith(bp.problem, kRadau, c.K, {Mesh::Uniform(n)});
    errors.push_back(MaxNodeError(run.solution.phases[0]));
    char line[96];
    std::snprintf(line, sizeof(line), "  N = %2d: max node error %.3e\n", n, errors.back());
    table += line;
  }
  const double order = FittedOrder(c.meshes, errors);
  RecordProperty("fitted_order", std::to_string(order));
  EXPECT_GT(order, 2 * c.K - 1 - 0.5) << "K = " << c.K << "\n" << table;
  EXPECT_LT(order, 2 * c.K + 0.5) << "K = " << c.K << "\n" << table;
  std::printf("radau K = %d: fitted node order %.2f\n%s", c.K, order, table.c_str());
}

INSTANTIATE_TEST_SUITE_P(Degrees, RadauOrder,
                         ::testing::Values(RadauOrderCase{1, {10, 20, 40, 80}},
                                           RadauOrderCase{2, {4, 8, 16, 32}},
                                           RadauOrderCase{3, {2, 4, 8}}),
                         [](const auto& param_info) {
                           return "K" + std::to_string(param_info.param.K);
                         });

TEST(Radau, ObjectiveConvergesExponentiallyInTheDegree) {
  // One interval, K = 1..8: |J - coth(1)/2| falls by at least 10x per added point until it
  // reaches 1e-12 (p-refinement on a smooth problem).
  const examples::BuiltinProblem bp = examples::MakeLqScalar();
  const double exact = 0.5 / std::tanh(1.0);
  double previous = 0.0;
  std::string table;
  for (int K = 1; K <= 8; ++K) {
    const MethodRun run = SolveWith(bp.problem, kRadau, K, {Mesh::Uniform(1)});
    const double e = std::abs(run.objective - exact) / exact;
    char line[64];
    std::snprintf(line, sizeof(line), "  K = %d: relative J error %.3e\n", K, e);
    table += line;
    if (K > 1 && previous > 1e-12) {
      EXPECT_LT(e, previous / 10.0) << table;
    }
    previous = e;
  }
  EXPECT_LT(previous, 1e-12) << table;
  std::printf("radau, one interval:\n%s", table.c_str());
}

TEST(HermiteSimpsonCompressed, SameSolutionAsSeparatedOnFewerVariables) {
  for (const std::string name : {"lq-scalar", "bryson-denham", "brachistochrone", "cart-pole"}) {
    const examples::BuiltinProblem bp = examples::MakeProblem(name);
    const int n = 20;
    const MethodRun sep =
        SolveWith(bp.problem, TranscriptionKind::kHermiteSimpson, 0, {Mesh::Uniform(n)});
    const MethodRun com = SolveWith(bp.problem, kHSC, 0, {Mesh::Uniform(n)});
    const Phase& ph = bp.problem.phases[0];
    EXPECT_NEAR(com.objective, sep.objective, 1e-8 * std::abs(sep.objective)) << name;
    EXPECT_EQ(com.variables, sep.variables - n * ph.nx) << name;
    int bounded = 0;  // state bounds become rows at the midpoints
    for (int i = 0; i < ph.nx; ++i) {
      bounded += std::isfinite(ph.x_lower[i]) || std::isfinite(ph.x_upper[i]);
    }
    EXPECT_EQ(com.constraints, sep.constraints - n * ph.nx + n * bounded) << name;
    // The reconstructed midpoint is the separated NLP's midpoint variable.
    const PhaseSolution& a = sep.solution.phases[0];
    const PhaseSolution& b = com.solution.phases[0];
    ASSERT_EQ(b.xm.cols(), n);
    EXPECT_LT((a.xm - b.xm).lpNorm<Eigen::Infinity>(), 1e-6 * (1 + a.xm.lpNorm<Eigen::Infinity>()))
        << name;
    EXPECT_LT((a.um - b.um).lpNorm<Eigen::Infinity>(), 1e-5 * (1 + a.um.lpNorm<Eigen::Infinity>()))
        << name;
  }
}

TEST(HermiteSimpsonCompressed, FourthOrderAtNodesOnLqScalar) {
  const examples::BuiltinProblem bp = examples::MakeLqScalar();
  const std::vector<int> meshes = {5, 10, 20, 40};
  std::vector<double> errors;
  for (int n : meshes) {
    errors.push_back(
        MaxNodeError(SolveWith(bp.problem, kHSC, 0, {Mesh::Uniform(n)}).solution.phases[0]));
  }
  EXPECT_NEAR(FittedOrder(meshes, errors), 4.0, 0.5);
}

// Bryson–Denham with x <= 1/9 as a path constraint instead of a state bound.
struct Position {
  template <typename T>
  bool operator()(const T* x, const T*, const T*, const T&, T* out) const {
    out[0] = x[0];
    return true;
  }
};

TEST(NewMethods, PathConstraintReachesBrysonDenhamOptimum) {
  examples::BuiltinProblem bp = examples::MakeBrysonDenham();
  Phase& ph = bp.problem.phases[0];
  ph.x_upper[0] = std::numeric_limits<double>::infinity();
  ph.path.push_back({"x limit",
                     MakePointFunction<2, 1, 0>(Position{}, 1),
                     Eigen::VectorXd::Constant(1, -std::numeric_limits<double>::infinity()),
                     Eigen::VectorXd::Constant(1, 1.0 / 9.0),
                     {"x"}});
  for (TranscriptionKind kind : {kHSC, kRadau}) {
    const MethodRun run = SolveWith(bp.problem, kind, 0, {Mesh::Uniform(40)});
    EXPECT_NEAR(run.objective, 4.0, 4e-3) << ToString(kind);
    // The constraint holds at every node.
    EXPECT_LE(run.solution.phases[0].x.row(0).maxCoeff(), 1.0 / 9.0 + 1e-7) << ToString(kind);
  }
}

TEST(NewMethods, ErrorEstimateFallsUnderRefinement) {
  // The estimate uses each method's interpolants and quadrature: on lq-scalar it falls with h.
  const examples::BuiltinProblem bp = examples::MakeLqScalar();
  for (TranscriptionKind kind : {kHSC, kRadau}) {
    const auto tr = MakeTranscription(kind);
    double previous = 1.0;
    for (int n : {4, 8, 16}) {
      const MethodRun run = SolveWith(bp.problem, kind, 0, {Mesh::Uniform(n)});
      Solution s = run.solution;
      s.objective = run.objective;
      const double e = EstimateDiscretizationError(bp.problem, s, *tr).estimate;
      EXPECT_LT(e, previous / 8.0) << ToString(kind) << " N " << n;
      EXPECT_GT(e, 0.0);
      previous = e;
    }
  }
}

}  // namespace
}  // namespace sotp
