#pragma once
/// @file command.h
/// The `sotp` executable is a set of subcommands (`solve`, `plan`, `model`). Each lives in its own
/// file and registers itself here, so the CLI grows without one file that knows everything.

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace sotp::cli {

/// Exit codes shared by all subcommands.
enum ExitCode : int {
  kExitOk = 0,            ///< solved / done
  kExitSolverFailed = 1,  ///< the solver ran and failed; outputs describe why
  kExitBadInput = 2,      ///< malformed input; nothing written
};

/// One subcommand: `setup` declares its options on the CLI11 sub-app; `run` executes it after
/// parsing and returns an exit code. `run` may throw sotp::InputError (mapped to exit 2).
struct Command {
  std::string name;
  std::string description;
  std::function<void(CLI::App& sub)> setup;
  std::function<int()> run;
};

/// Registry filled by static registrars in each command's file.
std::vector<Command>& Commands();

struct CommandRegistrar {
  explicit CommandRegistrar(Command command) { Commands().push_back(std::move(command)); }
};

}  // namespace sotp::cli
