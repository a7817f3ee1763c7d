// Hardening (issue 14): every hostile input of the issue, through the built binary. Bad input
// exits 2 before any work, names the key (or flag) and the value, and writes nothing; input
// that is only found bad after a solve (a duration known from TP) exits 1 with the outputs an
// exit 1 promises and a message naming the key; resource budgets and the wall-time budget stop
// runs that would grow without bound. Each case runs in well under a few seconds.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;

using sotp::testing::ReadFile;
using sotp::testing::RunResult;
using sotp::testing::RunSotp;

// The paper's circle without the simulation: PP + TP in a fraction of a second.
const char* kCircle = R"(model: rocr6
path: {type: circle, center: [250, 350, 300], radius: 100, start: [350, 350, 300]}
pp: {intervals: 19}
execution: {simulate: false}
)";

const char* kBlockMove = "problem: block-move\nintervals: 20\n";

class Hardening : public sotp::testing::CliTest {
 protected:
  // Exit 2, `needle` in the output, and nothing at --out (`out` overrides the default).
  RunResult ExpectBadInput(const std::string& command, const std::string& config,
                           const std::string& needle, std::vector<std::string> extra = {}) {
    std::vector<std::string> a = {command, config};
    const auto given = std::find(extra.begin(), extra.end(), "--out");
    // The directory the run would write: the caller's --out, else the default.
    const std::string out = given == extra.end() || given + 1 == extra.end() ? Out() : *(given + 1);
    if (given == extra.end()) a.insert(a.end(), {"--out", Out()});
    if (command == "plan") a.push_back("--no-plots");
    a.insert(a.end(), extra.begin(), extra.end());
    std::error_code ec;
    const bool existed = out.empty() || fs::exists(out, ec);
    RunResult r = RunSotp(a);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(needle), std::string::npos) << "expected '" << needle << "' in:\n"
                                                        << r.output;
    // Nothing is created (what existed before, a file given as --out or /proc, stays as it is).
    if (!existed) {
      EXPECT_FALSE(fs::exists(out, ec)) << out << ": bad input must not write anything";
    }
    return r;
  }
  RunResult PlanBad(const std::string& needle, const std::vector<std::string>& sets) {
    std::vector<std::string> extra;
    for (const auto& s : sets) extra.insert(extra.end(), {"--set", s});
    return ExpectBadInput("plan", WriteConfig(kCircle), needle, extra);
  }
  RunResult SolveBad(const std::string& needle, const std::vector<std::string>& sets) {
    std::vector<std::string> extra;
    for (const auto& s : sets) extra.insert(extra.end(), {"--set", s});
    return ExpectBadInput("solve", WriteConfig(kBlockMove), needle, extra);
  }
  // Exit 1, a summary.json whose status and message are as given.
  nlohmann::json ExpectFailedRun(const std::vector<std::string>& args, const std::string& status,
                                 const std::string& needle) {
    const RunResult r = RunSotp(args);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(fs::exists(dir_ / "out" / "summary.json")) << r.output;
    if (!fs::exists(dir_ / "out" / "summary.json")) return {};
    nlohmann::json j = Summary();
    EXPECT_EQ(j["status"], status) << j.dump(2);
    EXPECT_NE(j["message"].get<std::string>().find(needle), std::string::npos)
        << "expected '" << needle << "' in " << j["message"];
    return j;
  }
};

// Sizes refused up front with the estimate (they grew to 11.8 GB, or ran for minutes).
TEST_F(Hardening, SolveSizesAboveTheMemoryBudget) {
  SolveBad("intervals = 1e+09: the NLP of block-move would have about 6e+09 variables",
           {"intervals=1000000000"});
  SolveBad("intervals = 1e+07", {"intervals=10000000"});
  SolveBad("GB", {"intervals=10000000"});
  SolveBad("mesh_refinement.max_intervals = 1e+08", {"mesh_refinement.max_intervals=100000000"});
  SolveBad("mesh_refinement.max_intervals: must be a positive integer",
           {"mesh_refinement.max_intervals=0"});
}

