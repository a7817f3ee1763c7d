// The whole `sotp plan` pipeline (PP with refinement, TP, execution check; no plots, no files)
// on every example config, on the circle with each process limit of issue 13, on the ROCR6 circle
// with forced key-node counts, and with the full TP formulation on the circle, in one process, as
// the tool runs them (the same config loader). Prints one table (with the structural Jacobian and
// Hessian nonzeros of the last TP NLP) and the fitted growth exponent of the TP time in the number
// of key nodes.
//
//   sotp_plan_bench [--reps R] [--no-full] [--nodes 20,40,80,160,320] [--set key=value ...]
//                   [--ab key=value ...]
//
// Times are the minimum over R repetitions (default 3; the full formulation runs once). With
// --ab every case also runs with those settings added, right after the plain one (an A/B of
// options in one process), and gets a second row with its TP time as a ratio of the plain one's.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "cli/config.h"
#include "cli/plan_config.h"
#include "sotp/recipes/execution.h"
#include "sotp/recipes/path_planning.h"
#include "sotp/recipes/trajectory_planning.h"

namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Case {
  std::string name, config;
  std::vector<std::string> sets;
  int reps = 1;
  bool scaling = false;  // part of the key-node sweep
  std::string variant;   // "" or the --ab settings it runs with
};

struct Row {
  std::string name;
  bool ok = false;
  std::string error;
  int key_nodes = 0, variables = 0, constraints = 0, solves = 0, iterations = 0;
  int jacobian_nnz = 0, hessian_nnz = 0;
  double pp_s = 0, tp_s = 0, exec_s = 0, total_s = 0;
  double duration_s = 0, max_ratio = 0, deviation_mm = 0;
  double jerk = 0, tool_speed = 0, tool_acceleration = 0;  // servo-rate measures (issue 13)
  std::string formulation;
};

Row RunOnce(const Case& c) {
  Row r;
  r.name = c.name;
  const auto t0 = Clock::now();
  const sotp::cli::Config cfg = sotp::cli::Config::Load(c.config, c.sets);
  const sotp::cli::PlanSetup s = sotp::cli::LoadPlanSetup(cfg, c.config);
  r.formulation = sotp::recipes::ToString(s.tp.formulation);
  const auto t_pp = Clock::now();
  const auto pp = sotp::recipes::PlanPath(s.model, s.path, s.orientation, s.q0, s.qf, s.pp);
  r.pp_s = Since(t_pp);
  r.key_nodes = static_cast<int>(pp.key_s.size());
  if (!pp.solved || pp.key_s.size() < 2) {
    r.error = "PP failed";
    return r;
  }
  const auto t_tp = Clock::now();
  const auto tp = sotp::recipes::PlanTrajectory(s.model, s.path, s.orientation, pp, s.tp);
  r.tp_s = Since(t_tp);
  r.variables = tp.variables;
  r.constraints = tp.constraints;
  r.jacobian_nnz = tp.jacobian_nonzeros;
  r.hessian_nnz = tp.hessian_nonzeros;
  r.solves = tp.solves;
  r.iterations = tp.iterations;
  r.duration_s = tp.duration_s;
  r.max_ratio = tp.max_limit_ratio;
  if (!tp.solved) {
    r.error = "TP " + tp.status;
    return r;
  }
  const auto t_ex = Clock::now();
  const auto ex = sotp::recipes::CheckExecution(*s.model, *s.path, tp.trajectory,
                                                s.execution_limits, s.execution);
  r.exec_s = Since(t_ex);
  r.deviation_mm = ex.max_cartesian_deviation_mm;
  r.jerk = ex.max_jerk;
  r.tool_speed = ex.max_tool_speed_mm_s;
  r.tool_acceleration = ex.max_tool_acceleration_mm_s2;
  r.total_s = Since(t0);
  r.ok = true;
  return r;
}

