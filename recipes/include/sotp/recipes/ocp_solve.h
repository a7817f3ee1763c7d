#pragma once
/// @file ocp_solve.h
/// Moved: the one-call OCP driver `SolveOcp` is framework code and now lives in the `sotp::solve`
/// library, header sotp/solvers/ocp_solve.h, reachable without the robot and YAML stack. This
/// header forwards to it for code written against earlier releases.
#include "sotp/solvers/ocp_solve.h"
