// Loading model plugins (plugin.h) with dlopen.
#include <dlfcn.h>

#include <map>
#include <mutex>

#include "sotp/core/errors.h"
#include "sotp/core/files.h"
#include "sotp/models/plugin.h"
#include "sotp/models/registry.h"

namespace sotp::models {

std::shared_ptr<const RobotModel> LoadModelPlugin(const std::string& path) {
  static std::mutex mutex;
  // Libraries stay loaded for the life of the process: unloading code that may still be
  // referenced (e.g. by a static object the plugin created) is not worth the risk.
  static std::map<std::string, void*> handles;
  std::lock_guard<std::mutex> lock(mutex);
  void*& handle = handles[path];
  if (handle == nullptr) {
    if (const std::string why = IrregularFileReason(path); !why.empty()) {
      handles.erase(path);
      throw InputError("model plugin '" + path + "': " + why + ", expected a shared library");
    }
    // A bare file name would make dlopen search the library path; make it relative instead.
    const std::string file = path.find('/') == std::string::npos ? "./" + path : path;
    handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* err = dlerror();
      handles.erase(path);
      throw InputError("model plugin '" + path +
                       "': cannot load: " + (err ? err : "unknown error"));
    }
  }
  using EntryPoint = const SotpModelPluginV1* (*)();
  dlerror();
  auto entry = reinterpret_cast<EntryPoint>(dlsym(handle, "sotp_model_plugin"));
  if (entry == nullptr)
    throw InputError("model plugin '" + path + "': no 'sotp_model_plugin' entry point");
  const SotpModelPluginV1* table = entry();
  if (table == nullptr) throw InputError("model plugin '" + path + "': entry point returned null");
  if (table->abi_version != SOTP_MODEL_PLUGIN_ABI_VERSION) {
    throw InputError("model plugin '" + path + "': ABI version " +
                     std::to_string(table->abi_version) + ", this sotp expects " +
                     std::to_string(SOTP_MODEL_PLUGIN_ABI_VERSION));
  }
  if (table->model_size != sizeof(RobotModel)) {
    throw InputError("model plugin '" + path + "': built against a different RobotModel layout (" +
                     std::to_string(table->model_size) + " vs " +
                     std::to_string(sizeof(RobotModel)) +
                     " bytes); rebuild it with these sotp headers");
  }
  RobotModel* raw = table->create();
  if (raw == nullptr) {
    throw InputError("model plugin '" + path + "': factory failed: " +
                     (table->last_error ? table->last_error() : "no message"));
  }
  auto model = std::make_shared<const RobotModel>(*raw);
  table->destroy(raw);
  return model;
}

}  // namespace sotp::models
