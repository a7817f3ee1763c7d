#include "cli/plan_config.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <utility>

#include "cli/budget.h"
#include "cli/output.h"
#include "sotp/core/errors.h"
#include "sotp/models/builtin_models.h"
#include "sotp/models/kinematics.h"
#include "sotp/models/registry.h"
#include "sotp/recipes/path_config.h"
#include "sotp/solvers/registry.h"

namespace sotp::cli {
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Documented ranges of the sampling keys (docs/plan.md).
constexpr double kMinPeriodS = 1e-6;
constexpr double kMaxServoPeriodS = 1.0;
constexpr double kMaxSimulationRateHz = 1e6;
// Counts that multiply the work of every interval or solve (docs/plan.md): far above any use.
constexpr int kMaxErrorSamples = 1000;
constexpr int kMaxLimitPointsBetween = 16;
constexpr int kMaxLimitRounds = 100;

Eigen::VectorXd ToEigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// A section that must be a map when present (a scalar would otherwise be ignored silently).
void RequireMapOrAbsent(const Config& cfg, const std::string& key, bool none_allowed) {
  if (!cfg.Has(key) || cfg.IsMap(key)) return;
  if (none_allowed && cfg.IsNone(key)) return;
  throw InputError(key + ": expected a map of keys (docs/plan.md), got '" + cfg.Dump(key) + "'");
}

// Relative model files are resolved against the config file's directory, like csv paths.
std::string ResolveFile(const std::string& name, const fs::path& base_dir) {
  const fs::path p(name);
  if (p.is_absolute() || base_dir.empty()) return name;
  return (base_dir / p).lexically_normal().string();
}

bool HasModelFileExtension(const std::string& name) {
  const std::string ext = fs::path(name).extension().string();
  return ext == ".urdf" || ext == ".yaml" || ext == ".yml" || ext == ".so";
}

// A joint vector of exactly n finite entries.
Eigen::VectorXd JointVector(const Config& cfg, const std::string& key, int n) {
  const std::vector<double> v = cfg.GetVector(key);
  if (static_cast<int>(v.size()) != n) {
    throw InputError(key + ": expected a list of " + std::to_string(n) +
                     " joint values (the model has " + std::to_string(n) + " joints), got " +
                     std::to_string(v.size()) + ": '" + cfg.Dump(key) + "'");
  }
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) {
      throw InputError(key + "[" + std::to_string(i) + "]: must be finite, got " +
                       FormatNumber(v[i]));
    }
  }
  return ToEigen(v);
}

// A per-joint bound: a scalar for all joints, a list of n, or none (+inf). Entries must be > 0.
Eigen::VectorXd Bound(const Config& cfg, const std::string& key, int n,
                      const Eigen::VectorXd& fallback) {
  if (!cfg.Has(key)) return fallback;
  if (cfg.IsNone(key)) return Eigen::VectorXd::Constant(n, kInf);
  Eigen::VectorXd v = ToEigen(cfg.GetVector(key, n));
  for (int i = 0; i < n; ++i) {
    if (!(v[i] > 0)) {
      throw InputError(key + "[" + std::to_string(i) + "]: must be positive (or none), got " +
                       FormatNumber(v[i]));
    }
  }
  return v;
}

int PositiveInt(const Config& cfg, const std::string& key, int fallback) {
  const int v = cfg.GetInt(key, fallback);
  if (v < 1) throw InputError(key + ": must be a positive integer, got " + std::to_string(v));
  return v;
}

double PositiveDouble(const Config& cfg, const std::string& key, double fallback) {
  const double v = cfg.GetDouble(key, fallback);
  if (!(v > 0) || !std::isfinite(v)) {
    throw InputError(key + ": must be a positive number, got " + FormatNumber(v));
  }
  return v;
}

// A positive scalar limit, or none (+inf) when absent or `none`.
double ScalarBound(const Config& cfg, const std::string& key) {
  if (!cfg.Has(key) || cfg.IsNone(key)) return kInf;
  const double v = cfg.GetDouble(key, kInf);
  if (!(v > 0)) throw InputError(key + ": must be positive (or none), got " + FormatNumber(v));
  return v;
}

