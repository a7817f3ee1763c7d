#include "sotp/transcription/error_estimate.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sotp/core/quadrature.h"
#include "sotp/transcription/transcription.h"

namespace sotp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Evaluates a point function on the interpolants at t; false if it fails or is not finite.
bool EvalAt(const Phase& ph, const PhaseSolution& ps, const NlpFunction& f, double t,
            Eigen::VectorXd& z, Eigen::VectorXd& out) {
  z.head(ph.nx) = ps.State(t);
  z.segment(ph.nx, ph.nu) = ps.Control(t);
  z.segment(ph.nx + ph.nu, ph.np) = ps.p;
  z[ph.nx + ph.nu + ph.np] = t;
  return f.Evaluate(z.data(), out.data()) && out.allFinite();
}

// Absolute integrated residual per state of interval [a, b].
Eigen::VectorXd IntervalResidual(const Phase& ph, const PhaseSolution& ps, double a, double b,
                                 Eigen::VectorXd& z, Eigen::VectorXd& f) {
  Eigen::VectorXd integral = Eigen::VectorXd::Zero(ph.nx);
  for (int q = 0; q < GaussLegendre8::kPoints; ++q) {
    const double t = 0.5 * (a + b) + 0.5 * (b - a) * GaussLegendre8::kNodes[q];
    if (!EvalAt(ph, ps, *ph.dynamics, t, z, f)) return Eigen::VectorXd::Constant(ph.nx, kInf);
    integral += (0.5 * (b - a) * GaussLegendre8::kWeights[q]) * (ps.StateRate(t) - f).cwiseAbs();
  }
  return integral;
}

}  // namespace

std::vector<std::vector<double>> DynamicsResidualErrors(const Problem& problem,
                                                        const Solution& solution) {
  std::vector<std::vector<double>> out;
  for (size_t j = 0; j < solution.phases.size(); ++j) {
    const Phase& ph = problem.phases[j];
    const PhaseSolution& ps = solution.phases[j];
    std::vector<double> e(ps.intervals(), 0.0);
    Eigen::VectorXd z(ph.nx + ph.nu + ph.np + 1), f(ph.nx);
    for (int k = 0; k < ps.intervals(); ++k) {
      e[k] = IntervalResidual(ph, ps, ps.t[k], ps.t[k + 1], z, f).maxCoeff();
    }
    out.push_back(std::move(e));
  }
  return out;
}

DiscretizationError EstimateDiscretizationError(const Problem& problem, const Solution& solution,
                                                const Transcription& transcription) {
  DiscretizationError err;
  const std::vector<double> interior = transcription.InteriorPoints();  // of the uniform degree
  double duration = 0.0;
  for (const PhaseSolution& ps : solution.phases) duration += std::abs(ps.tf - ps.t0);
  // Scale of J: |J|, or the integral of |L| where the objective nearly cancels.
  double abs_integral = 0.0;
  // Per phase per interval: the absolute quadrature error of the Lagrange term (scaled once the
  // scale is known, below).
  std::vector<std::vector<double>> objective_abs;
  for (size_t j = 0; j < solution.phases.size(); ++j) {
    const Phase& ph = problem.phases[j];
    const PhaseSolution& ps = solution.phases[j];
    const int n = ps.intervals();
    Eigen::VectorXd z(ph.nx + ph.nu + ph.np + 1), f(ph.nx), l(1);
    // Betts' scale: the largest |x~_i| and |dx~_i/dt| at the nodes.
    Eigen::VectorXd w = Eigen::VectorXd::Zero(ph.nx);
    for (int k = 0; k <= n; ++k) {
      w = w.cwiseMax(ps.x.col(k).cwiseAbs());
      if (ps.f.col(k).allFinite()) w = w.cwiseMax(ps.f.col(k).cwiseAbs());
    }
    std::vector<double> dyn(n, 0.0), obj(n, 0.0);
    for (int k = 0; k < n; ++k) {
      const double a = ps.t[k], b = ps.t[k + 1];
      const Eigen::VectorXd eta = IntervalResidual(ph, ps, a, b, z, f);
      dyn[k] = (eta.array() / (1.0 + w.array())).maxCoeff();
      if (!ph.lagrange) continue;
      // The Lagrange integral of the interpolants against the method's quadrature of it.
      double exact = 0.0, method = 0.0;
      bool ok = true;
      for (int q = 0; q < GaussLegendre8::kPoints && ok; ++q) {
        const double t = 0.5 * (a + b) + 0.5 * (b - a) * GaussLegendre8::kNodes[q];
        ok = EvalAt(ph, ps, *ph.lagrange, t, z, l);
        exact += 0.5 * (b - a) * GaussLegendre8::kWeights[q] * l[0];
      }
      // A Radau interval of its own degree: its weights and the solution's interior points.
      const bool own_degree = !ps.mesh.degree.empty() && !ps.interior_start.empty();
      const std::vector<double> weights = own_degree
                                              ? transcription.QuadratureWeightsForDegree(
                                                    b - a, transcription.IntervalDegree(ps.mesh, k))
                                              : transcription.QuadratureWeights(b - a);
      for (size_t i = 0; i < weights.size() && ok; ++i) {
        const double s = i == 0                    ? 0.0
                         : i == weights.size() - 1 ? 1.0
                         : own_degree              ? ps.InteriorOffset(k, static_cast<int>(i) - 1)
                                                   : interior[i - 1];
        ok = EvalAt(ph, ps, *ph.lagrange, a + s * (b - a), z, l);
        method += weights[i] * l[0];
      }
      obj[k] = ok ? std::abs(exact - method) : kInf;
      abs_integral += std::abs(exact);
    }
    objective_abs.push_back(std::move(obj));
    err.dynamics_intervals.push_back(std::move(dyn));
  }
  err.objective_scale =
      std::max({std::abs(solution.objective), abs_integral, std::numeric_limits<double>::min()});
  for (size_t j = 0; j < solution.phases.size(); ++j) {
    const PhaseSolution& ps = solution.phases[j];
    const int n = ps.intervals();
    const std::vector<double>& dyn = err.dynamics_intervals[j];
    std::vector<double> combined(n);
    for (int k = 0; k < n; ++k) {
      const double obj = objective_abs[j][k] / err.objective_scale;
      const double h = ps.t[k + 1] - ps.t[k];
      const double share = (duration > 0.0 && h > 0.0) ? duration / h : 1.0;
      const double d = std::isnan(dyn[k]) ? kInf : dyn[k];
      combined[k] = std::max(d, obj * share);
      err.dynamics = std::max(err.dynamics, d);
      err.objective += obj;
    }
    err.intervals.push_back(std::move(combined));
  }
  err.estimate = std::max(err.dynamics, err.objective);
  return err;
}

}  // namespace sotp
