#include "lagrange.h"

#include <cmath>

namespace sotp::internal {
namespace {

constexpr double kPi = 3.14159265358979323846;

// P_n(x) and P_{n-1}(x) by the three-term recurrence (n >= 1).
void Legendre(int n, double x, double* pn, double* pn1) {
  double p0 = 1.0, p1 = x;
  for (int k = 2; k <= n; ++k) {
    const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  *pn = p1;
  *pn1 = p0;
}

// Roots of P_{K-1} + P_K on (-1, 1), besides tau = -1.
std::vector<double> RadauTau(int K) {
  std::vector<double> tau{-1.0};
  for (int j = 1; j < K; ++j) {
    double x = -std::cos(2.0 * kPi * j / (2.0 * K - 1.0));
    for (int it = 0; it < 100; ++it) {
      double pk, pk1, pkm, pk2;        // here K >= 2
      Legendre(K, x, &pk, &pk1);       // P_K, P_{K-1}
      Legendre(K - 1, x, &pkm, &pk2);  // P_{K-1}, P_{K-2}
      // d/dx P_n = n (x P_n - P_{n-1}) / (x^2 - 1).
      const double dk = K * (x * pk - pk1) / (x * x - 1.0);
      const double dk1 = (K - 1) * (x * pk1 - pk2) / (x * x - 1.0);
      const double step = (pk + pk1) / (dk + dk1);
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    tau.push_back(x);
  }
  return tau;
}

}  // namespace

std::vector<double> RadauPoints(int K) {
  std::vector<double> s;
  for (double t : RadauTau(K)) s.push_back(0.5 * (t + 1.0));
  return s;
}

std::vector<double> RadauWeights(int K) {
  const std::vector<double> tau = RadauTau(K);
  std::vector<double> w(K);
  w[0] = 1.0 / (K * K);  // 2/K^2 on [-1, 1], halved
  for (int j = 1; j < K; ++j) {
    double pk, pk1;
    Legendre(K, tau[j], &pk, &pk1);
    w[j] = 0.5 * (1.0 - tau[j]) / (K * K * pk1 * pk1);
  }
  return w;
}

void LagrangeBasis(const std::vector<double>& nodes, double s, double* l, double* dl, double* d2l) {
  const int n = static_cast<int>(nodes.size());
  for (int j = 0; j < n; ++j) {
    double denom = 1.0;
    for (int m = 0; m < n; ++m) {
      if (m != j) denom *= nodes[j] - nodes[m];
    }
    // l_j = prod_{m != j} (s - s_m) / denom and its derivatives as sums of partial products.
    double v = 1.0, d1 = 0.0, d2 = 0.0;
    for (int m = 0; m < n; ++m) {
      if (m == j) continue;
      const double a = s - nodes[m];
      d2 = d2 * a + 2.0 * d1;
      d1 = d1 * a + v;
      v = v * a;
    }
    if (l) l[j] = v / denom;
    if (dl) dl[j] = d1 / denom;
    if (d2l) d2l[j] = d2 / denom;
  }
}

}  // namespace sotp::internal
