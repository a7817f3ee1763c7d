// `sotp solve` as a user runs it: the built binary in a child process, on small configs.
// Checked: exit codes (0 solved, 1 solver failed with a summary, 2 bad input with nothing
// written), the summary.json fields, the solution.csv header, --set overrides and --list.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include "cli_runner.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using sotp::testing::ReadFile;
using sotp::testing::RunResult;
using sotp::testing::RunSotp;

// A fresh directory per test, removed afterwards.
class SolveCli : public sotp::testing::CliTest {};

constexpr const char* kBlockMove = "problem: block-move\n"
                                   "transcription: hermite-simpson\n"
                                   "intervals: 20\n"
                                   "solver: {name: ipopt}\n";

TEST_F(SolveCli, BlockMoveWritesSummaryAndSolution) {
  const RunResult r = RunSotp({"solve", WriteConfig(kBlockMove), "--out", Out()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = Summary();
  for (const char* key :
       {"status", "objective", "final_time", "intervals", "transcription", "solver", "iterations",
        "solve_time_s", "max_constraint_violation", "max_defect"}) {
    EXPECT_TRUE(j.contains(key)) << "summary.json lacks '" << key << "':\n" << j.dump(2);
  }
  EXPECT_EQ(j["status"], "solved");
  EXPECT_NEAR(j["objective"].get<double>(), 12.0, 12.0 * 1e-6);
  EXPECT_DOUBLE_EQ(j["final_time"].get<double>(), 1.0);
  EXPECT_EQ(j["intervals"], 20);
  EXPECT_EQ(j["transcription"], "hermite-simpson");
  EXPECT_EQ(j["solver"], "ipopt");
  EXPECT_GT(j["iterations"].get<int>(), 0);
  EXPECT_GE(j["solve_time_s"].get<double>(), 0.0);
  EXPECT_LT(j["max_constraint_violation"].get<double>(), 1e-7);
  EXPECT_LT(j["max_defect"].get<double>(), 1e-7);

  const std::string csv = ReadFile(dir_ / "out" / "solution.csv");
  std::istringstream lines(csv);
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header, "t,x,v,u");
  int rows = 0;
  std::string line, last;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    ++rows;
    last = line;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 3) << line;
  }
  EXPECT_EQ(rows, 2 * 20 + 1);         // Hermite–Simpson: nodes and midpoints
  EXPECT_EQ(last.substr(0, 2), "1,");  // ends at t = 1
  // Written whole (write then rename): no temporary file left beside the outputs.
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir_ / "out")) files.push_back(e.path().filename());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"solution.csv", "summary.json"}));
}