TEST_F(Hardening, PlanSizesAboveTheMemoryBudget) {
  PlanBad("pp.intervals = 1e+09: the path-planning NLP would have about", {"pp.intervals=1e9"});
  PlanBad("pp.intervals = 1e+07", {"pp.max_nodes=100000000", "pp.intervals=10000000"});
  PlanBad("pp.max_nodes = 1e+08: the path-planning NLP at pp.max_nodes nodes",
          {"pp.max_nodes=100000000"});
  PlanBad("pp.max_nodes = 10: must be at least the 20 initial nodes of pp.intervals = 19",
          {"pp.max_nodes=10"});
  PlanBad("tp.grid_per_phase = 1e+08: the convex trajectory-planning NLP",
          {"tp.grid_per_phase=1e8"});
  PlanBad("tp.intervals_per_phase = 1e+08", {"tp.formulation=full", "tp.intervals_per_phase=1e8"});
}

// Sampling keys have documented ranges; the limit check may not be coarser than the servo.
TEST_F(Hardening, PlanSamplingRanges) {
  PlanBad("execution.servo_period_s: must be within [1e-06, 1] s, got 1e-09",
          {"execution.servo_period_s=1e-9"});
  PlanBad("execution.servo_period_s: must be within [1e-06, 1] s, got 1000000000",
          {"execution.servo_period_s=1e9"});
  PlanBad("tp.check_period_s: must be within [1e-06, 0.004] s", {"tp.check_period_s=1e-9"});
  PlanBad("at most execution.servo_period_s", {"tp.check_period_s=1e9"});
  PlanBad("execution.simulation_rate_hz: must be within [1, 1000000] Hz, got 1000000000",
          {"execution.simulation_rate_hz=1e9"});
  // Counts that multiply the work of every interval or solve.
  PlanBad("pp.error_samples: must be within [1, 1000]", {"pp.error_samples=1e8"});
  PlanBad("tp.limit_points_between: must be within [0, 16]", {"tp.limit_points_between=-1"});
  PlanBad("tp.limit_rounds: must be within [0, 100]", {"tp.limit_rounds=1e6"});
}

// The duration is only known after a solve: PP's key nodes bound it from below (a 1e9 s plan
// used to be sampled at 4 ms for minutes), TP's result gives it exactly.
TEST_F(Hardening, DurationBudgetsAfterTheSolve) {
  const auto j = ExpectFailedRun({"plan", WriteConfig(kCircle), "--out", Out(), "--no-plots",
                                  "--set", "tp.limits.velocity=1e-9"},
                                 "tp-failed", "tp.check_period_s = 0.001");
  EXPECT_NE(j["message"].get<std::string>().find("by tp.limits.velocity"), std::string::npos);
  EXPECT_EQ(j["tp"]["status"], "not-run");
  EXPECT_TRUE(fs::exists(dir_ / "out" / "key_nodes.csv"));
  fs::remove_all(Out());
  // 0.5 s on a 1.87 s trajectory: 4 samples prove nothing.
  ExpectFailedRun({"plan", WriteConfig(kCircle), "--out", Out(), "--no-plots", "--set",
                   "execution.servo_period_s=0.5"},
                  "execution-failed", "execution.servo_period_s = 0.5: gives 4 samples");
  EXPECT_TRUE(fs::exists(dir_ / "out" / "trajectory.csv"));
}

// An unconverged PP hands no mesh to TP (a path doubling back: 1531 phases, minutes of TP).
TEST_F(Hardening, UnconvergedPathPlanningSkipsTp) {
  const auto j = ExpectFailedRun(
      {"plan", WriteConfig(kCircle), "--out", Out(), "--no-plots", "--set", "pp.max_iterations=1"},
      "pp-not-converged", "not converged after 1 iterations");
  EXPECT_EQ(j["tp"]["status"], "not-run");
  EXPECT_NE(j["tp"]["message"].get<std::string>().find("TP is not run"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "out" / "key_nodes.csv"));
}

