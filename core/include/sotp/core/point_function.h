#pragma once
/// @file point_function.h
/// Builders that turn a template functor on the scalar type into the point, event and linkage
/// NlpFunctions of an OCP phase, with exact derivatives by automatic differentiation.
///
/// @code
///   struct Dynamics {   // dx/dt = f(x, u, p, t)
///     template <typename T>
///     bool operator()(const T* x, const T* u, const T* p, const T& t, T* xdot) const;
///   };
///   phase.dynamics = MakePointFunction<4, 1, 0>(Dynamics{}, 4);
///
///   struct Terminal {   // event: (x0, t0, xf, tf, p) -> out
///     template <typename T>
///     bool operator()(const T* x0, const T& t0, const T* xf, const T& tf, const T* p, T* out)
///     const;
///   };
///   phase.mayer = MakeEventFunction<3, 0>(Terminal{}, 1);
///
///   struct Jump {       // linkage: (xf_a, tf_a, p_a, x0_b, t0_b, p_b) -> out
///     template <typename T>
///     bool operator()(const T* xf_a, const T& tf_a, const T* p_a, const T* x0_b, const T& t0_b,
///                     const T* p_b, T* out) const;
///   };
///   linkage.function.function = MakeLinkageFunction<2, 0, 2, 0>(Jump{}, 3);
///
///   phase.mayer = MakeFinalTime(phase);   // minimum time: J = tf
/// @endcode
/// Dimensions given as template arguments enable fixed-size Jets (one AD pass when the packed
/// input has at most 16 entries). Use the run-time overloads when dimensions are only known at
/// run time (e.g. a robot loaded from URDF); they use chunked Jets.

#include <utility>

#include "sotp/core/autodiff.h"
#include "sotp/core/ocp.h"

namespace sotp {
namespace internal {

template <typename F>
struct PointAdapter {
  F f;
  int nx, nu, np;
  template <typename T>
  bool operator()(const T* z, T* out) const {
    return f(z, z + nx, z + nx + nu, z[nx + nu + np], out);
  }
};

template <typename F>
struct LinkageAdapter {
  F f;
  int nxa, npa, nxb;
  template <typename T>
  bool operator()(const T* z, T* out) const {
    const T* xb = z + nxa + 1 + npa;
    return f(z, z[nxa], z + nxa + 1, xb, xb[nxb], xb + nxb + 1, out);
  }
};

struct FinalTimeFunctor {
  int nx;
  double scale;
  template <typename T>
  bool operator()(const T* z, T* out) const {  // z = [x0, t0, xf, tf, p]
    out[0] = scale * (z[2 * nx + 1] - z[nx]) + (1.0 - scale) * z[2 * nx + 1];
    return true;
  }
};

template <typename F>
struct EventAdapter {
  F f;
  int nx, np;
  template <typename T>
  bool operator()(const T* z, T* out) const {
    return f(z, z[nx], z + nx + 1, z[2 * nx + 1], z + 2 * nx + 2, out);
  }
};

}  // namespace internal

/// Point function z = [x, u, p, t] with compile-time dimensions.
template <int NX, int NU, int NP, typename F>
std::shared_ptr<NlpFunction> MakePointFunction(F f, int num_outputs) {
  constexpr int kIn = NX + NU + NP + 1;
  return MakeAutoDiff<kIn>(internal::PointAdapter<F>{std::move(f), NX, NU, NP}, kIn, num_outputs);
}

/// Point function with run-time dimensions.
template <typename F>
std::shared_ptr<NlpFunction> MakePointFunction(F f, int nx, int nu, int np, int num_outputs) {
  return MakeAutoDiff<0>(internal::PointAdapter<F>{std::move(f), nx, nu, np}, nx + nu + np + 1,
                         num_outputs);
}

/// Event function z = [x0, t0, xf, tf, p] with compile-time dimensions.
template <int NX, int NP, typename F>
std::shared_ptr<NlpFunction> MakeEventFunction(F f, int num_outputs) {
  constexpr int kIn = 2 * NX + 2 + NP;
  return MakeAutoDiff<kIn>(internal::EventAdapter<F>{std::move(f), NX, NP}, kIn, num_outputs);
}

/// Event function with run-time dimensions.
template <typename F>
std::shared_ptr<NlpFunction> MakeEventFunction(F f, int nx, int np, int num_outputs) {
  return MakeAutoDiff<0>(internal::EventAdapter<F>{std::move(f), nx, np}, 2 * nx + 2 + np,
                         num_outputs);
}

/// Linkage function z = [xf_a, tf_a, p_a, x0_b, t0_b, p_b] with compile-time dimensions
/// (phase a's nx and np, phase b's nx and np), for Linkage::function with continuity = false.
template <int NXA, int NPA, int NXB, int NPB, typename F>
std::shared_ptr<NlpFunction> MakeLinkageFunction(F f, int num_outputs) {
  constexpr int kIn = NXA + 1 + NPA + NXB + 1 + NPB;
  return MakeAutoDiff<kIn>(internal::LinkageAdapter<F>{std::move(f), NXA, NPA, NXB}, kIn,
                           num_outputs);
}

/// Linkage function with run-time dimensions.
template <typename F>
std::shared_ptr<NlpFunction> MakeLinkageFunction(F f, int nxa, int npa, int nxb, int npb,
                                                 int num_outputs) {
  return MakeAutoDiff<0>(internal::LinkageAdapter<F>{std::move(f), nxa, npa, nxb},
                         nxa + 1 + npa + nxb + 1 + npb, num_outputs);
}

/// Mayer term J = tf of a phase with `nx` states and `np` parameters: minimum final time.
/// (Maximize it with Problem::maximize.) Its derivatives are exact and its Hessian zero.
inline std::shared_ptr<NlpFunction> MakeFinalTime(int nx, int np) {
  return MakeAutoDiff<0>(internal::FinalTimeFunctor{nx, 0.0}, 2 * nx + 2 + np, 1);
}

/// MakeFinalTime(phase.nx, phase.np).
inline std::shared_ptr<NlpFunction> MakeFinalTime(const Phase& phase) {
  return MakeFinalTime(phase.nx, phase.np);
}

/// Mayer term J = tf - t0 (the phase's duration): minimum time when t0 is free too.
inline std::shared_ptr<NlpFunction> MakeDuration(int nx, int np) {
  return MakeAutoDiff<0>(internal::FinalTimeFunctor{nx, 1.0}, 2 * nx + 2 + np, 1);
}

}  // namespace sotp
