// Problems from plugins in `sotp solve` (problem: {plugin, name}): the example plugin solved to
// its analytic optima, paths relative to the config, and every way a library can be refused
// (missing, not a problem plugin, another ABI version, a factory that throws, a wrong name).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;

using sotp::testing::RunResult;
using sotp::testing::RunSotp;

class PluginCli : public sotp::testing::CliTest {
 protected:
  RunResult Solve(const std::string& config) {
    return RunSotp({"solve", WriteConfig(config), "--out", Out()});
  }
  void ExpectBadInput(const RunResult& r, const std::vector<std::string>& expect) {
    EXPECT_EQ(r.exit_code, 2) << r.output;
    for (const auto& e : expect) {
      EXPECT_NE(r.output.find(e), std::string::npos) << "expected '" << e << "' in:\n" << r.output;
    }
    EXPECT_FALSE(fs::exists(Out())) << "bad input must not create the output directory";
  }
};

const std::string kExample = SOTP_EXAMPLE_PLUGIN;

TEST_F(PluginCli, ExamplePluginProblemsReachTheirOptima) {
  RunResult r = Solve("problem: {plugin: " + kExample +
                      ", name: min-time-double-integrator}\n"
                      "intervals: 40\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json j = Summary();
  EXPECT_EQ(j["problem"], "min-time-double-integrator");
  EXPECT_NEAR(j["objective"].get<double>(), 2.0, 2.0 * 1e-4);  // bang-bang: tf* = 2
  EXPECT_EQ(j["reference_objective"].get<double>(), 2.0);

  fs::remove_all(Out());
  r = Solve("problem: {plugin: " + kExample + ", name: scalar-effort}\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  j = Summary();
  EXPECT_NEAR(j["objective"].get<double>(), 1.0, 1e-8);  // u* = 1
  EXPECT_EQ(j["intervals"], 10);                         // the plugin's default mesh
}

TEST_F(PluginCli, RelativePathIsTakenFromTheConfigsFolder) {
  const std::string rel = fs::relative(kExample, dir_).string();
  const RunResult r = Solve("problem: {plugin: " + rel + ", name: scalar-effort}\n");
  EXPECT_EQ(r.exit_code, 0) << rel << "\n" << r.output;
}

TEST_F(PluginCli, SeveralProblemsNeedAName) {
  ExpectBadInput(Solve("problem: {plugin: " + kExample + "}\n"),
                 {"problem.name", "required", "scalar-effort", "min-time-double-integrator"});
  ExpectBadInput(Solve("problem: {plugin: " + kExample + ", name: nope}\n"),
                 {"problem.name", "'nope'", "scalar-effort"});
}

TEST_F(PluginCli, MissingFile) {
  ExpectBadInput(Solve("problem: {plugin: /no/such/libocp.so}\n"),
                 {"problem.plugin", "/no/such/libocp.so", "no such file"});
}

TEST_F(PluginCli, NotAProblemPlugin) {
  // The ROCR6 robot-model plugin is a plugin, but not a problem plugin.
  ExpectBadInput(Solve(std::string("problem: {plugin: ") + SOTP_MODEL_PLUGIN + "}\n"),
                 {"problem.plugin", "libsotp_rocr6.so", "not a problem plugin"});
  ExpectBadInput(Solve("problem: {plugin: " + WriteConfig("not a library", "fake.so") + "}\n"),
                 {"problem.plugin", "fake.so", "cannot load"});
}

TEST_F(PluginCli, AbiVersionMismatch) {
  ExpectBadInput(Solve(std::string("problem: {plugin: ") + SOTP_BAD_ABI_PLUGIN + "}\n"),
                 {"problem.plugin", "bad_abi", "ABI version 999", "expects 1"});
}

TEST_F(PluginCli, PluginThatThrowsAtLoad) {
  ExpectBadInput(Solve(std::string("problem: {plugin: ") + SOTP_THROWING_PLUGIN + "}\n"),
                 {"problem.plugin", "throwing", "failed at load",
                  "deliberate failure while building the problems"});
}

TEST_F(PluginCli, BenchTakesPluginProblems) {
  const RunResult r = RunSotp({"bench",
                               WriteConfig("problems: [{plugin: " + kExample +
                                           ", name: scalar-effort}, block-move]\n"
                                           "transcriptions: [hermite-simpson]\nintervals: [4]\n"),
                               "--out", Out(), "--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("plugin:" + fs::path(kExample).filename().string() + ":scalar-effort"),
            std::string::npos)
      << r.output;
}

}  // namespace
