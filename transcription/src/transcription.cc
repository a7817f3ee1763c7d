#include "sotp/transcription/transcription.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "midpoint_function.h"
#include "phase_point_function.h"
#include "sotp/core/errors.h"

namespace sotp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<std::string> Names(int n, const std::function<std::string(int)>& name) {
  std::vector<std::string> out;
  out.reserve(n);
  for (int i = 0; i < n; ++i) out.push_back(name(i));
  return out;
}

// Linear interpolation of guess samples at absolute time t.
Eigen::VectorXd SampleGuess(const Eigen::VectorXd& ts, const Eigen::MatrixXd& v, double t) {
  const int n = static_cast<int>(ts.size());
  if (v.rows() == 0) return Eigen::VectorXd();
  if (t <= ts[0]) return v.col(0);
  if (t >= ts[n - 1]) return v.col(n - 1);
  const int k = static_cast<int>(std::upper_bound(ts.data(), ts.data() + n, t) - ts.data()) - 1;
  const double a = (t - ts[k]) / (ts[k + 1] - ts[k]);
  return v.col(k) * (1 - a) + v.col(k + 1) * a;
}

bool WarmStartMatches(const Problem& problem, const Solution* ws) {
  if (!ws || ws->phases.size() != problem.phases.size()) return false;
  for (size_t j = 0; j < problem.phases.size(); ++j) {
    const PhaseSolution& ps = ws->phases[j];
    if (ps.nx() != problem.phases[j].nx || ps.nu() != problem.phases[j].nu ||
        ps.p.size() != problem.phases[j].np || ps.intervals() < 1) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::unique_ptr<CollocationProblem> Transcription::Build(const Problem& problem,
                                                         const std::vector<Mesh>& meshes,
                                                         const Solution* warm_start) const {
  return Build(problem, meshes, warm_start, nullptr);
}

std::unique_ptr<CollocationProblem> Transcription::Build(const Problem& problem,
                                                         const std::vector<Mesh>& meshes,
                                                         const Solution* warm_start,
                                                         const Extension& extend) const {
  problem.Validate();
  if (meshes.size() != problem.phases.size()) {
    throw InputError("transcription: " + std::to_string(meshes.size()) + " meshes for " +
                     std::to_string(problem.phases.size()) + " phases");
  }
  for (size_t j = 0; j < meshes.size(); ++j) {
    const std::string what = "phase '" + problem.phases[j].name + "' mesh";
    meshes[j].Validate(what);
    if (!meshes[j].degree.empty() && !PerIntervalDegrees()) {
      throw InputError(what + ": a degree per interval needs the radau transcription, not " +
                       name());
    }
  }
  auto cp = std::unique_ptr<CollocationProblem>(new CollocationProblem());
  cp->problem_ = problem;
  cp->meshes_ = meshes;
  cp->kind_ = kind();
  cp->nlp_ = std::make_unique<Nlp>();
  Nlp& nlp = *cp->nlp_;
  const bool warm = WarmStartMatches(problem, warm_start);
  const bool interior_states = InteriorStates();
  cp->points_per_interval_ = 1 + static_cast<int>(InteriorPoints().size());
  const double sign = problem.maximize ? -1.0 : 1.0;
  nlp.set_maximization(problem.maximize);

  for (size_t j = 0; j < problem.phases.size(); ++j) {
    const Phase& ph = problem.phases[j];
    const Mesh& mesh = meshes[j];
    const int n_int = mesh.intervals();
    CollocationProblem::PhaseLayout lay;

    // Time and parameters, with the guess.
    double t0g = ph.t0_guess, tfg = ph.tf_guess;
    Eigen::VectorXd pg = ph.p_guess;
    if (warm) {
      t0g = warm_start->phases[j].t0;
      tfg = warm_start->phases[j].tf;
      pg = warm_start->phases[j].p;
    }
    t0g = std::clamp(t0g, ph.t0.lower, ph.t0.upper);
    tfg = std::clamp(tfg, ph.tf.lower, ph.tf.upper);
    if (!(tfg > t0g)) tfg = t0g + std::max(ph.min_duration, 1.0);
    const std::string pre = ph.name + ".";
    lay.t0 = nlp.AddVariables(pre + "t", 2, Eigen::Vector2d(ph.t0.lower, ph.tf.lower),
                              Eigen::Vector2d(ph.t0.upper, ph.tf.upper), Eigen::Vector2d(t0g, tfg),
                              {"t0", "tf"});
    nlp.AddVariables(pre + "p", ph.np, ph.p_lower, ph.p_upper, pg,
                     Names(ph.np, [&](int i) { return ph.parameter_name(i); }));

    // Interior points of every interval (by its degree for Radau), each degree's once.
    std::vector<const std::vector<double>*> interior(n_int);
    std::map<int, std::vector<double>> by_degree;
    for (int k = 0; k < n_int; ++k) {
      const int d = IntervalDegree(mesh, k);
      auto it = by_degree.find(d);
      if (it == by_degree.end()) it = by_degree.emplace(d, InteriorPointsForDegree(d)).first;
      interior[k] = &it->second;
    }
    // Collocation points: node k, interior points of interval k, ..., node N. Per point: its
    // interval and its index in it (0 at a node).
    std::vector<int> point_interval, point_offset;
    for (int k = 0; k <= n_int; ++k) {
      lay.node_points.push_back(static_cast<int>(lay.sigma.size()));
      lay.sigma.push_back(mesh.tau[k]);
      lay.offsets.push_back(0.0);
      point_interval.push_back(k);
      point_offset.push_back(0);
      if (k == n_int) break;
      int i = 0;
      for (double a : *interior[k]) {
        lay.sigma.push_back(mesh.tau[k] + a * mesh.width(k));
        lay.offsets.push_back(a);
        point_interval.push_back(k);
        point_offset.push_back(++i);
      }
    }
    const int n_pts = static_cast<int>(lay.sigma.size());
    // "start", "node 3", "mid 3" (interior point of interval 3), "end": in labels and messages.
    auto point_name = [&](int pt) -> std::string {
      if (pt == 0) return "start";
      if (pt == n_pts - 1) return "end";
      const int k = point_interval[pt], i = point_offset[pt];
      if (i == 0) return "node " + std::to_string(k);
      return (interior[k]->size() == 1 ? "mid " : "point " + std::to_string(i) + " of interval ") +
             std::to_string(k);
    };
    const auto x_names = Names(ph.nx, [&](int i) { return ph.state_name(i); });
    const auto u_names = Names(ph.nu, [&](int i) { return ph.control_name(i); });
    for (int pt = 0; pt < n_pts; ++pt) {
      const double sg = lay.sigma[pt];
      const double t = t0g + sg * (tfg - t0g);
      Eigen::VectorXd xg, ug;
      if (warm) {
        const PhaseSolution& ps = warm_start->phases[j];
        const double tw = ps.t0 + sg * (ps.tf - ps.t0);
        xg = ps.State(tw);
        ug = ps.Control(tw);
      } else if (ph.guess.t.size() > 0) {
        xg = SampleGuess(ph.guess.t, ph.guess.x, t);
        ug = SampleGuess(ph.guess.t, ph.guess.u, t);
      } else {
        xg = ph.x0_guess * (1 - sg) + ph.xf_guess * sg;
        ug = ph.u_guess;
      }
      Eigen::VectorXd xl = ph.x_lower, xu = ph.x_upper;
      const bool is_first = pt == 0, is_last = pt == n_pts - 1;
      if (is_first) {
        xl = xl.cwiseMax(ph.x0_lower);
        xu = xu.cwiseMin(ph.x0_upper);
      }
      if (is_last) {
        xl = xl.cwiseMax(ph.xf_lower);
        xu = xu.cwiseMin(ph.xf_upper);
      }
      for (int i = 0; i < ph.nx; ++i) {
        if (xl[i] > xu[i]) {
          const bool first =
              is_first && (ph.x0_lower[i] > ph.x_upper[i] || ph.x0_upper[i] < ph.x_lower[i]);
          const Eigen::VectorXd& el = first ? ph.x0_lower : ph.xf_lower;
          const Eigen::VectorXd& eu = first ? ph.x0_upper : ph.xf_upper;
          throw InputError("phase '" + ph.name + "': bounds on " + (first ? "x0" : "xf") +
                           " component " + ph.state_name(i) + " [" + MessageNumber(el[i]) + ", " +
                           MessageNumber(eu[i]) + "] do not meet the state bounds x_lower/" +
                           "x_upper [" + MessageNumber(ph.x_lower[i]) + ", " +
                           MessageNumber(ph.x_upper[i]) + "]" +
                           (is_first && is_last ? " (or x0 and xf bounds do not meet)" : ""));
        }
      }
      const std::string where = point_name(pt);
      const bool has_state = interior_states || point_offset[pt] == 0;
      lay.point_start.push_back(has_state ? nlp.AddVariables(pre + "x@" + where, ph.nx, xl, xu,
                                                             xg.cwiseMax(xl).cwiseMin(xu), x_names)
                                          : -1);
      lay.control_start.push_back(
          nlp.AddVariables(pre + "u@" + where, ph.nu, ph.u_lower, ph.u_upper,
                           ug.cwiseMax(ph.u_lower).cwiseMin(ph.u_upper), u_names));
    }

    // Point functions: scaled dynamics and Lagrange integrand; path constraints.
    // At a point without state variables (compressed midpoint) a function's inputs are
    // [x_k, u_k, x_k+1, u_k+1, u_m, p, t0, tf] and the state is eq. 15's (midpoint_function.h).
    auto append_xu = [&](std::vector<int>& in, int pt, bool with_state) {
      if (with_state) {
        for (int i = 0; i < ph.nx; ++i) in.push_back(lay.point_start[pt] + i);
      }
      for (int i = 0; i < ph.nu; ++i) in.push_back(lay.control_start[pt] + i);
    };
    auto inputs_of = [&](int pt) {
      std::vector<int> in;
      if (lay.point_start[pt] >= 0) {
        append_xu(in, pt, true);
      } else {
        append_xu(in, pt - 1, true);
        append_xu(in, pt + 1, true);
        append_xu(in, pt, false);
      }
      for (int i = 0; i < ph.np; ++i) in.push_back(lay.t0 + 2 + i);
      in.push_back(lay.t0);
      in.push_back(lay.t0 + 1);
      return in;
    };
    // Function of point `pt` from a point function f(x, u, p, t) (scaled by the duration or not).
    auto point_function = [&](const std::shared_ptr<const NlpFunction>& f, int pt,
                              bool scale) -> std::shared_ptr<const NlpFunction> {
      auto g = std::make_shared<internal::PhasePointFunction>(f, lay.sigma[pt], scale);
      if (lay.point_start[pt] >= 0) return g;
      const int k = point_interval[pt];
      return std::make_shared<internal::MidpointFunction>(
          g, std::make_shared<internal::PhasePointFunction>(ph.dynamics, lay.sigma[pt - 1], true),
          std::make_shared<internal::PhasePointFunction>(ph.dynamics, lay.sigma[pt + 1], true),
          mesh.width(k), ph.nx, ph.nu, ph.np);
    };
    std::vector<int> dyn(n_pts), lag(n_pts, -1);
    std::vector<std::string> state_names;
    for (int i = 0; i < ph.nx; ++i) state_names.push_back(ph.state_name(i));
    for (int pt = 0; pt < n_pts; ++pt) {
      const auto in = inputs_of(pt);
      const std::string at = " at " + point_name(pt);
      dyn[pt] = nlp.AddFunction(point_function(ph.dynamics, pt, true), in, pre + "dynamics" + at,
                                state_names);
      if (ph.lagrange) {
        lag[pt] = nlp.AddFunction(point_function(ph.lagrange, pt, true), in, pre + "lagrange" + at);
      }
      if (lay.point_start[pt] < 0) {
        // The state bounds, which a state variable would carry, as rows on eq. 15's state.
        const int fid = nlp.AddFunction(point_function(std::make_shared<internal::StateFunction>(
                                                           ph.nx, ph.nx + ph.nu + ph.np + 1),
                                                       pt, false),
                                        in, pre + "x" + at, state_names);
        for (int i = 0; i < ph.nx; ++i) {
          if (!std::isfinite(ph.x_lower[i]) && !std::isfinite(ph.x_upper[i])) continue;
          const int r = nlp.AddConstraint(ph.x_lower[i], ph.x_upper[i],
                                          "phase '" + ph.name + "' / " + point_name(pt) +
                                              " / state bound / " + ph.state_name(i));
          nlp.AddTerm(r, fid, i, 1.0);
        }
      }
      lay.path_rows.emplace_back(ph.path.size(), -1);
      for (size_t ci = 0; ci < ph.path.size(); ++ci) {
        const BoundedFunction& c = ph.path[ci];
        if ((c.skip_first_point && pt == 0) || (c.skip_last_point && pt == n_pts - 1)) continue;
        lay.path_rows[pt][ci] = nlp.num_constraints();
        const int fid = nlp.AddFunction(
            point_function(c.function, pt, false), in, pre + c.name + at,
            c.component_names.empty() ? std::vector<std::string>{} : c.component_names);
        for (int i = 0; i < c.function->num_outputs(); ++i) {
          const std::string comp = i < static_cast<int>(c.component_names.size())
                                       ? c.component_names[i]
                                       : std::to_string(i);
          const int r = nlp.AddConstraint(c.lower[i], c.upper[i],
                                          "phase '" + ph.name + "' / point " + std::to_string(pt) +
                                              " (t/T=" + std::to_string(lay.sigma[pt]) + ") / " +
                                              c.name + " / " + comp);
          nlp.AddTerm(r, fid, i, 1.0);
        }
      }
    }

    // Interval rows and Lagrange quadrature.
    for (int k = 0; k < n_int; ++k) {
      const int pk = lay.node_points[k];
      const int per_interval = 1 + static_cast<int>(interior[k]->size());
      const double h = mesh.width(k);
      IntervalPoints points;
      for (int q = 0; q <= per_interval; ++q) {
        points.x.push_back(lay.point_start[pk + q]);
        points.u.push_back(lay.control_start[pk + q]);
        points.F.push_back(dyn[pk + q]);
      }
      AddIntervalRows(nlp, ph, k, h, points, k == n_int - 1, &cp->defect_rows_);
      if (ph.lagrange) {
        const std::vector<double> w = QuadratureWeightsForDegree(h, IntervalDegree(mesh, k));
        for (int q = 0; q <= per_interval; ++q) {
          if (w[q] != 0.0) nlp.AddObjectiveTerm(lag[pk + q], 0, sign * w[q]);
        }
      }
    }

    // Events: Mayer term and boundary constraints on [x0, t0, xf, tf, p].
    std::vector<int> ev;
    for (int i = 0; i < ph.nx; ++i) ev.push_back(lay.point_start.front() + i);
    ev.push_back(lay.t0);
    for (int i = 0; i < ph.nx; ++i) ev.push_back(lay.point_start.back() + i);
    ev.push_back(lay.t0 + 1);
    for (int i = 0; i < ph.np; ++i) ev.push_back(lay.t0 + 2 + i);
    if (ph.mayer) nlp.AddObjectiveTerm(nlp.AddFunction(ph.mayer, ev, pre + "mayer"), 0, sign);
    for (const BoundedFunction& c : ph.boundary) {
      const int fid = nlp.AddFunction(c.function, ev, pre + c.name);
      for (int i = 0; i < c.function->num_outputs(); ++i) {
        const std::string comp = i < static_cast<int>(c.component_names.size())
                                     ? c.component_names[i]
                                     : std::to_string(i);
        const int r =
            nlp.AddConstraint(c.lower[i], c.upper[i],
                              "phase '" + ph.name + "' / boundary / " + c.name + " / " + comp);
        nlp.AddTerm(r, fid, i, 1.0);
      }
    }
    if (!ph.t0.fixed() || !ph.tf.fixed()) {
      const int r =
          nlp.AddConstraint(ph.min_duration, kInf, "phase '" + ph.name + "' / duration tf - t0");
      nlp.AddLinearTerm(r, lay.t0 + 1, 1.0);
      nlp.AddLinearTerm(r, lay.t0, -1.0);
    }
    cp->layout_.push_back(std::move(lay));
  }

  // Linkages between phases.
  for (const Linkage& l : problem.linkages) {
    const Phase& a = problem.phases[l.phase_a];
    const Phase& b = problem.phases[l.phase_b];
    const auto& la = cp->layout_[l.phase_a];
    const auto& lb = cp->layout_[l.phase_b];
    const std::string where = "linkage '" + a.name + "' -> '" + b.name + "'";
    if (l.continuity) {
      // v_a = v_b, unless the bounds already fix both to the same value: such a row would be a
      // redundant equality (a rank-deficient Jacobian that costs the solver digits).
      auto link = [&](int va, int vb, const std::string& what) {
        const double la_lo = nlp.variable_lower()[va], la_hi = nlp.variable_upper()[va];
        const double lb_lo = nlp.variable_lower()[vb], lb_hi = nlp.variable_upper()[vb];
        if (la_lo == la_hi && lb_lo == lb_hi && l.skip_fixed_rows) {
          if (la_lo != lb_lo) {
            throw InputError(where + ": " + what + " is fixed to " + MessageNumber(la_lo) +
                             " at the end of '" + a.name + "' and to " + MessageNumber(lb_lo) +
                             " at the start of '" + b.name + "', so continuity cannot hold");
          }
          return;
        }
        const int r = nlp.AddConstraint(0.0, 0.0, where + " / " + what);
        nlp.AddLinearTerm(r, va, 1.0);
        nlp.AddLinearTerm(r, vb, -1.0);
      };
      for (int i = 0; i < a.nx; ++i) {
        link(la.point_start.back() + i, lb.point_start.front() + i, "state " + a.state_name(i));
      }
      link(la.t0 + 1, lb.t0, "time");
      continue;
    }
    std::vector<int> in;
    for (int i = 0; i < a.nx; ++i) in.push_back(la.point_start.back() + i);
    in.push_back(la.t0 + 1);
    for (int i = 0; i < a.np; ++i) in.push_back(la.t0 + 2 + i);
    for (int i = 0; i < b.nx; ++i) in.push_back(lb.point_start.front() + i);
    in.push_back(lb.t0);
    for (int i = 0; i < b.np; ++i) in.push_back(lb.t0 + 2 + i);
    const BoundedFunction& c = l.function;
    const int fid = nlp.AddFunction(c.function, in, where + " / " + c.name);
    for (int i = 0; i < c.function->num_outputs(); ++i) {
      const int r = nlp.AddConstraint(c.lower[i], c.upper[i],
                                      where + " / " + c.name + " / " + std::to_string(i));
      nlp.AddTerm(r, fid, i, 1.0);
    }
  }
  if (extend) extend(*cp, nlp);
  nlp.Finalize();
  return cp;
}

int CollocationProblem::total_intervals() const {
  int n = 0;
  for (const Mesh& m : meshes_) n += m.intervals();
  return n;
}

Solution CollocationProblem::Reconstruct(const Eigen::VectorXd& xv) const {
  if (xv.size() != nlp_->num_variables()) {
    throw InputError("Reconstruct: point has size " + std::to_string(xv.size()) + ", NLP has " +
                     std::to_string(nlp_->num_variables()) + " variables");
  }
  Solution sol;
  const bool radau = kind_ == TranscriptionKind::kRadau;
  for (size_t j = 0; j < problem_.phases.size(); ++j) {
    const Phase& ph = problem_.phases[j];
    const PhaseLayout& lay = layout_[j];
    PhaseSolution ps;
    ps.name = ph.name;
    ps.kind = kind_;
    ps.mesh = meshes_[j];
    ps.t0 = xv[lay.t0];
    ps.tf = xv[lay.t0 + 1];
    ps.p = xv.segment(lay.t0 + 2, ph.np);
    const int n = meshes_[j].intervals();
    ps.t.resize(n + 1);
    ps.x.resize(ph.nx, n + 1);
    ps.u.resize(ph.nu, n + 1);
    ps.f.resize(ph.nx, n + 1);
    Eigen::MatrixXd* xi = &ps.xm;  // interior points
    Eigen::MatrixXd* ui = &ps.um;
    Eigen::MatrixXd* fi = &ps.fm;
    const int n_inner = static_cast<int>(lay.sigma.size()) - (n + 1);
    if (radau) {
      if (meshes_[j].degree.empty()) {
        ps.interior.assign(lay.offsets.begin() + 1, lay.offsets.begin() + lay.node_points[1]);
      } else {
        for (int k = 0; k <= n; ++k) ps.interior_start.push_back(lay.node_points[k] - k);
        for (int pt = 0; pt < static_cast<int>(lay.offsets.size()); ++pt) {
          if (lay.offsets[pt] != 0.0) ps.interior_offsets.push_back(lay.offsets[pt]);
        }
      }
      xi = &ps.xc;
      ui = &ps.uc;
      fi = &ps.fc;
    }
    xi->resize(ph.nx, n_inner);
    ui->resize(ph.nu, n_inner);
    fi->resize(ph.nx, n_inner);
    Eigen::VectorXd z(ph.nx + ph.nu + ph.np + 1), fv(ph.nx);
    auto eval = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& u, double t) {
      z.head(ph.nx) = x;
      z.segment(ph.nx, ph.nu) = u;
      z.segment(ph.nx + ph.nu, ph.np) = ps.p;
      z[ph.nx + ph.nu + ph.np] = t;
      if (!ph.dynamics->Evaluate(z.data(), fv.data())) fv.setConstant(std::nan(""));
      return fv;
    };
    // Nodes first: a compressed midpoint's state comes from them (eq. 15).
    for (int k = 0; k <= n; ++k) {
      const int pt = lay.node_points[k];
      ps.t[k] = ps.t0 + lay.sigma[pt] * (ps.tf - ps.t0);
      ps.x.col(k) = xv.segment(lay.point_start[pt], ph.nx);
      ps.u.col(k) = xv.segment(lay.control_start[pt], ph.nu);
      ps.f.col(k) = eval(ps.x.col(k), ps.u.col(k), ps.t[k]);
    }
    for (int k = 0; k < n; ++k) {
      for (int pt = lay.node_points[k] + 1; pt < lay.node_points[k + 1]; ++pt) {
        const int c = pt - k - 1;
        const double t = ps.t0 + lay.sigma[pt] * (ps.tf - ps.t0);
        if (lay.point_start[pt] >= 0) {
          xi->col(c) = xv.segment(lay.point_start[pt], ph.nx);
        } else {
          const double h = ps.t[k + 1] - ps.t[k];
          xi->col(c) =
              0.5 * (ps.x.col(k) + ps.x.col(k + 1)) + h / 8.0 * (ps.f.col(k) - ps.f.col(k + 1));
        }
        ui->col(c) = xv.segment(lay.control_start[pt], ph.nu);
        fi->col(c) = eval(xi->col(c), ui->col(c), t);
      }
    }
    sol.phases.push_back(std::move(ps));
  }
  return sol;
}

double CollocationProblem::Objective(const Eigen::VectorXd& x) {
  double f = std::nan("");
  nlp_->EvalObjective(x.data(), &f);
  return problem_.maximize ? -f : f;
}

double CollocationProblem::MaxDefect(const Eigen::VectorXd& x) {
  std::vector<double> g(nlp_->num_constraints());
  if (!nlp_->EvalConstraints(x.data(), g.data())) return std::numeric_limits<double>::infinity();
  double m = 0.0;
  for (int r : defect_rows_) m = std::max(m, std::abs(g[r]));
  return m;
}

}  // namespace sotp
