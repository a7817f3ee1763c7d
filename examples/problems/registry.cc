#include <functional>
#include <utility>

#include "sotp/core/errors.h"
#include "sotp/examples/problems.h"

namespace sotp::examples {
namespace {

const std::vector<std::pair<std::string, std::function<BuiltinProblem()>>>& Registry() {
  static const std::vector<std::pair<std::string, std::function<BuiltinProblem()>>> r = {
      {"block-move", MakeBlockMove},
      {"lq-scalar", MakeLqScalar},
      {"bryson-denham", MakeBrysonDenham},
      {"brachistochrone", MakeBrachistochrone},
      {"double-integrator", MakeDoubleIntegrator},
      {"robot-arm", MakeRobotArm},
      {"cart-pole", MakeCartPole},
  };
  return r;
}

}  // namespace

std::vector<std::string> ProblemNames() {
  std::vector<std::string> names;
  for (const auto& [name, make] : Registry()) names.push_back(name);
  return names;
}

BuiltinProblem MakeProblem(const std::string& name) {
  for (const auto& [n, make] : Registry()) {
    if (n == name) return make();
  }
  std::string known;
  for (const auto& n : ProblemNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("problem: unknown value '" + name + "' (known: " + known + ")");
}

}  // namespace sotp::examples
