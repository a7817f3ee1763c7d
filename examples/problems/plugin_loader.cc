// Loading problem plugins (problem_plugin.h) with dlopen, as models/src/plugin_loader.cc loads
// robot-model plugins.
#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <mutex>

#include "sotp/core/errors.h"
#include "sotp/core/files.h"
#include "sotp/examples/problem_plugin.h"

namespace sotp::examples {
namespace {

// The plugin's problems, copied out of it (the library itself stays loaded).
std::vector<BuiltinProblem> LoadAll(const std::string& path) {
  static std::mutex mutex;
  // Libraries stay loaded for the life of the process: the problems' functions are code in them.
  static std::map<std::string, void*> handles;
  std::lock_guard<std::mutex> lock(mutex);
  const std::string where = "problem.plugin '" + path + "': ";
  void*& handle = handles[path];
  if (handle == nullptr) {
    std::error_code ec;
    if (const std::string why = IrregularFileReason(path); !why.empty()) {
      handles.erase(path);
      throw InputError(where + why + ", expected a shared library");
    }
    if (!std::filesystem::is_regular_file(path, ec)) {
      handles.erase(path);
      throw InputError(where + "no such file");
    }
    // A bare file name would make dlopen search the library path; make it relative instead.
    const std::string file = path.find('/') == std::string::npos ? "./" + path : path;
    handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* err = dlerror();
      handles.erase(path);
      throw InputError(where + "cannot load: " + (err ? err : "unknown error"));
    }
  }
  using EntryPoint = const SotpProblemPluginV1* (*)();
  dlerror();
  auto entry = reinterpret_cast<EntryPoint>(dlsym(handle, "sotp_problem_plugin"));
  if (entry == nullptr) {
    throw InputError(where + "not a problem plugin (no 'sotp_problem_plugin' entry point; see "
                             "sotp/examples/problem_plugin.h)");
  }
  const SotpProblemPluginV1* table = entry();
  if (table == nullptr) throw InputError(where + "the entry point returned null");
  if (table->abi_version != SOTP_PROBLEM_PLUGIN_ABI_VERSION) {
    throw InputError(where + "ABI version " + std::to_string(table->abi_version) +
                     ", this sotp expects " + std::to_string(SOTP_PROBLEM_PLUGIN_ABI_VERSION) +
                     "; rebuild the plugin with these sotp headers");
  }
  if (table->problem_size != sizeof(BuiltinProblem)) {
    throw InputError(where + "built against a different BuiltinProblem layout (" +
                     std::to_string(table->problem_size) + " vs " +
                     std::to_string(sizeof(BuiltinProblem)) +
                     " bytes); rebuild it with these sotp headers");
  }
  std::vector<BuiltinProblem>* raw = table->create();
  if (raw == nullptr) {
    throw InputError(where + "the plugin failed at load: " +
                     (table->last_error ? table->last_error() : "no message"));
  }
  std::vector<BuiltinProblem> problems = *raw;
  table->destroy(raw);
  if (problems.empty()) throw InputError(where + "the plugin registers no problem");
  for (const BuiltinProblem& b : problems) {
    if (b.name.empty()) throw InputError(where + "a problem of the plugin has no name");
  }
  return problems;
}

}  // namespace

std::vector<std::string> ProblemPluginNames(const std::string& path) {
  std::vector<std::string> names;
  for (const BuiltinProblem& b : LoadAll(path)) names.push_back(b.name);
  return names;
}

BuiltinProblem LoadProblemPlugin(const std::string& path, const std::string& name) {
  std::vector<BuiltinProblem> problems = LoadAll(path);
  std::string known;
  for (const BuiltinProblem& b : problems) known += (known.empty() ? "" : ", ") + b.name;
  if (name.empty()) {
    if (problems.size() == 1) return problems.front();
    throw InputError("problem.name: required, since the plugin '" + path + "' registers " +
                     std::to_string(problems.size()) + " problems (" + known + ")");
  }
  for (BuiltinProblem& b : problems) {
    if (b.name == name) return b;
  }
  throw InputError("problem.name: unknown value '" + name + "' in the plugin '" + path +
                   "' (known: " + known + ")");
}

}  // namespace sotp::examples
