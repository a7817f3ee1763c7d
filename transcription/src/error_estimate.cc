#include "sotp/transcription/error_estimate.h"

#include <cmath>

#include "sotp/core/quadrature.h"

namespace sotp {

std::vector<std::vector<double>> DynamicsResidualErrors(const Problem& problem,
                                                        const Solution& solution) {
  std::vector<std::vector<double>> out;
  for (size_t j = 0; j < solution.phases.size(); ++j) {
    const Phase& ph = problem.phases[j];
    const PhaseSolution& ps = solution.phases[j];
    std::vector<double> e(ps.intervals(), 0.0);
    Eigen::VectorXd z(ph.nx + ph.nu + ph.np + 1), f(ph.nx);
    for (int k = 0; k < ps.intervals(); ++k) {
      const double a = ps.t[k], b = ps.t[k + 1];
      Eigen::VectorXd integral = Eigen::VectorXd::Zero(ph.nx);
      for (int q = 0; q < GaussLegendre8::kPoints; ++q) {
        const double t = 0.5 * (a + b) + 0.5 * (b - a) * GaussLegendre8::kNodes[q];
        z.head(ph.nx) = ps.State(t);
        z.segment(ph.nx, ph.nu) = ps.Control(t);
        z.segment(ph.nx + ph.nu, ph.np) = ps.p;
        z[ph.nx + ph.nu + ph.np] = t;
        if (!ph.dynamics->Evaluate(z.data(), f.data())) {
          integral.setConstant(INFINITY);
          break;
        }
        integral +=
            (0.5 * (b - a) * GaussLegendre8::kWeights[q]) * (ps.StateRate(t) - f).cwiseAbs();
      }
      e[k] = integral.maxCoeff();
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace sotp
