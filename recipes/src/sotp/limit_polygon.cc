#include "limit_polygon.h"

#include <algorithm>
#include <cmath>

namespace sotp::recipes::internal {
namespace {

struct Vertex {
  double a, b;
};

// Clips the convex polygon `p` to {alpha a + beta b <= c} (Sutherland–Hodgman, one edge).
std::vector<Vertex> Clip(const std::vector<Vertex>& p, double alpha, double beta, double c) {
  std::vector<Vertex> out;
  const size_t m = p.size();
  for (size_t i = 0; i < m; ++i) {
    const Vertex& u = p[i];
    const Vertex& v = p[(i + 1) % m];
    const double fu = alpha * u.a + beta * u.b - c, fv = alpha * v.a + beta * v.b - c;
    if (fu <= 0) out.push_back(u);
    if ((fu < 0 && fv > 0) || (fu > 0 && fv < 0)) {
      const double t = fu / (fu - fv);
      out.push_back({u.a + t * (v.a - u.a), u.b + t * (v.b - u.b)});
    }
  }
  return out;
}

}  // namespace

SupportingRows FindSupportingRows(const std::vector<LimitRow>& rows, double a_box, double b_box) {
  SupportingRows s;
  s.lower.assign(rows.size(), false);
  s.upper.assign(rows.size(), false);
  std::vector<Vertex> poly = {{-a_box, 0.0}, {a_box, 0.0}, {a_box, b_box}, {-a_box, b_box}};
  for (const LimitRow& r : rows) {
    if (std::isfinite(r.upper)) poly = Clip(poly, r.alpha, r.beta, r.upper - r.gamma);
    if (std::isfinite(r.lower)) poly = Clip(poly, -r.alpha, -r.beta, r.gamma - r.lower);
    if (poly.empty()) break;
  }
  if (poly.empty()) {
    s.feasible = false;
    return s;
  }
  // A side supports the polygon if some vertex lies on its line (within a relative tolerance
  // that errs on the side of keeping rows).
  constexpr double kTol = 1e-7;
  for (size_t k = 0; k < rows.size(); ++k) {
    const LimitRow& r = rows[k];
    for (const Vertex& v : poly) {
      const double lin = r.alpha * v.a + r.beta * v.b;
      const double value = lin + r.gamma;
      const double scale =
          std::abs(r.alpha * v.a) + std::abs(r.beta * v.b) + std::abs(r.gamma) + 1e-300;
      if (std::isfinite(r.upper) && r.upper - value <= kTol * (scale + std::abs(r.upper))) {
        s.upper[k] = true;
      }
      if (std::isfinite(r.lower) && value - r.lower <= kTol * (scale + std::abs(r.lower))) {
        s.lower[k] = true;
      }
    }
  }
  return s;
}

}  // namespace sotp::recipes::internal