// --max-time / time_budget_s stop the solve and the refinement with the exit-1 outputs.
TEST_F(Hardening, WallTimeBudget) {
  // 400 intervals: the first PP solve takes longer than the budget and stops at it.
  ExpectFailedRun({"plan", WriteConfig(kCircle), "--out", Out(), "--no-plots", "--max-time", "0.01",
                   "--set", "pp.intervals=400"},
                  "pp-failed", "wall-time limit");
  fs::remove_all(Out());
  const nlohmann::json j = ExpectFailedRun(
      {"solve",
       WriteConfig("problem: block-move\nintervals: 2000\nmesh_refinement: {tolerance: 1e-14}\n"
                   "time_budget_s: 0.05\n"),
       "--out", Out()},
      "max-time", "wall-time limit");
  EXPECT_TRUE(fs::exists(dir_ / "out" / "solution.csv"));
  fs::remove_all(Out());
  ExpectBadInput("solve", WriteConfig(kBlockMove), "--max-time: must be a positive number",
                 {"--max-time", "-1"});
  SolveBad("time_budget_s: must be a positive number", {"time_budget_s=0"});
  PlanBad("time_budget_s: must be a positive number", {"time_budget_s=-3"});
}

// --out is checked before any work: a file, under a file, empty, not creatable, not writable.
TEST_F(Hardening, OutputDirectoryCheckedFirst) {
  const fs::path file = dir_ / "a_file";
  std::ofstream(file) << "keep me\n";
  for (const std::string& command : {std::string("plan"), std::string("solve")}) {
    const std::string cfg = WriteConfig(command == "plan" ? kCircle : kBlockMove);
    ExpectBadInput(command, cfg, "--out '" + file.string() + "': exists and is not a directory",
                   {"--out", file.string()});
    ExpectBadInput(command, cfg, "which is not a directory", {"--out", (file / "sub").string()});
    ExpectBadInput(command, cfg, "--out: an empty output directory name", {"--out", ""});
    ExpectBadInput(command, cfg, "--out '/proc/x/y': cannot create", {"--out", "/proc/x/y"});
    ExpectBadInput(command, cfg, "--out '/proc': the output directory is not writable",
                   {"--out", "/proc"});
  }
  EXPECT_EQ(ReadFile(file), "keep me\n");
  // The probe leaves no directory behind, also when the input is refused after it (a backend
  // that cannot take the problem's equality rows says so when the solve is set up).
  const RunResult r =
      RunSotp({"solve", WriteConfig(kBlockMove), "--out", (dir_ / "new" / "deeper").string(),
               "--set", "solver.name=nlopt-mma"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "new")) << r.output;
}

// Files where a file is expected: a directory or a device is named as such.
TEST_F(Hardening, DirectoriesAndDevicesAsFiles) {
  ExpectBadInput("plan", dir_.string(), "is a directory, expected a YAML file");
  ExpectBadInput("solve", "/dev/null", "is not a regular file");
  fs::create_directories(dir_ / "csvdir");
  ExpectBadInput("plan", WriteConfig("model: rocr6\npath: {type: csv, file: csvdir}\n"),
                 "csvdir': is a directory, expected a CSV file");
  ExpectBadInput("plan", WriteConfig("model: rocr6\npath: {type: csv, file: /dev/zero}\n"),
                 "is not a regular file");
  for (const std::string& name : {std::string("arm.urdf"), std::string("arm.yaml")}) {
    fs::create_directories(dir_ / name);
    const RunResult r = RunSotp({"model", (dir_ / name).string(), "--info"});
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(name + "': is a directory, expected a file"), std::string::npos)
        << r.output;
  }
  // Plugins: a directory or a device is not handed to dlopen.
  fs::create_directories(dir_ / "lib.so");
  ExpectBadInput("solve", WriteConfig("problem: {plugin: lib.so}\n"),
                 "lib.so': is a directory, expected a shared library");
  ExpectBadInput("solve", WriteConfig("problem: {plugin: /dev/zero}\n"),
                 "'/dev/zero': is not a regular file (a device, socket or pipe), expected a "
                 "shared library");
  const RunResult r = RunSotp({"model", (dir_ / "lib.so").string(), "--info"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("lib.so': is a directory, expected a shared library"), std::string::npos)
      << r.output;
}

