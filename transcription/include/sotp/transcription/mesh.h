#pragma once
/// @file mesh.h
/// A phase's mesh in normalized time tau in [0, 1]: t = t0 + tau (tf - t0), with an optional
/// polynomial degree per interval (the radau transcription's hp meshes).

#include <string>
#include <vector>

namespace sotp {

struct Mesh {
  /// Node positions, strictly increasing, tau.front() == 0, tau.back() == 1. Intervals may differ.
  std::vector<double> tau{0.0, 1.0};
  /// Polynomial degree (collocation points) of every interval for the radau transcription, one
  /// entry per interval, each in [1, 30]; empty: every interval has the transcription's degree.
  /// The other transcriptions refuse a mesh with degrees.
  std::vector<int> degree;

  int intervals() const { return static_cast<int>(tau.size()) - 1; }
  double width(int k) const { return tau[k + 1] - tau[k]; }
  /// Degree of interval k: degree[k], or `uniform` where the mesh has no degrees.
  int DegreeOf(int k, int uniform) const { return degree.empty() ? uniform : degree[k]; }

  /// `intervals` equal intervals. @throws sotp::InputError if intervals < 1.
  static Mesh Uniform(int intervals);
  /// Mesh from arbitrary increasing positions (any range), normalized to [0, 1].
  static Mesh FromPoints(const std::vector<double>& points);
  /// Splits interval k into `pieces` equal parts for every k (pieces[k] >= 1); the pieces keep
  /// the interval's degree.
  Mesh Split(const std::vector<int>& pieces) const;
  /// Splits interval k into pieces[k] equal parts of degree degrees[k] (one entry per interval;
  /// the result always has degrees).
  Mesh Split(const std::vector<int>& pieces, const std::vector<int>& degrees) const;

  /// @throws sotp::InputError naming `what` if the mesh is not a valid partition of [0, 1] or
  /// its degrees are not one per interval in [1, 30].
  void Validate(const std::string& what) const;
};

/// Highest degree a radau interval may have.
constexpr int kMaxRadauDegree = 30;

}  // namespace sotp
