// `sotp bench` as a user runs it: the built binary in a child process on small matrices.
// Checked: the CSV (one row per cell, its columns), errors against the analytic optima and the
// trapezoidal order they imply, a fine-mesh reference, the refinement axis, refused and failed
// cells as rows, the Markdown table, and bad input (exit 2 naming key and value, nothing written).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;

using sotp::testing::ReadFile;
using sotp::testing::RunResult;
using sotp::testing::RunSotp;

class BenchCli : public sotp::testing::CliTest {
 protected:
  RunResult Bench(const std::string& config, std::vector<std::string> extra = {}) {
    std::vector<std::string> a = {"bench", WriteConfig(config), "--out", Out()};
    a.insert(a.end(), extra.begin(), extra.end());
    return RunSotp(a);
  }
};

// bench.csv as rows of column -> text (no quoted commas in these tests' rows except message).
std::vector<std::map<std::string, std::string>> ReadCsv(const fs::path& path) {
  std::istringstream in(ReadFile(path));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::map<std::string, std::string> row;
    size_t col = 0;
    std::string field;
    bool quoted = false;
    for (size_t i = 0; i <= line.size(); ++i) {
      const char c = i < line.size() ? line[i] : ',';
      if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        if (col < header.size()) row[header[col]] = field;
        ++col;
        field.clear();
      } else {
        field += c;
      }
    }
    rows.push_back(row);
  }
  return rows;
}

double Num(const std::map<std::string, std::string>& row, const std::string& key) {
  return std::stod(row.at(key));
}

TEST_F(BenchCli, RadauDegreesAndCompressedHermiteSimpsonAreColumnsOfTheirOwn) {
  const RunResult r =
      Bench("problems: [lq-scalar]\n"
            "transcriptions: [hermite-simpson-compressed, radau, {name: radau, degree: 5}]\n"
            "solvers: [ipopt]\n"
            "solver_options: {tolerance: 1e-12}\n"
            "intervals: [4]\n",
            {"--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = ReadCsv(dir_ / "out" / "bench.csv");
  ASSERT_EQ(rows.size(), 3u);
  std::map<std::string, double> err;
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("status"), "solved") << row.at("message");
    err[row.at("transcription")] = Num(row, "relative_error");
  }
  ASSERT_TRUE(err.count("hermite-simpson-compressed"));
  ASSERT_TRUE(err.count("radau(K=3)"));
  ASSERT_TRUE(err.count("radau(K=5)"));
  // Measured: 6.0e-6 (HS compressed), 1.0e-7 (K = 3), 5.4e-15 (K = 5) at 4 intervals.
  EXPECT_LT(err["radau(K=3)"], 0.1 * err["hermite-simpson-compressed"]);
  EXPECT_LT(err["radau(K=5)"], 1e-4 * err["radau(K=3)"]);
}

