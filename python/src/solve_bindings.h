#pragma once
/// @file solve_bindings.h
/// The `sotp solve` run from Python, for a built-in or plugin problem named in the config and for
/// a problem written in Python (problem_bindings.cc builds its sotp::Problem).

#include <memory>
#include <string>
#include <vector>

#include "cli/solve_setup.h"
#include "common.h"

namespace sotp::python {

/// The setup and its report, kept together (the report's NLP refers to the problem's functions).
struct SolveOutcome {
  cli::SolveSetup setup;
  OcpSolveReport report;
};

/// Reads the config (a YAML file when `is_path`, else YAML text) with the `--set` overrides and
/// solves; with `given`, that problem instead of the config's `problem`. Progress lines go to
/// `log`. Ctrl-C, or an exception from a Python callback, is re-raised after the solve stops.
std::shared_ptr<SolveOutcome> Solve(const std::string& source, bool is_path,
                                    const std::vector<std::string>& sets, py::object log,
                                    examples::BuiltinProblem* given, Interrupt* interrupt);

}  // namespace sotp::python
