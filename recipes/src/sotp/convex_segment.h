#pragma once
// Internal: the time law of the convex TP formulation on one grid segment, and its NLP
// functions (segment time and energy; limit rows at a point), written once for every scalar.
//
// On a segment of length ds, with theta = (s - s_i) / ds in [0, 1]:
//   a(theta) = a_l + (a_r - a_l) theta                       (d2s/dt2, linear)
//   b(theta) = b_l + ds (2 a_l theta + (a_r - a_l) theta^2)  ((ds/dt)^2, so b' = 2a exactly)
// and b_r = b_l + ds (a_l + a_r) is the segment's continuity row. The segment time is
// ds ∫ dtheta / sqrt(b) and its energy ds ∫ |tau|^2 / sqrt(b) dtheta, both convex in (b, a)
// (1/sqrt(b) and x^2/sqrt(b) are convex). At an end at rest (b = 0) the integrand has a
// 1/sqrt singularity; there theta = u^2 (or 1 - u^2) and sqrt(b) = u c(u) with
//   c(u)^2 = ds (2 a_l + (a_r - a_l) u^2)   (rest at the left end)
//   c(u)^2 = ds (-2 a_r + (a_r - a_l) u^2)  (rest at the right end),
// which makes the integrands regular, so 4-point Gauss–Legendre is accurate on every segment.

#include <cmath>
#include <vector>

#include "path_point.h"
#include "sotp/core/quadrature.h"
#include "sotp/models/scalar.h"

