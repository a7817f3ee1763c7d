#pragma once
/// @file ocp.h
/// The optimal-control model: a Problem of one or more Phases joined by Linkages.
///
/// A phase has states x (nx), controls u (nu) and static parameters p (np) with bounds, an
/// independent-variable interval [t0, tf] whose ends may be fixed or free, dynamics
/// dx/dt = f(x, u, p, t), path constraints cl <= c(x, u, p, t) <= cu, boundary (event)
/// constraints on (x(t0), t0, x(tf), tf, p), a Mayer term and a Lagrange integrand.
///
/// Functions are NlpFunctions with a fixed argument packing (see point_function.h for helpers
/// that build them from a template functor with exact AD derivatives):
///  - point functions   z = [x (nx), u (nu), p (np), t (1)]
///  - event functions   z = [x0 (nx), t0 (1), xf (nx), tf (1), p (np)]
///  - linkage functions z = [xf_a, tf_a, p_a, x0_b, t0_b, p_b] (phase a's end, phase b's start)

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

#include "sotp/core/nlp_function.h"

namespace sotp {

/// A function with bounds and a name, used for path, boundary and linkage constraints.
struct BoundedFunction {
  std::string name;
  std::shared_ptr<const NlpFunction> function;
  Eigen::VectorXd lower;                     ///< size = outputs; -inf for none
  Eigen::VectorXd upper;                     ///< size = outputs; +inf for none
  std::vector<std::string> component_names;  ///< optional, size = outputs
  /// Path constraints only: skip the first / last collocation point of the phase (useful when
  /// the phase's end states are fixed by bounds, which would make those rows redundant).
  bool skip_first_point = false;
  bool skip_last_point = false;
};

/// Bounds on one end of the independent variable. Fixed when lower == upper.
struct EndpointBounds {
  double lower = 0.0;
  double upper = 0.0;
  bool fixed() const { return lower == upper; }
  static EndpointBounds Fixed(double v) { return {v, v}; }
  static EndpointBounds Free(double lo, double hi) { return {lo, hi}; }
};

/// An initial guess as samples of a trajectory, interpolated linearly onto any mesh.
/// Empty `t` means: linear between (x0_guess, xf_guess), constant u_guess.
struct TrajectoryGuess {
  Eigen::VectorXd t;  ///< sample times, increasing (absolute, not normalized)
  Eigen::MatrixXd x;  ///< nx x samples
  Eigen::MatrixXd u;  ///< nu x samples
};

struct Phase {
  std::string name = "phase";
  int nx = 0, nu = 0, np = 0;
  std::vector<std::string> state_names, control_names, parameter_names;  ///< optional

  Eigen::VectorXd x_lower, x_upper;    ///< state bounds along the phase (nx)
  Eigen::VectorXd u_lower, u_upper;    ///< control bounds (nu)
  Eigen::VectorXd p_lower, p_upper;    ///< parameter bounds (np)
  Eigen::VectorXd x0_lower, x0_upper;  ///< bounds on x(t0) (nx); equal for a fixed start
  Eigen::VectorXd xf_lower, xf_upper;  ///< bounds on x(tf) (nx)
  EndpointBounds t0 = EndpointBounds::Fixed(0.0);
  EndpointBounds tf = EndpointBounds::Fixed(1.0);
  double min_duration = 1e-6;  ///< lower bound on tf - t0 when either end is free

  std::shared_ptr<const NlpFunction> dynamics;  ///< point function, nx outputs (required)
  std::shared_ptr<const NlpFunction> lagrange;  ///< point function, 1 output (optional)
  std::shared_ptr<const NlpFunction> mayer;     ///< event function, 1 output (optional)
  std::vector<BoundedFunction> path;            ///< point functions
  std::vector<BoundedFunction> boundary;        ///< event functions

  /// Guess. If `guess.t` is empty, the states go linearly from x0_guess to xf_guess.
  TrajectoryGuess guess;
  Eigen::VectorXd x0_guess, xf_guess, u_guess, p_guess;
  double t0_guess = 0.0, tf_guess = 1.0;

  /// Sets every bound vector to +-inf / zero-size defaults for the given dimensions.
  Phase(std::string name, int nx, int nu, int np = 0);
  Phase() = default;

  std::string state_name(int i) const;
  std::string control_name(int i) const;
  std::string parameter_name(int i) const;

  /// Throws sotp::InputError naming the offending field if sizes or bounds are inconsistent.
  void Validate() const;
};

/// Joins the end of phase a to the start of phase b.
struct Linkage {
  int phase_a = 0;
  int phase_b = 1;
  /// Continuity: x_f^a = x_0^b (all states) and t_f^a = t_0^b. If false, `function` applies.
  bool continuity = true;
  /// Continuity only: leave out the rows whose two sides the bounds already fix to the same
  /// value (e.g. a fixed switching time), which would be redundant equalities.
  bool skip_fixed_rows = true;
  BoundedFunction function;  ///< linkage function (see file comment) when !continuity
};

struct Problem {
  std::string name = "problem";
  std::vector<Phase> phases;
  std::vector<Linkage> linkages;
  /// The objective is the sum over phases of Mayer + integral of Lagrange. If `maximize`, the
  /// NLP minimizes its negative and results report the maximized value.
  bool maximize = false;

  /// Continuity linkages between every pair of consecutive phases.
  void LinkConsecutivePhases();
  /// Validates every phase and linkage; throws sotp::InputError naming the field.
  void Validate() const;
};

}  // namespace sotp
