#pragma once
// Internal: the grid of the convex TP formulation, the time law a solution defines on it, and
// that law sampled in time (for the output, the 1 ms limit certificate and the controller).

#include <Eigen/Core>

#include <string>
#include <vector>

#include "convex_segment.h"
#include "sotp/recipes/trajectory.h"
#include "tp_internal.h"

namespace sotp::recipes::internal {

/// Nodes in s: the key nodes, each key-node interval cut into equal segments. Variables: b at
/// every node but the two ends (at rest), one b for all cruise nodes under a constant speed
/// profile; a at every node of every non-cruise phase (one value per side at a key node, so a
/// may jump there), none on cruise phases (a = 0).
struct Grid {
  std::vector<double> s;      ///< nodes, M + 1
  std::vector<int> phase;     ///< per segment: its key-node interval
  std::vector<int> key_node;  ///< per key node: its grid node
  std::vector<int> bvar;      ///< per node: b variable, -1 at rest
  std::vector<int> al, ar;    ///< per segment: a variable at its left / right end, -1: a = 0
  std::vector<char> cruise;   ///< per segment: on a constant-speed phase (a = 0)
  /// With a jerk limit: a is continuous (one variable per node, 0 at rest and where a ramp
  /// meets the cruise) and the segments at rest have the kJerkRest* shapes.
  bool jerk = false;
  int num_b = 0, num_a = 0;  ///< variables: b first, then a
  int segments() const { return static_cast<int>(phase.size()); }
  bool Cruise(int i) const { return cruise[i]; }
  double Length(int i) const { return s[i + 1] - s[i]; }
  /// Arc length at fraction theta of segment i.
  double At(int i, double theta) const { return s[i] + theta * Length(i); }
  /// Whether b is identically zero at fraction theta of segment i (an end of the path).
  bool AtRest(int i, double theta) const {
    return (theta == 0.0 && bvar[i] < 0) || (theta == 1.0 && bvar[i + 1] < 0);
  }
  SegmentKind Kind(int i) const {
    if (bvar[i] < 0) return jerk ? SegmentKind::kJerkRestLeft : SegmentKind::kRestLeft;
    if (bvar[i + 1] < 0) return jerk ? SegmentKind::kJerkRestRight : SegmentKind::kRestRight;
    return SegmentKind::kRegular;
  }
  /// The segment holding arc length s.
  int SegmentOf(double arc) const;
  /// The function inputs of segment i (its distinct variables) with their scales.
  SegmentInputs Inputs(int i, double b_ref, double a_ref) const;
};
Grid MakeGrid(const TpContext& c, int per_phase);

/// The time law of a solution: b at the nodes, a at both ends of every segment, node times.
struct Profile {
  const Grid* grid = nullptr;
  std::vector<double> b, al, ar, t;
  SegmentState<double> State(int i) const {
    return {b[i], b[i + 1], al[i], ar[i], grid->Kind(i), grid->Length(i)};
  }
  /// Time from the start of segment i to fraction theta of it (8-point Gauss–Legendre, in u
  /// on a segment with an end at rest).
  double TimeTo(int i, double theta) const;
  /// Fraction, arc speed and arc acceleration at time `tau` after the start of segment i.
  void At(int i, double tau, double* theta, double* sd, double* sdd) const;
  double Speed(int i, double theta) const;  ///< ds/dt at fraction theta of segment i
};
/// x: the NLP variables (b / b_ref, then a / a_ref).
Profile MakeProfile(const Grid& grid, const Eigen::VectorXd& x, double b_ref, double a_ref);

/// Samples of the law in time, mapped through the PP cubics to the joints, with the torque
/// from full inverse dynamics (an independent check of the A, B, g decomposition).
class Sampler {
 public:
  Sampler(const models::RobotModel& model, const Grid& grid, const std::vector<PpCubic>& cubics)
      : model_(model), grid_(grid), cubics_(cubics) {}
  /// Every `period` s on the global time grid within each key-node interval plus its ends (the
  /// grid nodes if period <= 0).
  PlannedTrajectory Sample(const Profile& p, double period) const;

 private:
  const models::RobotModel& model_;
  const Grid& grid_;
  const std::vector<PpCubic>& cubics_;
};

/// The largest ratio to a limit on the plan sampled every `period` s, and where: |tau| and |qd|
/// at the samples, the mean |qdd| over each step (which bounds the mean over any coarser servo
/// period) — the definitions of the reduced and full forms' limit check.
struct LimitCertificate {
  double ratio = 0, s = 0;
  int row = 0;  ///< of [tau, qd, qdd]
  std::string label;
};
/// With tool limits (tool_row >= 0: the convex form's row of the tool speed, the acceleration
/// rows after it), also |v| = |J_p(q) qd| at the samples and the mean |dv/dt| over each step.
/// With a jerk limit (jerk_row >= 0: the row of joint 1's jerk), also the jerk between the mean
/// accelerations of consecutive steps (longer than 1e-5 s), divided by the distance of their
/// midpoints: if |d3q/dt3| <= J, that is <= J.
struct ToolLimitCheck {
  const models::RobotModel* model = nullptr;
  int tool_row = -1;
  double speed_mm_s = 0, acceleration_mm_s2 = 0;  // +inf: none
  int jerk_row = -1;
  Eigen::VectorXd jerk;  // n
};
LimitCertificate Certify(const PlannedTrajectory& d, const Eigen::VectorXd& limits,
                         const std::vector<double>& key_s, const ToolLimitCheck& tool = {});

}  // namespace sotp::recipes::internal
