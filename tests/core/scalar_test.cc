// User-style functors, written as one would for double, compile for every scalar the library
// instantiates (double, ad::Jet1, ad::Jet2) and differentiate correctly: the Jacobian against
// central differences of the double evaluation, the Hessian of the weighted outputs against
// central differences of the AD Jacobian.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "sotp/core/autodiff.h"

namespace sotp {
namespace {

// Constants written every ordinary way.
struct Constants {
  template <typename T>
  bool operator()(const T* z, T* out) const {
    const T one = T(1.0);
    const T two = static_cast<T>(2.0);
    const T three(3);
    T acc(0);
    acc += one * z[0] + two * z[1] + three * z[0] * z[1];
    acc += T(0.5) * z[2] * z[2];
    out[0] = acc;
    Eigen::Matrix<T, 3, 1> v = Eigen::Matrix<T, 3, 1>::Zero();
    v(0) = z[0];
    v(1) = z[1] * 2.0;
    v(2) = one;
    out[1] = v.squaredNorm() + v.norm();
    return true;
  }
};

// Mixed int/double arithmetic and compound assignment.
struct MixedArithmetic {
  template <typename T>
  bool operator()(const T* z, T* out) const {
    out[0] = z[0] * 2 + 3 * z[1] - 1 + 1 - z[2] + z[0] / 4 + 2 / (z[1] + 3) + 0.5 * z[2];
    T y = z[0];
    y *= 3;
    y += 2;
    y -= 0.25;
    y /= 2;
    y *= z[1];
    out[1] = y + 2u * z[2];
    return true;
  }
};

// Powers in every form.
struct Powers {
  template <typename T>
  bool operator()(const T* z, T* out) const {
    using std::pow;
    out[0] = pow(2.0, z[0]) + pow(z[1], 2) + pow(z[1], 2.5) + pow(z[0] * z[0] + 0.5, z[1]) +
             pow(3, z[2]);
    out[1] = std::pow(z[1], 3) + std::sqrt(z[1] * z[1] + 1.0) + std::exp(z[0]) * std::sin(z[2]) +
             std::log(z[1]) + std::cos(z[0]) + std::atan2(z[2], 2.0) + atan2(1, z[0]) +
             std::hypot(z[0], 3.0);
    return true;
  }
};

// max/min/abs/clamp, branches on comparisons with numbers.
struct Piecewise {
  template <typename T>
  bool operator()(const T* z, T* out) const {
    out[0] = std::max(z[0], 0.0) + std::max(0.0, z[1]) + std::min(z[2], 1.0) + std::min(0.1, z[0]) +
             std::abs(z[2]) + std::fabs(z[1] - 2.0) + std::clamp(z[0], -1.0, 1.0) +
             std::clamp(z[1], T(-2.0), T(0.5)) + std::max(z[0], z[1]) + fmax(z[2], 0.0);
    T g = z[0] * z[0];
    if (z[0] > 0.5 && z[1] < 2 && z[2] != 0 && 0.1 <= z[1]) g = g * z[1];
    out[1] = g * z[2];
    return true;
  }
};

template <typename F, int kChunk>
void CheckDerivatives(const F& f, int n, int m, const std::vector<double>& z) {
  AutoDiffFunction<F, kChunk> ad(f, n, m);
  std::vector<double> out(m), jac(m * n), hess(n * n);
  ASSERT_TRUE(ad.EvaluateJacobian(z.data(), out.data(), jac.data()));
  std::vector<double> direct(m);
  ASSERT_TRUE(ad.Evaluate(z.data(), direct.data()));
  for (int i = 0; i < m; ++i) EXPECT_DOUBLE_EQ(out[i], direct[i]);
  const double h = 1e-6;
  for (int j = 0; j < n; ++j) {
    std::vector<double> zp = z, zm = z, fp(m), fm(m);
    zp[j] += h;
    zm[j] -= h;
    f(zp.data(), fp.data());
    f(zm.data(), fm.data());
    for (int i = 0; i < m; ++i) {
      const double fd = (fp[i] - fm[i]) / (2 * h);
      EXPECT_NEAR(jac[i * n + j], fd, 1e-7 * (1 + std::abs(fd))) << "d out" << i << "/dz" << j;
    }
  }
  std::vector<double> w(m);
  for (int i = 0; i < m; ++i) w[i] = 0.7 + 0.3 * i;
  ASSERT_TRUE(ad.EvaluateHessian(z.data(), w.data(), hess.data()));
  for (int j = 0; j < n; ++j) {
    std::vector<double> zp = z, zm = z, jp(m * n), jm(m * n), o(m);
    zp[j] += h;
    zm[j] -= h;
    ad.EvaluateJacobian(zp.data(), o.data(), jp.data());
    ad.EvaluateJacobian(zm.data(), o.data(), jm.data());
    for (int k = 0; k < n; ++k) {
      double fd = 0.0;
      for (int i = 0; i < m; ++i) fd += w[i] * (jp[i * n + k] - jm[i * n + k]) / (2 * h);
      EXPECT_NEAR(hess[j * n + k], fd, 1e-6 * (1 + std::abs(fd))) << "d2/dz" << j << "dz" << k;
    }
  }
}

// Points away from the kinks of max/min/abs/clamp and the branch switch.
const std::vector<double> kPoints[] = {{0.7, 0.3, 0.45}, {-0.4, 1.3, -0.8}, {1.6, 0.2, 2.1}};

template <typename F>
void CheckEveryChunking(const F& f, int m) {
  for (const auto& z : kPoints) {
    CheckDerivatives<F, 3>(f, 3, m, z);  // one pass
    CheckDerivatives<F, 2>(f, 3, m, z);  // two chunks, cross blocks
    CheckDerivatives<F, 1>(f, 3, m, z);
  }
}

TEST(UserFunctors, ConstantsCompileAndDifferentiate) { CheckEveryChunking(Constants{}, 2); }
TEST(UserFunctors, MixedIntDoubleArithmetic) { CheckEveryChunking(MixedArithmetic{}, 2); }
TEST(UserFunctors, Powers) { CheckEveryChunking(Powers{}, 2); }
TEST(UserFunctors, MaxMinAbsClamp) { CheckEveryChunking(Piecewise{}, 2); }

TEST(UserFunctors, MaxTakesTheLargerBranchAndItsDerivative) {
  using J = ad::Jet2<1>;
  J x(ad::InnerJet<1>(2.0, Eigen::Matrix<double, 1, 1>(1.0)));
  x.v[0] = 1.0;
  const J hi = std::max(x, 5.0), lo = std::max(x, -5.0), cl = std::clamp(x, 0.0, 1.0);
  EXPECT_EQ(hi.a.a, 5.0);
  EXPECT_EQ(hi.v[0].a, 0.0);
  EXPECT_EQ(lo.a.a, 2.0);
  EXPECT_EQ(lo.v[0].a, 1.0);
  EXPECT_EQ(cl.a.a, 1.0);
  EXPECT_EQ(cl.v[0].a, 0.0);
}

TEST(UserFunctors, MakeAutoDiffBuildsThem) {
  auto f = MakeAutoDiff<3>(Powers{}, 3, 2);
  EXPECT_TRUE(f->HasHessian());
  std::vector<double> z = {0.7, 0.3, 0.45}, out(2), jac(6);
  EXPECT_TRUE(f->EvaluateJacobian(z.data(), out.data(), jac.data()));
  EXPECT_TRUE(std::isfinite(jac[0]));
}

}  // namespace
}  // namespace sotp
