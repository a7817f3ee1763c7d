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

}  // namespace sotp
