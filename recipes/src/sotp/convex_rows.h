#pragma once
// Internal: the convex TP's fixed set-up (ConvexSetup: the grid, the limit rows per point and
// their bounds) and the selection of the rows that can bind at each limit point (SelectRows),
// used by trajectory_convex.cc; CheckFixedCruise vets tp.cruise_speed_mm_s against every row
// before the solve. See tp_convex.h for the formulation.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "convex_profile.h"
#include "limit_polygon.h"
#include "tp_internal.h"

namespace sotp::recipes::internal {

// A point of a segment where the limit rows are imposed, and the factor on each row's limit
// (1 unless the check between the points has tightened it).
struct LimitPoint {
  double theta = 0;
  PathPoint point;
  std::vector<double> scale;
};

// Everything that stays fixed over the exchange rounds.
struct ConvexSetup {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  const TpContext* c = nullptr;
  int n = 0;
  // Rows per point: [tau, qd^2, qdd] (3n); with a tool limit the tool speed^2 (row tool_row)
  // and the kToolDirections tool-acceleration polygon rows after it; with a fixed cruise speed
  // the arc speed^2 (row arc_row: the ramps do not overshoot the process speed).
  int R = 0, tool_row = -1, arc_row = -1;
  int jerk_row = -1;  // with a jerk limit: the n joint jerks (nonlinear rows) from here on
  Grid grid;
  Eigen::VectorXd limits;  // [tau, qd, qdd] (and [tool speed, tool acceleration x K])
  double b_ref = 1, a_ref = 1;
  const models::RobotModel* friction_model = nullptr;
  std::vector<std::vector<QuadraturePoint>> quad;  // per segment
  std::vector<std::vector<PathPoint>> quad_points;
  // The pointwise check's samples: kChecks + 1 equally spaced fractions of every segment.
  static constexpr int kChecks = 16;
  std::vector<std::vector<PathPoint>> check_points;
  // tp.cruise_speed_mm_s squared (mm^2/s^2), or <= 0: the cruise speed is optimized.
  double fixed_cruise_b = -1;
  // Rows in squared speed (qd^2, |v|^2): bounded above only, depend on b alone.
  bool SpeedRow(int r) const {
    return (r >= n && r < 2 * n) || (r >= 0 && (r == tool_row || r == arc_row));
  }
  bool PolygonRow(int r) const {
    return tool_row >= 0 && r > tool_row && r <= tool_row + kToolDirections;
  }
  bool JerkRow(int r) const { return jerk_row >= 0 && r >= jerk_row && r < jerk_row + n; }
  // [tau, qd^2, qdd, tool rows, arc speed^2, jerks] at a path point (R entries); `sjerk` is
  // d3s/dt3 there.
  void Terms(const PathPoint& p, double a, double b, double sd, double sjerk, double* out) const {
    JointTerms(friction_model, p, a, b, &sd, out);
    if (arc_row >= 0) out[arc_row] = b;
    if (jerk_row >= 0) JerkTerms(p, a, b, sd, sjerk, out + jerk_row);
  }
  // "qdd3", "tool_speed", "tool_acceleration/7", "arc_speed".
  std::string RowName(int r) const {
    if (r == arc_row) return "arc_speed";
    if (JerkRow(r)) return "qddd" + std::to_string(r - jerk_row + 1);
    if (PolygonRow(r)) return "tool_acceleration/" + std::to_string(r - tool_row);
    return LimitRowName(r, n);
  }
  // One-sided rows: the speeds and the tool-acceleration polygon.
  bool OneSided(int r) const { return SpeedRow(r) || PolygonRow(r); }
  // Row r of [tau, qd^2, qdd, |v|^2, tool polygon] as bounds with the limit times `f`
  // (qd^2 <= (f qd_max)^2; a polygon row <= f a_max cos(pi / 2K)).
  double Lower(int r, double f) const { return OneSided(r) ? -kInf : -f * limits[r]; }
  double Upper(int r, double f) const {
    if (SpeedRow(r)) return f * f * limits[r] * limits[r];
    return PolygonRow(r) ? f * limits[r] * ToolPolygonFactor() : f * limits[r];
  }
  bool Limited(int r) const { return std::isfinite(limits[r]); }
  // The time and energy function of segment i.
  SegmentCost Cost(int i) const {
    SegmentCost cost;
    cost.in = grid.Inputs(i, b_ref, a_ref);
    cost.kind = grid.Kind(i);
    cost.ds = grid.Length(i);
    cost.quad = quad[i];
    cost.points = quad_points[i];
    cost.friction_model = friction_model;
    return cost;
  }
};

// Which sides of which rows enter the NLP at each limit point.
struct RowSelection {
  std::vector<std::vector<std::vector<char>>> lower, upper;  // [segment][point][row]
  int kept = 0, candidates = 0;
};

// Row r at a limit point as alpha a + beta b + gamma (the friction-free part).
LimitRow RowAt(const ConvexSetup& cs, const LimitPoint& lp, int r);

// The sides of the rows at the limit points `pts` (per segment) that can bind: on the cruise
// only the tightest bounds on its one b, at rest the tightest on a, elsewhere the supporting
// rows of the (a, b) polygon (limit_polygon.h). Throws InputError where no motion respects
// the limits, naming s.
RowSelection SelectRows(const ConvexSetup& cs, const std::vector<std::vector<LimitPoint>>& pts);

// tp.cruise_speed_mm_s against every limit row on the cruise: throws InputError naming the
// limit, joint and s that make the fixed speed infeasible.
void CheckFixedCruise(const ConvexSetup& cs);

}  // namespace sotp::recipes::internal
