// The reduced trajectory-planning problem: the time law s(t) along the PP joint path, with
// states (s, ds/dt) and control d2s/dt2; see trajectory_planning.h.
#include <cmath>
#include <functional>
#include <limits>
#include <tuple>

#include "sotp/core/point_function.h"
#include "sotp/models/dynamics.h"
#include "tp_common.h"
#include "tp_functions.h"
#include "tp_internal.h"

namespace sotp::recipes::internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct ArcDynamics {  // [s, sd]' = [sd, sdd]
  template <typename T>
  bool operator()(const T* x, const T* u, const T* /*p*/, const T& /*t*/, T* xdot) const {
    xdot[0] = x[1];
    xdot[1] = u[0];
    return true;
  }
};
struct ArcJerkDynamics {  // [s, sd, sdd]' = [sd, sdd, sddd], scaled (ArcScale)
  ArcScale scale;
  template <typename T>
  bool operator()(const T* x, const T* u, const T* /*p*/, const T& /*t*/, T* xdot) const {
    xdot[0] = x[1];
    xdot[1] = x[2] * scale.sdd;
    xdot[2] = u[0] * (scale.sddd / scale.sdd);
    return true;
  }
};

// The jerk form's sampled jerk at both ends of every interval (ReducedFunctions::jerk_at_end):
// the bounds on qddd at the points hold the control, these the slope of the arc speed's
// interpolant that the samples follow (without them the one-joint double-S reached 1.4-1.6x
// its jerk limit between the points).
void AddJerkEndRows(const TpContext& c, const CollocationProblem& cp, const Problem& problem,
                    const std::vector<ReducedFunctions>& functions, Nlp& nlp) {
  const int n = c.model->dof();
  const Eigen::VectorXd limits = c.Limits();
  for (int j = 0; j < static_cast<int>(functions.size()); ++j) {
    const Mesh& mesh = cp.meshes()[j];
    for (int k = 0; k < mesh.intervals(); ++k) {
      for (int end = 0; end < 2; ++end) {
        const int pt = 2 * k + 2 * end;
        std::vector<int> in;
        for (int i = 0; i < 3; ++i) in.push_back(cp.state_index(j, pt) + i);
        for (int p = 2 * k; p <= 2 * k + 2; ++p) in.push_back(cp.control_index(j, p));
        const std::string where = "phase '" + problem.phases[j].name + "' / interval " +
                                  std::to_string(k) + (end == 0 ? " start" : " end") +
                                  " / sampled jerk / ";
        const int fid = nlp.AddFunction(functions[j].jerk_at_end[end], in, where);
        for (int i = 0; i < n; ++i) {
          const int r = 3 * n + i;
          if (!std::isfinite(limits[r])) continue;
          const double bound = limits[r] * c.LimitScale(j, pt, r);
          const int row = nlp.AddConstraint(-bound, bound, where + c.RowName(r));
          nlp.AddTerm(row, fid, i, 1.0);
        }
      }
    }
  }
}

// The NLP variables of interval k of phase j that ReducedFunctions::between takes: [x, u] at
// its three points (nx states, one control), then t0, tf.
std::vector<int> IntervalInputs(const CollocationProblem& cp, int j, int k, int nx) {
  std::vector<int> in;
  for (int pt : {2 * k, 2 * k + 1, 2 * k + 2}) {
    for (int i = 0; i < nx; ++i) in.push_back(cp.state_index(j, pt) + i);
    in.push_back(cp.control_index(j, pt));
  }
  in.push_back(cp.t0_index(j));
  in.push_back(cp.tf_index(j));
  return in;
}

// The limit rows `take(r)` of Limits() at fraction a of interval k of phase j, on the method's
// interpolants (ReducedFunctions::between); `tag` marks the rows' labels. The bounds are those of
// the half's first point, as the limit check scaled them.
void AddRowsBetween(const TpContext& c, const CollocationProblem& cp, const Problem& problem,
                    const std::vector<ReducedFunctions>& functions, Nlp& nlp,
                    const std::vector<int>& in, int j, int k, double a, const char* tag,
                    const std::function<bool(int)>& take) {
  const Eigen::VectorXd limits = c.Limits();
  const std::string where = "phase '" + problem.phases[j].name + "' / interval " +
                            std::to_string(k) + " at " + std::to_string(a) + tag + " / joint / ";
  const int fid = nlp.AddFunction(functions[j].between(a, cp.meshes()[j].width(k)), in, where);
  const int half = a < 0.5 ? 0 : 1;
  for (int r = 0; r < limits.size(); ++r) {
    if (!take(r) || !std::isfinite(limits[r])) continue;
    const auto [lo, hi] = c.RowBounds(r, limits[r] * c.LimitScale(j, 2 * k + half, r));
    const int row = nlp.AddConstraint(lo, hi, where + c.RowName(r));
    nlp.AddTerm(row, fid, r, 1.0);
  }
}

