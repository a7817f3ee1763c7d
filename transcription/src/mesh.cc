#include "sotp/transcription/mesh.h"

#include <cmath>

#include "sotp/core/errors.h"

namespace sotp {

Mesh Mesh::Uniform(int intervals) {
  if (intervals < 1) {
    throw InputError("intervals must be a positive integer, got " + std::to_string(intervals));
  }
  Mesh m;
  m.tau.resize(intervals + 1);
  for (int k = 0; k <= intervals; ++k) m.tau[k] = static_cast<double>(k) / intervals;
  m.tau.back() = 1.0;
  return m;
}

Mesh Mesh::FromPoints(const std::vector<double>& points) {
  if (points.size() < 2) throw InputError("a mesh needs at least two points");
  const double a = points.front(), b = points.back();
  if (!(b > a)) throw InputError("mesh points must increase");
  Mesh m;
  m.tau.resize(points.size());
  for (size_t k = 0; k < points.size(); ++k) m.tau[k] = (points[k] - a) / (b - a);
  m.tau.front() = 0.0;
  m.tau.back() = 1.0;
  m.Validate("mesh");
  return m;
}

Mesh Mesh::Split(const std::vector<int>& pieces) const {
  if (static_cast<int>(pieces.size()) != intervals()) {
    throw InputError("Mesh::Split: one entry per interval expected");
  }
  Mesh m;
  m.tau.clear();
  for (int k = 0; k < intervals(); ++k) {
    const int p = pieces[k] < 1 ? 1 : pieces[k];
    for (int i = 0; i < p; ++i) {
      m.tau.push_back(tau[k] + width(k) * i / p);
      if (!degree.empty()) m.degree.push_back(degree[k]);
    }
  }
  m.tau.push_back(1.0);
  return m;
}

Mesh Mesh::Split(const std::vector<int>& pieces, const std::vector<int>& degrees) const {
  if (static_cast<int>(degrees.size()) != intervals()) {
    throw InputError("Mesh::Split: one degree per interval expected");
  }
  const Mesh with_degrees{tau, degrees};
  return with_degrees.Split(pieces);
}

void Mesh::Validate(const std::string& what) const {
  if (tau.size() < 2) throw InputError(what + ": a mesh needs at least one interval");
  if (tau.front() != 0.0 || tau.back() != 1.0) {
    throw InputError(what + ": mesh must start at 0 and end at 1");
  }
  for (size_t k = 1; k < tau.size(); ++k) {
    if (!(tau[k] > tau[k - 1]) || !std::isfinite(tau[k])) {
      throw InputError(what + ": mesh node " + std::to_string(k) + " is not after node " +
                       std::to_string(k - 1));
    }
  }
  if (!degree.empty() && static_cast<int>(degree.size()) != intervals()) {
    throw InputError(what + ": " + std::to_string(degree.size()) + " degrees for " +
                     std::to_string(intervals()) + " intervals");
  }
  for (size_t k = 0; k < degree.size(); ++k) {
    if (degree[k] < 1 || degree[k] > kMaxRadauDegree) {
      throw InputError(what + ": degree of interval " + std::to_string(k) +
                       " must be an integer in [1, " + std::to_string(kMaxRadauDegree) + "], got " +
                       std::to_string(degree[k]));
    }
  }
}

}  // namespace sotp