void InRange(const std::string& key, double v, double lo, double hi, const std::string& unit) {
  if (v >= lo && v <= hi) return;
  throw InputError(key + ": must be within [" + FormatNumber(lo) + ", " + FormatNumber(hi) + "] " +
                   unit + ", got " + FormatNumber(v));
}

void LoadModel(const Config& cfg, const fs::path& base_dir, PlanSetup* s) {
  if (!cfg.Has("model")) {
    throw InputError("model: required key is missing (a name such as rocr6, a .urdf/.yaml file, "
                     "or {plugin: file.so})");
  }
  try {
    if (cfg.IsMap("model")) {
      s->model_spec = ResolveFile(cfg.GetRequiredString("model.plugin"), base_dir);
      s->model = models::LoadModelPlugin(s->model_spec);
    } else {
      s->model_spec = cfg.GetString("model", "");
      if (HasModelFileExtension(s->model_spec)) {
        s->model_spec = ResolveFile(s->model_spec, base_dir);
      }
      s->model = models::MakeModel(s->model_spec);
    }
  } catch (const InputError& e) {
    const std::string msg = e.what();
    if (msg.rfind("model", 0) == 0) throw;
    throw InputError("model: " + msg);
  }
}

void LoadJoints(const Config& cfg, bool rocr6, PlanSetup* s) {
  const int n = s->model->dof();
  if (cfg.Has("q0")) {
    s->q0 = JointVector(cfg, "q0", n);
  } else if (rocr6) {
    s->q0 = models::Rocr6Q0();
  } else {
    throw InputError("q0: required key is missing (the start configuration, " + std::to_string(n) +
                     " joint values in rad)");
  }
  if (cfg.Has("qf")) {
    s->qf = JointVector(cfg, "qf", n);
  } else if (s->path->closed()) {
    s->qf = s->q0;
  }
  const Eigen::VectorXd lo = s->model->position_lower(), hi = s->model->position_upper();
  Eigen::VectorXd model_qmax = lo.cwiseAbs().cwiseMax(hi.cwiseAbs());
  if (rocr6) model_qmax = models::Rocr6Qmax();
  s->qmax = Bound(cfg, "qmax", n, model_qmax);
  if (cfg.Has("qmax") || rocr6) s->pp.qmax = s->qmax;
  s->execution_limits.position_lower = lo.cwiseMax(-s->qmax);
  s->execution_limits.position_upper = hi.cwiseMin(s->qmax);
}

void LoadOrientation(const Config& cfg, PlanSetup* s) {
  recipes::OrientationConfig oc;
  if (cfg.Has("orientation") && cfg.IsNone("orientation")) {
    oc.type = "none";
  } else if (cfg.IsMap("orientation")) {
    oc = recipes::ParseOrientationConfig(cfg.Dump("orientation"));
  } else if (cfg.Has("orientation")) {
    oc = recipes::ParseOrientationConfig("type: " + cfg.GetString("orientation", ""));
  }
  s->orientation_type = oc.type;
  const Eigen::Matrix3d r0 = models::tool_pose<double>(*s->model, s->q0).R;
  s->orientation = recipes::MakeOrientationProfile(oc, r0, s->path->length());
}

void LoadSolver(const Config& cfg, PlanSetup* s) {
  const std::string name = cfg.GetString("solver.name", "ipopt");
  std::unique_ptr<NlpSolver> solver;
  try {
    solver = MakeSolver(name);
  } catch (const InputError& e) {
    throw InputError(std::string("solver.name: ") + e.what());
  }
  const auto map = cfg.GetScalarMap("solver.options");
  SolverOptions options;
  try {
    options = SolverOptionsFromMap(map);
    solver->ValidateOptions(options);
  } catch (const InputError& e) {
    throw InputError(std::string("solver.options: ") + e.what());
  }
  auto has = [&](const char* key) {
    for (const auto& kv : map) {
      if (kv.first == key) return true;
    }
    return false;
  };
  s->pp.solver = s->tp.solver = name;
  s->tp.solver_options = options;
  s->pp.solver_options = options;
  if (!has("tolerance")) s->pp.solver_options.tolerance = kPpDefaultTolerance;
  if (!has("constraint_tolerance")) {
    s->pp.solver_options.constraint_tolerance = kPpDefaultConstraintTolerance;
  }
}

