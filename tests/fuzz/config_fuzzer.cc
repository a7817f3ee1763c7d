// libFuzzer target (`make fuzz FUZZ_SECONDS=...`, docs/framework.md "Fuzzing"): arbitrary bytes
// as a YAML config through the validation of `sotp plan` and `sotp solve` (LoadPlanSetup,
// LoadSolveSetup), up to the point where the solve would start. sotp::InputError is the
// documented answer to bad input (exit 2); any other exception, a crash or a sanitizer report
// is a finding: this target aborts on it so libFuzzer keeps the input.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "cli/config.h"
#include "cli/plan_config.h"
#include "cli/solve_setup.h"
#include "sotp/core/errors.h"

namespace {

// Relative file names in the config (csv paths, model files) resolve against examples/, so the
// seeds from there load their data files.
const std::string kConfigFile = std::string(SOTP_SOURCE_DIR) + "/examples/fuzz.yaml";

template <typename F>
void Expect(const char* stage, const std::string& text, F&& f) {
  try {
    f();
  } catch (const sotp::InputError&) {
    // bad input, reported with a message: the expected outcome
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: non-InputError exception: %s\ninput:\n%s\n", stage, e.what(),
                 text.c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return 0;  // configs are short; longer inputs only slow the search
  const std::string text(reinterpret_cast<const char*>(data), size);
  Expect("config", text, [&] {
    const sotp::cli::Config cfg = sotp::cli::Config::Parse(text, {});
    Expect("plan", text, [&] { sotp::cli::LoadPlanSetup(cfg, kConfigFile); });
    Expect("solve", text, [&] { sotp::cli::LoadSolveSetup(cfg, SOTP_SOURCE_DIR "/examples"); });
  });
  return 0;
}
