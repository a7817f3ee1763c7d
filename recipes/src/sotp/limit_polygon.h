#pragma once
// Internal: which of the limit rows at one path point can bind.
//
// Along a fixed path, at one arc length s, every torque, velocity and acceleration limit of a
// rigid arm without friction is a pair of half-planes in (a, b) = (d2s/dt2, (ds/dt)^2):
//   lower_r <= alpha_r a + beta_r b + gamma_r <= upper_r.
// Their intersection with b >= 0 is a convex polygon, and only the rows that carry one of its
// edges can ever be active at that point; the others are implied by them (Verscheure et al.
// 2009; TOPP-RA's per-stage polygons, Pham & Pham 2018). Dropping them is exact: every solution
// that respects the kept rows respects the dropped ones. With 3n rows per point (18 for a
// six-axis arm) typically 2-6 remain.

#include <vector>

namespace sotp::recipes::internal {

/// One limit row at a point: lower <= alpha a + beta b + gamma <= upper (either side may be
/// infinite).
struct LimitRow {
  double alpha = 0, beta = 0, gamma = 0;
  double lower = 0, upper = 0;
};

struct SupportingRows {
  bool feasible = true;  ///< false: no (a, b >= 0) respects all rows at this point
  /// Per row: whether its lower / upper side supports the polygon (may bind).
  std::vector<bool> lower, upper;
};

/// The polygon {(a, b): b >= 0, rows} clipped to the box |a| <= a_box, b <= b_box (boxes far
/// outside any reachable motion; an edge on the box is no limit), and the rows whose lines
/// touch it within a relative tolerance. A row that touches only at a vertex is kept too.
SupportingRows FindSupportingRows(const std::vector<LimitRow>& rows, double a_box, double b_box);

}  // namespace sotp::recipes::internal