void LoadPathPlanning(const Config& cfg, PlanSetup* s) {
  const int n = s->model->dof();
  recipes::PathPlanningOptions& o = s->pp;
  o.initial_intervals = PositiveInt(cfg, "pp.intervals", o.initial_intervals);
  CheckNlpBudget("pp.intervals", o.initial_intervals, PpVariables(o.initial_intervals + 1, n),
                 "the path-planning NLP");
  o.tol_joint_rad = PositiveDouble(cfg, "pp.tol_joint_rad", o.tol_joint_rad);
  o.tol_cartesian_mm = PositiveDouble(cfg, "pp.tol_cartesian_mm", o.tol_cartesian_mm);
  o.max_iterations = PositiveInt(cfg, "pp.max_iterations", o.max_iterations);
  o.max_nodes = PositiveInt(cfg, "pp.max_nodes", o.max_nodes);
  if (o.max_nodes < o.initial_intervals + 1) {
    throw InputError("pp.max_nodes = " + std::to_string(o.max_nodes) + ": must be at least the " +
                     std::to_string(o.initial_intervals + 1) +
                     " initial nodes of pp.intervals = " + std::to_string(o.initial_intervals));
  }
  CheckNlpBudget("pp.max_nodes", o.max_nodes, PpVariables(o.max_nodes, n),
                 "the path-planning NLP at pp.max_nodes nodes");
  o.error_samples = PositiveInt(cfg, "pp.error_samples", o.error_samples);
  InRange("pp.error_samples", o.error_samples, 1, kMaxErrorSamples, "samples per interval");
  const std::string guess = cfg.GetString("pp.guess", "ik");
  if (guess == "ik") {
    o.guess = recipes::PathPlanningOptions::Guess::kIk;
  } else if (guess == "zero") {
    o.guess = recipes::PathPlanningOptions::Guess::kZero;
  } else {
    throw InputError("pp.guess: unknown value '" + guess + "' (expected 'ik' or 'zero')");
  }
  o.regularization = cfg.GetDouble("pp.regularization", o.regularization);
  if (!(o.regularization >= 0) || !std::isfinite(o.regularization)) {
    throw InputError("pp.regularization: must be >= 0, got " + FormatNumber(o.regularization));
  }
  if (cfg.Has("pp.umax") && !cfg.IsNone("pp.umax")) {
    o.umax = Bound(cfg, "pp.umax", n, Eigen::VectorXd());
  }
  if (const std::string e = o.Validate(); !e.empty()) {
    throw InputError(e.rfind("pp.", 0) == 0 || e.rfind("solver", 0) == 0 ? e : "pp: " + e);
  }
}

