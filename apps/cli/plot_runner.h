#pragma once
/// @file plot_runner.h
/// Runs a plot script of recipes/plots with /usr/bin/python3 (matplotlib). Plots are a
/// convenience: a missing python, matplotlib or script is a warning on stderr, never a failure.

#include <string>
#include <vector>

namespace sotp::cli {

/// Locates recipes/plots/`script` ($SOTP_PLOT_SCRIPT overrides it for plot_plan.py), then runs
/// it with `args`. Warnings start with "sotp `command`: warning: ". Returns true if it ran and
/// exited 0.
bool RunPlotScript(const std::string& command, const std::string& script,
                   const std::vector<std::string>& args);

}  // namespace sotp::cli
