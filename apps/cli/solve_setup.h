#pragma once
/// @file solve_setup.h
/// The `sotp solve` configuration and run without the console: the keys, their validation into
/// OcpSolveOptions, the solve (with the error messages naming the keys), summary.json and
/// solution.csv. Shared by the CLI and the Python bindings (python/).

#include <filesystem>
#include <string>
#include <vector>

#include "sotp/examples/problems.h"
#include "sotp/solvers/ocp_solve.h"

namespace sotp::cli {

class Config;

/// Everything a `sotp solve` run needs, validated before anything is written.
struct SolveSetup {
  examples::BuiltinProblem builtin;
  OcpSolveOptions options;  ///< time_budget_s from the config's time_budget_s (or the default)
};

/// Every key `sotp solve` accepts (dotted; ".*" subtrees are checked by their own parsers).
const std::vector<std::string>& SolveKnownKeys();

/// Parses and validates `cfg`; a relative plugin path is taken relative to `base_dir`. With
/// `given` (a problem built in code, moved from), `cfg` must not name a `problem`.
/// @throws sotp::InputError naming the key and the value.
SolveSetup LoadSolveSetup(const Config& cfg, const std::filesystem::path& base_dir,
                          examples::BuiltinProblem* given = nullptr);

/// SolveOcp on the setup. A backend's refusal of the problem names the `solver.name` key.
OcpSolveReport RunSolve(const SolveSetup& s);

/// The content of summary.json (docs/framework.md, "sotp solve").
std::string SolveSummaryJson(const SolveSetup& s, const OcpSolveReport& rep);

/// solution.csv: t, states, controls at every collocation point of every phase.
std::string SolutionCsv(const examples::BuiltinProblem& b, const Solution& sol);

}  // namespace sotp::cli