void LoadTrajectoryPlanning(const Config& cfg, PlanSetup* s) {
  const int n = s->model->dof();
  recipes::TrajectoryPlanningOptions& o = s->tp;
  o.formulation = recipes::ParseTpFormulation(
      cfg.GetString("tp.formulation", recipes::ToString(kDefaultTpFormulation)));
  o.objective = recipes::ParseTpObjective(cfg.GetString("tp.objective", "time-energy"));
  o.energy_weight = cfg.GetDouble("tp.energy_weight", o.energy_weight);
  if (!(o.energy_weight >= 0) || !std::isfinite(o.energy_weight)) {
    throw InputError("tp.energy_weight: must be >= 0, got " + FormatNumber(o.energy_weight));
  }
  o.speed_profile = recipes::ParseSpeedProfile(cfg.GetString("tp.speed_profile", "constant"));
  o.ramp_length_mm = cfg.GetDouble("tp.ramp_length_mm", o.ramp_length_mm);
  if (!std::isfinite(o.ramp_length_mm) || o.ramp_length_mm < 0 ||
      o.ramp_length_mm >= s->path->length()) {
    throw InputError("tp.ramp_length_mm: must be >= 0 (0: 10 % of the path) and shorter than the "
                     "path (" +
                     FormatNumber(s->path->length()) + " mm), got " +
                     FormatNumber(o.ramp_length_mm));
  }
  o.intervals_per_phase = PositiveInt(cfg, "tp.intervals_per_phase", o.intervals_per_phase);
  o.grid_per_phase = PositiveInt(cfg, "tp.grid_per_phase", o.grid_per_phase);
  o.limit_points_between = cfg.GetInt("tp.limit_points_between", o.limit_points_between);
  InRange("tp.limit_points_between", o.limit_points_between, 0, kMaxLimitPointsBetween,
          "points per half-interval");
  o.limit_rounds = cfg.GetInt("tp.limit_rounds", o.limit_rounds);
  InRange("tp.limit_rounds", o.limit_rounds, 0, kMaxLimitRounds, "re-solves");
  o.check_period_s = PositiveDouble(cfg, "tp.check_period_s", o.check_period_s);
  const bool drop_all = cfg.Has("tp.limits") && cfg.IsNone("tp.limits");
  const Eigen::VectorXd none = Eigen::VectorXd::Constant(n, kInf);
  o.limits.torque = drop_all ? none : Bound(cfg, "tp.limits.torque", n, s->model->torque_limit());
  o.limits.velocity =
      drop_all ? none : Bound(cfg, "tp.limits.velocity", n, s->model->velocity_limit());
  o.limits.acceleration =
      drop_all ? none : Bound(cfg, "tp.limits.acceleration", n, s->model->acceleration_limit());
  o.limits.jerk = drop_all ? none : Bound(cfg, "tp.limits.jerk", n, none);
  o.limits.tool_speed_mm_s = drop_all ? kInf : ScalarBound(cfg, "tp.limits.tool_speed_mm_s");
  o.limits.tool_acceleration_mm_s2 =
      drop_all ? kInf : ScalarBound(cfg, "tp.limits.tool_acceleration_mm_s2");
  if (cfg.Has("tp.cruise_speed_mm_s") && !cfg.IsNone("tp.cruise_speed_mm_s")) {
    o.cruise_speed_mm_s = PositiveDouble(cfg, "tp.cruise_speed_mm_s", 0.0);
  }
  o.limits.position_lower = s->execution_limits.position_lower;
  o.limits.position_upper = s->execution_limits.position_upper;
  s->execution_limits = o.limits;
  if (const std::string e = o.Validate(n); !e.empty()) {
    throw InputError(e.rfind("tp.", 0) == 0 ? e : "solver.options: " + e);
  }
}

void LoadExecution(const Config& cfg, PlanSetup* s) {
  recipes::ExecutionOptions& o = s->execution;
  o.servo_period_s = cfg.GetDouble("execution.servo_period_s", o.servo_period_s);
  o.simulate = cfg.GetBool("execution.simulate", o.simulate);
  o.simulation_rate_hz = cfg.GetDouble("execution.simulation_rate_hz", o.simulation_rate_hz);
  if (cfg.Has("execution.controller")) {
    try {
      o.controller = recipes::ControllerFromString(cfg.GetString("execution.controller", ""));
    } catch (const InputError& e) {
      throw InputError(std::string("execution.controller: ") + e.what());
    }
  }
  if (cfg.Has("execution.torque_update")) {
    try {
      o.torque_update =
          recipes::TorqueUpdateFromString(cfg.GetString("execution.torque_update", ""));
    } catch (const InputError& e) {
      throw InputError(std::string("execution.torque_update: ") + e.what());
    }
  }
  o.natural_frequency_rad_s =
      cfg.GetDouble("execution.natural_frequency_rad_s", o.natural_frequency_rad_s);
  o.damping_ratio = cfg.GetDouble("execution.damping_ratio", o.damping_ratio);
  o.mass_scale = cfg.GetDouble("execution.mass_scale", o.mass_scale);
  o.accuracy_mm = cfg.GetDouble("execution.accuracy_mm", o.accuracy_mm);
  if (const std::string e = o.Validate(); !e.empty()) {
    throw InputError(e.rfind("execution", 0) == 0 ? e : "execution: " + e);
  }
  // Documented ranges (docs/plan.md): a servo period of more than a second checks nothing
  // between its samples; below a microsecond, or a simulation above a megahertz, no arm runs.
  InRange("execution.servo_period_s", o.servo_period_s, kMinPeriodS, kMaxServoPeriodS, "s");
  InRange("execution.simulation_rate_hz", o.simulation_rate_hz, 1.0, kMaxSimulationRateHz, "Hz");
  InRange("tp.check_period_s", s->tp.check_period_s, kMinPeriodS, o.servo_period_s,
          "s (at most execution.servo_period_s: a coarser check misses what the servo sees)");
}

