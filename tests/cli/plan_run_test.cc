// RunPlan in process: once the caller's stop hook fires (the Python bindings' Ctrl-C), the
// stages after the current one are skipped, not run with solves that stop at once.
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <string>

#include "cli/config.h"
#include "cli/plan_config.h"
#include "cli/plan_run.h"

namespace {

TEST(PlanRun, StopHookSkipsTheLaterStages) {
  const sotp::cli::Config cfg = sotp::cli::Config::Parse(
      "model: rocr6\n"
      "path: {type: circle, center: [250, 350, 300], radius: 100, start: [350, 350, 300]}\n"
      "pp: {intervals: 19}\n"
      "execution: {simulate: false}\n"
      "baseline: true\n"
      "compare_formulations: true\n",
      {});
  sotp::cli::PlanSetup setup = sotp::cli::LoadPlanSetup(cfg, "<test>");
  // PP runs as usual (its own hook is unset); the stop is seen right after it.
  int polls = 0;
  setup.tp.solver_options.stop_requested = [&polls] { return ++polls > 0; };
  std::ostringstream log;
  const sotp::cli::PlanRun run =
      sotp::cli::RunPlan(setup, log, std::chrono::steady_clock::now(), 600);
  EXPECT_TRUE(run.pp.solved) << log.str();
  EXPECT_FALSE(run.tp.has_value()) << log.str();
  EXPECT_FALSE(run.tp_other.has_value()) << log.str();
  EXPECT_FALSE(run.baseline.has_value()) << log.str();
  EXPECT_FALSE(run.execution.has_value()) << log.str();
  EXPECT_NE(log.str().find("TP skipped: stopped by the caller"), std::string::npos) << log.str();
  EXPECT_EQ(run.tp_skipped, "stopped by the caller");  // not "trajectory planning did not run"
  EXPECT_GE(polls, 1);
}

}  // namespace
