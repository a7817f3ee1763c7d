#pragma once
/// @file transcription_choice.h
/// A transcription as a config names it: `transcription: radau` or, with Radau's degree,
/// `transcription: {name: radau, degree: 4}` (docs/framework.md, "sotp solve").

#include <string>

#include "sotp/transcription/solution.h"

namespace sotp::cli {

class Config;

struct TranscriptionChoice {
  TranscriptionKind kind = TranscriptionKind::kHermiteSimpson;
  int degree = 0;  ///< Radau's K; 0 = kDefaultRadauDegree
  /// The name, with Radau's degree: "radau(K=3)".
  std::string Label() const;
};

/// Reads `key` of `cfg` (absent: `fallback`). A degree is accepted for radau only and must be a
/// positive integer (at most 30).
/// @throws sotp::InputError naming the key and the offending value.
TranscriptionChoice ParseTranscriptionChoice(const Config& cfg, const std::string& key,
                                             const std::string& fallback);

}  // namespace sotp::cli
