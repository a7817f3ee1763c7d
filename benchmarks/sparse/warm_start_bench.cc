// Does the Gauss-Newton projection onto the equality constraints (warm_start=project) reduce
// Ipopt iterations? Cart-pole and brachistochrone (examples/), Hermite-Simpson, from the
// problems' own linear guess and from a poor guess (states constant at the initial state,
// controls zero), with and without projection. Also solves once with the Jacobian from colored
// finite differences (derivatives=fd-colored) and reports the objective's relative difference
// from the AD solve. Prints a markdown table. Usage: sotp_sparse_warm_start_bench
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sotp/core/sparse/colored_fd.h"
#include "sotp/core/sparse/projection.h"
#include "sotp/examples/problems.h"
#include "sotp/solvers/registry.h"
#include "sotp/transcription/transcription.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Outcome {
  std::string status;
  int iterations = 0;
  double objective = NAN;
  double seconds = 0.0;
};

sotp::Problem WithGuess(sotp::Problem problem, bool poor) {
  if (!poor) return problem;
  for (sotp::Phase& ph : problem.phases) {
    ph.guess = sotp::TrajectoryGuess{};
    ph.xf_guess = ph.x0_guess;
    ph.u_guess = Eigen::VectorXd::Zero(ph.nu).cwiseMax(ph.u_lower).cwiseMin(ph.u_upper);
  }
  return problem;
}

Outcome Solve(sotp::Nlp& nlp, const Eigen::VectorXd& x0, const sotp::NlpSolver& solver) {
  nlp.set_initial_point(x0);
  sotp::SolverOptions options;
  options.max_iterations = 1000;
  const auto start = Clock::now();
  const sotp::SolveResult r = solver.Solve(nlp, options);
  Outcome o;
  o.status = sotp::ToString(r.status);
  o.iterations = r.iterations;
  o.objective = r.objective;
  o.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return o;
}

}  // namespace

int main() {
  auto ipopt = sotp::MakeSolver("ipopt");
  if (!ipopt->available()) {
    std::printf("Ipopt is not available in this build: nothing to measure.\n");
    return 0;
  }
  std::printf("Hermite-Simpson, Ipopt (exact Hessian, tol 1e-8). Iterations and status; "
              "'proj' = after ProjectOntoEqualities (its GN iterations and time in brackets).\n\n");
  std::printf("| problem | intervals | guess | eq. violation of guess | plain: status, iters, "
              "time | projected: status, iters, time [GN its, time] | objective plain | "
              "objective projected | fd-colored: iters, rel. obj. diff |\n");
  std::printf("|---|---:|---|---:|---|---|---:|---:|---|\n");
  for (const std::string name : {"cart-pole", "brachistochrone"}) {
    for (int intervals : {50, 200}) {
      for (bool poor : {false, true}) {
        const sotp::examples::BuiltinProblem bp = sotp::examples::MakeProblem(name);
        const sotp::Problem problem = WithGuess(bp.problem, poor);
        std::vector<sotp::Mesh> meshes(problem.phases.size(), sotp::Mesh::Uniform(intervals));
        auto transcription = sotp::MakeTranscription(sotp::TranscriptionKind::kHermiteSimpson);
        auto cp = transcription->Build(problem, meshes);
        sotp::Nlp& nlp = cp->nlp();
        const Eigen::VectorXd guess = nlp.initial_point();

        const Outcome plain = Solve(nlp, guess, *ipopt);
        const auto t_proj = Clock::now();
        const sotp::sparse::ProjectionResult proj = sotp::sparse::ProjectOntoEqualities(nlp, guess);
        const double proj_s = std::chrono::duration<double>(Clock::now() - t_proj).count();
        const Outcome projected = Solve(nlp, proj.x, *ipopt);

        auto fd_cp = transcription->Build(problem, meshes);
        sotp::sparse::EnableColoredFiniteDifferences(fd_cp->nlp());
        const Outcome colored = Solve(fd_cp->nlp(), guess, *ipopt);
        const double rel = std::abs(colored.objective - plain.objective) /
                           std::max(1.0, std::abs(plain.objective));

        std::printf("| %s | %d | %s | %.3g | %s, %d, %.2f s | %s, %d, %.2f s [%d%s, %.1f ms] | "
                    "%.10g | %.10g | %d, %.1e |\n",
                    name.c_str(), intervals, poor ? "poor" : "linear", proj.initial_violation,
                    plain.status.c_str(), plain.iterations, plain.seconds, projected.status.c_str(),
                    projected.iterations, projected.seconds, proj.iterations,
                    proj.converged ? "" : ", not converged", proj_s * 1e3, plain.objective,
                    projected.objective, colored.iterations, rel);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
