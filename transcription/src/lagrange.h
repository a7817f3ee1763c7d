#pragma once
// Internal: Legendre–Gauss–Radau points and weights, and Lagrange basis polynomials, shared by
// the Radau transcription (its collocation rows and quadrature) and its interpolant.

#include <vector>

namespace sotp::internal {

/// The K flipped Legendre–Gauss–Radau points mapped to [0, 1): s_0 = 0 < s_1 < ... < s_{K-1} < 1,
/// the roots of P_{K-1}(tau) + P_K(tau) with s = (tau + 1)/2 (K >= 1).
std::vector<double> RadauPoints(int K);
/// Their quadrature weights on [0, 1] (sum 1; exact for polynomials of degree 2K - 2).
std::vector<double> RadauWeights(int K);

/// Values, first and second derivatives of the Lagrange basis polynomials of `nodes` at s
/// (any of the output pointers may be null; each gets nodes.size() values).
void LagrangeBasis(const std::vector<double>& nodes, double s, double* l, double* dl, double* d2l);

}  // namespace sotp::internal
