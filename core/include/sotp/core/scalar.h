#pragma once
/// @file scalar.h
/// The scalar types that user functors are instantiated with, and the arithmetic that lets a
/// functor written the ordinary way for `double` compile unchanged for all of them.
///
/// A functor `template <typename T> bool operator()(const T* z, T* out) const` runs with
///  - `double` (values),
///  - `ad::Jet1<N>` = `ceres::Jet<double, N>` (first derivatives, N directions),
///  - `ad::Jet2<N>` = `ceres::Jet<ad::InnerJet<N>, N>` (second derivatives, forward over
///    forward).
///
/// `InnerJet<N>` is a `ceres::Jet<double, N>` that can be built implicitly from any arithmetic
/// value. With it, the outer Jet's explicit value constructor accepts a plain number, so
/// `T(1.0)`, `static_cast<T>(2)`, `T(0)` and Eigen's `Matrix<T, ...>::Zero()` compile for every
/// scalar. This header also adds what Ceres leaves out:
///  - arithmetic between any Jet and any arithmetic type (`x * 2`, `1 - x`, `x / 3u`),
///  - `pow`, `atan2`, `hypot`, `fmax`, `fmin` with one plain argument (`pow(2.0, x)`),
///  - `std::max`, `std::min`, `std::clamp` of a Jet and a number (`std::max(x, 0.0)`), and the
///    `std::`-qualified math functions (`std::abs(x)`, `std::pow(x, 2)`, `std::sqrt(x)`, ...)
///    on Jets.
///
/// The last item declares overloads in namespace `std`, which the standard reserves; every
/// compiler this project supports accepts it, and it is the only way a functor that calls
/// `std::max(x, 0.0)` can be differentiated. Define `SOTP_NO_STD_JET_OVERLOADS` to leave `std`
/// alone (then write `using std::max; max(x, T(0.0))` and unqualified math calls).
///
/// Copy-initialisation from a number (`T x = 0.0;`) still does not compile for Jets, because
/// `ceres::Jet`'s value constructor is explicit: write `T x(0.0);` or `T x = T(0.0);`.
///
/// max/min/abs/clamp are piecewise: their derivative is the derivative of the branch taken at
/// the point (at a tie, of the first argument), as for any forward-mode AD.

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace sotp::ad {

/// A first-order Jet that converts implicitly from numbers: the inner scalar of `Jet2`.
template <int N>
struct InnerJet : ceres::Jet<double, N> {
  using Base = ceres::Jet<double, N>;
  InnerJet() = default;
  template <typename A, std::enable_if_t<std::is_arithmetic_v<A>>* = nullptr>
  InnerJet(A value) : Base(static_cast<double>(value)) {}  // NOLINT(google-explicit-constructor)
  InnerJet(const Base& jet) : Base(jet) {}                 // NOLINT(google-explicit-constructor)
  template <typename Derived>
  InnerJet(double value, const Eigen::DenseBase<Derived>& derivative) : Base(value, derivative) {}
};

/// First derivatives in N directions.
template <int N>
using Jet1 = ceres::Jet<double, N>;

/// Second derivatives in N x N directions (forward over forward).
template <int N>
using Jet2 = ceres::Jet<InnerJet<N>, N>;

}  // namespace sotp::ad

namespace sotp::ad {

/// The value, for Ceres' comparisons of a Jet2 (found by argument-dependent lookup).
template <int N>
constexpr double AsScalar(const InnerJet<N>& x) noexcept {
  return x.a;
}

// Comparisons of an InnerJet with an InnerJet or a number compare values. (Ceres' own
// comparison templates do not take InnerJet, see below.)
#define SOTP_INNER_JET_COMPARISON(op)                                                \
  template <int N>                                                                   \
  constexpr bool operator op(const InnerJet<N>& f, const InnerJet<N>& g) noexcept {  \
    return f.a op g.a;                                                               \
  }                                                                                  \
  template <int N, typename S, std::enable_if_t<std::is_arithmetic_v<S>>* = nullptr> \
  constexpr bool operator op(const InnerJet<N>& f, S g) noexcept {                   \
    return f.a op g;                                                                 \
  }                                                                                  \
  template <int N, typename S, std::enable_if_t<std::is_arithmetic_v<S>>* = nullptr> \
  constexpr bool operator op(S f, const InnerJet<N>& g) noexcept {                   \
    return f op g.a;                                                                 \
  }
SOTP_INNER_JET_COMPARISON(<)
SOTP_INNER_JET_COMPARISON(<=)
SOTP_INNER_JET_COMPARISON(>)
SOTP_INNER_JET_COMPARISON(>=)
SOTP_INNER_JET_COMPARISON(==)
SOTP_INNER_JET_COMPARISON(!=)
#undef SOTP_INNER_JET_COMPARISON

}  // namespace sotp::ad

