#pragma once
/// @file transcription.h
/// Direct collocation: turns an OCP (core/ocp.h) on given meshes into an Nlp, and an NLP
/// solution back into trajectories. It builds the NLP; it never solves it.
///
/// Per phase the variables are [t0, tf, p, then for every collocation point (x, u)], the points
/// being the mesh nodes and each interval's interior points (Hermite–Simpson: the midpoint;
/// Radau of degree K: K - 1 Legendre–Gauss–Radau points, K = K_k per interval on a mesh with
/// Mesh::degree). With F = (tf - t0) f(x, u, p, t) the
/// dynamics in normalized time, the constraints per interval are
///  - trapezoidal:      x_{k+1} - x_k - h/2 (F_k + F_{k+1}) = 0
///  - Hermite–Simpson:  x_{k+1} - x_k - h/6 (F_k + 4 F_m + F_{k+1}) = 0                (eq. 14)
///                      x_m - (x_k + x_{k+1})/2 - h/8 (F_k - F_{k+1}) = 0              (eq. 15)
///  - Hermite–Simpson compressed: eq. 14 only; the midpoint has a control but no state
///    variable, x_m being eq. 15's expression of the node states and dynamics (Betts 2010 §4.6)
///  - Radau (K points s_0 = 0 < ... < s_{K-1} < 1 of the interval, s_K = 1 the next node):
///                      sum_j D_ij x_j - h F_i = 0,  i = 0..K-1,  D_ij = l_j'(s_i)
///    with l_j the Lagrange polynomials of s_0..s_K; the control at the phase's last node (no
///    collocation point) is the extrapolation of the last interval's controls, without bounds.
/// (h the normalized interval width), path constraints hold at every collocation point
/// (eq. 16; for compressed Hermite–Simpson also the state bounds at the midpoints, as rows), and
/// the Lagrange term uses the matching quadrature (trapezoid / Simpson / Radau).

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
  /// `phase`. Points are numbered node 0, interior points of interval 0, node 1, ... (the
  /// midpoint for Hermite–Simpson). The state index is -1 at a compressed Hermite–Simpson
  /// midpoint (no state variable there).
  int state_index(int phase, int point) const { return layout_[phase].point_start[point]; }
  int control_index(int phase, int point) const { return layout_[phase].control_start[point]; }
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
  /// Point index of node k on a mesh without per-interval degrees (k · points_per_interval()).
  int node_point(int k) const { return k * points_per_interval_; }
  /// Point index of node k of `phase`, on any mesh (Radau intervals may differ in degree).
  int node_point(int phase, int k) const { return layout_[phase].node_points[k]; }
  /// Collocation points per interval counting its first node (1 trapezoidal, 2 Hermite–Simpson,
  /// K Radau) where the mesh has no per-interval degrees; Mesh::degree[k] for interval k of a
  /// Radau mesh that has them.
  int points_per_interval() const { return points_per_interval_; }

 private:
  friend class Transcription;
  struct PhaseLayout {
    int t0 = 0;                               // t0, tf, p follow
    std::vector<int> point_start;             // per collocation point: x (-1 if none)
    std::vector<int> control_start;           // per collocation point: u
    std::vector<double> sigma;                // normalized time per point
    std::vector<std::vector<int>> path_rows;  // per point, per path constraint: first row or -1
    std::vector<int> node_points;             // per node: its point index
    std::vector<double> offsets;              // per point: its offset in its interval (0: node)
  };
  CollocationProblem() = default;

  Problem problem_;
  std::vector<Mesh> meshes_;
  TranscriptionKind kind_ = TranscriptionKind::kHermiteSimpson;
  int points_per_interval_ = 2;
  std::unique_ptr<Nlp> nlp_;
  std::vector<PhaseLayout> layout_;
  std::vector<int> defect_rows_;
};

