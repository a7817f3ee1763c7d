// A problem plugin whose factory throws at load: the loader must report the message.
#include <stdexcept>
#include <vector>

#include "sotp/examples/problem_plugin.h"

namespace {
std::vector<sotp::examples::BuiltinProblem> Throwing() {
  throw std::runtime_error("deliberate failure while building the problems");
}
}  // namespace

SOTP_PROBLEM_PLUGIN(Throwing)