TEST_F(SolveCli, MaximizationReportsTheMaximizedValue) {
  const RunResult r = RunSotp(
      {"solve", WriteConfig("problem: double-integrator\nintervals: 20\n"), "--out", Out()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = Summary();
  EXPECT_NEAR(j["objective"].get<double>(), 0.25, 0.25 * 1e-3) << j.dump(2);
}

TEST_F(SolveCli, SetOverridesSolverAndIntervals) {
  const RunResult r = RunSotp({"solve", WriteConfig(kBlockMove), "--out", Out(), "--set",
                               "solver.name=nlopt-slsqp", "--set", "intervals=10"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = Summary();
  EXPECT_EQ(j["solver"], "nlopt-slsqp");
  EXPECT_EQ(j["intervals"], 10);
  EXPECT_EQ(j["status"], "solved");
  EXPECT_NEAR(j["objective"].get<double>(), 12.0, 12.0 * 1e-6);
}

TEST_F(SolveCli, SetCreatesNestedKeysAndTrapezoidal) {
  const RunResult r = RunSotp({"solve", WriteConfig("problem: lq-scalar\n"), "--out", Out(),
                               "--set", "transcription=trapezoidal", "--set",
                               "solver.options.tolerance=1e-10", "--set", "intervals=8"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = Summary();
  EXPECT_EQ(j["transcription"], "trapezoidal");
  EXPECT_EQ(j["intervals"], 8);
  const std::string csv = ReadFile(dir_ / "out" / "solution.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,x,u");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 9);  // header + nodes only
}

TEST_F(SolveCli, RadauWithADegreeAndCompressedHermiteSimpson) {
  // lq-scalar, J* = coth(1)/2: Radau of degree 4 on 8 intervals is within 1e-10 relative.
  const RunResult r = RunSotp({"solve",
                               WriteConfig("problem: lq-scalar\nintervals: 8\n"
                                           "transcription: {name: radau, degree: 4}\n"
                                           "solver: {options: {tolerance: 1e-12}}\n"),
                               "--out", Out()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("radau(K=4)"), std::string::npos) << r.output;
  const nlohmann::json j = Summary();
  EXPECT_EQ(j["transcription"], "radau");
  EXPECT_EQ(j["transcription_degree"], 4);
  const double exact = 0.5 / std::tanh(1.0);
  EXPECT_NEAR(j["objective"].get<double>(), exact, 1e-10 * exact);
  const std::string csv = ReadFile(dir_ / "out" / "solution.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 9 + 8 * 3);  // nodes + LGR points

  const RunResult c = RunSotp({"solve", WriteConfig("problem: lq-scalar\nintervals: 8\n"), "--out",
                               Out(), "--set", "transcription=hermite-simpson-compressed"});
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_EQ(Summary()["transcription"], "hermite-simpson-compressed");
  const std::string csv2 = ReadFile(dir_ / "out" / "solution.csv");
  EXPECT_EQ(std::count(csv2.begin(), csv2.end(), '\n'), 1 + 9 + 8);  // nodes + midpoints
}

TEST_F(SolveCli, MeshRefinementReportsEachIteration) {
  const RunResult r =
      RunSotp({"solve",
               WriteConfig("problem: bryson-denham\nintervals: 10\n"
                           "mesh_refinement: {tolerance: 1e-5, max_iterations: 4}\n"),
               "--out", Out()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = Summary();
  ASSERT_TRUE(j.contains("mesh_refinement")) << j.dump(2);
  const auto& its = j["mesh_refinement"]["iterations"];
  ASSERT_GE(its.size(), 2u) << j.dump(2);
  EXPECT_GT(j["intervals"].get<int>(), 10);
  size_t lines = 0;
  for (size_t pos = r.output.find("mesh refinement "); pos != std::string::npos;
       pos = r.output.find("mesh refinement ", pos + 1)) {
    ++lines;
  }
  EXPECT_EQ(lines, its.size()) << r.output;
  EXPECT_LT(its.back()["max_error"].get<double>(), its.front()["max_error"].get<double>());
}

TEST_F(SolveCli, RadauRefinesHpByDefaultAndReportsTheDegrees) {
  const RunResult r = RunSotp({"solve",
                               WriteConfig("problem: brachistochrone\nintervals: 8\n"
                                           "transcription: {name: radau, degree: 3}\n"
                                           "mesh_refinement: {tolerance: 1e-6, max_degree: 8}\n"),
                               "--out", Out()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = Summary();
  EXPECT_EQ(j["mesh_refinement"]["method"], "hp") << j.dump(2);
  EXPECT_TRUE(j["mesh_refinement"]["converged"].get<bool>()) << j.dump(2);
  ASSERT_TRUE(j.contains("interval_degrees")) << j.dump(2);
  const auto degrees = j["interval_degrees"][0].get<std::vector<int>>();
  EXPECT_EQ(static_cast<int>(degrees.size()), j["intervals"].get<int>());
  int points = 0, top = 0;
  for (int d : degrees) {
    points += d;
    top = std::max(top, d);
    EXPECT_LE(d, 8);
  }
  EXPECT_GT(top, 3);
  EXPECT_EQ(j["mesh_refinement"]["iterations"].back()["max_degree"].get<int>(), top);
  EXPECT_NE(r.output.find(", degrees 3-3, "), std::string::npos) << r.output;
  // One row per collocation point: sum of the degrees + the last node.
  const std::string csv = ReadFile(dir_ / "out" / "solution.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + points + 1);
  EXPECT_NEAR(j["objective"].get<double>(), 1.8016, 2e-4);

  // method: h keeps the degree and has no interval_degrees.
  const RunResult h = RunSotp({"solve",
                               WriteConfig("problem: brachistochrone\nintervals: 8\n"
                                           "transcription: {name: radau, degree: 3}\n"
                                           "mesh_refinement: {tolerance: 1e-6, method: h}\n"),
                               "--out", Out() + "-h"});
  ASSERT_EQ(h.exit_code, 0) << h.output;
  const nlohmann::json jh =
      nlohmann::json::parse(ReadFile(fs::path(Out() + "-h") / "summary.json"));
  EXPECT_EQ(jh["mesh_refinement"]["method"], "h");
  EXPECT_FALSE(jh.contains("interval_degrees"));
  EXPECT_GT(jh["variables"].get<int>(), j["variables"].get<int>());
}

TEST_F(SolveCli, SolverFailureExitsOneAndStillWritesTheSummary) {
  const RunResult r = RunSotp({"solve", WriteConfig("problem: robot-arm\nintervals: 20\n"), "--out",
                               Out(), "--set", "solver.options.max_iterations=2"});
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const nlohmann::json j = Summary();
  EXPECT_EQ(j["status"], "max-iterations") << j.dump(2);
  EXPECT_EQ(j["success"], false);
  EXPECT_FALSE(j["message"].get<std::string>().empty());
  EXPECT_TRUE(fs::exists(dir_ / "out" / "solution.csv"));
}

TEST_F(SolveCli, ListPrintsEveryProblemTranscriptionAndSolver) {
  const RunResult r = RunSotp({"solve", "--list"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"problems:",       "block-move\t",      "lq-scalar\t",
                           "bryson-denham\t", "brachistochrone\t", "double-integrator\t",
                           "robot-arm\t",     "cart-pole\t",       "transcriptions:",
                           "trapezoidal\t",   "hermite-simpson\t", "hermite-simpson-compressed\t",
                           "radau\t",         "solvers:",          "ipopt\t",
                           "ipopt-lbfgs\t",   "nlopt-slsqp\t",     "nlopt-auglag\t",
                           "nlopt-mma\t",     "nlopt-ccsaq\t"}) {
    EXPECT_NE(r.output.find(name), std::string::npos) << name << " missing from:\n" << r.output;
  }
}

// One kind each, one line per method: "name<TAB>description".
TEST_F(SolveCli, ListOfOneKindHasOneLinePerMethod) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> kinds = {
      {"--list-solvers",
       {"ipopt", "ipopt-lbfgs", "nlopt-slsqp", "nlopt-auglag", "nlopt-mma", "nlopt-ccsaq"}},
      {"--list-transcriptions",
       {"trapezoidal", "hermite-simpson", "hermite-simpson-compressed", "radau"}},
      {"--list-problems",
       {"block-move", "lq-scalar", "bryson-denham", "brachistochrone", "double-integrator",
        "robot-arm", "cart-pole"}}};
  for (const auto& [flag, names] : kinds) {
    const RunResult r = RunSotp({"solve", flag});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::istringstream lines(r.output);
    std::vector<std::string> listed;
    std::string line;
    while (std::getline(lines, line)) {
      const auto tab = line.find('\t');
      ASSERT_NE(tab, std::string::npos) << flag << ": " << line;
      EXPECT_GT(line.size(), tab + 10) << flag << ": no description in '" << line << "'";
      listed.push_back(line.substr(0, tab));
    }
    EXPECT_EQ(listed, names) << flag;
  }
}

// sparsity: exact hands Ipopt only the structural nonzeros; the solve is the same.
TEST_F(SolveCli, ExactSparsityHandsFewerNonzerosAndSolvesTheSame) {
  ASSERT_EQ(RunSotp({"solve", WriteConfig(kBlockMove), "--out", Out()}).exit_code, 0);
  const nlohmann::json block = Summary();
  const RunResult r = RunSotp(
      {"solve", WriteConfig(std::string(kBlockMove) + "sparsity: exact\n"), "--out", Out()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json exact = Summary();
  EXPECT_EQ(block["sparsity"], "block");
  EXPECT_EQ(exact["sparsity"], "exact");
  EXPECT_LT(exact["jacobian_nonzeros"].get<int>(), block["jacobian_nonzeros"].get<int>());
  EXPECT_LT(exact["hessian_nonzeros"].get<int>(), block["hessian_nonzeros"].get<int>());
  EXPECT_GT(exact["hessian_nonzeros"].get<int>(), 0);
  EXPECT_EQ(exact["iterations"], block["iterations"]);
  EXPECT_NEAR(exact["objective"].get<double>(), block["objective"].get<double>(), 1e-9);
}

TEST_F(SolveCli, ACheckToleranceThatIsNotPositiveIsRefusedBeforeSolving) {
  const RunResult r = RunSotp({"solve", WriteConfig("problem: block-move\nintervals: 10\n"),
                               "--check-derivatives", "--check-tolerance", "-1", "--out", Out()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--check-tolerance: must be a positive number, got -1"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("ipopt:"), std::string::npos) << "it solved first:\n" << r.output;
  EXPECT_FALSE(fs::exists(Out()));
}

// Bad input: exit 2, a message naming the key and the value, and no output directory.
struct BadInput {
  std::string name;
  std::string config;
  std::vector<std::string> sets;
  std::vector<std::string> expect;  // substrings of the error message
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class SolveCliBadInput : public SolveCli, public ::testing::WithParamInterface<BadInput> {};

TEST_P(SolveCliBadInput, ExitsTwoNamesKeyAndValueWritesNothing) {
  const BadInput& c = GetParam();
  std::vector<std::string> args = {"solve", WriteConfig(c.config), "--out", Out()};
  for (const auto& s : c.sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  const RunResult r = RunSotp(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  for (const auto& e : c.expect) {
    EXPECT_NE(r.output.find(e), std::string::npos) << "expected '" << e << "' in:\n" << r.output;
  }
  EXPECT_NE(r.output.find("error"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(Out())) << "bad input must not create the output directory";
}

const std::string kBase = "problem: block-move\nintervals: 10\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, SolveCliBadInput,
    ::testing::Values(
        BadInput{"MalformedYaml", "problem: [block-move\nintervals: 10\n", {}, {"malformed YAML"}},
        BadInput{"TopLevelNotAMap", "- block-move\n", {}, {"top level"}},
        // A YAML alias to its own anchor used to overflow the stack in the key checker.
        BadInput{"SelfReferencingAlias",
                 kBase + "mesh_refinement: &m {tolerance: 1e-6, foo: *m}\n",
                 {},
                 {"mesh_refinement.foo", "refers to a map that encloses it"}},
        BadInput{"DuplicateKey", kBase + "problem: lq-scalar\n", {}, {"duplicate key 'problem'"}},
        BadInput{"MissingProblem", "intervals: 10\n", {}, {"problem", "missing"}},
        BadInput{
            "UnknownProblem", "problem: no-such-problem\n", {}, {"problem", "no-such-problem"}},
        BadInput{"UnknownSolver", kBase + "solver: {name: cplex}\n", {}, {"solver.name", "cplex"}},
        BadInput{"UnknownSparsity", kBase + "sparsity: dense\n", {}, {"sparsity", "dense"}},
        BadInput{"UnknownTranscription",
                 kBase + "transcription: euler\n",
                 {},
                 {"transcription", "euler"}},
        BadInput{"UnknownTranscriptionInMap",
                 kBase + "transcription: {name: gauss}\n",
                 {},
                 {"transcription.name", "gauss"}},
        BadInput{"RadauDegreeZero",
                 kBase + "transcription: {name: radau, degree: 0}\n",
                 {},
                 {"transcription.degree", "0"}},
        BadInput{"RadauDegreeNegative",
                 kBase + "transcription: {name: radau, degree: -2}\n",
                 {},
                 {"transcription.degree", "-2"}},
        BadInput{"RadauDegreeNotAnInteger",
                 kBase + "transcription: {name: radau, degree: 3.5}\n",
                 {},
                 {"transcription.degree", "3.5"}},
        BadInput{"RadauDegreeNotANumber",
                 kBase + "transcription: {name: radau, degree: four}\n",
                 {},
                 {"transcription.degree", "four"}},
        BadInput{"RadauDegreeSet",
                 kBase + "transcription: {name: radau}\n",
                 {"transcription.degree=0"},
                 {"transcription.degree", "0"}},
        BadInput{"RefinementMethodUnknown",
                 kBase + "transcription: radau\nmesh_refinement: {method: p}\n",
                 {},
                 {"mesh_refinement.method", "'p'"}},
        BadInput{"HpOnHermiteSimpson",
                 kBase + "mesh_refinement: {method: hp}\n",
                 {},
                 {"mesh_refinement.method", "hermite-simpson"}},
        BadInput{"MinDegreeWithH",
                 kBase + "transcription: radau\nmesh_refinement: {method: h, min_degree: 2}\n",
                 {},
                 {"mesh_refinement.min_degree", "method is h"}},
        BadInput{"MaxDegreeOnTrapezoidal",
                 kBase + "transcription: trapezoidal\nmesh_refinement: {max_degree: 6}\n",
                 {},
                 {"mesh_refinement.max_degree", "trapezoidal"}},
        BadInput{"MinDegreeZero",
                 kBase + "transcription: radau\nmesh_refinement: {min_degree: 0}\n",
                 {},
                 {"mesh_refinement.min_degree", "got 0"}},
        BadInput{"MaxDegreeTooLarge",
                 kBase + "transcription: radau\nmesh_refinement: {max_degree: 31}\n",
                 {},
                 {"mesh_refinement.max_degree", "got 31"}},
        BadInput{"MaxDegreeBelowMin",
                 kBase + "transcription: radau\nmesh_refinement: {min_degree: 5, max_degree: 4}\n",
                 {},
                 {"mesh_refinement.max_degree", "4", "min_degree 5"}},
        BadInput{
            "MaxDegreeBelowTheDegree",
            kBase + "transcription: {name: radau, degree: 6}\nmesh_refinement: {max_degree: 5}\n",
            {},
            {"mesh_refinement.max_degree", "5", "transcription.degree 6"}},
        BadInput{"MinDegreeNotAnInteger",
                 kBase + "transcription: radau\nmesh_refinement: {min_degree: 2.5}\n",
                 {},
                 {"mesh_refinement.min_degree", "2.5"}},
        BadInput{"DegreeOnTrapezoidal",
                 kBase + "transcription: {name: trapezoidal, degree: 2}\n",
                 {},
                 {"transcription.degree", "only radau"}},
        BadInput{"UnknownTranscriptionKey",
                 kBase + "transcription: {name: radau, order: 2}\n",
                 {},
                 {"transcription", "order"}},
        BadInput{"UnknownTopLevelKey", kBase + "intervalz: 10\n", {}, {"intervalz"}},
        BadInput{"UnknownSectionKey",
                 kBase + "mesh_refinement: {tolerance: 1e-6, tol: 2}\n",
                 {},
                 {"mesh_refinement.tol"}},
        BadInput{"UnknownSolverOptionIpopt",
                 kBase + "solver: {options: {no_such_option: 3}}\n",
                 {},
                 {"solver.options", "no_such_option", "3"}},
        BadInput{"UnknownSolverOptionSlsqp",
                 kBase + "solver: {name: nlopt-slsqp, options: {no_such_option: 3}}\n",
                 {},
                 {"solver.options", "no_such_option", "3"}},
        BadInput{"IntervalsNotANumber",
                 "problem: block-move\nintervals: abc\n",
                 {},
                 {"intervals", "abc"}},
        BadInput{"IntervalsNotAnInteger",
                 "problem: block-move\nintervals: 2.5\n",
                 {},
                 {"intervals", "2.5"}},
        BadInput{"IntervalsZero", "problem: block-move\nintervals: 0\n", {}, {"intervals", "0"}},
        BadInput{
            "IntervalsNegative", "problem: block-move\nintervals: -4\n", {}, {"intervals", "-4"}},
        BadInput{"IntervalsSetAbc", kBase, {"intervals=abc"}, {"intervals", "abc"}},
        BadInput{"HslLinearSolver",
                 kBase + "solver: {options: {linear_solver: ma57}}\n",
                 {},
                 {"solver.options", "linear_solver", "ma57"}},
        BadInput{"SolverOptionWrongType",
                 kBase + "solver: {options: {tolerance: abc}}\n",
                 {},
                 {"solver.options", "tolerance", "abc"}},
        BadInput{"IpoptOptionWrongType",
                 kBase + "solver: {options: {mu_init: fast}}\n",
                 {},
                 {"solver.options", "mu_init", "fast"}},
        BadInput{"HessianWrongValue",
                 kBase + "solver: {options: {hessian: sometimes}}\n",
                 {},
                 {"solver.options", "hessian", "sometimes"}},
        BadInput{"RefinementTolerance",
                 kBase + "mesh_refinement: {tolerance: -1}\n",
                 {},
                 {"mesh_refinement.tolerance", "-1"}},
        BadInput{"DerivativesWrongValue",
                 kBase + "derivatives: symbolic\n",
                 {},
                 {"derivatives", "symbolic"}},
        BadInput{"SetWithoutEquals", kBase, {"intervals"}, {"--set", "intervals"}},
        BadInput{"SetUnknownKey", kBase, {"solver.nam=ipopt"}, {"solver.nam"}},
        BadInput{"SolverNotAMap", kBase + "solver: nlopt-slsqp\n", {}, {"solver", "nlopt-slsqp"}},
        BadInput{"RefinementNotAMap",
                 kBase + "mesh_refinement: 1e-3\n",
                 {},
                 {"mesh_refinement", "1e-3"}},
        BadInput{
            "SolverOptionsNotAMap", kBase + "solver: {options: 5}\n", {}, {"solver.options", "5"}},
        BadInput{"RefinementIterationsNotAnInteger",
                 kBase + "mesh_refinement: {max_iterations: 2.5}\n",
                 {},
                 {"mesh_refinement.max_iterations", "2.5"}},
        BadInput{"IntervalsSequence",
                 "problem: block-move\nintervals: [10]\n",
                 {},
                 {"intervals", "[10]"}},
        BadInput{"ProblemMapWithoutPlugin",
                 "problem: {name: block-move}\n",
                 {},
                 {"problem.plugin", "missing"}},
        BadInput{"ProblemMapUnknownKey", "problem: {plugin: x.so, nam: y}\n", {}, {"problem.nam"}},
        BadInput{"PluginNotFound",
                 "problem: {plugin: no_such_lib.so}\n",
                 {},
                 {"problem.plugin", "no_such_lib.so", "no such file"}},
        BadInput{"MmaOnEqualities",
                 kBase + "solver: {name: nlopt-mma}\n",
                 {},
                 {"solver.name", "nlopt-mma", "equality", "nlopt-auglag"}},
        BadInput{"UnknownAuglagInner",
                 kBase + "solver: {name: nlopt-auglag, options: "
                         "{inner: newton}}\n",
                 {},
                 {"solver.options", "inner", "newton"}},
        BadInput{"SetUnknownSolver", kBase, {"solver.name=snopt"}, {"solver.name", "snopt"}}),
    [](const ::testing::TestParamInfo<BadInput>& param_info) { return param_info.param.name; });

TEST_F(SolveCli, MissingConfigFileExitsTwo) {
  const std::string missing = (dir_ / "no_such_config.yaml").string();
  const RunResult r = RunSotp({"solve", missing, "--out", Out()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no_such_config.yaml"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(Out()));
}

}  // namespace
