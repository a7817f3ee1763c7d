#pragma once
/// @file quadrature.h
/// Fixed quadrature rules shared by the error estimates and arc-length integrals.

namespace sotp {

/// The 8-point Gauss–Legendre rule on [-1, 1] (exact for polynomials of degree 15):
/// ∫_a^b f ≈ (b − a)/2 · Σ_k kWeights[k] f((a + b)/2 + (b − a)/2 · kNodes[k]).
struct GaussLegendre8 {
  static constexpr int kPoints = 8;
  static constexpr double kNodes[kPoints] = {
      -0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
      0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static constexpr double kWeights[kPoints] = {
      0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
      0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
};

/// The 4-point Gauss–Legendre rule on [-1, 1] (exact for polynomials of degree 7), same use.
struct GaussLegendre4 {
  static constexpr int kPoints = 4;
  static constexpr double kNodes[kPoints] = {-0.8611363115940526, -0.3399810435848563,
                                             0.3399810435848563, 0.8611363115940526};
  static constexpr double kWeights[kPoints] = {0.3478548451374538, 0.6521451548625461,
                                               0.6521451548625461, 0.3478548451374538};
};

}  // namespace sotp