Row Run(const Case& c) {
  Row best;
  for (int k = 0; k < c.reps; ++k) {
    Row r;
    try {
      r = RunOnce(c);
    } catch (const std::exception& e) {
      r.name = c.name;
      r.error = e.what();
    }
    if (k == 0 || (r.ok && r.total_s < best.total_s)) best = r;
    if (!r.ok) break;
  }
  return best;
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
  int reps = 3;
  bool full = true;
  std::vector<int> nodes = {20, 40, 80, 160, 320};
  std::vector<std::string> extra, ab;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--reps") && i + 1 < argc) {
      reps = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--no-full")) {
      full = false;
    } else if (!std::strcmp(argv[i], "--nodes") && i + 1 < argc) {
      nodes = ParseList(argv[++i]);
    } else if (!std::strcmp(argv[i], "--set") && i + 1 < argc) {
      extra.push_back(argv[++i]);
    } else if (!std::strcmp(argv[i], "--ab") && i + 1 < argc) {
      ab.push_back(argv[++i]);
    } else {
      std::fprintf(stderr,
                   "usage: %s [--reps R] [--no-full] [--nodes 20,40,...] [--set key=value]... "
                   "[--ab key=value]...\n",
                   argv[0]);
      return 2;
    }
  }
  const std::string ex = std::string(SOTP_SOURCE_DIR) + "/examples/";
  std::vector<Case> cases;
  for (const char* name : {"rocr6_circle", "rocr6_circle_smooth", "rocr6_line", "rocr6_csv",
                           "rocr6_helix", "rocr6_polyline"}) {
    cases.push_back({name, ex + name + ".yaml", extra, reps, false, ""});
  }
  // The process limits of issue 13 on the circle, one at a time (convex TP).
  for (const char* set :
       {"tp.limits.tool_speed_mm_s=200", "tp.limits.tool_acceleration_mm_s2=2000",
        "tp.cruise_speed_mm_s=100", "tp.cruise_speed_mm_s=300", "tp.limits.jerk=500"}) {
    std::vector<std::string> sets = extra;
    sets.push_back(set);
    cases.push_back(
        {std::string("circle, ") + set, ex + "rocr6_circle.yaml", sets, reps, false, ""});
  }
  // Forced key-node counts: a uniform PP mesh with tolerances that hold at once.
  for (int k : nodes) {
    std::vector<std::string> sets = extra;
    sets.push_back("pp.intervals=" + std::to_string(k - 1));
    sets.push_back("pp.tol_joint_rad=10");
    sets.push_back("pp.tol_cartesian_mm=1e6");
    cases.push_back({"circle, " + std::to_string(k) + " key nodes", ex + "rocr6_circle.yaml", sets,
                     reps, true, ""});
  }
  if (full) {
    std::vector<std::string> sets = extra;
    sets.push_back("tp.formulation=full");
    cases.push_back({"circle, tp.formulation=full", ex + "rocr6_circle.yaml", sets, 1, false, ""});
  }

  std::printf("# sotp_plan_bench: whole plan (PP + TP + execution check), min of %d run(s)\n\n",
              reps);
  std::printf(
      "| case | TP form | key nodes | TP NLP vars / rows | TP Jacobian / Hessian nnz | PP s "
      "| TP s | total s | TP solves / iterations | duration s | max limit ratio (1 ms) | "
      "servo dev. mm | servo jerk rad/s^3 | tool speed mm/s | tool acc. mm/s^2 |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<double> lx, ly;
  bool all_ok = true;
  std::string ab_label;
  for (const std::string& a : ab) ab_label += (ab_label.empty() ? "" : ", ") + a;
  std::vector<Case> runs;
  for (const Case& c : cases) {
    runs.push_back(c);
    if (ab.empty()) continue;
    Case b = c;
    b.sets.insert(b.sets.end(), ab.begin(), ab.end());
    b.variant = ab_label;
    runs.push_back(b);
  }
  double plain_tp_s = 0;
  for (const Case& c : runs) {
    Row r = Run(c);
    if (c.variant.empty()) {
      plain_tp_s = r.ok ? r.tp_s : 0;
    } else {
      char ratio[64] = "";
      if (r.ok && plain_tp_s > 0)
        std::snprintf(ratio, sizeof(ratio), ", TP x %.2f", r.tp_s / plain_tp_s);
      r.name += " [+ " + c.variant + ratio + "]";
    }
    if (!r.ok) {
      all_ok = false;
      std::printf("| %s | %s | %d | | | %.3f | %.3f | | | | | FAILED: %s |\n", r.name.c_str(),
                  r.formulation.c_str(), r.key_nodes, r.pp_s, r.tp_s, r.error.c_str());
      std::fflush(stdout);
      continue;
    }
    std::printf("| %s | %s | %d | %d / %d | %d / %d | %.3f | %.3f | %.3f | %d / %d | %.6f | %.7f | "
                "%.4f | %.0f | %.2f | %.0f |\n",
                r.name.c_str(), r.formulation.c_str(), r.key_nodes, r.variables, r.constraints,
                r.jacobian_nnz, r.hessian_nnz, r.pp_s, r.tp_s, r.total_s, r.solves, r.iterations,
                r.duration_s, r.max_ratio, r.deviation_mm, r.jerk, r.tool_speed,
                r.tool_acceleration);
    std::fflush(stdout);
    if (c.scaling && c.variant.empty() && r.tp_s > 0) {
      lx.push_back(std::log(static_cast<double>(r.key_nodes)));
      ly.push_back(std::log(r.tp_s));
    }
  }
  if (lx.size() >= 2) {
    double mx = 0, my = 0;
    for (size_t i = 0; i < lx.size(); ++i) mx += lx[i], my += ly[i];
    mx /= lx.size();
    my /= ly.size();
    double sxy = 0, sxx = 0;
    for (size_t i = 0; i < lx.size(); ++i) {
      sxy += (lx[i] - mx) * (ly[i] - my);
      sxx += (lx[i] - mx) * (lx[i] - mx);
    }
    std::printf("\nTP time growth in key nodes (least-squares fit of log TP s on log nodes, "
                "%zu points): exponent %.2f\n",
                lx.size(), sxx > 0 ? sxy / sxx : 0.0);
  }
  return all_ok ? 0 : 1;
}
