#pragma once
/// @file scalar.h
/// Scalar plumbing shared by the templated robot algorithms. The algorithms are written once on a
/// `Scalar` type and run with `double`, `ceres::Jet<double, N>` and nested Jets
/// (`ceres::Jet<ceres::Jet<double, N>, M>`). Nested Jets cannot be built from a plain `double`
/// (their value constructor is explicit and takes the inner Jet), and Eigen's own zero literals
/// (`Scalar(0)`) do not compile for them, so the algorithms never rely on Eigen arithmetic on the
/// Scalar: they use the small fixed-size types of internal/small_math.h and build constants
/// through `ScalarOps<T>::From(double)`.
///
/// This header does not include ceres/jet.h; include it yourself when you evaluate with Jets.

#include <Eigen/Core>

namespace ceres {
template <typename T, int N>
struct Jet;
}  // namespace ceres
namespace sotp::ad {
template <int N>
struct InnerJet;
}  // namespace sotp::ad

namespace sotp::models {

/// Column vector of a templated scalar, e.g. joint positions q (n, rad or m).
template <typename T>
using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;

/// Dense matrix of a templated scalar.
template <typename T>
using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

/// Pose of a frame in the base frame. SI units: `p` in metres; `R` maps frame coordinates to base
/// coordinates (columns are the frame's axes expressed in the base frame).
template <typename T>
struct Pose {
  Eigen::Matrix<T, 3, 1> p;
  Eigen::Matrix<T, 3, 3> R;
};

/// Conversions between `double` and a (possibly nested) AD scalar.
template <typename T>
struct ScalarOps {
  /// A constant with zero derivatives.
  static T From(double x) { return T(x); }
  /// The plain value (derivatives dropped).
  static double Value(const T& x) { return static_cast<double>(x); }
};

template <typename U, int N>
struct ScalarOps<ceres::Jet<U, N>> {
  static ceres::Jet<U, N> From(double x) { return ceres::Jet<U, N>(ScalarOps<U>::From(x)); }
  static double Value(const ceres::Jet<U, N>& x) { return ScalarOps<U>::Value(x.a); }
};

/// The inner scalar of the framework's second-order Jets (sotp/core/scalar.h).
template <int N>
struct ScalarOps<ad::InnerJet<N>> {
  static ad::InnerJet<N> From(double x) { return ad::InnerJet<N>(x); }
  static double Value(const ad::InnerJet<N>& x) { return x.a; }
};

/// Shorthand for `ScalarOps<T>::From(x)`.
template <typename T>
inline T Const(double x) {
  return ScalarOps<T>::From(x);
}

/// Shorthand for `ScalarOps<T>::Value(x)`.
template <typename T>
inline double ValueOf(const T& x) {
  return ScalarOps<T>::Value(x);
}

}  // namespace sotp::models