TEST_F(BenchCli, MatrixRowsErrorsAndTrapezoidalOrder) {
  const RunResult r = Bench("problems: [block-move, lq-scalar]\n"
                            "transcriptions: [trapezoidal, hermite-simpson]\n"
                            "solvers: [ipopt, nlopt-mma]\n"
                            "solver_options: {tolerance: 1e-10}\n"
                            "intervals: [10, 20]\n",
                            {"--no-plots"});
  // nlopt-mma refuses the collocation NLPs (their defects are equality rows): refused cells
  // are rows, not failures, so the run exits 0.
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("= 16 cells"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[16/16]"), std::string::npos) << r.output;  // a progress line a cell
  const auto rows = ReadCsv(dir_ / "out" / "bench.csv");
  ASSERT_EQ(rows.size(), 16u);
  std::map<std::string, double> err;
  for (const auto& row : rows) {
    for (const char* col :
         {"problem", "transcription", "solver", "intervals", "variables", "constraints",
          "objective", "reference", "reference_source", "relative_error", "iterations", "setup_s",
          "solve_s", "eval_share", "status"}) {
      ASSERT_TRUE(row.count(col)) << col;
    }
    if (row.at("solver") == "nlopt-mma") {
      EXPECT_EQ(row.at("status"), "refused");
      EXPECT_NE(row.at("message").find("nlopt-auglag"), std::string::npos) << row.at("message");
      continue;
    }
    EXPECT_EQ(row.at("status"), "solved") << row.at("problem") << " " << row.at("message");
    EXPECT_NE(row.at("reference_source").find("known"), std::string::npos);
    EXPECT_GT(Num(row, "solve_s"), 0.0);
    EXPECT_GE(Num(row, "setup_s"), 0.0);
    EXPECT_GT(Num(row, "variables"), 0.0);
    err[row.at("problem") + "/" + row.at("transcription") + "/" + row.at("intervals")] =
        Num(row, "relative_error");
  }
  // Against the analytic optima: Hermite-Simpson is exact on block-move (cubic state), and
  // trapezoidal converges with order 2 (error ratio 4 from 10 to 20 intervals).
  EXPECT_LT(err["block-move/hermite-simpson/10"], 1e-12);
  for (const char* p : {"block-move", "lq-scalar"}) {
    const double ratio =
        err[std::string(p) + "/trapezoidal/10"] / err[std::string(p) + "/trapezoidal/20"];
    EXPECT_NEAR(ratio, 4.0, 0.3) << p;
  }
  EXPECT_LT(err["lq-scalar/hermite-simpson/20"], err["lq-scalar/trapezoidal/20"] * 1e-3);
  const std::string md = ReadFile(dir_ / "out" / "bench.md");
  EXPECT_NE(md.find("| problem | transcription | solver | N = 10 | N = 20 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| lq-scalar | hermite-simpson | ipopt |"), std::string::npos) << md;
  EXPECT_NE(md.find("refused"), std::string::npos) << md;
}

// Without a known optimum (or with `reference.source: fine-mesh`) the reference is a solve on a
// fine mesh; for lq-scalar it must agree with the analytic optimum (coth(1)/2).
TEST_F(BenchCli, FineMeshReferenceAgreesWithTheAnalyticOptimum) {
  const RunResult r =
      Bench("problems: [lq-scalar]\ntranscriptions: [hermite-simpson]\nintervals: [8]\n"
            "reference: {source: fine-mesh, intervals: 200}\n",
            {"--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = ReadCsv(dir_ / "out" / "bench.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].at("reference_source"), "fine mesh: hermite-simpson N=200, ipopt");
  EXPECT_NEAR(Num(rows[0], "reference"), 0.5 / std::tanh(1.0), 1e-9);
}

// The mesh axis as refinement tolerances: a tighter tolerance refines further and gets closer
// to the published optimum (brachistochrone, trapezoidal, from 5 intervals).
TEST_F(BenchCli, RefinementAxis) {
  const RunResult r = Bench("problems: [brachistochrone]\ntranscriptions: [trapezoidal]\n"
                            "mesh_refinement: {tolerances: [1e-3, 1e-6], intervals: 5}\n",
                            {"--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = ReadCsv(dir_ / "out" / "bench.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(Num(rows[0], "refinement_tolerance"), 1e-3);
  EXPECT_LT(Num(rows[0], "intervals"), Num(rows[1], "intervals"));
  EXPECT_GT(Num(rows[0], "relative_error"), Num(rows[1], "relative_error"));
  EXPECT_NE(ReadFile(dir_ / "out" / "bench.md").find("tol 1.0e-06"), std::string::npos);
}

// The refinement method of a bench: radau refines hp by default (raising degrees: fewer
// intervals than h for the same smooth problem and tolerance), h when asked.
TEST_F(BenchCli, RefinementMethodOfRadau) {
  const std::string cfg = "problems: [brachistochrone]\ntranscriptions: [radau]\n"
                          "mesh_refinement: {tolerances: [1e-6], intervals: 8, max_iterations: 20";
  ASSERT_EQ(Bench(cfg + "}\n", {"--no-plots"}).exit_code, 0);
  const auto hp = ReadCsv(dir_ / "out" / "bench.csv");
  fs::remove_all(dir_ / "out");
  ASSERT_EQ(Bench(cfg + ", method: h}\n", {"--no-plots"}).exit_code, 0);
  const auto h = ReadCsv(dir_ / "out" / "bench.csv");
  ASSERT_EQ(hp.size(), 1u);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(hp[0].at("status"), "solved");
  EXPECT_EQ(h[0].at("status"), "solved");
  EXPECT_LT(Num(hp[0], "intervals"), Num(h[0], "intervals"));
}

// A cell whose solve fails is a row with its status; the others still run; exit 1.
TEST_F(BenchCli, FailedCellIsARowNotAnAbort) {
  const RunResult r =
      Bench("problems: [brachistochrone]\ntranscriptions: [hermite-simpson]\n"
            "solvers: [{name: ipopt, label: starved, options: {max_iterations: 2}}, ipopt]\n"
            "intervals: [10]\n",
            {"--no-plots"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const auto rows = ReadCsv(dir_ / "out" / "bench.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("solver"), "starved");
  EXPECT_EQ(rows[0].at("status"), "max-iterations");
  EXPECT_EQ(rows[1].at("status"), "solved");
  EXPECT_NE(r.output.find("1 failed"), std::string::npos) << r.output;
}

TEST_F(BenchCli, SetOverridesTheMatrixAndPlotsAreWritten) {
  const RunResult r = Bench("problems: [block-move]\ntranscriptions: [trapezoidal]\n"
                            "intervals: [10, 20, 40]\n",
                            {"--set", "intervals=[5, 10]"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(ReadCsv(dir_ / "out" / "bench.csv").size(), 2u);
  if (r.output.find("no plots") == std::string::npos &&
      r.output.find("plotting failed") == std::string::npos) {
    EXPECT_TRUE(fs::exists(dir_ / "out" / "bench_error_vs_time.png")) << r.output;
    EXPECT_TRUE(fs::exists(dir_ / "out" / "bench_error_vs_intervals.png")) << r.output;
  }
}

struct BadBench {
  std::string name;
  std::string config;
  std::vector<std::string> expect;
};

void PrintTo(const BadBench& c, std::ostream* os) { *os << c.name; }

class BenchCliBadInput : public BenchCli, public ::testing::WithParamInterface<BadBench> {};

TEST_P(BenchCliBadInput, ExitsTwoNamesKeyAndValueWritesNothing) {
  const RunResult r = Bench(GetParam().config);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  for (const auto& e : GetParam().expect) {
    EXPECT_NE(r.output.find(e), std::string::npos) << "expected '" << e << "' in:\n" << r.output;
  }
  EXPECT_NE(r.output.find("sotp bench: error"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(Out())) << "bad input must not create the output directory";
}

const std::string kMesh = "intervals: [10]\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, BenchCliBadInput,
    ::testing::Values(
        BadBench{"UnknownTranscription",
                 "transcriptions: [trapezoidal, gauss]\n" + kMesh,
                 {"transcriptions[1]", "'gauss'"}},
        BadBench{"RadauDegreeZero",
                 "transcriptions: [radau, {name: radau, degree: 0}]\n" + kMesh,
                 {"transcriptions[1].degree", "0"}},
        BadBench{"RadauDegreeNotAnInteger",
                 "transcriptions: [{name: radau, degree: 2.5}]\n" + kMesh,
                 {"transcriptions[0].degree", "2.5"}},
        BadBench{"DegreeOnHermiteSimpson",
                 "transcriptions: [{name: hermite-simpson, degree: 3}]\n" + kMesh,
                 {"transcriptions[0].degree", "only radau"}},
        BadBench{"UnknownSolver", "solvers: [snopt]\n" + kMesh, {"solvers[0]", "'snopt'"}},
        BadBench{"UnknownSolverOption",
                 "solvers: [{name: nlopt-mma, options: {ftol_rell: 1}}]\n" + kMesh,
                 {"solvers[0].options", "ftol_rell", "similar options: ftol_rel"}},
        BadBench{"UnknownCommonOption",
                 "solver_options: {mu_strategi: adaptive}\n" + kMesh,
                 {"solver_options", "mu_strategi", "mu_strategy"}},
        BadBench{
            "UnknownProblem", "problems: [block-move, nope]\n" + kMesh, {"problems[1]", "'nope'"}},
        BadBench{"PluginNotFound",
                 "problems: [{plugin: missing.so}]\n" + kMesh,
                 {"problems[0].plugin", "missing.so", "no such file"}},
        BadBench{"IntervalsZero", "intervals: [10, 0]\n", {"intervals[1]", "'0'"}},
        BadBench{"IntervalsNotANumber", "intervals: ten\n", {"intervals", "'ten'"}},
        BadBench{"NoMeshAxis", "problems: [block-move]\n", {"intervals", "required"}},
        BadBench{"BothMeshAxes",
                 kMesh + "mesh_refinement: {tolerances: [1e-3]}\n",
                 {"intervals", "mesh_refinement", "not both"}},
        BadBench{"RefinementMethodUnknown",
                 "mesh_refinement: {tolerances: [1e-3], method: p}\n",
                 {"mesh_refinement.method", "'p'"}},
        BadBench{"RefinementHpOnTrapezoidal",
                 "transcriptions: [radau, trapezoidal]\n"
                 "mesh_refinement: {tolerances: [1e-3], method: hp}\n",
                 {"mesh_refinement.method", "only radau", "trapezoidal"}},
        BadBench{"RefinementToleranceNegative",
                 "mesh_refinement: {tolerances: [1e-3, -1]}\n",
                 {"mesh_refinement.tolerances[1]", "'-1'"}},
        BadBench{"ReferenceSource",
                 kMesh + "reference: {source: guess}\n",
                 {"reference.source", "'guess'"}},
        BadBench{"ReferenceIntervalsZero",
                 kMesh + "reference: {intervals: 0}\n",
                 {"reference.intervals", "0"}},
        BadBench{"UnknownKey", kMesh + "solverz: [ipopt]\n", {"solverz"}},
        BadBench{"UnknownSolverKey",
                 "solvers: [{name: ipopt, option: {}}]\n" + kMesh,
                 {"solvers[0].option"}},
        BadBench{"DuplicateLabel",
                 "solvers: [ipopt, ipopt]\n" + kMesh,
                 {"solvers[1]", "'ipopt'", "twice"}},
        BadBench{"CellTimeLimit", kMesh + "cell_time_limit_s: 0\n", {"cell_time_limit_s", "0"}}),
    [](const ::testing::TestParamInfo<BadBench>& param_info) { return param_info.param.name; });

}  // namespace
