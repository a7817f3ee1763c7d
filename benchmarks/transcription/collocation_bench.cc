// Cart-pole swing-up (Kelly 2017 §6) under both transcriptions at 25..400 intervals, solved by
// Ipopt with the exact Hessian, Ipopt with L-BFGS, and NLopt SLSQP (dense; 60 s wall-time
// limit, larger sizes skipped once one times out). Prints a markdown table: NLP size, setup
// (transcription + Finalize) time, objective, iterations, wall time, and the share of the wall
// time spent in function and derivative evaluation (SolveResult::eval_time_s / wall_time_s),
// followed by the fitted growth exponent of Ipopt's solve time in the number of intervals, and
// a table of the NLP's structural Jacobian and Hessian nonzeros (what Ipopt is handed) with the
// time of one Hessian evaluation (Nlp::EvalHessian at the initial point, random multipliers,
// median of 51 calls). Each Ipopt row and each size is run with the block and the exact
// sparsity patterns (Nlp::SetSparsity; --sparsity block|exact keeps one).
//
//   sotp_collocation_bench [--repeats R] [--max-intervals N] [--slsqp-limit SECONDS] [--no-slsqp]
//                          [--sparsity block|exact|both]
//
// Ipopt rows are the median of R runs (default 3) on fresh NLPs; SLSQP rows are one run.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "sotp/examples/problems.h"
#include "sotp/solvers/registry.h"
#include "sotp/transcription/transcription.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Config {
  int repeats = 3;
  int max_intervals = 400;
  double slsqp_limit_s = 60.0;
  bool slsqp = true;
  std::vector<sotp::SparsityMode> sparsity = {sotp::SparsityMode::kBlock,
                                              sotp::SparsityMode::kExact};
};

struct Variant {
  std::string label;   // as printed
  std::string solver;  // registry name
  sotp::SolverOptions::Hessian hessian;
  sotp::SparsityMode sparsity;
};

struct Row {
  std::string transcription, solver, sparsity;
  int intervals = 0, variables = 0, constraints = 0;
  double setup_ms = 0, objective = 0, wall_s = 0, eval_share = 0;
  int iterations = 0;
  std::string status;
};

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Builds the NLP and solves it once; returns the row (setup time of this build included).
Row RunOnce(const sotp::Problem& problem, sotp::TranscriptionKind kind, int intervals,
            const Variant& variant, double time_limit_s) {
  Row row;
  row.transcription = sotp::ToString(kind);
  row.solver = variant.label;
  row.sparsity = sotp::ToString(variant.sparsity);
  row.intervals = intervals;
  const auto t0 = Clock::now();
  auto cp = sotp::MakeTranscription(kind)->Build(problem, {sotp::Mesh::Uniform(intervals)});
  cp->nlp().SetSparsity(variant.sparsity, variant.sparsity);
  row.setup_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  row.variables = cp->nlp().num_variables();
  row.constraints = cp->nlp().num_constraints();
  sotp::SolverOptions options;
  options.hessian = variant.hessian;
  options.max_wall_time_s = time_limit_s;
  const sotp::SolveResult r = sotp::MakeSolver(variant.solver)->Solve(cp->nlp(), options);
  row.status = sotp::ToString(r.status);
  row.objective = r.x.size() > 0 ? cp->Objective(r.x) : std::nan("");
  row.iterations = r.iterations;
  row.wall_s = r.wall_time_s;
  row.eval_share = r.wall_time_s > 0 ? r.eval_time_s / r.wall_time_s : 0.0;
  return row;
}

struct SizeRow {
  int intervals = 0, jacobian_nnz = 0, hessian_nnz = 0;
  double hessian_ms = 0;
};

