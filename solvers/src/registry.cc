// The solver registry: names to backends, with stand-ins for backends not compiled in.

#include "sotp/solvers/registry.h"

#include <string>
#include <vector>

#include "internal/backends.h"
#include "sotp/core/errors.h"

namespace sotp {
namespace internal {
namespace {

class UnavailableSolver final : public NlpSolver {
 public:
  UnavailableSolver(std::string name, std::string reason)
      : name_(std::move(name)), reason_(std::move(reason)) {}
  std::string name() const override { return name_; }
  bool available() const override { return false; }

 protected:
  // Without the backend its option names are unknown; the common fields were checked already.
  void DoValidateOptions(const SolverOptions&) const override {}
  SolveResult DoSolve(Nlp&, const SolverOptions&) const override {
    SolveResult result;
    result.status = SolveStatus::kNotAvailable;
    result.message = reason_;
    return result;
  }

 private:
  std::string name_;
  std::string reason_;
};

}  // namespace

std::unique_ptr<NlpSolver> MakeUnavailableSolver(const std::string& name,
                                                 const std::string& reason) {
  return std::make_unique<UnavailableSolver>(name, reason);
}

}  // namespace internal

namespace {

struct Entry {
  const char* name;
  const char* description;
  bool ipopt;  // which library the backend needs
};

// Every backend the project knows, in the order of SolverNames().
const std::vector<Entry>& Entries() {
  static const std::vector<Entry> kEntries = {
      {"ipopt", "Ipopt interior point, sparse, exact Hessian (falls back to L-BFGS without one)",
       true},
      {"ipopt-lbfgs", "Ipopt interior point, sparse, limited-memory (L-BFGS) Hessian always", true},
      {"nlopt-slsqp", "NLopt SLSQP, dense sequential quadratic programming, BFGS Hessian", false},
      {"nlopt-auglag",
       "NLopt augmented Lagrangian; inner optimizer `inner`: slsqp (default), lbfgs or mma", false},
      {"nlopt-mma", "NLopt MMA (method of moving asymptotes); inequality constraints only", false},
      {"nlopt-ccsaq",
       "NLopt CCSAQ (conservative quadratic approximations); inequality "
       "constraints only",
       false},
  };
  return kEntries;
}

}  // namespace

std::vector<std::string> SolverNames() {
  std::vector<std::string> names;
  for (const Entry& e : Entries()) names.push_back(e.name);
  return names;
}

std::string SolverDescription(const std::string& name) {
  for (const Entry& e : Entries()) {
    if (name == e.name) return e.description;
  }
  MakeSolver(name);  // throws the message that lists the known names
  return "";
}

std::vector<std::string> AvailableSolverNames() {
  std::vector<std::string> names;
  for (const std::string& name : SolverNames()) {
    if (MakeSolver(name)->available()) names.push_back(name);
  }
  return names;
}

std::unique_ptr<NlpSolver> MakeSolver(const std::string& name) {
  for (const Entry& e : Entries()) {
    if (name != e.name) continue;
    if (e.ipopt) {
#ifdef SOTP_SOLVERS_HAVE_IPOPT
      return internal::MakeIpoptSolver(name == "ipopt-lbfgs");
#else
      return internal::MakeUnavailableSolver(
          name, "solver '" + name + "' is not available: sotp was built with SOTP_WITH_IPOPT=OFF");
#endif
    }
#ifdef SOTP_SOLVERS_HAVE_NLOPT
    if (name == "nlopt-slsqp") return internal::MakeNloptSlsqpSolver();
    if (name == "nlopt-auglag") return internal::MakeNloptAuglagSolver();
    if (name == "nlopt-mma") return internal::MakeNloptMmaSolver();
    return internal::MakeNloptCcsaqSolver();
#else
    return internal::MakeUnavailableSolver(
        name, "solver '" + name + "' is not available: sotp was built with SOTP_WITH_NLOPT=OFF");
#endif
  }
  std::string known;
  for (const std::string& n : SolverNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown solver '" + name + "' (known solvers: " + known + ")");
}

}  // namespace sotp
