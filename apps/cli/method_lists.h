#pragma once
/// @file method_lists.h
/// What `sotp solve --list*` prints: every built-in problem, transcription and solver backend,
/// one line each ("name<TAB>description").

#include <iosfwd>
#include <string>
#include <vector>

namespace sotp::cli {

/// The transcriptions `transcription:` accepts, with one line each.
std::vector<std::pair<std::string, std::string>> TranscriptionList();

void PrintProblems(std::ostream& os);
void PrintTranscriptions(std::ostream& os);
/// Solvers not compiled into this build are listed too, marked "(not built)".
void PrintSolvers(std::ostream& os);

}  // namespace sotp::cli