// Pattern sizes and the median time of one EvalHessian on a fresh NLP.
SizeRow MeasureSize(const sotp::Problem& problem, sotp::TranscriptionKind kind, int intervals,
                    sotp::SparsityMode sparsity) {
  auto cp = sotp::MakeTranscription(kind)->Build(problem, {sotp::Mesh::Uniform(intervals)});
  sotp::Nlp& nlp = cp->nlp();
  nlp.SetSparsity(sparsity, sparsity);
  SizeRow row;
  row.intervals = intervals;
  row.jacobian_nnz = nlp.jacobian_pattern().nnz();
  row.hessian_nnz = nlp.hessian_pattern().nnz();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> lambda(nlp.num_constraints()), values(row.hessian_nnz);
  for (double& l : lambda) l = uniform(rng);
  std::vector<double> times;
  for (int r = 0; r < 51; ++r) {
    const auto t0 = Clock::now();
    nlp.EvalHessian(nlp.initial_point().data(), 1.0, lambda.data(), values.data());
    times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  row.hessian_ms = Median(times);
  return row;
}

// Least-squares slope of log(wall) against log(intervals).
double GrowthExponent(const std::vector<Row>& rows) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const Row& r : rows) {
    if (r.status != "solved" || r.wall_s <= 0) continue;
    const double x = std::log(r.intervals), y = std::log(r.wall_s);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
    ++n;
  }
  if (n < 2) return std::nan("");
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

