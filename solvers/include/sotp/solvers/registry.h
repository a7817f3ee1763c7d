#pragma once
/// @file registry.h
/// Makes NLP solvers from their names. Every backend the project knows has a name here whether
/// or not it was compiled in; a backend that was not built yields a solver that reports itself
/// unavailable (available() == false, Solve returns SolveStatus::kNotAvailable) instead of
/// failing to link.

#include <memory>
#include <string>
#include <vector>

#include "sotp/solvers/solver.h"

namespace sotp {

/// Makes the solver called `name`: "ipopt" (interior point, sparse, exact or limited-memory
/// Hessian), "ipopt-lbfgs" (the same with the limited-memory Hessian always), "nlopt-slsqp"
/// (NLopt's SLSQP, dense sequential quadratic programming), "nlopt-auglag" (NLopt's augmented
/// Lagrangian around an inner lbfgs, slsqp or mma), "nlopt-mma" or "nlopt-ccsaq" (NLopt's CCSA
/// methods, inequality constraints only).
/// @throws sotp::InputError for an unknown name; the message lists the known names.
std::unique_ptr<NlpSolver> MakeSolver(const std::string& name);

/// Every known solver name, available or not, in a fixed order.
std::vector<std::string> SolverNames();

/// One line on what the solver called `name` is (for `sotp solve --list-solvers`).
/// @throws sotp::InputError for an unknown name.
std::string SolverDescription(const std::string& name);

/// The names of the solvers compiled into this build.
std::vector<std::string> AvailableSolverNames();

}  // namespace sotp
