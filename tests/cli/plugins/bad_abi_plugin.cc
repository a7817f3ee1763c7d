// A problem plugin built for another ABI version: the loader must refuse it by the version.
#include "sotp/examples/problem_plugin.h"

extern "C" __attribute__((visibility("default"))) const SotpProblemPluginV1* sotp_problem_plugin() {
  static const SotpProblemPluginV1 table = {SOTP_PROBLEM_PLUGIN_ABI_VERSION + 998,
                                            sizeof(sotp::examples::BuiltinProblem), nullptr,
                                            nullptr, nullptr};
  return &table;
}