/// A collocation method. MakeTranscription gives the built-in ones.
class Transcription {
 public:
  virtual ~Transcription() = default;
  virtual TranscriptionKind kind() const = 0;
  std::string name() const { return ToString(kind()); }
  /// Polynomial degree K (collocation points per interval) of Radau; 0 for the others. The
  /// degree of the intervals of a mesh without per-interval degrees (Mesh::degree).
  virtual int degree() const { return 0; }
  /// Whether meshes may give each interval its own degree (Mesh::degree; Radau only).
  virtual bool PerIntervalDegrees() const { return false; }
  /// Degree of interval k of `mesh` (Mesh::DegreeOf with degree()).
  int IntervalDegree(const Mesh& mesh, int k) const { return mesh.DegreeOf(k, degree()); }
  /// Order p of the method (2 trapezoidal, 4 Hermite–Simpson, 2K - 1 Radau).
  int order() const { return MethodOrder(kind(), degree()); }
  /// The p with which mesh refinement expects an interval's estimated error to fall like
  /// h^(p+1) (eq. 27). order() for trapezoidal and Hermite–Simpson; K for Radau, whose
  /// estimate (the residual of its degree-K interpolant between the collocation points) falls
  /// like h^(K+1) although its node values converge like h^(2K-1).
  virtual int refinement_order() const { return order(); }
  /// refinement_order() of an interval of degree `degree` (Radau: the degree; the others ignore
  /// it).
  virtual int RefinementOrderForDegree(int /*degree*/) const { return refinement_order(); }

  /// Builds the NLP of `problem` on `meshes` (one per phase). The initial point comes from
  /// `warm_start` (interpolated with its own interpolants) if given and shaped like the
  /// problem, else from each phase's guess.
  /// @throws sotp::InputError for an invalid problem or mesh.
  std::unique_ptr<CollocationProblem> Build(const Problem& problem, const std::vector<Mesh>& meshes,
                                            const Solution* warm_start = nullptr) const;

  /// Called after the collocation problem is assembled and before its NLP is finalized, so a
  /// caller can add functions and rows of its own on the NLP variables (e.g. constraints at
  /// points between the collocation points); CollocationProblem's index accessors locate them.
  using Extension = std::function<void(CollocationProblem& problem, Nlp& nlp)>;
  std::unique_ptr<CollocationProblem> Build(const Problem& problem, const std::vector<Mesh>& meshes,
                                            const Solution* warm_start,
                                            const Extension& extend) const;

  /// Collocation points of one interval of degree `degree` (Radau; the others ignore it) other
  /// than its nodes: normalized offsets in (0, 1).
  virtual std::vector<double> InteriorPointsForDegree(int degree) const = 0;
  /// Quadrature weights of node k, the interior points, node k+1 for an interval of width h and
  /// degree `degree` (the method's quadrature of the Lagrange term).
  virtual std::vector<double> QuadratureWeightsForDegree(double h, int degree) const = 0;
  /// The same for an interval of degree degree().
  std::vector<double> InteriorPoints() const { return InteriorPointsForDegree(degree()); }
  std::vector<double> QuadratureWeights(double h) const {
    return QuadratureWeightsForDegree(h, degree());
  }
  /// Whether the interior points carry state variables (false: compressed Hermite–Simpson,
  /// whose midpoint state is eq. 15's expression of the node values).
  virtual bool InteriorStates() const { return true; }

  /// The variables and dynamics of one interval's points: node k, the interior points, node
  /// k+1 (for Radau, the interval's degree is x.size() - 1). `x` / `u` the first state / control
  /// index (x -1 where there is no state variable), `F` the id of the scaled-dynamics function at
  /// the point.
  struct IntervalPoints {
    std::vector<int> x, u, F;
  };

 protected:
  /// Adds the collocation rows of interval k of a phase (h the normalized width, `last` for the
  /// phase's last interval); the defect rows' indices go to `defect_rows`.
  virtual void AddIntervalRows(Nlp& nlp, const Phase& phase, int interval, double h,
                               const IntervalPoints& points, bool last,
                               std::vector<int>* defect_rows) const = 0;
};

/// The method of `kind`; `degree` is Radau's K (collocation points per interval), 0 for its
/// default kDefaultRadauDegree, ignored by the others.
/// @throws sotp::InputError for a Radau degree < 0 or above 30.
std::unique_ptr<Transcription> MakeTranscription(TranscriptionKind kind, int degree = 0);

}  // namespace sotp
