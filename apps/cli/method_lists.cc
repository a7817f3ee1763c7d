#include "cli/method_lists.h"

#include <ostream>

#include "sotp/examples/problems.h"
#include "sotp/solvers/registry.h"
#include "sotp/transcription/transcription.h"

namespace sotp::cli {

std::vector<std::pair<std::string, std::string>> TranscriptionList() {
  // A new transcription adds its kind and line here; the name comes from the transcription layer.
  const std::vector<std::pair<TranscriptionKind, std::string>> kinds = {
      {TranscriptionKind::kTrapezoidal,
       "trapezoidal collocation: quadratic state, linear control interpolant"},
      {TranscriptionKind::kHermiteSimpson,
       "separated Hermite-Simpson collocation (midpoints kept): cubic state, quadratic control"},
      {TranscriptionKind::kHermiteSimpsonCompressed,
       "compressed Hermite-Simpson (midpoint state eliminated, midpoint control kept): cubic "
       "state, quadratic control"},
      {TranscriptionKind::kRadau,
       "Legendre-Gauss-Radau collocation, K points per interval ({name: radau, degree: K}, "
       "default K = " +
           std::to_string(kDefaultRadauDegree) + "): degree-K state and control polynomials"},
  };
  std::vector<std::pair<std::string, std::string>> list;
  list.reserve(kinds.size());
  for (const auto& [kind, description] : kinds) {
    list.emplace_back(ToString(kind),
                      description + ", order " +
                          (kind == TranscriptionKind::kRadau ? "2K-1 at the nodes"
                                                             : std::to_string(MethodOrder(kind))));
  }
  return list;
}

void PrintProblems(std::ostream& os) {
  for (const std::string& name : examples::ProblemNames()) {
    os << name << "\t" << examples::MakeProblem(name).description << "\n";
  }
}

void PrintTranscriptions(std::ostream& os) {
  for (const auto& [name, description] : TranscriptionList()) {
    os << name << "\t" << description << "\n";
  }
}

void PrintSolvers(std::ostream& os) {
  for (const std::string& name : SolverNames()) {
    os << name << "\t" << SolverDescription(name)
       << (MakeSolver(name)->available() ? "" : " (not built)") << "\n";
  }
}

}  // namespace sotp::cli
