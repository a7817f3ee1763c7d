// `sotp bench CONFIG.yaml [--out DIR] [--set key=value ...] [--no-plots]`: a matrix of problems x
// transcriptions x solvers x mesh sizes (or refinement tolerances), one solve per cell, with
// each objective's error against a reference; writes bench.csv, bench.md and the plots
// bench_error_vs_time.png and bench_error_vs_intervals.png (docs/framework.md, "sotp bench").
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "cli/bench_config.h"
#include "cli/command.h"
#include "cli/config.h"
#include "cli/output.h"
#include "cli/plot_runner.h"
#include "sotp/core/errors.h"
#include "sotp/solvers/ocp_solve.h"

namespace sotp::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct BenchArgs {
  std::string config;
  std::string out = "out/bench";
  std::vector<std::string> sets;
  bool no_plots = false;
} args;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Reference {
  double objective = kNaN;
  std::string source;  // "known: <source>" or "fine mesh: <transcription> N=<n>, <solver>"
};

struct Row {
  std::string problem, transcription, solver, status, message;
  double tolerance = kNaN;  // refinement axis only
  int intervals = 0;        // of the final mesh
  int variables = 0, constraints = 0, jacobian_nonzeros = 0, iterations = 0;
  double objective = kNaN, reference = kNaN, error = kNaN;
  double setup_s = kNaN, solve_s = kNaN, eval_share = kNaN, max_defect = kNaN;
  std::string reference_source;
};

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

double RelativeError(double value, double reference) {
  if (!std::isfinite(value) || !std::isfinite(reference)) return kNaN;
  return std::abs(value - reference) / std::max(std::abs(reference), 1e-300);
}

std::string Fixed(double v, int digits) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

std::string Sci(double v) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.1e", v);
  return buf;
}

Reference FindReference(const BenchConfig& cfg, const BenchProblem& p) {
  Reference ref;
  if (cfg.reference == "auto" && p.problem.reference) {
    ref.objective = *p.problem.reference;
    ref.source = "known: " + p.problem.reference_source;
    return ref;
  }
  OcpSolveOptions o;
  o.transcription = cfg.reference_transcription.kind;
  o.transcription_degree = cfg.reference_transcription.degree;
  o.intervals = cfg.reference_intervals;
  o.solver = cfg.reference_solver;
  o.solver_options.tolerance = 1e-10;
  o.solver_options.max_wall_time_s = cfg.cell_time_limit_s;
  ref.source = "fine mesh: " + cfg.reference_transcription.Label() +
               " N=" + std::to_string(o.intervals) + ", " + o.solver;
  try {
    const OcpSolveReport rep = SolveOcp(p.problem.problem, o);
    if (rep.success()) {
      ref.objective = rep.objective;
    } else {
      ref.source += " (failed: " + ToString(rep.result.status) + ")";
    }
  } catch (const std::exception& e) {
    ref.source += std::string(" (failed: ") + e.what() + ")";
  }
  return ref;
}

