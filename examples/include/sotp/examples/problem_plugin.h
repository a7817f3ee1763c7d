#pragma once
/// @file problem_plugin.h
/// Problems of your own for `sotp solve` and `sotp bench`: a shared library that exports
///
///   extern "C" const SotpProblemPluginV1* sotp_problem_plugin();
///
/// loaded with dlopen as the robot-model plugins are (sotp/models/plugin.h), from a config's
/// `problem: {plugin: path/to/libmyocp.so, name: my-problem}`. The returned table carries the
/// ABI version, the size of BuiltinProblem the plugin was built with and create/destroy
/// functions. A sotp::Problem crosses the library boundary (its functions keep pointing into the
/// plugin, which stays loaded for the life of the process), so a plugin must be built with the
/// same compiler, standard library and sotp headers as the host; the loader checks the version
/// and the size and refuses anything else. The loader copies the problems and hands the
/// plugin's vector back to `destroy`, so no memory is freed across the boundary.
///
/// Write a plugin with the macro, around a function that returns one or more problems (each
/// with its own name; `reference` set where the optimum is known):
/// @code
///   std::vector<sotp::examples::BuiltinProblem> MyProblems();  // may throw
///   SOTP_PROBLEM_PLUGIN(MyProblems)
/// @endcode
/// and build it as a MODULE library linked to sotp::core (examples/plugin_problem/).

#include <exception>
#include <new>
#include <string>
#include <vector>

#include "sotp/examples/problems.h"

/// Bumped whenever BuiltinProblem's (or Problem's) layout or this table changes.
#define SOTP_PROBLEM_PLUGIN_ABI_VERSION 1

extern "C" {

struct SotpProblemPluginV1 {
  int abi_version;             ///< SOTP_PROBLEM_PLUGIN_ABI_VERSION the plugin was built with
  unsigned long problem_size;  ///< sizeof(sotp::examples::BuiltinProblem) in the plugin
  /// The plugin's problems, or nullptr on failure (then `last_error` says why).
  std::vector<sotp::examples::BuiltinProblem>* (*create)();
  void (*destroy)(std::vector<sotp::examples::BuiltinProblem>*);
  const char* (*last_error)();
};

}  // extern "C"

#define SOTP_PROBLEM_PLUGIN(FACTORY)                                                          \
  namespace {                                                                                 \
  std::string sotp_problem_plugin_error;                                                      \
  std::vector<sotp::examples::BuiltinProblem>* SotpProblemPluginCreate() {                    \
    try {                                                                                     \
      return new std::vector<sotp::examples::BuiltinProblem>(FACTORY());                      \
    } catch (const std::exception& e) {                                                       \
      sotp_problem_plugin_error = e.what();                                                   \
    } catch (...) {                                                                           \
      sotp_problem_plugin_error = "unknown exception";                                        \
    }                                                                                         \
    return nullptr;                                                                           \
  }                                                                                           \
  void SotpProblemPluginDestroy(std::vector<sotp::examples::BuiltinProblem>* p) { delete p; } \
  const char* SotpProblemPluginError() { return sotp_problem_plugin_error.c_str(); }          \
  const SotpProblemPluginV1 sotp_problem_plugin_table = {                                     \
      SOTP_PROBLEM_PLUGIN_ABI_VERSION, sizeof(sotp::examples::BuiltinProblem),                \
      &SotpProblemPluginCreate, &SotpProblemPluginDestroy, &SotpProblemPluginError};          \
  }                                                                                           \
  extern "C" __attribute__((visibility("default"))) const SotpProblemPluginV1*                \
  sotp_problem_plugin() {                                                                     \
    return &sotp_problem_plugin_table;                                                        \
  }

namespace sotp::examples {

/// Loads the problem plugin at `path` and returns its problem called `name`, or its only
/// problem when `name` is empty. The library stays loaded for the life of the process.
/// @throws sotp::InputError (message starting "problem.plugin '<path>': " or "problem.name
///         '<name>': ") for a missing or unloadable file, a library without the entry point (not
///         a problem plugin), an ABI version or layout mismatch, a plugin whose factory threw
///         (its message), no problems, an unknown name (the known ones listed), or several
///         problems and no name.
BuiltinProblem LoadProblemPlugin(const std::string& path, const std::string& name);

/// The names of the problems in the plugin at `path` (same errors as LoadProblemPlugin).
std::vector<std::string> ProblemPluginNames(const std::string& path);

}  // namespace sotp::examples