// Ceres' traits see a Jet2's scalar as double with rank N, so that fmax, fmin, fdim and the
// comparisons of a Jet2 with a number accept it. InnerJet itself stays out of IsJet/AreAnyJet:
// Ceres' comparison templates could not reach its value through their qualified AsScalar.
namespace ceres::internal {
template <int N>
struct UnderlyingScalar<sotp::ad::InnerJet<N>> {
  using type = double;
};
template <int N>
struct Rank<sotp::ad::InnerJet<N>> : std::integral_constant<int, N> {};
}  // namespace ceres::internal

namespace ceres {

/// True for the plain numbers a Jet may be mixed with, other than the Jet's own scalar (which
/// Ceres' operators already take).
template <typename T, typename S>
inline constexpr bool kMixedScalar = std::is_arithmetic_v<S> && !std::is_same_v<S, T>;

#define SOTP_JET_MIXED_OPERATOR(op)                                                         \
  template <typename T, int N, typename S, std::enable_if_t<kMixedScalar<T, S>>* = nullptr> \
  inline Jet<T, N> operator op(const Jet<T, N>& f, S s) {                                   \
    return f op T(s);                                                                       \
  }                                                                                         \
  template <typename T, int N, typename S, std::enable_if_t<kMixedScalar<T, S>>* = nullptr> \
  inline Jet<T, N> operator op(S s, const Jet<T, N>& f) {                                   \
    return T(s) op f;                                                                       \
  }
SOTP_JET_MIXED_OPERATOR(+)
SOTP_JET_MIXED_OPERATOR(-)
SOTP_JET_MIXED_OPERATOR(*)
SOTP_JET_MIXED_OPERATOR(/)
#undef SOTP_JET_MIXED_OPERATOR

#define SOTP_JET_MIXED_BINARY(fn)                                                                \
  template <typename T, int N, typename S, std::enable_if_t<std::is_arithmetic_v<S>>* = nullptr> \
  inline Jet<T, N> fn(const Jet<T, N>& f, S s) {                                                 \
    return fn(f, Jet<T, N>(T(s)));                                                               \
  }                                                                                              \
  template <typename T, int N, typename S, std::enable_if_t<std::is_arithmetic_v<S>>* = nullptr> \
  inline Jet<T, N> fn(S s, const Jet<T, N>& f) {                                                 \
    return fn(Jet<T, N>(T(s)), f);                                                               \
  }
SOTP_JET_MIXED_BINARY(atan2)
SOTP_JET_MIXED_BINARY(hypot)
#undef SOTP_JET_MIXED_BINARY

/// pow(number, Jet) for every Jet (Ceres has it only for the Jet's own scalar).
template <typename T, int N, typename S, std::enable_if_t<kMixedScalar<T, S>>* = nullptr>
inline Jet<T, N> pow(S s, const Jet<T, N>& f) {
  return pow(T(s), f);
}

/// pow(Jet, integer): the exponent as a double.
template <typename T, int N, typename S, std::enable_if_t<std::is_integral_v<S>>* = nullptr>
inline Jet<T, N> pow(const Jet<T, N>& f, S s) {
  return pow(f, static_cast<double>(s));
}

}  // namespace ceres

namespace sotp::ad {

/// The common type of a Jet and a number, or of two equal Jets.
template <typename A, typename B>
using MinMaxType = std::conditional_t<ceres::internal::IsJet_v<A>, A, B>;

template <typename A, typename B>
inline constexpr bool kJetAndNumber = (ceres::internal::IsJet_v<A> && std::is_arithmetic_v<B>) ||
                                      (std::is_arithmetic_v<A> && ceres::internal::IsJet_v<B>);

/// max of a Jet and a number: the larger branch, with its derivatives (ties take `a`).
template <typename A, typename B, std::enable_if_t<kJetAndNumber<A, B>>* = nullptr>
inline MinMaxType<A, B> Max(const A& a, const B& b) {
  using J = MinMaxType<A, B>;
  return (b > a) ? J(b) : J(a);
}

/// min of a Jet and a number: the smaller branch, with its derivatives (ties take `a`).
template <typename A, typename B, std::enable_if_t<kJetAndNumber<A, B>>* = nullptr>
inline MinMaxType<A, B> Min(const A& a, const B& b) {
  using J = MinMaxType<A, B>;
  return (b < a) ? J(b) : J(a);
}

}  // namespace sotp::ad

