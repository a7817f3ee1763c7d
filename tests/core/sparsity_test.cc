// AutoDiffFunction's sparsity detection: the detected Jacobian and per-output Hessian patterns
// of functors with a known structure, the union over sampled points for a point-dependent
// dependence, declared patterns, and the Hessian passes over the nonlinear inputs only (each
// Jet width) against finite differences of the exact Jacobian. This file turns the structure
// check on (as debug builds do) to test that an entry called zero is caught when it is not.
#define SOTP_CHECK_STRUCTURE 1
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sotp/core/autodiff.h"
#include "sotp/core/errors.h"

namespace sotp {
namespace {

// out0 = z0 z1 + 3 z2, out1 = sin(z3), out2 = 2 z4 - z0: Hessians {(0,1)}, {(3,3)}, {}.
struct Known {
  template <typename T>
  bool operator()(const T* z, T* out) const {
    out[0] = z[0] * z[1] + 3.0 * z[2];
    out[1] = sin(z[3]);
    out[2] = 2.0 * z[4] - z[0];
    return true;
  }
};

std::vector<bool> Pairs(int n, const std::vector<std::pair<int, int>>& p) {
  std::vector<bool> s(n * n, false);
  for (auto [a, b] : p) s[a * n + b] = s[b * n + a] = true;
  return s;
}

TEST(Sparsity, DetectsTheExactPatternOfAKnownFunction) {
  AutoDiffFunction<Known, 5> f(Known{}, 5, 3);
  EXPECT_EQ(f.structure_samples(), kStructureSamples);
  const std::vector<bool> jac = {1, 1, 1, 0, 0,  //
                                 0, 0, 0, 1, 0,  //
                                 1, 0, 0, 0, 1};
  EXPECT_EQ(f.JacobianStructure(), jac);
  EXPECT_EQ(f.OutputHessianStructure(0), Pairs(5, {{0, 1}}));
  EXPECT_EQ(f.OutputHessianStructure(1), Pairs(5, {{3, 3}}));
  EXPECT_EQ(f.OutputHessianStructure(2), Pairs(5, {}));
  EXPECT_EQ(f.HessianStructure(), Pairs(5, {{0, 1}, {3, 3}}));
}

// A dependence through max(., 0): the union over sampled points of both signs has it.
struct Ramp {
  template <typename T>
  bool operator()(const T* z, T* out) const {
    out[0] = std::max(z[0], 0.0) * z[1];
    return true;
  }
};

TEST(Sparsity, PointDependentBranchesAreTheUnionOverTheSamples) {
  AutoDiffFunction<Ramp, 2> f(Ramp{}, 2, 1);
  EXPECT_EQ(f.JacobianStructure(), std::vector<bool>({true, true}));
  EXPECT_EQ(f.HessianStructure(), Pairs(2, {{0, 1}}));
}

// A branch no sample reaches (z0 > 5): detection misses z1, the check catches it.
struct FarBranch {
  template <typename T>
  bool operator()(const T* z, T* out) const {
    out[0] = z[0] > 5.0 ? z[0] * z[1] : z[0] * z[0];
    return true;
  }
};

TEST(Sparsity, TheStructureCheckCatchesAnEntryCalledZero) {
  AutoDiffFunction<FarBranch, 2> f(FarBranch{}, 2, 1);
  EXPECT_EQ(f.JacobianStructure(), std::vector<bool>({true, false}));
  const double near[2] = {1.0, 2.0}, far[2] = {6.0, 2.0}, w[1] = {1.0};
  double out[1], jac[2], hess[4];
  EXPECT_TRUE(f.EvaluateJacobian(near, out, jac));
  EXPECT_TRUE(f.EvaluateHessian(near, w, hess));
  EXPECT_FALSE(f.EvaluateJacobian(far, out, jac));
  EXPECT_FALSE(f.EvaluateHessian(far, w, hess));
  // Declared by the user, the pattern holds everywhere.
  f.SetStructure({true, true}, {true, true, true, false});
  EXPECT_TRUE(f.EvaluateJacobian(far, out, jac));
  EXPECT_TRUE(f.EvaluateHessian(far, w, hess));
  EXPECT_DOUBLE_EQ(hess[1], 1.0);
  EXPECT_THROW(f.SetStructure({true}, {true}), InputError);
}

// Fails off (0, inf) in every coordinate: too few samples succeed, the pattern is dense.
struct Positive {
  template <typename T>
  bool operator()(const T* z, T* out) const {
    for (int j = 0; j < 12; ++j) {
      if (z[j] < 0.0) return false;
    }
    out[0] = z[0];
    return true;
  }
};

TEST(Sparsity, TooFewSuccessfulSamplesGiveADensePattern) {
  AutoDiffFunction<Positive, 12> f(Positive{}, 12, 1);
  EXPECT_LE(f.structure_samples(), 1);
  EXPECT_EQ(f.JacobianStructure(), std::vector<bool>(12, true));
  EXPECT_EQ(f.HessianStructure(), std::vector<bool>(144, true));
}

// n inputs, of which the first k enter nonlinearly (pairwise products and a square), the rest
// linearly: Hessians through Jets 2, 4 or kChunk wide, and chunked.
template <int K>
struct PartlyNonlinear {
  int n;
  template <typename T>
  bool operator()(const T* z, T* out) const {
    T s(0.0), l(0.0);
    for (int j = 0; j + 1 < K; ++j) s += z[j] * z[j + 1];
    s += z[K - 1] * z[K - 1] * z[0];
    for (int j = K; j < n; ++j) l += (j + 1.0) * z[j];
    out[0] = s + l;
    out[1] = exp(z[0]) + l;
    return true;
  }
};

template <int K, int kChunk>
void CheckHessian(int n) {
  const PartlyNonlinear<K> functor{n};
  AutoDiffFunction<PartlyNonlinear<K>, kChunk> f(functor, n, 2);
  const std::vector<bool> hs = f.HessianStructure();
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      if (a >= K || b >= K) {
        EXPECT_FALSE(hs[a * n + b]) << a << ", " << b;
      }
    }
  }
  std::vector<double> z(n), w = {0.7, -1.3}, hess(n * n), out(2), jp(2 * n), jm(2 * n);
  for (int j = 0; j < n; ++j) z[j] = 0.3 + 0.1 * j;
  ASSERT_TRUE(f.EvaluateHessian(z.data(), w.data(), hess.data()));
  const double h = 1e-6;
  for (int j = 0; j < n; ++j) {
    std::vector<double> zp = z, zm = z;
    zp[j] += h;
    zm[j] -= h;
    ASSERT_TRUE(f.EvaluateJacobian(zp.data(), out.data(), jp.data()));
    ASSERT_TRUE(f.EvaluateJacobian(zm.data(), out.data(), jm.data()));
    for (int a = 0; a < n; ++a) {
      double fd = 0.0;
      for (int i = 0; i < 2; ++i) fd += w[i] * (jp[i * n + a] - jm[i * n + a]) / (2 * h);
      EXPECT_NEAR(hess[a * n + j], fd, 1e-6 * (1 + std::abs(fd))) << a << ", " << j;
    }
  }
}

TEST(Sparsity, HessianOverTheNonlinearInputsMatchesFiniteDifferences) {
  CheckHessian<1, 10>(10);  // 2-wide Jets
  CheckHessian<2, 10>(10);
  CheckHessian<3, 10>(10);  // 4-wide
  CheckHessian<7, 10>(10);  // kChunk-wide
  CheckHessian<3, 8>(20);   // run-time size, chunks of 8, 4-wide
  CheckHessian<13, 8>(20);  // two chunks of nonlinear inputs
  CheckHessian<2, 2>(5);    // kChunk itself 2
}

TEST(Sparsity, ZeroHessianBlocksShrinkThePattern) {
  AutoDiffFunction<Known, 2> f(Known{}, 5, 3);  // chunks {0,1}, {2,3}, {4}
  f.SetZeroHessianBlock(0, 0);
  EXPECT_EQ(f.HessianStructure(), Pairs(5, {{3, 3}}));
}

}  // namespace
}  // namespace sotp