bool IsPaperCircle(const PlanSetup& s) {
  if (s.path_type != "circle" || !s.path->closed()) return false;
  const double kTol = 1e-6;
  const double L = s.path->length();
  return std::abs(L - 200 * M_PI) < kTol &&
         (s.path->position(0) - Eigen::Vector3d(350, 350, 300)).norm() < kTol &&
         (s.path->position(L / 4) - Eigen::Vector3d(250, 450, 300)).norm() < kTol;
}

}  // namespace

const std::vector<std::string>& PlanKnownKeys() {
  static const std::vector<std::string> keys = {"model",
                                                "model.plugin",
                                                "path",
                                                "path.*",
                                                "orientation",
                                                "orientation.*",
                                                "q0",
                                                "qf",
                                                "qmax",
                                                "pp",
                                                "pp.intervals",
                                                "pp.tol_joint_rad",
                                                "pp.tol_cartesian_mm",
                                                "pp.max_iterations",
                                                "pp.max_nodes",
                                                "pp.guess",
                                                "pp.regularization",
                                                "pp.umax",
                                                "pp.error_samples",
                                                "tp",
                                                "tp.formulation",
                                                "tp.objective",
                                                "tp.energy_weight",
                                                "tp.speed_profile",
                                                "tp.ramp_length_mm",
                                                "tp.intervals_per_phase",
                                                "tp.grid_per_phase",
                                                "tp.limit_points_between",
                                                "tp.limit_rounds",
                                                "tp.check_period_s",
                                                "tp.limits",
                                                "tp.limits.torque",
                                                "tp.limits.velocity",
                                                "tp.limits.acceleration",
                                                "tp.limits.jerk",
                                                "tp.limits.tool_speed_mm_s",
                                                "tp.limits.tool_acceleration_mm_s2",
                                                "tp.cruise_speed_mm_s",
                                                "execution",
                                                "execution.servo_period_s",
                                                "execution.simulate",
                                                "execution.simulation_rate_hz",
                                                "execution.controller",
                                                "execution.torque_update",
                                                "execution.natural_frequency_rad_s",
                                                "execution.damping_ratio",
                                                "execution.mass_scale",
                                                "execution.accuracy_mm",
                                                "solver",
                                                "solver.name",
                                                "solver.options.*",
                                                "baseline",
                                                "compare_formulations",
                                                "time_budget_s",
                                                "sparsity"};
  return keys;
}

double PpVariables(int nodes, int dof) {
  // Hermite-Simpson: q and u = dq/ds at every node and midpoint.
  return 4.0 * dof * std::max(nodes - 1, 1) + 2.0 * dof;
}

recipes::TpFormulation ComparisonFormulation(const PlanSetup& s) {
  return s.tp.formulation != recipes::TpFormulation::kFull ? recipes::TpFormulation::kFull
                                                           : recipes::TpFormulation::kConvex;
}

