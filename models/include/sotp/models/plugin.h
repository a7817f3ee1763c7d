#pragma once
/// @file plugin.h
/// The entry point of a robot-model plugin: a shared library that exports
///
///   extern "C" const SotpModelPluginV1* sotp_model_plugin();
///
/// The returned table carries the ABI version, the size of RobotModel the plugin was built with
/// and create/destroy functions. A RobotModel crosses the library boundary, so a plugin must be
/// built with the same compiler, standard library and sotp headers as the host; the loader checks
/// the version and the size and refuses anything else. The loader copies the model and hands the
/// plugin's instance back to `destroy`, so no memory is freed across the boundary.
///
/// Write a plugin with the macro:
/// @code
///   sotp::models::RobotModel MakeMyArm();  // may throw
///   SOTP_MODEL_PLUGIN("my_arm", "My arm, nominal parameters", MakeMyArm)
/// @endcode

#include <exception>
#include <new>
#include <string>

#include "sotp/models/robot_model.h"

/// Bumped whenever RobotModel's layout or this table changes.
#define SOTP_MODEL_PLUGIN_ABI_VERSION 1

extern "C" {

struct SotpModelPluginV1 {
  int abi_version;           ///< SOTP_MODEL_PLUGIN_ABI_VERSION the plugin was built with
  unsigned long model_size;  ///< sizeof(sotp::models::RobotModel) in the plugin
  const char* name;          ///< registry-style name, e.g. "rocr6"
  const char* description;
  /// A new model, or nullptr on failure (then `last_error` says why).
  sotp::models::RobotModel* (*create)();
  void (*destroy)(sotp::models::RobotModel*);
  const char* (*last_error)();
};

}  // extern "C"

#define SOTP_MODEL_PLUGIN(NAME, DESCRIPTION, FACTORY)                                              \
  namespace {                                                                                      \
  std::string sotp_plugin_error;                                                                   \
  sotp::models::RobotModel* SotpPluginCreate() {                                                   \
    try {                                                                                          \
      return new sotp::models::RobotModel(FACTORY());                                              \
    } catch (const std::exception& e) {                                                            \
      sotp_plugin_error = e.what();                                                                \
    } catch (...) {                                                                                \
      sotp_plugin_error = "unknown exception";                                                     \
    }                                                                                              \
    return nullptr;                                                                                \
  }                                                                                                \
  void SotpPluginDestroy(sotp::models::RobotModel* m) { delete m; }                                \
  const char* SotpPluginError() { return sotp_plugin_error.c_str(); }                              \
  const SotpModelPluginV1 sotp_plugin_table = {SOTP_MODEL_PLUGIN_ABI_VERSION,                      \
                                               sizeof(sotp::models::RobotModel),                   \
                                               NAME,                                               \
                                               DESCRIPTION,                                        \
                                               &SotpPluginCreate,                                  \
                                               &SotpPluginDestroy,                                 \
                                               &SotpPluginError};                                  \
  }                                                                                                \
  extern "C" __attribute__((visibility("default"))) const SotpModelPluginV1* sotp_model_plugin() { \
    return &sotp_plugin_table;                                                                     \
  }
