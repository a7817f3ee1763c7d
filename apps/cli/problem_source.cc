#include "cli/problem_source.h"

#include "cli/config.h"
#include "sotp/core/errors.h"
#include "sotp/examples/problem_plugin.h"

namespace sotp::cli {

std::string ProblemSpec::Label() const {
  if (plugin.empty()) return builtin;
  const std::string file = std::filesystem::path(plugin).filename().string();
  return "plugin:" + file + (name.empty() ? "" : ":" + name);
}

ProblemSpec ProblemSpecFromConfig(const Config& cfg, const std::string& key,
                                  const std::filesystem::path& base_dir) {
  ProblemSpec spec;
  if (!cfg.IsMap(key)) {
    spec.builtin = cfg.GetRequiredString(key);
    return spec;
  }
  for (const std::string& child : cfg.Children(key)) {
    if (child != "plugin" && child != "name") {
      throw InputError(key + "." + child +
                       ": unknown key (a problem map has 'plugin' and "
                       "'name')");
    }
  }
  spec.plugin = cfg.GetRequiredString(key + ".plugin");
  spec.name = cfg.GetString(key + ".name", "");
  const std::filesystem::path p(spec.plugin);
  if (!p.is_absolute() && !base_dir.empty()) spec.plugin = (base_dir / p).lexically_normal();
  return spec;
}

examples::BuiltinProblem MakeProblem(const ProblemSpec& spec, const std::string& key) {
  // The library's messages start with "problem: ", "problem.plugin '...'" or "problem.name";
  // put the caller's key in front of what follows.
  auto rekey = [&](const std::string& msg) {
    for (const char* prefix : {"problem.plugin", "problem.name", "problem"}) {
      const std::string p = prefix;
      if (msg.rfind(p, 0) == 0) return key + p.substr(7) + msg.substr(p.size());
    }
    return key + ": " + msg;
  };
  try {
    if (spec.plugin.empty()) return examples::MakeProblem(spec.builtin);
    return examples::LoadProblemPlugin(spec.plugin, spec.name);
  } catch (const InputError& e) {
    throw InputError(rekey(e.what()));
  }
}

}  // namespace sotp::cli
