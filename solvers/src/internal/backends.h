#pragma once
// Factories of the backends, defined in solvers/ipopt and solvers/nlopt when those are built.
// Only registry.cc calls them; it knows which exist from the SOTP_SOLVERS_HAVE_* definitions.

#include <memory>
#include <string>

#include "sotp/solvers/solver.h"

namespace sotp::internal {

/// Ipopt; `lbfgs_preset` makes "ipopt-lbfgs" (hessian_approximation limited-memory, always).
std::unique_ptr<NlpSolver> MakeIpoptSolver(bool lbfgs_preset = false);
std::unique_ptr<NlpSolver> MakeNloptSlsqpSolver();
std::unique_ptr<NlpSolver> MakeNloptAuglagSolver();
std::unique_ptr<NlpSolver> MakeNloptMmaSolver();
std::unique_ptr<NlpSolver> MakeNloptCcsaqSolver();

/// A stand-in for a backend that was not compiled in: available() is false, option validation
/// accepts only the common fields, and Solve returns kNotAvailable with `reason`.
std::unique_ptr<NlpSolver> MakeUnavailableSolver(const std::string& name,
                                                 const std::string& reason);

}  // namespace sotp::internal
