// The `sotp` command-line tool: dispatches to the registered subcommands.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "cli/command.h"
#include "sotp/core/errors.h"

namespace sotp::cli {
std::vector<Command>& Commands() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace sotp::cli

int main(int argc, char** argv) {
  using sotp::cli::Commands;
  CLI::App app{"sotp: optimal control and path-following trajectory planning"};
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, const sotp::cli::Command*>> subs;
  for (const auto& command : Commands()) {
    CLI::App* sub = app.add_subcommand(command.name, command.description);
    command.setup(*sub);
    subs.emplace_back(sub, &command);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : sotp::cli::kExitBadInput;
  }
  for (const auto& [sub, command] : subs) {
    if (!sub->parsed()) continue;
    try {
      return command->run();
    } catch (const sotp::InputError& e) {
      std::cerr << "sotp " << command->name << ": error: " << e.what() << "\n";
      return sotp::cli::kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "sotp " << command->name << ": error: " << e.what() << "\n";
      return sotp::cli::kExitSolverFailed;
    }
  }
  return sotp::cli::kExitBadInput;
}
