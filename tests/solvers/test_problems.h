#pragma once
/// @file test_problems.h
/// Small hand-built NLPs with known answers, shared by the solver tests. Each function returns a
/// finalized sotp::Nlp whose functions are templated functors differentiated by MakeAutoDiff
/// (so exact Hessians are available unless stated otherwise).

#include <Eigen/Dense>

#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "sotp/core/autodiff.h"
#include "sotp/core/nlp.h"

namespace sotp::testing {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A problem with its known optimum.
struct KnownProblem {
  std::string name;
  std::function<std::unique_ptr<Nlp>()> make;
  double objective;   ///< optimal objective
  Eigen::VectorXd x;  ///< optimal point (all variables, fixed ones included)
};

struct Hs071Objective {  // x0 x3 (x0 + x1 + x2) + x2
  template <typename T>
  bool operator()(const T* x, T* out) const {
    out[0] = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
    return true;
  }
};

struct Hs071Constraints {  // x0 x1 x2 x3 >= 25,  sum x^2 = 40
  template <typename T>
  bool operator()(const T* x, T* out) const {
    out[0] = x[0] * x[1] * x[2] * x[3];
    out[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
    return true;
  }
};

/// Hock-Schittkowski problem 71 (W. Hock, K. Schittkowski, Test Examples for Nonlinear
/// Programming Codes, 1981), the example of Ipopt's documentation. f* = 17.0140173.
inline std::unique_ptr<Nlp> MakeHs071() {
  auto nlp = std::make_unique<Nlp>();
  nlp->AddVariables("x", 4, Eigen::Vector4d::Constant(1.0), Eigen::Vector4d::Constant(5.0),
                    Eigen::Vector4d(1.0, 5.0, 5.0, 1.0));
  const int f = nlp->AddFunction(MakeAutoDiff<4>(Hs071Objective{}, 4, 1), {0, 1, 2, 3}, "obj");
  const int g = nlp->AddFunction(MakeAutoDiff<4>(Hs071Constraints{}, 4, 2), {0, 1, 2, 3}, "g");
  nlp->AddObjectiveTerm(f, 0, 1.0);
  nlp->AddTerm(nlp->AddConstraint(25.0, kInf, "product"), g, 0, 1.0);
  nlp->AddTerm(nlp->AddConstraint(40.0, 40.0, "sum_of_squares"), g, 1, 1.0);
  nlp->Finalize();
  return nlp;
}

inline Eigen::VectorXd Hs071Solution() {
  return Eigen::Vector4d(1.0, 4.74299963, 3.82114998, 1.37940829);
}

struct Rosenbrock {
  template <typename T>
  bool operator()(const T* x, T* out) const {
    out[0] = (1.0 - x[0]) * (1.0 - x[0]) + 100.0 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]);
    return true;
  }
};

struct SquaredNorm2 {
  template <typename T>
  bool operator()(const T* x, T* out) const {
    out[0] = x[0] * x[0] + x[1] * x[1];
    return true;
  }
};

struct Cube {
  template <typename T>
  bool operator()(const T* x, T* out) const {
    out[0] = x[0] * x[0] * x[0];
    return true;
  }
};

/// Rosenbrock's function with the nonlinear constraint x0^3 <= 1/8, from (-1.2, 1). The
/// constraint cuts the valley at x0 = 1/2: x* = (1/2, 1/4), f* = 1/4, with multiplier 4/3 (a
/// strictly active constraint; a constraint through the unconstrained minimum (1, 1) would be
/// degenerate, and an interior-point method only approaches it to ~sqrt(tol)).
inline std::unique_ptr<Nlp> MakeConstrainedRosenbrock() {
  auto nlp = std::make_unique<Nlp>();
  nlp->AddVariables("x", 2, Eigen::Vector2d::Constant(-kInf), Eigen::Vector2d::Constant(kInf),
                    Eigen::Vector2d(-1.2, 1.0));
  const int f = nlp->AddFunction(MakeAutoDiff<2>(Rosenbrock{}, 2, 1), {0, 1}, "rosenbrock");
  const int g = nlp->AddFunction(MakeAutoDiff<1>(Cube{}, 1, 1), {0}, "cube");
  nlp->AddObjectiveTerm(f, 0, 1.0);
  nlp->AddTerm(nlp->AddConstraint(-kInf, 0.125, "cube"), g, 0, 1.0);
  nlp->Finalize();
  return nlp;
}

/// 0.5 * ||z - a||^2 over a fixed-size vector.
template <int kN>
struct DistanceTo {
  Eigen::Matrix<double, kN, 1> a;
  template <typename T>
  bool operator()(const T* z, T* out) const {
    T s = 0.0 * z[0];
    for (int i = 0; i < kN; ++i) s += 0.5 * (z[i] - a[i]) * (z[i] - a[i]);
    out[0] = s;
    return true;
  }
};

