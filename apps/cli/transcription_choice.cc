#include "cli/transcription_choice.h"

#include "cli/config.h"
#include "sotp/core/errors.h"

namespace sotp::cli {

std::string TranscriptionChoice::Label() const {
  if (kind != TranscriptionKind::kRadau) return ToString(kind);
  return ToString(kind) + "(K=" + std::to_string(degree > 0 ? degree : kDefaultRadauDegree) + ")";
}

TranscriptionChoice ParseTranscriptionChoice(const Config& cfg, const std::string& key,
                                             const std::string& fallback) {
  const bool map = cfg.IsMap(key);
  const std::string name_key = map ? key + ".name" : key;
  for (const std::string& child : map ? cfg.Children(key) : std::vector<std::string>{}) {
    if (child != "name" && child != "degree") {
      throw InputError(key + ": unknown key '" + child + "' (expected name, degree)");
    }
  }
  const std::string name = map ? cfg.GetRequiredString(name_key) : cfg.GetString(key, fallback);
  TranscriptionChoice c;
  try {
    c.kind = ParseTranscriptionKind(name);
  } catch (const InputError& e) {
    std::string msg = e.what();
    if (msg.rfind("transcription: ", 0) == 0) msg = msg.substr(15);
    throw InputError(name_key + ": " + msg);
  }
  if (!map || !cfg.Has(key + ".degree")) return c;
  const std::string degree_key = key + ".degree";
  if (c.kind != TranscriptionKind::kRadau) {
    throw InputError(degree_key + ": '" + cfg.Dump(degree_key) + "' given, but only radau has a " +
                     "degree (" + name_key + " is '" + name + "')");
  }
  c.degree = cfg.GetInt(degree_key, 0);  // names the key for a non-integer
  if (c.degree <= 0 || c.degree > 30) {
    throw InputError(degree_key + ": must be an integer in [1, 30], got " +
                     std::to_string(c.degree));
  }
  return c;
}

}  // namespace sotp::cli