// A coordinate at 1e308 made an open path "closed" (differences overflow).
TEST_F(Hardening, HugeCoordinatesAreRefused) {
  std::ofstream(dir_ / "big.csv") << "x,y,z\n350,350,300\n350,400,300\n1e308,450,300\n";
  ExpectBadInput("plan", WriteConfig("model: rocr6\npath: {type: csv, file: big.csv}\n"),
                 "line 4: coordinate beyond +-10000000 mm");
  ExpectBadInput("plan",
                 WriteConfig("model: rocr6\npath: {type: spline, waypoints: [[350, 350, 300], "
                             "[350, 400, 300], [1e300, 0, 0]]}\n"),
                 "path.waypoints[2]");
}

// urdfdom logs "Could not parse inertial element" and drops the inertia: refused, naming it.
TEST_F(Hardening, UrdfWithNonFiniteNumbers) {
  const fs::path urdf = dir_ / "rocr6.urdf";
  ASSERT_EQ(RunSotp({"model", "rocr6", "--urdf", urdf.string()}).exit_code, 0);
  const std::string xml = ReadFile(urdf);
  auto with = [&](const std::string& attr, const std::string& value, const std::string& name) {
    const size_t i = xml.find(attr + "=\"");
    const size_t j = xml.find('"', i + attr.size() + 2);
    std::ofstream(dir_ / name) << xml.substr(0, i + attr.size() + 2) + value + xml.substr(j);
    return (dir_ / name).string();
  };
  const std::string nan_mass = with("<mass value", "nan", "nan_mass.urdf");
  const RunResult r = RunSotp({"model", nan_mass, "--info"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("link 'joint1_link' <inertial><mass>: attribute value='nan'"),
            std::string::npos)
      << r.output;
  ExpectBadInput("plan", WriteConfig(std::string("model: nan_mass.urdf\n") + (kCircle + 13)),
                 "model: " + nan_mass + ": link 'joint1_link' <inertial><mass>");
  const RunResult inf = RunSotp({"model", with("ixx", "inf", "inf_inertia.urdf"), "--info"});
  EXPECT_EQ(inf.exit_code, 2) << inf.output;
  EXPECT_NE(inf.output.find("<inertial><inertia>: attribute ixx='inf'"), std::string::npos)
      << inf.output;
  const RunResult lim = RunSotp({"model", with("velocity", "nan", "nan_limit.urdf"), "--info"});
  EXPECT_EQ(lim.exit_code, 2) << lim.output;
  EXPECT_NE(lim.output.find("<limit>: attribute velocity='nan'"), std::string::npos) << lim.output;
}

// Ipopt options that fail only at the solve are named before it.
TEST_F(Hardening, IpoptOptionsNamedBeforeTheSolve) {
  SolveBad("Ipopt option 'output_file' = '/proc/x/y': cannot be opened for writing",
           {"solver.options.output_file=/proc/x/y"});
  SolveBad("Ipopt option 'nlp_scaling_method' = 'user-scaling'",
           {"solver.options.nlp_scaling_method=user-scaling"});
  PlanBad("Ipopt option 'output_file' = '/proc/x/y'", {"solver.options.output_file=/proc/x/y"});
  SolveBad("'output_file' = '" + dir_.string() + "': is a directory",
           {"solver.options.output_file=" + dir_.string()});
  // A FIFO would block the probe until a reader appears.
  const std::string fifo = (dir_ / "fifo").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  SolveBad("'output_file' = '" + fifo + "': is a pipe or socket",
           {"solver.options.output_file=" + fifo});
  // A writable output_file is accepted, and the probe leaves no file behind.
  const RunResult r = RunSotp({"solve", WriteConfig(kBlockMove), "--out", Out(), "--set",
                               "solver.options.output_file=" + (dir_ / "ipopt.out").string()});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "ipopt.out"));  // written by Ipopt itself
}