bool ParseArgs(int argc, char** argv, Config* c) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--repeats" && has_value) {
      c->repeats = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--max-intervals" && has_value) {
      c->max_intervals = std::atoi(argv[++i]);
    } else if (a == "--slsqp-limit" && has_value) {
      c->slsqp_limit_s = std::atof(argv[++i]);
    } else if (a == "--no-slsqp") {
      c->slsqp = false;
    } else if (a == "--sparsity" && has_value) {
      const std::string v = argv[++i];
      if (v == "both") {
        c->sparsity = {sotp::SparsityMode::kBlock, sotp::SparsityMode::kExact};
      } else if (v == "block" || v == "exact") {
        c->sparsity = {sotp::ParseSparsityMode(v)};
      } else {
        std::fprintf(stderr, "--sparsity: expected block, exact or both, got '%s'\n", v.c_str());
        return false;
      }
    } else {
      std::fprintf(stderr,
                   "usage: %s [--repeats R] [--max-intervals N] [--slsqp-limit SECONDS] "
                   "[--no-slsqp] [--sparsity block|exact|both]\n",
                   argv[0]);
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Config config;
  if (!ParseArgs(argc, argv, &config)) return 2;
  const sotp::examples::BuiltinProblem cart_pole = sotp::examples::MakeCartPole();
  const std::vector<int> sizes = {25, 50, 100, 200, 400};
  std::vector<Variant> variants;
  for (sotp::SparsityMode mode : config.sparsity) {
    variants.push_back(
        {"ipopt (exact Hessian)", "ipopt", sotp::SolverOptions::Hessian::kExact, mode});
    variants.push_back(
        {"ipopt (L-BFGS)", "ipopt", sotp::SolverOptions::Hessian::kLimitedMemory, mode});
  }
  if (config.slsqp) {  // dense internally: the pattern does not matter
    variants.push_back({"nlopt-slsqp", "nlopt-slsqp", sotp::SolverOptions::Hessian::kExact,
                        config.sparsity.front()});
  }
  for (const Variant& v : variants) {
    if (!sotp::MakeSolver(v.solver)->available()) {
      std::fprintf(stderr, "collocation_bench: solver %s is not built in\n", v.solver.c_str());
      return 1;
    }
  }

  // One untimed solve first, so that one-time costs (library initialization, first page
  // faults) do not land in the first row.
  RunOnce(cart_pole.problem, sotp::TranscriptionKind::kHermiteSimpson, 25, variants.front(),
          std::numeric_limits<double>::infinity());

  std::printf("## Cart-pole swing-up: collocation benchmark\n\n");
  std::printf("Ipopt rows: median of %d runs; SLSQP: one run, wall-time limit %.0f s. Setup = "
              "transcription and NLP finalize. Eval share = time in function and derivative "
              "evaluation / solve wall time.\n\n",
              config.repeats, config.slsqp_limit_s);
  std::printf("| transcription | N | variables | constraints | solver | sparsity | setup (ms) "
              "| objective | iterations | solve wall (s) | eval share | status |\n");
  std::printf("|---|---:|---:|---:|---|---|---:|---:|---:|---:|---:|---|\n");
  std::fflush(stdout);

  std::vector<std::pair<std::string, std::vector<Row>>> ipopt_series;
  for (sotp::TranscriptionKind kind :
       {sotp::TranscriptionKind::kHermiteSimpson, sotp::TranscriptionKind::kTrapezoidal}) {
    for (const Variant& v : variants) {
      const bool is_slsqp = v.solver == "nlopt-slsqp";
      bool timed_out = false;
      std::vector<Row> series;
      for (int n : sizes) {
        if (n > config.max_intervals) continue;
        if (timed_out) {
          std::printf("| %s | %d | | | %s | %s | | | | | | skipped (a smaller size timed out) |\n",
                      sotp::ToString(kind).c_str(), n, v.label.c_str(),
                      sotp::ToString(v.sparsity).c_str());
          continue;
        }
        const int runs = is_slsqp ? 1 : config.repeats;
        std::vector<Row> rows;
        for (int r = 0; r < runs; ++r) {
          rows.push_back(
              RunOnce(cart_pole.problem, kind, n, v,
                      is_slsqp ? config.slsqp_limit_s : std::numeric_limits<double>::infinity()));
        }
        std::vector<double> walls, setups, shares;
        for (const Row& r : rows) {
          walls.push_back(r.wall_s);
          setups.push_back(r.setup_ms);
          shares.push_back(r.eval_share);
        }
        Row row = rows.front();
        row.wall_s = Median(walls);
        row.setup_ms = Median(setups);
        row.eval_share = Median(shares);
        std::printf("| %s | %d | %d | %d | %s | %s | %.2f | %.8g | %d | %.4f | %.0f%% | %s |\n",
                    row.transcription.c_str(), n, row.variables, row.constraints,
                    row.solver.c_str(), row.sparsity.c_str(), row.setup_ms, row.objective,
                    row.iterations, row.wall_s, 100.0 * row.eval_share, row.status.c_str());
        std::fflush(stdout);
        series.push_back(row);
        if (row.status == "max-time") timed_out = true;
      }
      if (!is_slsqp) {
        ipopt_series.emplace_back(
            sotp::ToString(kind) + ", " + v.label + ", " + sotp::ToString(v.sparsity), series);
      }
    }
  }

  std::printf("\nGrowth of Ipopt's solve wall time with N (least-squares exponent over the sizes "
              "above; 1 = linear):\n\n");
  for (const auto& [label, rows] : ipopt_series) {
    std::printf("- %s: %.2f\n", label.c_str(), GrowthExponent(rows));
  }

  std::printf("\nNonzeros handed to Ipopt (Jacobian; lower triangle of the Hessian of the "
              "Lagrangian) and the time of one Hessian evaluation (median of 51):\n\n");
  std::printf(
      "| transcription | N | sparsity | Jacobian nnz | Hessian nnz | Hessian eval (ms) |\n");
  std::printf("|---|---:|---|---:|---:|---:|\n");
  for (sotp::TranscriptionKind kind :
       {sotp::TranscriptionKind::kHermiteSimpson, sotp::TranscriptionKind::kTrapezoidal}) {
    for (int n : sizes) {
      if (n > config.max_intervals) continue;
      for (sotp::SparsityMode mode : config.sparsity) {
        const SizeRow r = MeasureSize(cart_pole.problem, kind, n, mode);
        std::printf("| %s | %d | %s | %d | %d | %.3f |\n", sotp::ToString(kind).c_str(), n,
                    sotp::ToString(mode).c_str(), r.jacobian_nnz, r.hessian_nnz, r.hessian_ms);
      }
    }
  }
  return 0;
}