/// min 0.5 ||x - a||^2 s.t. A x = b with linear constraint terms, plus (if `with_fixed`) a fifth
/// variable fixed by its bounds at 0.5 that appears in the objective and in the first row.
/// Solution x = a - A^T (A A^T)^{-1} (A a - b).
inline std::unique_ptr<Nlp> MakeEqualityQp(bool with_fixed) {
  auto nlp = std::make_unique<Nlp>();
  const Eigen::Vector4d a(1.0, 2.0, 3.0, 4.0);
  nlp->AddVariables("x", 4, Eigen::Vector4d::Constant(-kInf), Eigen::Vector4d::Constant(kInf),
                    Eigen::Vector4d::Zero());
  const int f = nlp->AddFunction(MakeAutoDiff<4>(DistanceTo<4>{a}, 4, 1), {0, 1, 2, 3}, "obj");
  nlp->AddObjectiveTerm(f, 0, 1.0);
  const int r0 = nlp->AddConstraint(1.0, 1.0, "sum");
  for (int j = 0; j < 4; ++j) nlp->AddLinearTerm(r0, j, 1.0);
  const int r1 = nlp->AddConstraint(0.5, 0.5, "difference");
  nlp->AddLinearTerm(r1, 0, 1.0);
  nlp->AddLinearTerm(r1, 2, -1.0);
  if (with_fixed) {
    // x4 = 0.5 enters row 0 (so x0 + .. + x3 = 0.5) and the objective (the constant
    // 0.5 (0.5 - 2)^2 = 1.125), and alone makes up a third row that only it affects.
    const int v =
        nlp->AddVariables("fixed", 1, Eigen::VectorXd::Constant(1, 0.5),
                          Eigen::VectorXd::Constant(1, 0.5), Eigen::VectorXd::Constant(1, 3.0));
    const int h = nlp->AddFunction(
        MakeAutoDiff<1>(DistanceTo<1>{Eigen::Matrix<double, 1, 1>(2.0)}, 1, 1), {v}, "fixed");
    nlp->AddObjectiveTerm(h, 0, 1.0);
    nlp->AddLinearTerm(r0, v, 1.0);
    const int r2 = nlp->AddConstraint(1.0, 1.0, "fixed_only");  // 2 x4 = 1: constant row
    nlp->AddLinearTerm(r2, v, 2.0);
  }
  nlp->Finalize();
  return nlp;
}

/// Known solution of MakeEqualityQp for x0..x3 when row 0 reads x0 + .. + x3 = sum_rhs
/// (1 without the fixed variable, 0.5 with it).
inline Eigen::Vector4d EqualityQpSolution(double sum_rhs = 1.0) {
  Eigen::Matrix<double, 2, 4> A;
  A << 1, 1, 1, 1, 1, 0, -1, 0;
  const Eigen::Vector4d a(1.0, 2.0, 3.0, 4.0);
  const Eigen::Vector2d b(sum_rhs, 0.5);
  const Eigen::Matrix2d AAt = A * A.transpose();
  return a - A.transpose() * AAt.ldlt().solve(A * a - b);
}

/// min (x0 - 3s)^2 + x1^2 over -1 <= x0 - x1 <= 1, 0 <= x0 + x1 <= 2 (s = +-1): two-sided
/// rows, with the upper sides active for s = +1 (x* = (1.5, 0.5), f* = 2.5) and the lower sides
/// for s = -1 (x* = (-0.5, 0.5), f* = 6.5).
struct ShiftedSquares {
  double s;
  template <typename T>
  bool operator()(const T* x, T* out) const {
    out[0] = (x[0] - 3.0 * s) * (x[0] - 3.0 * s) + x[1] * x[1];
    return true;
  }
};

inline std::unique_ptr<Nlp> MakeTwoSidedQp(double s) {
  auto nlp = std::make_unique<Nlp>();
  nlp->AddVariables("x", 2, Eigen::Vector2d::Constant(-10.0), Eigen::Vector2d::Constant(10.0),
                    Eigen::Vector2d(0.2, 0.1));
  const int f = nlp->AddFunction(MakeAutoDiff<2>(ShiftedSquares{s}, 2, 1), {0, 1}, "obj");
  nlp->AddObjectiveTerm(f, 0, 1.0);
  const int r0 = nlp->AddConstraint(-1.0, 1.0, "difference");
  nlp->AddLinearTerm(r0, 0, 1.0);
  nlp->AddLinearTerm(r0, 1, -1.0);
  const int r1 = nlp->AddConstraint(0.0, 2.0, "sum");
  nlp->AddLinearTerm(r1, 0, 1.0);
  nlp->AddLinearTerm(r1, 1, 1.0);
  nlp->Finalize();
  return nlp;
}

/// x0^2 + x1^2 <= 1 and x0 + x1 >= 3 cannot both hold.
inline std::unique_ptr<Nlp> MakeInfeasible() {
  auto nlp = std::make_unique<Nlp>();
  nlp->AddVariables("x", 2, Eigen::Vector2d::Constant(-10.0), Eigen::Vector2d::Constant(10.0),
                    Eigen::Vector2d(0.5, 0.5));
  const int f = nlp->AddFunction(MakeAutoDiff<2>(SquaredNorm2{}, 2, 1), {0, 1}, "norm");
  nlp->AddObjectiveTerm(f, 0, 1.0);
  nlp->AddTerm(nlp->AddConstraint(-kInf, 1.0, "disk"), f, 0, 1.0);
  const int r = nlp->AddConstraint(3.0, kInf, "sum");
  nlp->AddLinearTerm(r, 0, 1.0);
  nlp->AddLinearTerm(r, 1, 1.0);
  nlp->Finalize();
  return nlp;
}