// The limits the check flagged in TpContext::whole_interval, at kReducedBetweenFractions of
// their interval (with tp.limit_points_between every interval has rows between its points
// already).
void AddFlaggedBetweenRows(const TpContext& c, const CollocationProblem& cp, const Problem& problem,
                           const std::vector<ReducedFunctions>& functions, Nlp& nlp, int nx) {
  for (int j = 0;
       j < static_cast<int>(c.whole_interval.size()) && j < static_cast<int>(functions.size());
       ++j) {
    const Eigen::MatrixXi& w = c.whole_interval[j];
    for (int k = 0; k < w.rows() && k < cp.meshes()[j].intervals(); ++k) {
      if (w.row(k).sum() == 0) continue;
      const std::vector<int> in = IntervalInputs(cp, j, k, nx);
      for (const double a : kReducedBetweenFractions) {
        AddRowsBetween(c, cp, problem, functions, nlp, in, j, k, a, " (flagged)",
                       [&](int r) { return r < w.cols() && w(k, r) != 0; });
      }
    }
  }
}

}  // namespace

TrajectoryPlanningResult PlanReduced(const TpContext& c) {
  const int phases = static_cast<int>(c.key_s.size()) - 1;
  // With a jerk limit the arc acceleration sdd is a state (continuous, 0 at rest at both ends)
  // and the arc jerk sddd the control; the joint path is then C2 (UseC2JointPath), so qdd is
  // continuous everywhere.
  const bool jerk = c.JerkRows();
  const int nx = jerk ? 3 : 2;
  const ArcScale scale = jerk ? JerkArcScale(c.law) : ArcScale{};
  Problem problem;
  problem.name = jerk ? "trajectory-planning (reduced, jerk)" : "trajectory-planning (reduced)";
  std::vector<ReducedFunctions> functions;
  for (int j = 0; j < phases; ++j) {
    const double s0 = c.key_s[j], s1 = c.key_s[j + 1];
    Phase ph("phase " + std::to_string(j), nx, 1, 0);
    ph.state_names = {"s", "sd"};
    if (jerk) ph.state_names.push_back("sdd");
    ph.control_names = {jerk ? "sddd" : "sdd"};
    ph.t0 = j == 0 ? EndpointBounds::Fixed(0.0) : EndpointBounds::Free(0.0, kInf);
    ph.tf = EndpointBounds::Free(0.0, kInf);
    ph.min_duration = 1e-5;
    ph.x_lower = Eigen::VectorXd::Constant(nx, -kInf);
    ph.x_upper = Eigen::VectorXd::Constant(nx, kInf);
    ph.x_lower.head(2) = Eigen::Vector2d(s0, 0.0);
    ph.x_upper[0] = s1;
    ph.x0_lower[0] = ph.x0_upper[0] = s0;
    ph.xf_lower[0] = ph.xf_upper[0] = s1;
    for (int i = 1; i < nx; ++i) {  // rest: sd (and sdd) 0 at both ends
      if (j == 0) ph.x0_lower[i] = ph.x0_upper[i] = 0.0;
      if (j == phases - 1) ph.xf_lower[i] = ph.xf_upper[i] = 0.0;
    }
    const bool cruise = c.CruisePhase(j);
    const bool fixed_speed = cruise && c.options.cruise_speed_mm_s > 0;
    if (cruise) {
      // The control is 0 on the cruise, so the defects keep sd (with jerk, sdd) constant; sdd = 0
      // and a fixed process speed (vetted by CheckFixedCruiseSpeed) at the first cruise point
      // only (TpContext::FirstCruisePhase).
      ph.u_lower[0] = ph.u_upper[0] = 0.0;
      if (c.FirstCruisePhase(j)) {
        if (jerk) ph.x0_lower[2] = ph.x0_upper[2] = 0.0;
        if (fixed_speed) ph.x0_lower[1] = ph.x0_upper[1] = c.options.cruise_speed_mm_s;
      }
    }
    if (j < static_cast<int>(c.sd_upper.size()) && !fixed_speed) {
      // the fixed speed on the ramps, the tool-speed limit
      ph.x_upper[1] = std::min(ph.x_upper[1], c.sd_upper[j]);
    }
    ph.dynamics = jerk ? MakePointFunction<3, 1, 0>(ArcJerkDynamics{scale}, 3)
                       : MakePointFunction<2, 1, 0>(ArcDynamics{}, 2);
    BoundedFunction terms;
    terms.name = "joint";
    const ReducedFunctions rf = MakeReducedFunctions(c.model, c.cubics[j], c.energy_weight, jerk,
                                                     scale, c.ToolAccelerationRow() >= 0);
    functions.push_back(rf);
    terms.function = rf.joint_terms;
    const Eigen::VectorXd limits = c.Limits();
    terms.lower.resize(limits.size());
    terms.upper.resize(limits.size());
    for (int r = 0; r < limits.size(); ++r) {
      std::tie(terms.lower[r], terms.upper[r]) = c.RowBounds(r, limits[r]);
      terms.component_names.push_back(c.RowName(r));
    }
    ph.path.push_back(terms);
    ph.lagrange = rf.energy;
    if (c.minimize_time && j == phases - 1) ph.mayer = MakeFinalTime(nx, 0);

    const double ta = c.law.Time(s0), tb = c.law.Time(s1);
    ph.t0_guess = ta;
    ph.tf_guess = tb;
    const int samples = 4 * c.options.intervals_per_phase + 1;
    ph.guess.t.resize(samples);
    ph.guess.x.resize(nx, samples);
    ph.guess.u.resize(1, samples);
    for (int k = 0; k < samples; ++k) {
      const double t = ta + (tb - ta) * k / (samples - 1);
      const double s = std::clamp(c.law.ArcLength(t), s0, s1);
      const double sdd = c.CruisePhase(j) ? 0.0 : c.law.Accel(s);
      ph.guess.t[k] = t;
      ph.guess.x(0, k) = s;
      ph.guess.x(1, k) = c.law.Speed(s);
      if (jerk) ph.guess.x(2, k) = sdd / scale.sdd;
      ph.guess.u(0, k) = jerk ? 0.0 : sdd;
    }
    problem.phases.push_back(std::move(ph));
  }
  problem.LinkConsecutivePhases();

  // Limits tightened by the a-posteriori check, and the limits between the collocation points
  // on the interpolated (s, sd, sdd).
  const int between = c.options.limit_points_between;
  const Transcription::Extension extend = [&](CollocationProblem& cp, Nlp& nlp) {
    ForEachTightenedLimit(c, cp, [&](int j, int pt, int r, double b) {
      const int row0 = cp.path_row(j, pt, 0);  // the "joint" terms [tau, qd, qdd, ...]
      const auto [lo, hi] = c.RowBounds(r, b);
      if (row0 >= 0) nlp.SetConstraintBounds(row0 + r, lo, hi);
    });
    AddArcSpeedHullRows(
        c, cp, nlp,
        [&](int j, int pt, int which) {
          return which < nx ? cp.state_index(j, pt) + which : cp.control_index(j, pt);
        },
        scale.sdd);
    if (jerk) AddJerkEndRows(c, cp, problem, functions, nlp);
    if (between <= 0) {
      AddFlaggedBetweenRows(c, cp, problem, functions, nlp, nx);
      return;
    }
    for (int j = 0; j < phases; ++j) {
      const Mesh& mesh = cp.meshes()[j];
      for (int k = 0; k < mesh.intervals(); ++k) {
        const std::vector<int> in = IntervalInputs(cp, j, k, nx);
        for (int half = 0; half < 2; ++half) {
          for (int b = 1; b <= between; ++b) {
            const double a = 0.5 * (half + static_cast<double>(b) / (between + 1));
            AddRowsBetween(c, cp, problem, functions, nlp, in, j, k, a, "",
                           [](int) { return true; });
          }
        }
      }
    }
  };

  return SolveTp(
      c, problem,
      [&](const Solution& sol, double period, PlannedTrajectory* traj,
          std::vector<double>* key_times, std::vector<double>* key_speeds, double* cruise_speed) {
        SamplePhases(
            c, sol, period, 1,
            [&](int j, const PhaseSolution& ps, double t) {
              const Eigen::VectorXd x = ps.State(t), u = ps.Control(t);
              TrajectorySample k{x[0], {}, {}, {}};
              Eigen::VectorXd qdd;
              // The arc acceleration as the samples move: the slope of sd's interpolant (with a
              // jerk limit not the sdd state's own interpolant; ReducedTermsBetween).
              JointMotion(c.cubics[j], x[0], x[1], jerk ? ps.StateRate(t)[1] : u[0], &k.q, &k.qd,
                          &qdd);
              k.tau = models::inverse_dynamics<double>(*c.model, k.q, k.qd, qdd);
              return k;
            },
            traj, key_times, key_speeds, cruise_speed);
      },
      extend);
}

}  // namespace sotp::recipes::internal