namespace sotp::recipes::internal {

// With a jerk limit (tp.limits.jerk) the acceleration is 0 at rest, and a linear a from 0 would
// never leave rest (b = k s^2, so the time integral of 1/sqrt(b) diverges). A segment with an end
// at rest then follows the jerk-limited start s ∝ t^3 exactly:
//   rest at the left:  b = b_r theta^(4/3),       a = (2/3) b_r theta^(1/3) / ds
//   rest at the right: b = b_l (1 - theta)^(4/3), a = -(2/3) b_l (1 - theta)^(1/3) / ds
// so that b' = 2a, a_r = (2/3) b_r / ds (resp. a_l = -(2/3) b_l / ds) is its linear continuity
// row, and sqrt(b) a' = (2/9) b_r^(3/2) / ds^2 is constant on it (the jerk of s).
enum class SegmentKind { kRegular, kRestLeft, kRestRight, kJerkRestLeft, kJerkRestRight };

template <typename T>
struct SegmentState {
  T bl, br, al, ar;
  SegmentKind shape = SegmentKind::kRegular;
  double ds = 0;  // the segment's length (read by the jerk-rest kinds only)
  bool JerkRest() const {
    return shape == SegmentKind::kJerkRestLeft || shape == SegmentKind::kJerkRestRight;
  }
  T A(double th) const {
    if (shape == SegmentKind::kJerkRestLeft) return br * (2.0 / 3.0 * std::cbrt(th) / ds);
    if (shape == SegmentKind::kJerkRestRight) return bl * (-2.0 / 3.0 * std::cbrt(1.0 - th) / ds);
    return al + (ar - al) * th;
  }
  T B(double ds_, double th) const {
    if (shape == SegmentKind::kJerkRestLeft) return br * std::pow(th, 4.0 / 3.0);
    if (shape == SegmentKind::kJerkRestRight) return bl * std::pow(1.0 - th, 4.0 / 3.0);
    return bl + (al * (2.0 * th) + (ar - al) * (th * th)) * ds_;
  }
  /// d3s/dt3 = sqrt(b) da/ds at fraction th, given sqrt(b) there (`speed`).
  T SJerk(double ds_, const T& speed) const {
    using std::sqrt;
    if (shape == SegmentKind::kJerkRestLeft) return br * sqrt(br) * (2.0 / 9.0 / (ds_ * ds_));
    if (shape == SegmentKind::kJerkRestRight) return bl * sqrt(bl) * (2.0 / 9.0 / (ds_ * ds_));
    return speed * (ar - al) * (1.0 / ds_);
  }
  /// c(u)^2 of a segment with an end at rest (see the file comment).
  T RestC2(SegmentKind kind, double width, double u) const {
    return kind == SegmentKind::kRestLeft ? (al * 2.0 + (ar - al) * (u * u)) * width
                                          : (ar * -2.0 + (ar - al) * (u * u)) * width;
  }
};

/// Where a segment's b_l, b_r, a_l, a_r come from among its function's inputs (-1: zero, a
/// constant of the problem), and the variable scales (b = b_ref x, a = a_ref x).
struct SegmentInputs {
  int slot[4] = {-1, -1, -1, -1};
  double b_ref = 1, a_ref = 1;
  SegmentKind shape = SegmentKind::kRegular;
  double ds = 0;
  std::vector<int> vars;  ///< the NLP variables, in input order
  template <typename T>
  SegmentState<T> Get(const T* z) const {
    const T zero = z[0] * 0.0;
    auto at = [&](int k, double scale) { return slot[k] >= 0 ? z[slot[k]] * scale : zero; };
    return {at(0, b_ref), at(1, b_ref), at(2, a_ref), at(3, a_ref), shape, ds};
  }
};

/// One quadrature point of a segment: theta, the substitution variable u (rest segments) and
/// the weight on [0, 1].
struct QuadraturePoint {
  double theta, u, weight;
};
inline std::vector<QuadraturePoint> SegmentQuadrature(SegmentKind kind) {
  using G = GaussLegendre4;
  std::vector<QuadraturePoint> q;
  for (int k = 0; k < G::kPoints; ++k) {
    const double x = 0.5 * (1.0 + G::kNodes[k]), w = 0.5 * G::kWeights[k];
    const double th = kind == SegmentKind::kRegular        ? x
                      : kind == SegmentKind::kRestLeft     ? x * x
                      : kind == SegmentKind::kRestRight    ? 1.0 - x * x
                      : kind == SegmentKind::kJerkRestLeft ? x * x * x
                                                           : 1.0 - x * x * x;
    q.push_back({th, x, w});
  }
  return q;
}

/// 1/sqrt(b) times the substitution's Jacobian (the time density in the quadrature variable),
/// and sqrt(b), at a quadrature point. False outside the domain (b <= 0 or c^2 <= 0).
template <typename T>
bool TimeDensity(const SegmentState<T>& v, SegmentKind kind, double ds, const QuadraturePoint& q,
                 T* density, T* speed) {
  using std::sqrt;
  if (kind == SegmentKind::kRegular) {
    const T b = v.B(ds, q.theta);
    if (!(models::ValueOf(b) > 0)) return false;
    *speed = sqrt(b);
    *density = 1.0 / *speed;
  } else if (kind == SegmentKind::kJerkRestLeft || kind == SegmentKind::kJerkRestRight) {
    // theta = u^3 (or 1 - u^3): b = b_end u^4, dt = ds 3 u^2 du / (sqrt(b_end) u^2).
    const T b_end = kind == SegmentKind::kJerkRestLeft ? v.br : v.bl;
    if (!(models::ValueOf(b_end) > 0)) return false;
    const T root = sqrt(b_end);
    *speed = root * (q.u * q.u);
    *density = 3.0 / root;
  } else {
    const T c2 = v.RestC2(kind, ds, q.u);
    if (!(models::ValueOf(c2) > 0)) return false;
    const T c = sqrt(c2);
    *speed = c * q.u;
    *density = 2.0 / c;
  }
  return true;
}

/// [segment time, ∫|tau|^2 dt over the segment] on the inputs of SegmentInputs.
struct SegmentCost {
  SegmentInputs in;
  SegmentKind kind = SegmentKind::kRegular;
  double ds = 0;
  std::vector<QuadraturePoint> quad;
  std::vector<PathPoint> points;  // at the quadrature points
  const models::RobotModel* friction_model = nullptr;
  template <typename T>
  bool operator()(const T* z, T* out) const {
    const SegmentState<T> v = in.Get(z);
    T time = z[0] * 0.0, energy = z[0] * 0.0;
    for (size_t g = 0; g < quad.size(); ++g) {
      T density, speed;
      if (!TimeDensity(v, kind, ds, quad[g], &density, &speed)) return false;
      const T a = v.A(quad[g].theta), b = speed * speed;
      const PathPoint& p = points[g];
      T sq = z[0] * 0.0;
      for (int i = 0; i < static_cast<int>(p.dq.size()); ++i) {
        T tau = a * p.A[i] + b * p.B[i] + p.g[i];
        if (friction_model) tau += models::friction_torque(*friction_model, i, speed * p.dq[i]);
        sq += tau * tau;
      }
      time += density * quad[g].weight;
      energy += sq * density * quad[g].weight;
    }
    out[0] = time * ds;
    out[1] = energy * ds;
    return true;
  }
};

/// [tau, qd^2, qdd] (3n) at fraction theta of a segment, then the tool rows when the point
/// has them (JointTerms) and b itself at `arc_row` (>= 0: a fixed cruise speed).
struct SegmentLimits {
  SegmentInputs in;
  double ds = 0, theta = 0;
  bool at_rest = false;  // b is identically zero at this point
  int arc_row = -1;
  int jerk_row = -1;  // >= 0: the n joint jerks from this row on (JerkTerms)
  PathPoint point;
  const models::RobotModel* friction_model = nullptr;
  template <typename T>
  bool operator()(const T* z, T* out) const {
    using std::sqrt;
    const SegmentState<T> v = in.Get(z);
    const T a = v.A(theta), b = v.B(ds, theta);
    if (jerk_row >= 0) {
      const T speed = at_rest ? b * 0.0 : sqrt(b);
      JerkTerms(point, a, b, speed, v.SJerk(ds, speed), out + jerk_row);
    }
    if (friction_model && !at_rest) {
      if (!(models::ValueOf(b) > 0)) return false;
      const T speed = sqrt(b);
      JointTerms(friction_model, point, a, b, &speed, out);
    } else {
      JointTerms<T>(nullptr, point, a, b, nullptr, out);
    }
    if (arc_row >= 0) out[arc_row] = b;
    return true;
  }
};

}  // namespace sotp::recipes::internal