/// x - log(x), undefined (evaluation returns false) for x <= 0; minimum at x = 1, f = 1.
struct XMinusLog {
  template <typename T>
  bool operator()(const T* x, T* out) const {
    using std::log;
    if (!(x[0] > 0.0)) return false;
    out[0] = x[0] - log(x[0]);
    return true;
  }
};

/// min x - log x with no bounds, from `x0`: a full Newton step from x0 = 10 lands at x < 0,
/// where the objective cannot be evaluated, so the solver has to step back.
inline std::unique_ptr<Nlp> MakeLogBarrier(double x0) {
  auto nlp = std::make_unique<Nlp>();
  nlp->AddVariables("x", 1, Eigen::VectorXd::Constant(1, -kInf), Eigen::VectorXd::Constant(1, kInf),
                    Eigen::VectorXd::Constant(1, x0));
  const int f = nlp->AddFunction(MakeAutoDiff<1>(XMinusLog{}, 1, 1), {0}, "x_minus_log");
  nlp->AddObjectiveTerm(f, 0, 1.0);
  nlp->Finalize();
  return nlp;
}

/// Rosenbrock again, but every evaluation sleeps `ms` milliseconds (for time limits and the
/// timing split).
struct SlowRosenbrock {
  int ms;
  template <typename T>
  bool operator()(const T* x, T* out) const {
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    return Rosenbrock{}(x, out);
  }
};

inline std::unique_ptr<Nlp> MakeSlowRosenbrock(int ms) {
  auto nlp = std::make_unique<Nlp>();
  nlp->AddVariables("x", 2, Eigen::Vector2d::Constant(-kInf), Eigen::Vector2d::Constant(kInf),
                    Eigen::Vector2d(-1.2, 1.0));
  const int f = nlp->AddFunction(MakeAutoDiff<2>(SlowRosenbrock{ms}, 2, 1), {0, 1}, "slow");
  nlp->AddObjectiveTerm(f, 0, 1.0);
  nlp->Finalize();
  return nlp;
}

/// Throws from inside the evaluation once x0 > `limit` (a user callback that misbehaves).
struct ThrowingSquare {
  double limit;
  template <typename T>
  bool operator()(const T* x, T* out) const {
    if (x[0] > limit) throw std::runtime_error("deliberate test exception");
    out[0] = (x[0] - 5.0) * (x[0] - 5.0);
    return true;
  }
};

inline std::unique_ptr<Nlp> MakeThrowing(double limit) {
  auto nlp = std::make_unique<Nlp>();
  nlp->AddVariables("x", 1, Eigen::VectorXd::Constant(1, -kInf), Eigen::VectorXd::Constant(1, kInf),
                    Eigen::VectorXd::Zero(1));
  const int f = nlp->AddFunction(MakeAutoDiff<1>(ThrowingSquare{limit}, 1, 1), {0}, "throwing");
  nlp->AddObjectiveTerm(f, 0, 1.0);
  nlp->Finalize();
  return nlp;
}

/// The problems with known optima that every backend must solve to 1e-6.
inline std::vector<KnownProblem> KnownProblems() {
  Eigen::VectorXd qp_fixed(5);
  qp_fixed << EqualityQpSolution(0.5), 0.5;
  const Eigen::Vector4d qp = EqualityQpSolution();
  const double qp_f = 0.5 * (qp - Eigen::Vector4d(1, 2, 3, 4)).squaredNorm();
  const Eigen::Vector4d qpf = EqualityQpSolution(0.5);
  const double qpf_f = 0.5 * (qpf - Eigen::Vector4d(1, 2, 3, 4)).squaredNorm() + 1.125;
  return {
      {"hs071", MakeHs071, 17.014017140224, Hs071Solution()},
      {"rosenbrock_cut", MakeConstrainedRosenbrock, 0.25, Eigen::Vector2d(0.5, 0.25)},
      {"equality_qp", [] { return MakeEqualityQp(false); }, qp_f, qp},
      {"equality_qp_fixed", [] { return MakeEqualityQp(true); }, qpf_f, qp_fixed},
      {"two_sided_upper", [] { return MakeTwoSidedQp(1.0); }, 2.5, Eigen::Vector2d(1.5, 0.5)},
      {"two_sided_lower", [] { return MakeTwoSidedQp(-1.0); }, 6.5, Eigen::Vector2d(-0.5, 0.5)},
      {"log_barrier", [] { return MakeLogBarrier(10.0); }, 1.0, Eigen::VectorXd::Ones(1)},
  };
}

}  // namespace sotp::testing
