#pragma once
/// @file baseline.h
/// The baselines the SOTP paper argues against (§1, §5), with the same model, limits and solver:
///  (a) traditional multiphase direct collocation with mesh refinement in the time domain: the
///      phases run between mesh nodes whose joint positions come straight from inverse
///      kinematics (no path-planning stage), the whole TP problem is solved on the mesh, the
///      path discretization error of the joint path the TP follows (the cubic through the IK
///      nodes; with the reduced TP the executed path itself) is measured against the ideal path
///      with PP's definitions, at PP's points (8 Gauss + error_samples uniform per interval) and
///      with PP's tolerances, the mesh is refined by PP's eq. 27 rule, and the whole TP is solved
///      again, until the tolerances hold;
///  (b) the uniform-mesh variant: one TP solve on a uniform mesh of fewer than 20 nodes, with
///      its path error reported (the paper's "t_2s" group).

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sotp/recipes/path_planning.h"
#include "sotp/recipes/trajectory_planning.h"

namespace sotp::recipes {

struct BaselineOptions {
  int initial_nodes = 20;   ///< uniform nodes of the first mesh (as PP)
  int uniform_nodes = 19;   ///< nodes of the uniform variant (b), < 20
  int max_iterations = 8;   ///< full TP solves in (a) at most
  double max_time_s = 600;  ///< wall-time budget of (a); stops (unconverged) above it
  /// Nodes a refined mesh may have (as pp.max_nodes); a refinement that needs more stops
  /// unconverged instead of building that TP.
  int max_nodes = 2000;
  double tol_joint_rad = 1e-3;     ///< δ1, as PP
  double tol_cartesian_mm = 2e-3;  ///< δ2, as PP
  int error_samples = 16;          ///< uniform samples per interval of the Cartesian error, as PP
  TrajectoryPlanningOptions tp;    ///< the TP problem solved at every iteration
  Eigen::VectorXd qmax;            ///< |q| <= qmax for the IK nodes (empty: none)
};

struct BaselineIteration {
  int nodes = 0;
  double max_joint_error_rad = 0, max_cartesian_error_mm = 0;
  std::string tp_status;
  double duration_s = 0;
  double tp_time_s = 0;
};

struct BaselineResult {
  bool converged = false;
  std::string message;
  std::vector<BaselineIteration> iterations;  ///< (a)
  double total_time_s = 0;                    ///< (a), wall
  int nodes = 0;                              ///< (a) final mesh
  double duration_s = 0;                      ///< (a) final trajectory
  BaselineIteration uniform;                  ///< (b)
  double uniform_time_s = 0;
};

/// Runs (a) and (b). @throws sotp::InputError as PlanPath / PlanTrajectory do.
BaselineResult RunBaseline(std::shared_ptr<const models::RobotModel> model,
                           std::shared_ptr<const Path> path,
                           const std::optional<OrientationProfile>& orientation,
                           const Eigen::VectorXd& q0, const BaselineOptions& options,
                           std::ostream* progress = nullptr);

}  // namespace sotp::recipes
