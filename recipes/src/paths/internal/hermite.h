#pragma once
/// @file hermite.h
/// The cubic Hermite basis shared by the servo resampling, the execution check's reference and
/// the TP guesses.

namespace sotp::recipes::internal {

/// Cubic Hermite basis h00, h10, h01, h11 at x in [0, 1] (value of p(x) = h00 p0 + h10 m0 +
/// h01 p1 + h11 m1 with end tangents m0, m1 in x) and its first and second derivatives in x.
inline void HermiteBasis(double x, double h[4], double dh[4], double ddh[4]) {
  const double x2 = x * x, x3 = x2 * x;
  h[0] = 2 * x3 - 3 * x2 + 1;
  h[1] = x3 - 2 * x2 + x;
  h[2] = -2 * x3 + 3 * x2;
  h[3] = x3 - x2;
  dh[0] = 6 * x2 - 6 * x;
  dh[1] = 3 * x2 - 4 * x + 1;
  dh[2] = -dh[0];
  dh[3] = 3 * x2 - 2 * x;
  ddh[0] = 12 * x - 6;
  ddh[1] = 6 * x - 4;
  ddh[2] = -ddh[0];
  ddh[3] = 6 * x - 2;
}

}  // namespace sotp::recipes::internal