double TpVariables(const PlanSetup& s, recipes::TpFormulation formulation, int phases) {
  const int n = s.model->dof();
  switch (formulation) {
    case recipes::TpFormulation::kConvex:
      // b and s'' per grid point (the jerk form doubles the grid).
      return 2.0 * phases * s.tp.grid_per_phase *
                 (s.tp.limits.jerk.array().isFinite().any() ? 2 : 1) +
             2;
    case recipes::TpFormulation::kReduced:
      // (s, sd) and sdd at every node and midpoint, plus the phase times.
      return phases * (2.0 * s.tp.intervals_per_phase * 3 + 1);
    case recipes::TpFormulation::kFull:
      // (q, qd) and (qdd, tau) at every node and midpoint, plus the phase times.
      return phases * (2.0 * s.tp.intervals_per_phase * 4 * n + 1);
  }
  return 0;
}

PlanSetup LoadPlanSetup(const Config& cfg, const std::string& config_file) {
  cfg.CheckKnownKeys(PlanKnownKeys());
  for (const char* section : {"pp", "tp", "execution", "solver"}) {
    RequireMapOrAbsent(cfg, section, false);
  }
  RequireMapOrAbsent(cfg, "tp.limits", true);
  if (!cfg.IsMap("path")) {
    throw InputError(cfg.Has("path") ? "path: expected a map with a type (docs/paths.md), got '" +
                                           cfg.Dump("path") + "'"
                                     : "path: required section is missing");
  }
  PlanSetup s;
  s.config_file = config_file;
  const fs::path base_dir = fs::path(config_file).parent_path();
  LoadModel(cfg, base_dir, &s);
  const bool rocr6 = s.model_spec == "rocr6";

  const recipes::PathConfig pc = recipes::ParsePathConfig(cfg.Dump("path"), base_dir.string());
  s.path_type = pc.type;
  s.path = recipes::MakePath(pc);

  LoadJoints(cfg, rocr6, &s);
  LoadOrientation(cfg, &s);
  LoadSolver(cfg, &s);
  LoadPathPlanning(cfg, &s);
  LoadTrajectoryPlanning(cfg, &s);
  LoadExecution(cfg, &s);
  // The plan is sampled on the controller's grid, so the servo samples coincide with the
  // plan's own (and the limit check's 1 ms grid contains them when the period is a multiple).
  s.tp.sample_period_s = s.execution.servo_period_s;
  s.tp.max_samples = kMaxSamples;  // the library's guard, at the CLI's cap (cli/budget.h)
  s.pp.sparsity = s.tp.sparsity = ParseSparsityMode(cfg.GetString("sparsity", "block"));
  s.baseline = cfg.GetBool("baseline", false);
  s.compare_formulations = cfg.GetBool("compare_formulations", false);
  if (s.compare_formulations) {
    // The comparison's formulation must support the process limits set here.
    recipes::TrajectoryPlanningOptions other = s.tp;
    other.formulation = ComparisonFormulation(s);
    if (const std::string e = other.Validate(s.model->dof()); !e.empty()) {
      throw InputError("compare_formulations: the comparison's tp.formulation " +
                       recipes::ToString(other.formulation) + " cannot plan this: " + e +
                       "; turn one of them off");
    }
  }
  // TP on the initial mesh must fit, in the plan's formulation and in the one the comparison
  // solves (a finer PP mesh is checked again before each TP runs).
  const int phases0 = s.pp.initial_intervals;
  auto check_tp = [&](recipes::TpFormulation f, const std::string& why) {
    const bool convex = f == recipes::TpFormulation::kConvex;
    CheckNlpBudget(convex ? "tp.grid_per_phase" : "tp.intervals_per_phase",
                   convex ? s.tp.grid_per_phase : s.tp.intervals_per_phase,
                   TpVariables(s, f, phases0),
                   "the " + recipes::ToString(f) + " trajectory-planning NLP" + why + " on the " +
                       std::to_string(phases0) + " phases of the initial PP mesh (pp.intervals)");
  };
  check_tp(s.tp.formulation, "");
  if (s.compare_formulations) check_tp(ComparisonFormulation(s), " of compare_formulations");
  s.paper_case = rocr6 && IsPaperCircle(s);
  return s;
}

}  // namespace sotp::cli