#ifndef SOTP_NO_STD_JET_OVERLOADS
namespace std {  // NOLINT(cert-dcl58-cpp): see the file comment

template <typename T, int N, typename S, enable_if_t<is_arithmetic_v<S>>* = nullptr>
inline ceres::Jet<T, N> max(const ceres::Jet<T, N>& a, S b) {
  return sotp::ad::Max(a, b);
}
template <typename T, int N, typename S, enable_if_t<is_arithmetic_v<S>>* = nullptr>
inline ceres::Jet<T, N> max(S a, const ceres::Jet<T, N>& b) {
  return sotp::ad::Max(a, b);
}
template <typename T, int N, typename S, enable_if_t<is_arithmetic_v<S>>* = nullptr>
inline ceres::Jet<T, N> min(const ceres::Jet<T, N>& a, S b) {
  return sotp::ad::Min(a, b);
}
template <typename T, int N, typename S, enable_if_t<is_arithmetic_v<S>>* = nullptr>
inline ceres::Jet<T, N> min(S a, const ceres::Jet<T, N>& b) {
  return sotp::ad::Min(a, b);
}
/// clamp(x, lo, hi) with number bounds; also std::clamp(x, T(lo), T(hi)) works as before.
template <typename T, int N, typename L, typename H,
          enable_if_t<is_arithmetic_v<L> && is_arithmetic_v<H>>* = nullptr>
inline ceres::Jet<T, N> clamp(const ceres::Jet<T, N>& x, L lo, H hi) {
  return sotp::ad::Min(sotp::ad::Max(x, lo), hi);
}

using ceres::abs;
using ceres::acos;
using ceres::asin;
using ceres::atan;
using ceres::atan2;
using ceres::cbrt;
using ceres::cos;
using ceres::cosh;
using ceres::exp;
using ceres::fmax;
using ceres::fmin;
using ceres::hypot;
using ceres::log;
using ceres::log10;
using ceres::pow;
using ceres::sin;
using ceres::sinh;
using ceres::sqrt;
using ceres::tan;
using ceres::tanh;
template <typename T, int N>
inline ceres::Jet<T, N> fabs(const ceres::Jet<T, N>& x) {
  return ceres::abs(x);
}

}  // namespace std
#endif  // SOTP_NO_STD_JET_OVERLOADS

namespace std {
/// Limits of InnerJet are those of double (a specialization for a program-defined type).
template <int N>
struct numeric_limits<sotp::ad::InnerJet<N>> : numeric_limits<ceres::Jet<double, N>> {};
}  // namespace std

namespace Eigen {
/// InnerJet behaves in Eigen matrices like the Jet it is.
template <int N>
struct NumTraits<sotp::ad::InnerJet<N>> : NumTraits<ceres::Jet<double, N>> {
  using Real = sotp::ad::InnerJet<N>;
  using NonInteger = sotp::ad::InnerJet<N>;
  using Nested = sotp::ad::InnerJet<N>;
  using Literal = sotp::ad::InnerJet<N>;
  static inline Real dummy_precision() { return Real(1e-12); }
  static inline Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static inline Real highest() { return Real((std::numeric_limits<double>::max)()); }
  static inline Real lowest() { return Real(-(std::numeric_limits<double>::max)()); }
};

/// Eigen expressions may mix a second-order Jet with double, as they may a Jet with its scalar.
template <typename BinaryOp, int N>
struct ScalarBinaryOpTraits<ceres::Jet<sotp::ad::InnerJet<N>, N>, double, BinaryOp> {
  using ReturnType = ceres::Jet<sotp::ad::InnerJet<N>, N>;
};
template <typename BinaryOp, int N>
struct ScalarBinaryOpTraits<double, ceres::Jet<sotp::ad::InnerJet<N>, N>, BinaryOp> {
  using ReturnType = ceres::Jet<sotp::ad::InnerJet<N>, N>;
};
}  // namespace Eigen
