// SOTP against the time-domain baseline it argues against (paper §1, §5), in one process, on a
// case set where refinement needs one or several iterations: the paper's ROCR6 circle at the
// default tolerances and at tight ones (δ1 = 1e-4 rad, δ2 = 2e-4 mm), the polyline and the helix
// (paths from examples/*.yaml, with the examples' defaults: 19 initial intervals, time-energy TP,
// constant speed). Per case: SOTP = PP with mesh refinement + one TP (with its limit check);
// baseline (a) = the whole TP re-solved at every refinement iteration until the same path
// tolerances hold. Both sides measure the path error with one definition at the same points
// (recipes/src/sotp/path_error.h), so "equal path accuracy" means the same on both sides.
//
//   sotp_baseline_bench [--formulation convex|reduced|full] [--reps R]
//                       [--cases circle,circle-tight,polyline,helix]
//
// The default is the convex TP (the default of `sotp plan`); each side's time is the fastest of
// R runs (default 3).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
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
#include "sotp/recipes/path_config.h"
#include "sotp/recipes/path_planning.h"
#include "sotp/recipes/trajectory_planning.h"

namespace {

using namespace sotp;
using namespace sotp::recipes;

double Since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Case {
  std::string name;
  std::string example;  // examples/<example>.yaml: its path
  double tol_joint_rad, tol_cartesian_mm;
};

const std::vector<Case> kCases = {
    {"circle", "rocr6_circle", 1e-3, 2e-3},
    {"circle-tight", "rocr6_circle", 1e-4, 2e-4},
    {"polyline", "rocr6_polyline", 1e-3, 2e-3},
    {"helix", "rocr6_helix", 1e-3, 2e-3},
};

std::shared_ptr<const Path> ExamplePath(const std::string& example) {
  const std::string dir = std::string(SOTP_SOURCE_DIR) + "/examples";
  const YAML::Node root = YAML::LoadFile(dir + "/" + example + ".yaml");
  return MakePath(ParsePathConfig(YAML::Dump(root["path"]), dir));
}

}  // namespace

int Run(int argc, char** argv) {
  TpFormulation formulation = TpFormulation::kConvex;  // the default of `sotp plan`
  int reps = 3;
  std::vector<std::string> names;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--formulation")) {
      formulation = ParseTpFormulation(argv[i + 1]);
    } else if (!std::strcmp(argv[i], "--reps")) {
      reps = std::max(1, std::atoi(argv[i + 1]));
    } else if (!std::strcmp(argv[i], "--cases")) {
      std::stringstream ss(argv[i + 1]);
      std::string item;
      while (std::getline(ss, item, ',')) names.push_back(item);
    } else {
      std::fprintf(stderr,
                   "usage: %s [--formulation convex|reduced|full] [--reps R] "
                   "[--cases circle,circle-tight,...]\n",
                   argv[0]);
      return 2;
    }
  }
  std::vector<Case> cases;
  for (const std::string& n : names) {
    bool known = false;
    for (const Case& c : kCases) known = known || n == c.name;
    if (!known) throw InputError("--cases: unknown case '" + n + "'");
  }
  for (const Case& c : kCases) {
    bool take = names.empty();
    for (const std::string& n : names) take = take || n == c.name;
    if (take) cases.push_back(c);
  }
  const auto model = models::MakeModel("rocr6");
  const Eigen::VectorXd q0 = models::Rocr6Q0(), qmax = models::Rocr6Qmax();
  const std::optional<OrientationProfile> orientation =
      OrientationProfile::Constant(models::tool_pose<double>(*model, q0).R);
  TrajectoryPlanningOptions tp;  // the examples': time-energy, w = 1, constant speed, N = 3
  tp.formulation = formulation;
  tp.limits.position_lower = model->position_lower().cwiseMax(-qmax);
  tp.limits.position_upper = model->position_upper().cwiseMin(qmax);
  tp.limits.velocity = model->velocity_limit();
  tp.limits.acceleration = model->acceleration_limit();
  tp.limits.torque = model->torque_limit();

  std::printf("# SOTP vs. baseline (a), ROCR6, TP %s, same path-error definition and points, "
              "fastest of %d runs per side\n\n",
              ToString(formulation).c_str(), reps);
  std::printf("| case | δ1 [rad] | δ2 [mm] | SOTP key nodes | PP [s] | TP [s] | SOTP total [s] | "
              "baseline TP solves | baseline nodes | baseline [s] | baseline / SOTP | T sotp [s] "
              "| T baseline [s] |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  for (const Case& c : cases) {
    const std::shared_ptr<const Path> path = ExamplePath(c.example);
    const std::optional<Eigen::VectorXd> qf =
        path->closed() ? std::optional<Eigen::VectorXd>(q0) : std::nullopt;
    PathPlanningOptions pp;  // the examples': 19 initial intervals
    pp.tol_joint_rad = c.tol_joint_rad;
    pp.tol_cartesian_mm = c.tol_cartesian_mm;
    pp.qmax = qmax;
    pp.solver_options.tolerance = 1e-9;  // what `sotp plan` uses for PP
    pp.solver_options.constraint_tolerance = 1e-9;
    // Each side's time is the fastest of `reps` runs (the machine is shared; the results are
    // the same every run).
    PathPlanningResult ppr;
    TrajectoryPlanningResult tpr;
    double pp_s = 0, sotp_s = 0;
    for (int k = 0; k < reps; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      ppr = PlanPath(model, path, orientation, q0, qf, pp);
      const double p_s = Since(t0);
      if (ppr.converged) tpr = PlanTrajectory(model, path, orientation, ppr, tp);
      const double s_s = Since(t0);
      if (k == 0 || s_s < sotp_s) pp_s = p_s, sotp_s = s_s;
    }

    BaselineOptions bo;
    bo.initial_nodes = pp.initial_intervals + 1;
    bo.tol_joint_rad = pp.tol_joint_rad;
    bo.tol_cartesian_mm = pp.tol_cartesian_mm;
    bo.error_samples = pp.error_samples;
    bo.tp = tp;
    bo.qmax = qmax;
    bo.max_iterations = 12;
    BaselineResult b;
    for (int k = 0; k < reps; ++k) {
      BaselineResult run = RunBaseline(model, path, orientation, q0, bo);
      if (k == 0 || run.total_time_s < b.total_time_s) b = std::move(run);
    }
    std::printf("| %s | %.0e | %.0e | %zu%s | %.3f | %.3f | %.3f%s | %zu%s | %d | %.3f | %.2f | "
                "%.4f | %.4f |\n",
                c.name.c_str(), c.tol_joint_rad, c.tol_cartesian_mm, ppr.key_s.size(),
                ppr.converged ? "" : " (not converged)", pp_s, sotp_s - pp_s, sotp_s,
                tpr.solved ? "" : " (TP failed)", b.iterations.size(),
                b.converged ? "" : " (not converged)", b.nodes, b.total_time_s,
                sotp_s > 0 ? b.total_time_s / sotp_s : 0.0, tpr.duration_s, b.duration_s);
    std::fflush(stdout);
  }
  std::printf("\nBoth sides include the TP limit check's re-solves (tp.limit_rounds). The "
              "baseline's\nuniform run (b) is not in its time. Reproduce: "
              "build/benchmarks/recipes/sotp_baseline_bench\n");
  return 0;
}

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const sotp::InputError& e) {
    std::fprintf(stderr, "sotp_baseline_bench: %s\n", e.what());
    return 2;
  }
}
