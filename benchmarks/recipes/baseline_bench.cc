// SOTP against the time-domain baseline it argues against (paper §1, §5), in one process, on the
// paper's ROCR6 circle: for several initial meshes, the wall time of SOTP (PP with mesh
// refinement + one TP) and of baseline (a) (the whole TP re-solved at every refinement iteration
// until the same path tolerances hold), and their ratio. The scheme's advantage is the number of
// TP solves it saves, so the ratio grows with the refinement iterations the start mesh needs.
//
//   sotp_baseline_bench [--formulation reduced|full] [--intervals 4,9,19]
//
// The full formulation takes minutes per TP solve on the circle; the default is reduced.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "sotp/core/errors.h"
#include "sotp/models/builtin_models.h"
#include "sotp/models/kinematics.h"
#include "sotp/models/registry.h"
#include "sotp/recipes/baseline.h"
#include "sotp/recipes/orientation.h"
#include "sotp/recipes/path.h"
#include "sotp/recipes/path_planning.h"
#include "sotp/recipes/trajectory_planning.h"

namespace {

using namespace sotp;
using namespace sotp::recipes;

double Since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<int> ParseList(const char* s) {
  std::vector<int> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(std::atoi(item.c_str()));
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  TpFormulation formulation = TpFormulation::kReduced;
  std::vector<int> intervals = {4, 9, 19};
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--formulation")) {
      formulation = ParseTpFormulation(argv[i + 1]);
    } else if (!std::strcmp(argv[i], "--intervals")) {
      intervals = ParseList(argv[i + 1]);
    } else {
      std::fprintf(stderr, "usage: %s [--formulation reduced|full] [--intervals 4,9,19]\n",
                   argv[0]);
      return 2;
    }
  }
  const auto model = models::MakeModel("rocr6");
  const std::shared_ptr<const Path> path = MakePaperCirclePath();
  const Eigen::VectorXd q0 = models::Rocr6Q0(), qmax = models::Rocr6Qmax();
  const std::optional<OrientationProfile> orientation =
      OrientationProfile::Constant(models::tool_pose<double>(*model, q0).R);
  JointLimits limits;
  limits.position_lower = model->position_lower().cwiseMax(-qmax);
  limits.position_upper = model->position_upper().cwiseMin(qmax);
  limits.velocity = model->velocity_limit();
  limits.acceleration = model->acceleration_limit();
  limits.torque = model->torque_limit();
  TrajectoryPlanningOptions tp;  // the example's: time-energy, w = 1, constant speed, N = 3
  tp.formulation = formulation;
  tp.limits = limits;

  std::printf("# SOTP vs. baseline (a), ROCR6 circle, TP %s, delta1 = 1e-3 rad, delta2 = 2e-3 mm\n\n",
              ToString(formulation).c_str());
  std::fflush(stdout);
  std::printf("| initial nodes | PP iterations | key nodes | SOTP PP + TP [s] | baseline TP solves "
              "| baseline nodes | baseline [s] | baseline / SOTP | T sotp [s] | T baseline [s] |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n_int : intervals) {
    PathPlanningOptions pp;
    pp.initial_intervals = n_int;
    pp.tol_joint_rad = 1e-3;
    pp.tol_cartesian_mm = 2e-3;
    pp.qmax = qmax;
    pp.solver_options.tolerance = 1e-9;
    pp.solver_options.constraint_tolerance = 1e-9;
    const auto t0 = std::chrono::steady_clock::now();
    const PathPlanningResult ppr = PlanPath(model, path, orientation, q0, q0, pp);
    TrajectoryPlanningResult tpr;
    if (ppr.converged) tpr = PlanTrajectory(model, path, orientation, ppr, tp);
    const double sotp_s = Since(t0);

    BaselineOptions bo;
    bo.initial_nodes = n_int + 1;
    bo.tol_joint_rad = pp.tol_joint_rad;
    bo.tol_cartesian_mm = pp.tol_cartesian_mm;
    bo.tp = tp;
    bo.qmax = qmax;
    bo.max_iterations = 12;
    const BaselineResult b = RunBaseline(model, path, orientation, q0, bo);
    std::printf("| %d | %zu | %zu | %.3f%s | %zu%s | %d | %.3f | %.2f | %.4f | %.4f |\n", n_int + 1,
                ppr.iterations.size(), ppr.key_s.size(), sotp_s, tpr.solved ? "" : " (TP failed)",
                b.iterations.size(), b.converged ? "" : " (not converged)", b.nodes, b.total_time_s,
                sotp_s > 0 ? b.total_time_s / sotp_s : 0.0, tpr.duration_s, b.duration_s);
    std::fflush(stdout);
  }
  std::printf("\nBoth sides include the TP limit check's re-solves (tp.limit_rounds). The baseline's\n"
              "uniform run (b) is not in its time. Reproduce: build/benchmarks/recipes/"
              "sotp_baseline_bench\n");
  return 0;
}
