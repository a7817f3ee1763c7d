#pragma once
/// @file solve_config.h
/// The `sotp solve` configuration (docs/framework.md, "sotp solve"): the problem, the
/// transcription and the solver options, every key checked (and the NLP's size estimated
/// against the resource budget, cli/budget.h) before any work.

#include <filesystem>

#include "cli/config.h"
#include "sotp/examples/problems.h"
#include "sotp/solvers/ocp_solve.h"

namespace sotp::cli {

/// Everything a `sotp solve` run needs, validated before anything is written.
struct SolveSetup {
  examples::BuiltinProblem builtin;
  OcpSolveOptions options;  ///< time_budget_s from the config's time_budget_s (or the default)
};

/// Parses and validates the config; `base_dir` locates relative plugin paths.
/// @throws sotp::InputError naming the key and the value.
SolveSetup LoadSolveSetup(const Config& cfg, const std::filesystem::path& base_dir);

}  // namespace sotp::cli
