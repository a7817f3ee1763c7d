#pragma once
/// @file small_math.h
/// Internal: 3-vectors and 3x3 matrices on any Scalar that has + - * and a `ScalarOps`
/// specialization. Written out by hand so that nested ceres::Jet types work (Eigen's generic code
/// builds `Scalar(0)`, which nested Jets reject) and so the double path stays allocation-free and
/// inlinable. Not part of the public API.

#include <Eigen/Core>

#include "sotp/models/scalar.h"

namespace sotp::models::internal {

template <typename T>
// NOLINTNEXTLINE(bugprone-reserved-identifier): clang-tidy 14 names the implicit array copy.
struct V3 {
  T x[3];

  static V3 Zero() {
    const T z = Const<T>(0.0);
    return V3{{z, z, z}};
  }
  static V3 From(const Eigen::Vector3d& v) {
    return V3{{Const<T>(v.x()), Const<T>(v.y()), Const<T>(v.z())}};
  }
  T& operator[](int i) { return x[i]; }
  const T& operator[](int i) const { return x[i]; }
};

/// Row-major 3x3 matrix.
template <typename T>
// NOLINTNEXTLINE(bugprone-reserved-identifier): clang-tidy 14 names the implicit array copy.
struct M3 {
  T m[9];

  static M3 Identity() {
    const T z = Const<T>(0.0), o = Const<T>(1.0);
    return M3{{o, z, z, z, o, z, z, z, o}};
  }
  static M3 Zero() {
    const T z = Const<T>(0.0);
    return M3{{z, z, z, z, z, z, z, z, z}};
  }
  static M3 From(const Eigen::Matrix3d& a) {
    M3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[3 * i + j] = Const<T>(a(i, j));
    return r;
  }
  T& operator()(int i, int j) { return m[3 * i + j]; }
  const T& operator()(int i, int j) const { return m[3 * i + j]; }
};

template <typename T>
inline V3<T> operator+(const V3<T>& a, const V3<T>& b) {
  return V3<T>{{a[0] + b[0], a[1] + b[1], a[2] + b[2]}};
}
template <typename T>
inline V3<T> operator-(const V3<T>& a, const V3<T>& b) {
  return V3<T>{{a[0] - b[0], a[1] - b[1], a[2] - b[2]}};
}
template <typename T>
inline V3<T> operator-(const V3<T>& a) {
  return V3<T>{{-a[0], -a[1], -a[2]}};
}
template <typename T>
inline V3<T>& operator+=(V3<T>& a, const V3<T>& b) {
  a[0] += b[0];
  a[1] += b[1];
  a[2] += b[2];
  return a;
}
template <typename T>
inline V3<T> operator*(const T& s, const V3<T>& a) {
  return V3<T>{{s * a[0], s * a[1], s * a[2]}};
}
template <typename T>
inline T Dot(const V3<T>& a, const V3<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <typename T>
inline V3<T> Cross(const V3<T>& a, const V3<T>& b) {
  return V3<T>{{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

/// a * v
template <typename T>
inline V3<T> operator*(const M3<T>& a, const V3<T>& v) {
  return V3<T>{{a.m[0] * v[0] + a.m[1] * v[1] + a.m[2] * v[2],
                a.m[3] * v[0] + a.m[4] * v[1] + a.m[5] * v[2],
                a.m[6] * v[0] + a.m[7] * v[1] + a.m[8] * v[2]}};
}
/// a^T * v
template <typename T>
inline V3<T> TransposeTimes(const M3<T>& a, const V3<T>& v) {
  return V3<T>{{a.m[0] * v[0] + a.m[3] * v[1] + a.m[6] * v[2],
                a.m[1] * v[0] + a.m[4] * v[1] + a.m[7] * v[2],
                a.m[2] * v[0] + a.m[5] * v[1] + a.m[8] * v[2]}};
}
/// a * b
template <typename T>
inline M3<T> operator*(const M3<T>& a, const M3<T>& b) {
  M3<T> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r.m[3 * i + j] =
          a.m[3 * i] * b.m[j] + a.m[3 * i + 1] * b.m[3 + j] + a.m[3 * i + 2] * b.m[6 + j];
  return r;
}
template <typename T>
inline M3<T> operator+(const M3<T>& a, const M3<T>& b) {
  M3<T> r;
  for (int i = 0; i < 9; ++i) r.m[i] = a.m[i] + b.m[i];
  return r;
}
template <typename T>
inline M3<T> Transpose(const M3<T>& a) {
  M3<T> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[3 * i + j] = a.m[3 * j + i];
  return r;
}

/// Rotation by angle q about the unit axis whose cross-product matrix is K (Rodrigues):
/// R = I + sin(q) K + (1 - cos(q)) K^2, with K2 = K^2 precomputed.
template <typename T>
inline M3<T> AxisRotation(const M3<T>& K, const M3<T>& K2, const T& q) {
  using std::cos;
  using std::sin;
  const T s = sin(q);
  const T c1 = Const<T>(1.0) - cos(q);
  M3<T> r;
  for (int i = 0; i < 9; ++i) r.m[i] = s * K.m[i] + c1 * K2.m[i];
  r.m[0] += Const<T>(1.0);
  r.m[4] += Const<T>(1.0);
  r.m[8] += Const<T>(1.0);
  return r;
}

/// Cross-product matrix [a]x of a double vector.
inline Eigen::Matrix3d Skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d k;
  k << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return k;
}

template <typename T>
inline void ToEigen(const V3<T>& v, Eigen::Matrix<T, 3, 1>& out) {
  for (int i = 0; i < 3; ++i) out(i) = v[i];
}
template <typename T>
inline void ToEigen(const M3<T>& a, Eigen::Matrix<T, 3, 3>& out) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = a(i, j);
}

}  // namespace sotp::models::internal
