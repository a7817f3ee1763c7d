// Model registry: built-in models, user factories, model files and plugins by path.
#include "sotp/models/registry.h"

#include <algorithm>
#include <map>
#include <mutex>

#include "sotp/core/errors.h"
#include "sotp/models/builtin_models.h"
#include "sotp/models/dh.h"
#include "sotp/models/urdf.h"

namespace sotp::models {
namespace {

struct Entry {
  std::string description;
  std::function<RobotModel()> factory;
};

// Built-ins are listed here rather than through static registrars, which a static library's
// linker would drop.
std::map<std::string, Entry>& Registry() {
  static std::map<std::string, Entry> registry = {
      {"rocr6",
       {"Nominal ROCR6 (paper's arm; solved UR-class geometry, UR5-scaled dynamics)", MakeRocr6}},
      {"ur5", {"Universal Robots UR5 (CB3), published DH and dynamics", MakeUr5}},
      {"puma560", {"Unimation Puma 560, Armstrong-Khatib-Burdick / Corke parameters", MakePuma560}},
  };
  return registry;
}

std::mutex& RegistryMutex() {
  static std::mutex m;
  return m;
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::shared_ptr<const RobotModel> MakeModel(const std::string& name_or_path) {
  if (name_or_path.empty()) throw InputError("model: empty name");
  if (EndsWith(name_or_path, ".urdf"))
    return std::make_shared<const RobotModel>(LoadUrdfFile(name_or_path));
  if (EndsWith(name_or_path, ".yaml") || EndsWith(name_or_path, ".yml"))
    return std::make_shared<const RobotModel>(LoadDhYamlFile(name_or_path));
  if (EndsWith(name_or_path, ".so") || name_or_path.find(".so.") != std::string::npos)
    return LoadModelPlugin(name_or_path);
  std::function<RobotModel()> factory;
  {
    std::lock_guard<std::mutex> lock(RegistryMutex());
    auto it = Registry().find(name_or_path);
    if (it != Registry().end()) factory = it->second.factory;
  }
  if (!factory) {
    std::string names;
    for (const std::string& n : RegisteredModels()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("model: unknown model '" + name_or_path + "' (registered: " + names +
                     "; or give a .urdf, .yaml or plugin .so path)");
  }
  return std::make_shared<const RobotModel>(factory());
}

std::vector<std::string> RegisteredModels() {
  std::lock_guard<std::mutex> lock(RegistryMutex());
  std::vector<std::string> names;
  for (const auto& kv : Registry()) names.push_back(kv.first);
  return names;
}

std::string ModelDescription(const std::string& name) {
  std::lock_guard<std::mutex> lock(RegistryMutex());
  auto it = Registry().find(name);
  return it == Registry().end() ? std::string() : it->second.description;
}

void RegisterModel(const std::string& name, const std::string& description,
                   std::function<RobotModel()> factory) {
  if (name.empty()) throw InputError("RegisterModel: empty name");
  if (!factory) throw InputError("RegisterModel('" + name + "'): empty factory");
  std::lock_guard<std::mutex> lock(RegistryMutex());
  if (!Registry().emplace(name, Entry{description, std::move(factory)}).second)
    throw InputError("RegisterModel: a model named '" + name + "' is already registered");
}

}  // namespace sotp::models
