#pragma once
/// @file plan_config.h
/// The `sotp plan` configuration (docs/plan.md): every section parsed and checked up front into
/// the options of the three SOTP stages, so a bad key or value is reported (exit 2) before any
/// solve runs and before anything is written.

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>

#include "cli/config.h"
#include "sotp/models/robot_model.h"
#include "sotp/recipes/execution.h"
#include "sotp/recipes/orientation.h"
#include "sotp/recipes/path.h"
#include "sotp/recipes/path_planning.h"
#include "sotp/recipes/trajectory.h"
#include "sotp/recipes/trajectory_planning.h"

namespace sotp::cli {

/// Default of `tp.formulation`: the convex (b, a) form, tens of milliseconds on the examples
/// (docs/sotp.md); `full` is the paper's own multiphase form.
constexpr recipes::TpFormulation kDefaultTpFormulation = recipes::TpFormulation::kConvex;

/// PP solver tolerances used unless `solver.options` sets them: the key nodes are the TP's
/// boundary conditions, so PP must be solved tighter than the path tolerance it is refined to.
constexpr double kPpDefaultTolerance = 1e-9;
constexpr double kPpDefaultConstraintTolerance = 1e-9;

/// The paper's Table 1 (sotp-paper.md §4, ../shared/REFERENCES.md): nodes and max joint error
/// per refinement iteration on the ROCR6 circle, and its TP duration.
struct PaperTable1Row {
  int nodes;
  double max_joint_error_rad;
};
constexpr PaperTable1Row kPaperTable1[] = {{20, 6.326e-2}, {28, 1.423e-2}, {39, 5.426e-3},
                                           {54, 2.509e-3}, {75, 1.248e-3}, {82, 9.342e-4}};
constexpr int kPaperKeyNodes = 82;
constexpr double kPaperDurationS = 5.494;

/// Everything a `sotp plan` run needs, validated.
struct PlanSetup {
  std::string config_file;  ///< as given on the command line
  std::string model_spec;   ///< the `model` value (name or resolved file path)
  std::shared_ptr<const models::RobotModel> model;
  std::string path_type;  ///< path.type
  std::shared_ptr<const recipes::Path> path;
  std::string orientation_type;  ///< constant | slerp | none
  std::optional<recipes::OrientationProfile> orientation;
  Eigen::VectorXd q0;
  std::optional<Eigen::VectorXd> qf;
  Eigen::VectorXd qmax;  ///< |q| <= qmax (rad, n); +inf entries where unbounded
  recipes::PathPlanningOptions pp;
  recipes::TrajectoryPlanningOptions tp;
  recipes::ExecutionOptions execution;
  /// Limits of the execution check: position from the model and qmax, the rest as in `tp`.
  recipes::JointLimits execution_limits;
  bool baseline = false;
  /// `compare_formulations: on`: after the plan, solve TP again with ComparisonFormulation and
  /// report both (not part of the plan's timing or outputs).
  bool compare_formulations = false;
  /// The paper's case: the ROCR6 on the eq. 65 circle (Table 1 and t_opt are printed beside ours).
  bool paper_case = false;
};

/// The formulation `compare_formulations` solves beside the plan's: full for convex and reduced
/// plans (the paper's form), convex for a full plan.
recipes::TpFormulation ComparisonFormulation(const PlanSetup& setup);

/// Estimated NLP variables of PP on `nodes` key nodes, and of TP in `formulation` on `phases`
/// phases, for the resource budget (cli/budget.h).
double PpVariables(int nodes, int dof);
double TpVariables(const PlanSetup& setup, recipes::TpFormulation formulation, int phases);

/// Every key `sotp plan` accepts (dotted; ".*" subtrees are checked by their own parsers).
const std::vector<std::string>& PlanKnownKeys();

/// Parses and validates the whole config. `config_file` locates relative file names (csv paths,
/// model files). @throws sotp::InputError naming the key and value.
PlanSetup LoadPlanSetup(const Config& cfg, const std::string& config_file);

}  // namespace sotp::cli
