#pragma once
/// @file solution.h
/// Trajectories reconstructed from a collocation solution, with each method's own interpolants
/// (Kelly, "An Introduction to Trajectory Optimization", SIAM Review 59(4), 2017, §3-4):
/// trapezoidal: linear control, quadratic state; Hermite–Simpson (separated or compressed):
/// quadratic control, cubic state; Radau of degree K: the Lagrange polynomials of degree K through
/// the K Legendre–Gauss–Radau points of the interval and its end, for the state and the control.

#include <Eigen/Core>

#include <string>
#include <vector>

#include "sotp/transcription/mesh.h"

namespace sotp {

enum class TranscriptionKind { kTrapezoidal, kHermiteSimpson, kHermiteSimpsonCompressed, kRadau };

/// Collocation points per interval of `radau` unless configured.
constexpr int kDefaultRadauDegree = 3;

/// "trapezoidal" | "hermite-simpson" | "hermite-simpson-compressed" | "radau".
std::string ToString(TranscriptionKind kind);
/// Every kind, in the order the CLI lists them.
std::vector<TranscriptionKind> TranscriptionKinds();
/// @throws sotp::InputError naming the value and the accepted names.
TranscriptionKind ParseTranscriptionKind(const std::string& name);
/// Order of accuracy p of the method (the p of the paper's eq. 26-27): 2 trapezoidal, 4
/// Hermite–Simpson, 2K - 1 at the nodes for Radau of degree K (`degree`, ignored otherwise).
int MethodOrder(TranscriptionKind kind, int degree = kDefaultRadauDegree);

struct PhaseSolution {
  std::string name;
  TranscriptionKind kind = TranscriptionKind::kHermiteSimpson;
  Mesh mesh;
  double t0 = 0.0, tf = 1.0;
  Eigen::VectorXd p;           ///< static parameters (np)
  Eigen::VectorXd t;           ///< node times (N+1)
  Eigen::MatrixXd x;           ///< states at nodes, nx x (N+1)
  Eigen::MatrixXd u;           ///< controls at nodes, nu x (N+1)
  Eigen::MatrixXd f;           ///< dynamics dx/dt at nodes, nx x (N+1)
  Eigen::MatrixXd xm, um, fm;  ///< Hermite–Simpson midpoints, nx|nu x N (empty otherwise)
  /// Radau: the K_k - 1 collocation points of interval k after its first node (K_k its degree),
  /// at normalized offsets in (0, 1), are the columns InteriorBegin(k) ... InteriorBegin(k) +
  /// InteriorCount(k) - 1 of xc, uc, fc (empty otherwise). The state and control interpolants of
  /// interval k go through node k, these points and node k+1.
  ///  - Every interval of degree K (mesh.degree empty): the offsets are `interior` (K - 1 of
  ///    them) and column k (K - 1) + j is point j of interval k; `interior_start` is empty.
  ///  - Per-interval degrees: `interior_start` (N + 1 entries) is the first column of each
  ///    interval and `interior_offsets` the offset of every column; `interior` is empty.
  std::vector<double> interior;
  std::vector<int> interior_start;
  std::vector<double> interior_offsets;
  Eigen::MatrixXd xc, uc, fc;
  int InteriorBegin(int k) const {
    return interior_start.empty() ? k * static_cast<int>(interior.size()) : interior_start[k];
  }
  int InteriorCount(int k) const {
    return interior_start.empty() ? static_cast<int>(interior.size())
                                  : interior_start[k + 1] - interior_start[k];
  }
  /// Normalized offset in (0, 1) of interior point j of interval k.
  double InteriorOffset(int k, int j) const {
    return interior_start.empty() ? interior[j] : interior_offsets[interior_start[k] + j];
  }

  int intervals() const { return static_cast<int>(t.size()) - 1; }
  int nx() const { return static_cast<int>(x.rows()); }
  int nu() const { return static_cast<int>(u.rows()); }
  /// Index of the interval containing t (clamped to [0, N-1]).
  int IntervalOf(double time) const;
  /// Interpolated state, its time derivative, and control at time t (clamped to [t0, tf]).
  Eigen::VectorXd State(double time) const;
  Eigen::VectorXd StateRate(double time) const;
  /// Second time derivative of the state interpolant (piecewise constant for trapezoidal,
  /// piecewise linear for Hermite–Simpson, degree K_k - 2 for Radau; discontinuous at the nodes).
  Eigen::VectorXd StateAcceleration(double time) const;
  Eigen::VectorXd Control(double time) const;
};

struct Solution {
  std::vector<PhaseSolution> phases;
  double objective = 0.0;  ///< the problem's own objective (maximized value for maximization)
};

}  // namespace sotp