// Alias expansion is bounded (aliases share nodes: each level doubles the keys).
TEST_F(Hardening, AliasExpansionIsBounded) {
  std::string yaml = "problem: block-move\nsolver:\n  options:\n    a0: &a0 {x: 1, y: 2}\n";
  for (int k = 1; k <= 20; ++k) {
    yaml += "    a" + std::to_string(k) + ": &a" + std::to_string(k) + " {p: *a" +
            std::to_string(k - 1) + ", q: *a" + std::to_string(k - 1) + "}\n";
  }
  ExpectBadInput("solve", WriteConfig(yaml), "keys after alias expansion");
}

// A key written flat ("solver.name" at the top level) would pass the key check and then be read
// by no getter (the run would silently use the default solver).
TEST_F(Hardening, DottedKeyNamesAreRefused) {
  ExpectBadInput("solve", WriteConfig("problem: block-move\n\"solver.name\": nlopt-slsqp\n"),
                 "key 'solver.name' contains a '.'; write it nested (solver: {name: ...})");
  ExpectBadInput("plan", WriteConfig(std::string(kCircle) + "tp: {\"limits.velocity\": 1}\n"),
                 "key 'tp.limits.velocity' contains a '.'");
}

// --set key=null is YAML's null (as in a file), not the string "null".
TEST_F(Hardening, NullOverrideIsNull) {
  const RunResult r = RunSotp({"solve",
                               WriteConfig("problem: block-move\nintervals: 10\n"
                                           "mesh_refinement: {tolerance: 1e-3}\n"),
                               "--out", Out(), "--set", "mesh_refinement=null"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("refinement"), std::string::npos) << r.output;
}

// The formulation compare_formulations solves is estimated too (the full form on a fine grid
// would need 547 GB while the convex plan is small).
TEST_F(Hardening, ComparisonFormulationIsBudgeted) {
  PlanBad("tp.intervals_per_phase = 100000: the full trajectory-planning NLP of "
          "compare_formulations",
          {"tp.intervals_per_phase=100000", "compare_formulations=true"});
}

// Every bench cell and the reference mesh are estimated before any solve.
TEST_F(Hardening, BenchCellsAreBudgeted) {
  const std::string head =
      "problems: [block-move]\ntranscriptions: [trapezoidal]\nsolvers: [ipopt]\n";
  ExpectBadInput("bench", WriteConfig(head + "intervals: [10, 1000000]\n"),
                 "intervals = 1e+06: the trapezoidal NLP of block-move would have about");
  ExpectBadInput("bench",
                 WriteConfig(head + "intervals: [10]\nreference: {source: fine-mesh, "
                                    "intervals: 100000000}\n"),
                 "reference.intervals = 1e+08: the reference NLP of block-move");
  ExpectBadInput("bench", WriteConfig(head + "intervals: [100000000]\n"),
                 "intervals[0]: expected an integer in [1, 1000000], got '100000000'");
}

// --max-time 0 is a value, not "no flag".
TEST_F(Hardening, MaxTimeZeroIsRefused) {
  ExpectBadInput("solve", WriteConfig(kBlockMove),
                 "--max-time: must be a positive number of seconds, got 0", {"--max-time", "0"});
  ExpectBadInput("plan", WriteConfig(kCircle),
                 "--max-time: must be a positive number of seconds, got 0", {"--max-time", "0"});
}

TEST_F(Hardening, RefinementSplitCapIsChecked) {
  for (const char* v : {"0", "-5", "1000001"}) {
    SolveBad("mesh_refinement.max_new_points_per_interval: must be in [1, 1000]",
             {"mesh_refinement.tolerance=1e-6",
              std::string("mesh_refinement.max_new_points_per_interval=") + v});
  }
}

}  // namespace
