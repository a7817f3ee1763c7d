// The full multiphase trajectory-planning problem (paper eqs. 28-53); see trajectory_planning.h.
// States [q, qd, s, sd], controls [tau, qdd, sdd]; s is the arc length the path constraint
// follows (the paper's eq. 35: s = s0 + ∫ sd dt).
#include <algorithm>
#include <cmath>
#include <limits>

#include "../paths/internal/hermite.h"
#include "arc_length_map.h"
#include "pose_constraint.h"
#include "projected_function.h"
#include "sotp/models/dynamics.h"
#include "tp_common.h"
#include "tp_functions.h"
#include "tp_internal.h"

namespace sotp::recipes::internal {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

std::vector<Eigen::MatrixXi> PredictWholeIntervalLimits(const TpContext& c, const Solution& reduced,
                                                        double fraction) {
  const int n = c.model->dof(), phases = static_cast<int>(c.key_s.size()) - 1;
  const int N = c.options.intervals_per_phase;
  std::vector<Eigen::MatrixXi> flags(phases, Eigen::MatrixXi::Zero(N, c.Limits().size()));
  if (static_cast<int>(reduced.phases.size()) != phases) return flags;
  const Eigen::VectorXd limits = c.Limits();
  for (int j = 0; j < phases; ++j) {
    const PhaseSolution& ps = reduced.phases[j];
    if (ps.intervals() != N || ps.nx() != 2 || ps.nu() != 1 || ps.xm.cols() != N) continue;
    // [tau, qdd] at the interval's node, midpoint, node along the PP cubic.
    auto controls = [&](double s, double sd, double sdd) {
      Eigen::VectorXd qv, qdv, qddv;
      JointMotion(c.cubics[j], std::clamp(s, c.key_s[j], c.key_s[j + 1]), sd, sdd, &qv, &qdv,
                  &qddv);
      Eigen::VectorXd u(2 * n);
      u << models::inverse_dynamics<double>(*c.model, qv, qdv, qddv), qddv;
      return u;
    };
    for (int k = 0; k < N; ++k) {
      const Eigen::VectorXd u0 = controls(ps.x(0, k), ps.x(1, k), ps.u(0, k));
      const Eigen::VectorXd um = controls(ps.xm(0, k), ps.xm(1, k), ps.um(0, k));
      const Eigen::VectorXd u1 = controls(ps.x(0, k + 1), ps.x(1, k + 1), ps.u(0, k + 1));
      for (int b = 0; b < 2; ++b) {
        for (int i = 0; i < n; ++i) {
          const int e = b * n + i, r = (b == 0 ? 0 : 2 * n) + i;
          if (!std::isfinite(limits[r])) continue;
          const double reach = std::max({std::abs(u0[e]), std::abs(um[e]), std::abs(u1[e]),
                                         std::abs(0.25 * u0[e] + um[e] - 0.25 * u1[e]),
                                         std::abs(-0.25 * u0[e] + um[e] + 0.25 * u1[e])});
          if (reach >= fraction * limits[r]) flags[j](k, r) = 1;
        }
      }
    }
  }
  return flags;
}

TrajectoryPlanningResult PlanFull(const TpContext& c) {
  const int n = c.model->dof();
  const int phases = static_cast<int>(c.key_s.size()) - 1;
  const JointLimits& lim = c.options.limits;
  const Eigen::VectorXd limits = c.Limits();
  const FullPointLayout lay = FullPointLayout::Make(n);
  const int nx = lay.nx, nu = lay.nu;
  Problem problem;
  problem.name = "trajectory-planning (full)";
  for (int j = 0; j < phases; ++j) {
    const double s0 = c.key_s[j], s1 = c.key_s[j + 1];
    const bool cruise = c.CruisePhase(j);
    Phase ph("phase " + std::to_string(j), nx, nu, 0);
    for (const char* kind : {"q", "qd"}) {
      for (int i = 0; i < n; ++i) ph.state_names.push_back(kind + std::to_string(i + 1));
    }
    ph.state_names.push_back("s");
    ph.state_names.push_back("sd");
    for (const char* kind : {"tau", "qdd"}) {
      for (int i = 0; i < n; ++i) ph.control_names.push_back(kind + std::to_string(i + 1));
    }
    ph.control_names.push_back("sdd");
    ph.t0 = j == 0 ? EndpointBounds::Fixed(0.0) : EndpointBounds::Free(0.0, kInf);
    ph.tf = EndpointBounds::Free(0.0, kInf);
    ph.min_duration = 1e-5;
    ph.x_lower << lim.position_lower, -lim.velocity, s0, 0.0;
    ph.x_upper << lim.position_upper, lim.velocity, s1, kInf;
    ph.u_lower << -lim.torque, -lim.acceleration, cruise ? 0.0 : -kInf;
    ph.u_upper << lim.torque, lim.acceleration, cruise ? 0.0 : kInf;
    // A fixed process speed on the cruise (at its first point: sdd = 0 keeps it,
    // TpContext::FirstCruisePhase); the arc-speed caps elsewhere (ArcSpeedCaps: the fixed speed
    // on the ramps, the tool-speed limit).
    if (cruise && c.options.cruise_speed_mm_s > 0) {
      if (c.FirstCruisePhase(j)) {
        ph.x0_lower[lay.sd] = ph.x0_upper[lay.sd] = c.options.cruise_speed_mm_s;
      }
    } else if (j < static_cast<int>(c.sd_upper.size())) {
      ph.x_upper[lay.sd] = std::min(ph.x_upper[lay.sd], c.sd_upper[j]);
    }
    const Eigen::VectorXd qa = c.key_q.row(j).transpose(), qb = c.key_q.row(j + 1).transpose();
    ph.x0_lower.head(n) = ph.x0_upper.head(n) = qa;
    ph.xf_lower.head(n) = ph.xf_upper.head(n) = qb;
    ph.x0_lower[lay.s] = ph.x0_upper[lay.s] = s0;
    ph.xf_lower[lay.s] = ph.xf_upper[lay.s] = s1;
    if (j == 0) {
      ph.x0_lower.segment(n, n).setZero();
      ph.x0_upper.segment(n, n).setZero();
      ph.x0_lower[lay.sd] = ph.x0_upper[lay.sd] = 0.0;
    }
    if (j == phases - 1) {
      ph.xf_lower.segment(n, n).setZero();
      ph.xf_upper.segment(n, n).setZero();
      ph.xf_lower[lay.sd] = ph.xf_upper[lay.sd] = 0.0;
    }
    ph.dynamics = MakeStateRate(lay);
    BoundedFunction id;
    id.name = "dynamics";
    id.function = MakeDynamicsResidual(c.model, lay);
    id.lower = id.upper = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i) id.component_names.push_back("tau" + std::to_string(i + 1));
    ph.path.push_back(id);
    BoundedFunction pose;
    pose.name = "path";
    pose.function =
        std::make_shared<PoseConstraint>(c.model, c.path, c.orientation, lay.num_inputs,
                                         std::make_shared<AffineArcLength>(lay.s, 0.0, 1.0));
    {
      Eigen::VectorXd z0 = Eigen::VectorXd::Zero(lay.num_inputs);
      z0.head(n) = qa;
      z0[lay.s] = s0;
      pose.function = ProjectOntoMotionSpace(pose.function, z0, n);
    }
    pose.lower = pose.upper = Eigen::VectorXd::Zero(pose.function->num_outputs());
    pose.component_names = PoseComponentNames(*pose.function);
    pose.skip_first_point = pose.skip_last_point = true;  // q is fixed there by the key nodes
    ph.path.push_back(pose);
    if (c.ToolRow() >= 0) {  // path constraint 2: |J_p(q) qd|^2 <= v_max^2
      const int r = c.ToolRow();
      BoundedFunction tool;
      tool.name = "tool";
      tool.function = MakeToolSpeedSquared(c.model, lay);
      const auto [lo, hi] = c.RowBounds(r, limits[r]);
      tool.lower = Eigen::VectorXd::Constant(1, lo);
      tool.upper = Eigen::VectorXd::Constant(1, hi);
      tool.component_names = {c.RowName(r)};
      ph.path.push_back(tool);
    }
    if (c.energy_weight > 0) ph.lagrange = MakeControlEnergy(nx, nu, 0, n, c.energy_weight);
    if (c.minimize_time && j == phases - 1) ph.mayer = MakeFinalTime(nx, 0);

    // Guess: a time law (s, sd, sdd) at samples, mapped through the PP cubic of this interval.
    // From the reduced solution at its collocation points when there is one, otherwise a cubic
    // Hermite time law through the guessed key-node times and speeds.
    const PhaseSolution* red = nullptr;
    if (c.reduced_guess && static_cast<int>(c.reduced_guess->phases.size()) == phases) {
      red = &c.reduced_guess->phases[j];
      if (red->nx() != 2 || red->nu() != 1 || red->xm.cols() != red->intervals()) red = nullptr;
    }
    const double ta = red ? red->t0 : c.guess_key_t[j], tb = red ? red->tf : c.guess_key_t[j + 1];
    const double D = tb - ta;
    const double ma = c.guess_key_v[j] * D, mb = c.guess_key_v[j + 1] * D;
    ph.t0_guess = ta;
    ph.tf_guess = tb;
    const int samples = red ? 2 * red->intervals() + 1 : 4 * c.options.intervals_per_phase + 1;
    ph.guess.t.resize(samples);
    ph.guess.x.resize(nx, samples);
    ph.guess.u.resize(nu, samples);
    for (int k = 0; k < samples; ++k) {
      double t = 0, s = 0, sd = 0, sdd = 0;
      if (red) {  // node k/2 or the midpoint of interval k/2
        const int i = k / 2;
        const bool mid = k % 2 == 1;
        t = mid ? 0.5 * (red->t[i] + red->t[i + 1]) : red->t[i];
        s = mid ? red->xm(0, i) : red->x(0, i);
        sd = mid ? red->xm(1, i) : red->x(1, i);
        sdd = mid ? red->um(0, i) : red->u(0, i);
      } else {
        const double tau = static_cast<double>(k) / (samples - 1);
        double h[4], dh[4], ddh[4];
        HermiteBasis(tau, h, dh, ddh);
        t = ta + tau * D;
        s = h[0] * s0 + h[1] * ma + h[2] * s1 + h[3] * mb;
        sd = (dh[0] * s0 + dh[1] * ma + dh[2] * s1 + dh[3] * mb) / D;
        sdd = (ddh[0] * s0 + ddh[1] * ma + ddh[2] * s1 + ddh[3] * mb) / (D * D);
      }
      if (cruise) sdd = 0.0;
      if (red) s = std::clamp(s, s0, s1);
      Eigen::VectorXd qv, qdv, qddv;
      JointMotion(c.cubics[j], s, sd, sdd, &qv, &qdv, &qddv);
      ph.guess.t[k] = t;
      ph.guess.x.col(k) << qv, qdv, s, sd;
      ph.guess.u.col(k) << models::inverse_dynamics<double>(*c.model, qv, qdv, qddv), qddv, sdd;
    }
    problem.phases.push_back(std::move(ph));
  }
  problem.LinkConsecutivePhases();  // q, qd, s, sd and time (eqs. 39, 50)
  // The q and s rows at the key nodes are fixed on both sides, so the transcription would leave
  // them out. Measured: without them Ipopt ends 7.8 % above the closed-form duration on the
  // one-joint 10 mm case (tests/recipes, OneJointFullFormulationMatchesClosedForm) and takes 3.6x
  // longer on the 200 mm one; with them it matches to 2e-5. So the full form keeps them.
  for (Linkage& l : problem.linkages) l.skip_fixed_rows = false;