Row RunCell(const BenchConfig& cfg, const BenchProblem& p, const Reference& ref,
            const TranscriptionChoice& transcription, const BenchSolver& solver, int intervals,
            double tolerance) {
  Row row;
  row.problem = p.spec.Label();
  row.transcription = transcription.Label();
  row.solver = solver.label;
  row.tolerance = tolerance;
  row.reference = ref.objective;
  row.reference_source = ref.source;
  OcpSolveOptions o;
  o.transcription = transcription.kind;
  o.transcription_degree = transcription.degree;
  o.solver = solver.name;
  o.solver_options = solver.options;
  if (std::isfinite(tolerance)) {
    o.intervals = cfg.refinement_intervals;
    o.refine = true;
    o.refinement.tolerance = tolerance;
    o.refinement.max_iterations = cfg.refinement_max_iterations;
    o.refinement.method = cfg.refinement_method;
  } else {
    o.intervals = intervals;
  }
  row.intervals = o.intervals;
  const auto start = Clock::now();
  try {
    const OcpSolveReport rep = SolveOcp(p.problem.problem, o);
    const double wall = Seconds(start);
    const Nlp& nlp = rep.problem->nlp();
    row.intervals = rep.problem->total_intervals();
    row.variables = nlp.num_variables();
    row.constraints = nlp.num_constraints();
    row.jacobian_nonzeros = nlp.jacobian_pattern().nnz();
    row.iterations = rep.total_iterations;
    row.objective = rep.objective;
    row.error = RelativeError(rep.objective, ref.objective);
    row.solve_s = rep.total_solve_time_s;
    row.setup_s = std::max(0.0, wall - rep.total_solve_time_s);
    row.eval_share =
        rep.total_solve_time_s > 0 ? rep.total_eval_time_s / rep.total_solve_time_s : kNaN;
    row.max_defect = rep.max_defect;
    row.status = ToString(rep.result.status);
    if (rep.refined && !rep.refinement_converged) row.status += " (refinement not converged)";
    if (!rep.success()) row.message = rep.result.message;
  } catch (const InputError& e) {
    // The backend cannot take this problem (e.g. nlopt-mma and equality constraints).
    row.status = "refused";
    row.message = e.what();
  } catch (const std::exception& e) {
    row.status = "error";
    row.message = e.what();
  }
  return row;
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

std::string Csv(const std::vector<Row>& rows) {
  std::ostringstream os;
  os << "problem,transcription,solver,refinement_tolerance,intervals,variables,constraints,"
        "jacobian_nonzeros,objective,reference,reference_source,relative_error,iterations,"
        "setup_s,solve_s,eval_share,max_defect,status,message\n";
  for (const Row& r : rows) {
    os << CsvField(r.problem) << "," << r.transcription << "," << CsvField(r.solver) << ","
       << (std::isfinite(r.tolerance) ? FormatNumber(r.tolerance) : "") << "," << r.intervals << ","
       << r.variables << "," << r.constraints << "," << r.jacobian_nonzeros << ","
       << FormatNumber(r.objective) << "," << FormatNumber(r.reference) << ","
       << CsvField(r.reference_source) << "," << FormatNumber(r.error) << "," << r.iterations << ","
       << FormatNumber(r.setup_s) << "," << FormatNumber(r.solve_s) << ","
       << FormatNumber(r.eval_share) << "," << FormatNumber(r.max_defect) << ","
       << CsvField(r.status) << "," << CsvField(r.message) << "\n";
  }
  return os.str();
}

bool Solved(const Row& r) { return r.status == "solved" || r.status == "acceptable"; }

// bench.md: the references, a compact table of errors (one row per problem and method, one
// column per mesh), and the full table of every cell.
std::string Markdown(const BenchConfig& cfg, const std::vector<Row>& rows,
                     const std::map<std::string, Reference>& refs, double total_s) {
  std::ostringstream os;
  const bool refine = cfg.refinement_axis();
  os << "# sotp bench\n\n"
     << rows.size() << " cells in " << Fixed(total_s, 1)
     << " s. Error = |J - J_ref| / |J_ref|, the relative error of the objective.\n\n";
  os << "| problem | reference J | source |\n|---|---:|---|\n";
  for (const BenchProblem& p : cfg.problems) {
    const Reference& r = refs.at(p.spec.Label());
    os << "| " << p.spec.Label() << " | " << FormatNumber(r.objective) << " | " << r.source
       << " |\n";
  }
  os << "\n## Relative error of the objective\n\n";
  os << "A blank cell did not solve (its status is in the full table).\n\n";
  os << "| problem | transcription | solver |";
  const size_t columns = refine ? cfg.refinement_tolerances.size() : cfg.intervals.size();
  for (size_t c = 0; c < columns; ++c) {
    os << (refine ? " tol " + Sci(cfg.refinement_tolerances[c])
                  : " N = " + std::to_string(cfg.intervals[c]))
       << " |";
  }
  os << " total solve s |\n|---|---|---|";
  for (size_t c = 0; c <= columns; ++c) os << "---:|";
  os << "\n";
  for (size_t i = 0; i < rows.size(); i += columns) {
    os << "| " << rows[i].problem << " | " << rows[i].transcription << " | " << rows[i].solver
       << " |";
    double total = 0.0;
    for (size_t c = 0; c < columns; ++c) {
      const Row& r = rows[i + c];
      if (std::isfinite(r.solve_s)) total += r.solve_s;
      std::string cell;
      if (Solved(r)) {
        cell = Sci(r.error);
        if (refine) cell += " (N " + std::to_string(r.intervals) + ")";
      }
      os << " " << cell << " |";
    }
    os << " " << Fixed(total, 3) << " |\n";
  }
  os << "\n## Every cell\n\n"
     << "| problem | transcription | solver |" << (refine ? " tol |" : "")
     << " N | vars | rows | objective | rel. error | iter | setup ms | solve ms | eval % | "
        "status |\n|---|---|---|"
     << (refine ? "---:|" : "") << "---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const Row& r : rows) {
    os << "| " << r.problem << " | " << r.transcription << " | " << r.solver << " |";
    if (refine) os << " " << Sci(r.tolerance) << " |";
    char objective[64] = "";
    if (std::isfinite(r.objective)) {
      std::snprintf(objective, sizeof(objective), "%.10g", r.objective);
    }
    os << " " << r.intervals << " | " << r.variables << " | " << r.constraints << " | " << objective
       << " | " << Sci(r.error) << " | " << r.iterations << " | " << Fixed(1e3 * r.setup_s, 1)
       << " | " << Fixed(1e3 * r.solve_s, 1) << " | " << Fixed(100.0 * r.eval_share, 0) << " | "
       << r.status << " |\n";
  }
  return os.str();
}

