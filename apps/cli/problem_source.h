#pragma once
/// @file problem_source.h
/// Where a command's OCP comes from: a built-in problem by name (`problem: block-move`) or a
/// problem plugin (`problem: {plugin: path/to/libmyocp.so, name: my-problem}`, see
/// sotp/examples/problem_plugin.h). Shared by `sotp solve` and `sotp bench`.

#include <filesystem>
#include <string>

#include "sotp/examples/problems.h"

namespace sotp::cli {

class Config;

struct ProblemSpec {
  std::string builtin;  ///< a built-in name, or empty for a plugin
  std::string plugin;   ///< path of the plugin library (resolved against the config's folder)
  std::string name;     ///< problem in the plugin; empty = its only one
  /// "block-move" or "plugin:libmyocp.so:my-problem", for messages and tables.
  std::string Label() const;
};

/// Reads `key` of `cfg`: a string (built-in name) or a map with `plugin` (required) and `name`.
/// A relative plugin path is taken relative to `base_dir` (the config file's folder).
/// @throws sotp::InputError naming the key and the value.
ProblemSpec ProblemSpecFromConfig(const Config& cfg, const std::string& key,
                                  const std::filesystem::path& base_dir);

/// Makes the problem. Errors name `key` (e.g. "problem" or "problems[2]") and the value.
/// @throws sotp::InputError for an unknown built-in name or a plugin that cannot be used.
examples::BuiltinProblem MakeProblem(const ProblemSpec& spec, const std::string& key);

}  // namespace sotp::cli