  // Limits tightened by the a-posteriori check: bounds on tau and qdd (controls) and qd (states),
  // and the tool-speed path constraint.
  const Transcription::Extension extend = [&](CollocationProblem& cp, Nlp& nlp) {
    ForEachTightenedLimit(c, cp, [&](int j, int pt, int r, double b) {
      if (r == c.ToolRow()) {  // path constraint 2
        const int row = cp.path_row(j, pt, 2);
        const auto [lo, hi] = c.RowBounds(r, b);
        if (row >= 0) nlp.SetConstraintBounds(row, lo, hi);
        return;
      }
      // A point's variables are [x, u], in the order of the point layout.
      const int block = r / n, i = r % n;
      const int offset = block == 0 ? lay.tau : block == 1 ? lay.qd : lay.qdd;
      const int v = cp.state_index(j, pt) + offset + i;
      nlp.SetVariableBounds(v, std::max(nlp.variable_lower()[v], -b),
                            std::min(nlp.variable_upper()[v], b));
    });
    // Limits on the whole interval: the control interpolant p(σ) on interval k is the
    // quadratic through u0 = p(0), um = p(1/2), u1 = p(1); split at σ = 1/2, its halves have the
    // Bernstein coefficients (u0, u0/4 + um - u1/4, um) and (um, -u0/4 + um + u1/4, u1), and
    // each half lies in the convex hull of its coefficients. With the three values bounded
    // (the variable bounds above), two linear rows per interval and limit bound all of p.
    for (int j = 0; j < static_cast<int>(c.whole_interval.size()) && j < phases; ++j) {
      const Eigen::MatrixXi& w = c.whole_interval[j];
      for (int k = 0; k < w.rows(); ++k) {
        for (int r = 0; r < w.cols(); ++r) {
          const int block = r / n, i = r % n;
          if (!w(k, r) || !c.FullControlRow(r) || !std::isfinite(limits[r])) continue;
          const int offset = (block == 0 ? lay.tau : lay.qdd) + i;
          const int v0 = cp.state_index(j, 2 * k) + offset;
          const int vm = cp.state_index(j, 2 * k + 1) + offset;
          const int v1 = cp.state_index(j, 2 * k + 2) + offset;
          // The tightest bound of the interval's three points (the check may have scaled them).
          double b = limits[r];
          for (int pt = 2 * k; pt <= 2 * k + 2; ++pt) {
            b = std::min(b, limits[r] * c.LimitScale(j, pt, r));
          }
          const std::string where = "phase " + std::to_string(j) + " / interval " +
                                    std::to_string(k) + " / whole-interval " + c.RowName(r);
          for (int half = 0; half < 2; ++half) {
            const int row =
                nlp.AddConstraint(-b, b, where + (half ? " (second half)" : " (first half)"));
            nlp.AddLinearTerm(row, v0, half ? -0.25 : 0.25);
            nlp.AddLinearTerm(row, vm, 1.0);
            nlp.AddLinearTerm(row, v1, half ? 0.25 : -0.25);
          }
        }
      }
    }
    AddArcSpeedHullRows(c, cp, nlp, [&](int j, int pt, int which) {
      return cp.state_index(j, pt) + (which == 0 ? lay.s : which == 1 ? lay.sd : lay.sdd);
    });
  };

  return SolveTp(
      c, problem,
      [&](const Solution& sol, double period, PlannedTrajectory* traj,
          std::vector<double>* key_times, std::vector<double>* key_speeds, double* cruise_speed) {
        SamplePhases(
            c, sol, period, lay.sd,
            [&](int, const PhaseSolution& ps, double t) {
              const Eigen::VectorXd x = ps.State(t), u = ps.Control(t);
              return TrajectorySample{x[lay.s], x.head(n), x.segment(n, n), u.head(n)};
            },
            traj, key_times, key_speeds, cruise_speed);
      },
      extend);
}

}  // namespace sotp::recipes::internal