int Run() {
  const auto start = Clock::now();
  if (args.config.empty()) throw InputError("bench: a CONFIG.yaml argument is required");
  const Config cfg = Config::Load(args.config, args.sets);
  const BenchConfig bench = LoadBenchConfig(cfg, std::filesystem::path(args.config).parent_path());
  OutputDir(args.out).CheckWritable("--out");
  std::cout << "sotp bench: " << bench.problems.size() << " problem(s) x "
            << bench.transcriptions.size() << " transcription(s) x " << bench.solvers.size()
            << " solver(s) x "
            << (bench.refinement_axis() ? bench.refinement_tolerances.size()
                                        : bench.intervals.size())
            << (bench.refinement_axis() ? " refinement tolerance(s)" : " mesh size(s)") << " = "
            << bench.cells() << " cells\n"
            << std::flush;

  // The first solve of a process pays for loading and setting up the backend libraries (about
  // 10 ms for Ipopt); one discarded solve keeps that out of the first cell's time.
  if (bench.cells() > 0) {
    RunCell(bench, bench.problems.front(), Reference{}, bench.transcriptions.front(),
            bench.solvers.front(), bench.refinement_axis() ? 0 : bench.intervals.front(),
            bench.refinement_axis() ? bench.refinement_tolerances.front() : kNaN);
  }

  std::map<std::string, Reference> refs;
  std::vector<Row> rows;
  int cell = 0, failed = 0;
  for (const BenchProblem& p : bench.problems) {
    const Reference& ref = refs[p.spec.Label()] = FindReference(bench, p);
    std::cout << p.spec.Label() << ": reference J = " << FormatNumber(ref.objective) << " ("
              << ref.source << ")\n";
    for (const TranscriptionChoice& t : bench.transcriptions) {
      for (const BenchSolver& s : bench.solvers) {
        const size_t mesh =
            bench.refinement_axis() ? bench.refinement_tolerances.size() : bench.intervals.size();
        for (size_t m = 0; m < mesh; ++m) {
          const double tol = bench.refinement_axis() ? bench.refinement_tolerances[m] : kNaN;
          const int n = bench.refinement_axis() ? 0 : bench.intervals[m];
          rows.push_back(RunCell(bench, p, ref, t, s, n, tol));
          const Row& r = rows.back();
          if (!Solved(r) && r.status != "refused") ++failed;
          char line[512];
          std::snprintf(line, sizeof(line),
                        "[%*d/%d] %-18s %-16s %-13s N=%-5d %-10s J=%-14.9g err=%-8s %8.3f s",
                        static_cast<int>(std::to_string(bench.cells()).size()), ++cell,
                        bench.cells(), r.problem.c_str(), r.transcription.c_str(), r.solver.c_str(),
                        r.intervals, r.status.c_str(), r.objective, Sci(r.error).c_str(),
                        std::isfinite(r.solve_s) ? r.solve_s : 0.0);
          std::cout << line << (r.status == "refused" ? "  (" + r.message + ")" : "") << "\n"
                    << std::flush;
        }
      }
    }
  }

  const double total = Seconds(start);
  const OutputDir out(args.out);
  out.Write("bench.csv", Csv(rows));
  out.Write("bench.md", Markdown(bench, rows, refs, total));
  std::cout << "wrote " << out.File("bench.csv") << " and " << out.File("bench.md") << "\n";
  if (!args.no_plots) {
    RunPlotScript("bench", "plot_bench.py", {out.File("bench.csv"), "--dest", out.path()});
  }
  std::cout << "sotp bench: " << rows.size() << " cells in " << Fixed(total, 1) << " s, " << failed
            << " failed\n";
  return failed == 0 ? kExitOk : kExitSolverFailed;
}

const CommandRegistrar kRegistrar(Command{
    "bench", "benchmark a matrix of problems x transcriptions x solvers x meshes",
    [](CLI::App& sub) {
      sub.add_option("config", args.config,
                     "YAML config (problems, transcriptions, solvers, "
                     "intervals | mesh_refinement, reference)");
      sub.add_option("--out", args.out, "output directory (default out/bench)");
      sub.add_option("--set", args.sets, "override a config key: key.path=value")
          ->allow_extra_args(false);
      sub.add_flag("--no-plots", args.no_plots, "skip the PNG plots");
    },
    Run});

}  // namespace
}  // namespace sotp::cli
