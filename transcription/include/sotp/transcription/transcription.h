#pragma once
/// @file transcription.h
/// Direct collocation: turns an OCP (core/ocp.h) on given meshes into an Nlp, and an NLP
/// solution back into trajectories. It builds the NLP; it never solves it.
///
/// Per phase the variables are [t0, tf, p, then for every collocation point (x, u)], the points
/// being the mesh nodes and, for Hermite–Simpson in separated form, the interval midpoints. With
/// F = (tf - t0) f(x, u, p, t) the dynamics in normalized time, the constraints per interval are
///  - trapezoidal:      x_{k+1} - x_k - h/2 (F_k + F_{k+1}) = 0
///  - Hermite–Simpson:  x_{k+1} - x_k - h/6 (F_k + 4 F_m + F_{k+1}) = 0                (eq. 14)
///                      x_m - (x_k + x_{k+1})/2 - h/8 (F_k - F_{k+1}) = 0              (eq. 15)
/// (h the normalized interval width), path constraints hold at every collocation point
/// (eq. 16), and the Lagrange term uses the matching quadrature (trapezoid / Simpson).

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sotp/core/nlp.h"
#include "sotp/core/ocp.h"
#include "sotp/transcription/mesh.h"
#include "sotp/transcription/solution.h"

namespace sotp {

class Transcription;

/// The NLP of one problem on one set of meshes, with the map from NLP variables back to
/// trajectories.
class CollocationProblem {
 public:
  const Problem& problem() const { return problem_; }
  const std::vector<Mesh>& meshes() const { return meshes_; }
  TranscriptionKind kind() const { return kind_; }
  Nlp& nlp() { return *nlp_; }
  const Nlp& nlp() const { return *nlp_; }

  /// Total number of mesh intervals over all phases.
  int total_intervals() const;
  /// Trajectories at NLP point x (size nlp().num_variables()).
  Solution Reconstruct(const Eigen::VectorXd& x) const;
  /// The problem's own objective at x (sign restored for maximization).
  double Objective(const Eigen::VectorXd& x);
  /// Largest |residual| of the collocation (defect and interpolation) rows at x.
  double MaxDefect(const Eigen::VectorXd& x);

  /// NLP variable index of the state (x) / control (u) block at collocation point `point` of
  /// `phase`. Points are numbered node 0, [mid 0], node 1, ... (midpoints for Hermite–Simpson).
  int state_index(int phase, int point) const { return layout_[phase].point_start[point]; }
  int control_index(int phase, int point) const {
    return layout_[phase].point_start[point] + problem_.phases[phase].nx;
  }
  int t0_index(int phase) const { return layout_[phase].t0; }
  int tf_index(int phase) const { return layout_[phase].t0 + 1; }
  int parameter_index(int phase) const { return layout_[phase].t0 + 2; }
  /// Collocation points per phase and the normalized time of each.
  int num_points(int phase) const { return static_cast<int>(layout_[phase].sigma.size()); }
  double point_sigma(int phase, int point) const { return layout_[phase].sigma[point]; }
  /// First NLP constraint row of path constraint `path` (index into Phase::path) at collocation
  /// point `point` of `phase` (its outputs are consecutive rows), or -1 where it is skipped.
  int path_row(int phase, int point, int path) const {
    return layout_[phase].path_rows[point][path];
  }
  /// Point index of node k.
  int node_point(int k) const { return kind_ == TranscriptionKind::kHermiteSimpson ? 2 * k : k; }

 private:
  friend class Transcription;
  struct PhaseLayout {
    int t0 = 0;                    // t0, tf, p follow
    std::vector<int> point_start;  // per collocation point: x then u
    std::vector<double> sigma;     // normalized time per point
    std::vector<std::vector<int>> path_rows;  // per point, per path constraint: first row or -1
  };
  CollocationProblem() = default;

  Problem problem_;
  std::vector<Mesh> meshes_;
  TranscriptionKind kind_ = TranscriptionKind::kHermiteSimpson;
  std::unique_ptr<Nlp> nlp_;
  std::vector<PhaseLayout> layout_;
  std::vector<int> defect_rows_;
};

/// A collocation method. MakeTranscription gives the two built-in ones.
class Transcription {
 public:
  virtual ~Transcription() = default;
  virtual TranscriptionKind kind() const = 0;
  std::string name() const { return ToString(kind()); }
  /// Order p of the method (2 trapezoidal, 4 Hermite–Simpson).
  int order() const { return MethodOrder(kind()); }

  /// Builds the NLP of `problem` on `meshes` (one per phase). The initial point comes from
  /// `warm_start` (interpolated with its own interpolants) if given and shaped like the
  /// problem, else from each phase's guess.
  /// @throws sotp::InputError for an invalid problem or mesh.
  std::unique_ptr<CollocationProblem> Build(const Problem& problem,
                                            const std::vector<Mesh>& meshes,
                                            const Solution* warm_start = nullptr) const;

  /// Called after the collocation problem is assembled and before its NLP is finalized, so a
  /// caller can add functions and rows of its own on the NLP variables (e.g. constraints at
  /// points between the collocation points); CollocationProblem's index accessors locate them.
  using Extension = std::function<void(CollocationProblem& problem, Nlp& nlp)>;
  std::unique_ptr<CollocationProblem> Build(const Problem& problem,
                                            const std::vector<Mesh>& meshes,
                                            const Solution* warm_start,
                                            const Extension& extend) const;

  /// Collocation points of one interval other than its nodes: normalized offsets in (0, 1).
  virtual std::vector<double> InteriorPoints() const = 0;
  /// Quadrature weights of node k, the interior points, node k+1 for an interval of width h
  /// (the method's quadrature of the Lagrange term).
  virtual std::vector<double> QuadratureWeights(double h) const = 0;

 protected:
  /// Adds the collocation rows of interval k of a phase. `xk`, `xm`, `x1` are the state
  /// indices of node k, the midpoint (-1 if none), node k+1; `Fk`, `Fm`, `F1` the ids of the
  /// scaled-dynamics functions at those points (-1 if none); h the normalized width.
  virtual void AddIntervalRows(Nlp& nlp, const Phase& phase, int interval, double h, int xk,
                               int xm, int x1, int Fk, int Fm, int F1,
                               std::vector<int>* defect_rows) const = 0;
};

std::unique_ptr<Transcription> MakeTranscription(TranscriptionKind kind);

}  // namespace sotp
